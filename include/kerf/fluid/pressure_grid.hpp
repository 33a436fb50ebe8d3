#pragma once
// Finite-volume pore-pressure grid (module `fluid`; knows nothing of particles).
//
//   S dp/dt - div(kappa/mu (grad p - rho_w g)) = -q,   S = n beta_f (+ skeleton compressibility),
//
// q the volumetric strain rate of the skeleton [1/s], on a structured grid of box
// cells distributed with a PETSc DMDA. Backward Euler in time; face transmissibilities
// use the harmonic mean of the two cells' permeabilities; a pressure boundary acts at
// the boundary face (half a cell from the centre); an axis may be periodic. The linear
// solver is a PETSc KSP, configured from the options database (prefix `fluid_`, e.g.
// -fluid_ksp_type cg -fluid_pc_type gamg -fluid_ksp_monitor).
//
// Cavitation: with a vapour pressure set, p >= p_v is imposed as a bound and each step
// is solved as a variational inequality (PETSc SNES, reduced-space active set,
// -fluid_snes_* options); cells held at the bound are the cavitated ones.
//
// Besides the fields of the equation the grid keeps work fields (cell gradients, Darcy
// fluxes, deposited solid volume and flux) so that a caller can move blocks of cells to
// and from the ranks that need them (gather/deposit over a CellWindow).
#include <petscdmda.h>
#include <petscksp.h>
#include <petscsnes.h>

#include <array>
#include <functional>
#include <optional>
#include <span>
#include <vector>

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
  Vec3 lo = Vec3::Zero();             ///< corner of the grid [m]
  std::array<int, 3> cells{1, 1, 1};  ///< cells per axis
  Vec3 spacing = Vec3::Ones();        ///< cell edge per axis [m]
  std::array<bool, 3> periodic{false, false, false};
  double viscosity = 1.0e-3;           ///< mu [Pa s]
  double water_density = 1000.0;       ///< rho_w [kg/m^3]
  Vec3 gravity = Vec3::Zero();         ///< the Darcy flux is -kappa/mu (grad p - rho_w g)
  Hydrostatic hydrostatic;             ///< pressure of Ambient faces
  std::array<FluidFaceBC, 6> faces{};  ///< x0, x1, y0, y1, z0, z1 (ignored on periodic axes)
  /// A cell this permeable or less is sealed (a tool): the gradient at its faces is that
  /// of no flow, as at a wall, so its held pressure pushes no grain.
  double sealed_permeability = 0.0;

  double cell_volume() const { return spacing[0] * spacing[1] * spacing[2]; }
  /// Centre of cell (i, j, k) (global indices).
  Vec3 centre(int i, int j, int k) const {
    return lo + Vec3((i + 0.5) * spacing[0], (j + 0.5) * spacing[1], (k + 0.5) * spacing[2]);
  }
  Vec3 hi() const { return lo + Vec3(cells[0] * spacing[0], cells[1] * spacing[1], cells[2] * spacing[2]); }
};

/// Cell fields, one value per cell. The first four define the equation; Porosity is
/// kept for output; the rest are work fields of callers (see compute_gradients()).
enum class FluidField {
  Permeability,
  Storage,
  Source,
  Pressure,
  Porosity,
  SolidVolume,
  SolidFluxX,
  SolidFluxY,
  SolidFluxZ,
  VelocityX,
  VelocityY,
  VelocityZ,
  GradX,
  GradY,
  GradZ,
  FluxX,
  FluxY,
  FluxZ,
  ForceX,
  ForceY,
  ForceZ,
  SkeletonWeight,
  FaceOpenX,  ///< the open part of each cell's lower face on x (the tools' share taken off)
  FaceOpenY,
  FaceOpenZ,
  Count
};

/// A block of cells lo[d] .. lo[d] + n[d] - 1 per axis; on periodic axes the indices
/// wrap, elsewhere they must lie in the grid. Values are stored i fastest, then j, k.
struct CellWindow {
  std::array<int, 3> lo{0, 0, 0};
  std::array<int, 3> n{0, 0, 0};
  std::size_t size() const {
    return static_cast<std::size_t>(n[0]) * static_cast<std::size_t>(n[1]) * static_cast<std::size_t>(n[2]);
  }
  std::size_t index(int i, int j, int k) const {  ///< offsets from lo
    return static_cast<std::size_t>(i) +
           static_cast<std::size_t>(n[0]) *
               (static_cast<std::size_t>(j) + static_cast<std::size_t>(n[1]) * k);
  }
  bool operator==(const CellWindow&) const = default;
};

class PressureGrid {
 public:
  PressureGrid(MPI_Comm comm, const FluidGridSpec& spec);
  ~PressureGrid();
  PressureGrid(const PressureGrid&) = delete;
  PressureGrid& operator=(const PressureGrid&) = delete;

