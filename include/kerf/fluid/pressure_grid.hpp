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
  /// NoFlow: impermeable. Pressure: p = value on the face. Ambient: the hydrostatic
  /// pressure of the open water (FluidGridSpec::hydrostatic) on the face. Inflow: a Darcy
  /// flux `value` into the grid [m/s].
  enum class Kind { NoFlow, Pressure, Ambient, Inflow };
  Kind kind = Kind::NoFlow;
  double value = 0.0;
};

/// Pressure of still water: p(x) = p_ref + rho_w g . (x - x_ref), e.g. p_ref =
/// p_atm + rho_w |g| h_w at the bed surface x_ref under h_w of water.
struct Hydrostatic {
  double p_ref = 101325.0;  ///< [Pa absolute]
  Vec3 x_ref = Vec3::Zero();
  double pressure_at(const Vec3& x, const Vec3& gravity, double density) const {
    return p_ref + density * gravity.dot(x - x_ref);
  }
};

struct FluidGridSpec {
  Vec3 lo = Vec3::Zero();              ///< corner of the grid [m]
  std::array<int, 3> cells{1, 1, 1};   ///< cells per axis
  double cell_size = 1.0;              ///< edge of a cubic cell [m]
  double viscosity = 1.0e-3;           ///< mu [Pa s]
  double water_density = 1000.0;       ///< rho_w [kg/m^3]
  Vec3 gravity = Vec3::Zero();         ///< the Darcy flux is -kappa/mu (grad p - rho_w g)
  Hydrostatic hydrostatic;             ///< pressure of Ambient faces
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
  /// Right-hand side every step; the matrix only when it changed (returns true then).
  bool assemble(double dt);
  Vec3 centre(PetscInt i, PetscInt j, PetscInt k) const;
  int solve_bounded();
  static PetscErrorCode residual(SNES snes, ::Vec p, ::Vec r, void* ctx);
  static PetscErrorCode jacobian(SNES snes, ::Vec p, Mat a, Mat pre, void* ctx);

  FluidGridSpec spec_;
  MPI_Comm comm_;
  bool matrix_stale_ = true;
  double matrix_dt_ = 0.0;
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
