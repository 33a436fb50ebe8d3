#pragma once
// Finite-volume pore-pressure grid (module `fluid`; knows nothing of particles).
//
//   S dp/dt - div(kappa/mu grad p) = -q,   S = n beta_f (+ skeleton compressibility),
//
// q the volumetric strain rate of the skeleton [1/s], on a structured grid of cubic
// cells distributed with a PETSc DMDA. Backward Euler in time; face transmissibilities
// use the harmonic mean of the two cells' permeabilities; a pressure boundary acts at
// the boundary face (half a cell from the centre). The linear solver is a PETSc KSP,
// configured from the options database (prefix `fluid_`, e.g. -fluid_ksp_type cg
// -fluid_pc_type gamg -fluid_ksp_monitor).
//
// Cavitation: with a vapour pressure set, p >= p_v is imposed as a bound and each step
// is solved as a variational inequality (PETSc SNES, reduced-space active set,
// -fluid_snes_* options); cells held at the bound are the cavitated ones.
#include <petscdmda.h>
#include <petscksp.h>
#include <petscsnes.h>

#include <array>
#include <functional>

#include "kerf/core/vec3.hpp"

namespace kerf {

struct FluidFaceBC {
  enum class Kind { NoFlow, Pressure, Inflow };
  Kind kind = Kind::NoFlow;
  double value = 0.0;  ///< Pressure: p at the face [Pa]; Inflow: Darcy flux into the grid [m/s]
};

struct FluidGridSpec {
  Vec3 lo = Vec3::Zero();              ///< corner of the grid [m]
  std::array<int, 3> cells{1, 1, 1};   ///< cells per axis
  double cell_size = 1.0;              ///< edge of a cubic cell [m]
  double viscosity = 1.0e-3;           ///< mu [Pa s]
  std::array<FluidFaceBC, 6> faces{};  ///< x0, x1, y0, y1, z0, z1
};

/// Cell fields, one value per cell.
enum class FluidField { Permeability, Storage, Source, Pressure };

class PressureGrid {
 public:
  PressureGrid(MPI_Comm comm, const FluidGridSpec& spec);
  ~PressureGrid();
  PressureGrid(const PressureGrid&) = delete;
  PressureGrid& operator=(const PressureGrid&) = delete;

  const FluidGridSpec& spec() const { return spec_; }
  /// Sets a field on the cells this rank owns from f(i, j, k) (global cell indices).
  void set(FluidField field, const std::function<double(int, int, int)>& f);
  /// Calls f(i, j, k, value) for every cell this rank owns.
  void visit(FluidField field, const std::function<void(int, int, int, double)>& f) const;
  /// One backward-Euler step of length dt: pressure(t + dt) from pressure(t).
  /// Returns the KSP iteration count; throws Error if the solver diverged.
  int step(double dt);
  /// Sum over all cells of field * cell volume (collective).
  double integral(FluidField field) const;
  /// Imposes p >= p_v [Pa absolute] from the next step on (cavitation).
  void set_vapour_pressure(double p_v);
  /// Volume of the cells held at the vapour pressure after the last step [m^3] (collective).
  double cavitated_volume() const;

 private:
  ::Vec vec(FluidField f) const;
  void assemble(double dt);
  int solve_bounded();
  static PetscErrorCode residual(SNES snes, ::Vec p, ::Vec r, void* ctx);
  static PetscErrorCode jacobian(SNES snes, ::Vec p, Mat a, Mat pre, void* ctx);

  FluidGridSpec spec_;
  DM da_ = nullptr;
  ::Vec kappa_ = nullptr, storage_ = nullptr, source_ = nullptr, pressure_ = nullptr, rhs_ = nullptr;
  Mat a_ = nullptr;
  KSP ksp_ = nullptr;
  bool bounded_ = false;
  double vapour_pressure_ = 0.0;
  SNES snes_ = nullptr;
  ::Vec lower_ = nullptr, upper_ = nullptr, residual_ = nullptr;
};

}  // namespace kerf