  const FluidGridSpec& spec() const { return spec_; }
  /// Centre of cell (i, j, k).
  Vec3 centre(int i, int j, int k) const;
  /// Sets a field on the cells this rank owns from f(i, j, k) (global cell indices).
  void set(FluidField field, const std::function<double(int, int, int)>& f);
  /// Calls f(i, j, k, value) for every cell this rank owns.
  void visit(FluidField field, const std::function<void(int, int, int, double)>& f) const;
  /// Replaces each owned cell's value v by f(i, j, k, v).
  void update(FluidField field, const std::function<double(int, int, int, double)>& f);
  /// The cells this rank owns: first index and count per axis.
  CellWindow owned() const;
  /// One backward-Euler step of length dt: pressure(t + dt) from pressure(t).
  /// Returns the linear iteration count; throws Error if the solver diverged.
  int step(double dt);
  /// Sum over all cells of field * cell volume (collective).
  double integral(FluidField field) const;
  /// Smallest and largest value of a field over all cells (collective).
  double min(FluidField field) const;
  double max(FluidField field) const;
  /// Imposes p >= p_v [Pa absolute] from the next step on (cavitation).
  void set_vapour_pressure(double p_v);
  /// Volume of the cells held at the vapour pressure after the last step [m^3] (collective).
  double cavitated_volume() const;
  /// Whether the cell's pressure sits at the vapour bound.
  bool cavitated(double pressure) const;

  /// Cell-centred pressure gradient (GradX..Z, the mean of the gradients in the cell's
  /// two halves, each face's drop shared by the two cells in proportion to their
  /// resistance 1 / kappa; boundary conditions included) and Darcy flux (FluxX..Z, the
  /// mean of the two face fluxes) from the current pressure and permeability (collective).
  void compute_gradients();
  /// out = div(fx, fy, fz) by face values: the mean of the two cells', or with face_weight
  /// their mean weighted by that field (the plain mean where both weights are zero); a
  /// NoFlow face has no normal component, an open face takes the cell's value; periodic
  /// axes wrap. With face_open (FaceOpenX..Z: the open part of each cell's lower face)
  /// each face value is multiplied by its open part; the upper face of the grid's last
  /// cell on a closed axis counts as open (collective).
  void divergence(FluidField fx, FluidField fy, FluidField fz, FluidField out,
                  std::optional<FluidField> face_weight = std::nullopt, bool face_open = false);

  /// Copies fields on the window's cells to this rank: out[f * w.size() + w.index(..)]
  /// (collective: every rank calls it, with its own window). A caller with several
  /// kinds of window gives each its own slot (0, 1 or 2) so its transfer plan is kept.
  void gather(std::span<const FluidField> fields, const CellWindow& w, std::vector<double>& out,
              int slot = 0);
  /// Sets each field to the sum over ranks of the window values they pass, zero in cells
  /// no rank covers (collective); values laid out as in gather().
  void deposit(std::span<const FluidField> fields, const CellWindow& w, const std::vector<double>& values,
               int slot = 0);

 private:
  ::Vec vec(FluidField f) const;
  /// Right-hand side every step; the matrix only when it changed (returns true then).
  bool assemble(double dt);
  int solve_bounded();
  int solve_linear(::Vec p);
  /// Pressure on the boundary face of cell (i, j, k) on `axis`, side -1 or +1, of a
  /// Pressure or Ambient face.
  double face_pressure(const FluidFaceBC& bc, PetscInt i, PetscInt j, PetscInt k, int axis,
                       PetscInt side) const;
  double absolute_tolerance();
  struct Transfer {
    CellWindow window{};
    VecScatter scatter = nullptr;
    ::Vec values = nullptr;
  };
  Transfer& prepare_window(const CellWindow& w, int slot);
  static PetscErrorCode residual(SNES snes, ::Vec p, ::Vec r, void* ctx);
  static PetscErrorCode jacobian(SNES snes, ::Vec p, Mat a, Mat pre, void* ctx);

  FluidGridSpec spec_;
  MPI_Comm comm_;
  bool matrix_stale_ = true;
  double matrix_dt_ = 0.0;
  DM da_ = nullptr;
  mutable std::array<::Vec, static_cast<std::size_t>(FluidField::Count)> fields_{};
  ::Vec rhs_ = nullptr;
  Mat a_ = nullptr;
  KSP ksp_ = nullptr;
  bool bounded_ = false;
  double vapour_pressure_ = 0.0;
  SNES snes_ = nullptr;
  ::Vec lower_ = nullptr, upper_ = nullptr, residual_ = nullptr, trial_ = nullptr;
  // Window transfers, each rebuilt when its window changes.
  std::array<Transfer, 3> transfers_{};
};

}  // namespace kerf
