#include "kerf/fluid/pressure_grid.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "kerf/core/error.hpp"

namespace kerf {

namespace {

void check(PetscErrorCode code, const char* what) {
  if (code != 0) throw Error(std::string("PETSc: ") + what + " failed (error " + std::to_string(code) + ")");
}

/// Harmonic mean: the face between a tight and an open cell is as tight as the tight one.
double harmonic(double a, double b) { return a > 0.0 && b > 0.0 ? 2.0 * a * b / (a + b) : 0.0; }

constexpr std::size_t idx(FluidField f) { return static_cast<std::size_t>(f); }

// A ghosted copy of a global field, released on scope exit.
class LocalField {
 public:
  LocalField(DM da, ::Vec global) : da_(da) {
    check(DMGetLocalVector(da_, &local_), "DMGetLocalVector");
    check(DMGlobalToLocalBegin(da_, global, INSERT_VALUES, local_), "DMGlobalToLocalBegin");
    check(DMGlobalToLocalEnd(da_, global, INSERT_VALUES, local_), "DMGlobalToLocalEnd");
    check(DMDAVecGetArrayRead(da_, local_, &a_), "DMDAVecGetArrayRead");
  }
  ~LocalField() {
    DMDAVecRestoreArrayRead(da_, local_, &a_);
    DMRestoreLocalVector(da_, &local_);
  }
  LocalField(const LocalField&) = delete;
  LocalField& operator=(const LocalField&) = delete;
  double operator()(PetscInt i, PetscInt j, PetscInt k) const { return a_[k][j][i]; }

 private:
  DM da_;
  ::Vec local_ = nullptr;
  const PetscScalar*** a_ = nullptr;
};

// Write access to the owned cells of a global field.
class OwnedField {
 public:
  OwnedField(DM da, ::Vec v) : da_(da), v_(v) { check(DMDAVecGetArray(da_, v_, &a_), "DMDAVecGetArray"); }
  ~OwnedField() { DMDAVecRestoreArray(da_, v_, &a_); }
  OwnedField(const OwnedField&) = delete;
  OwnedField& operator=(const OwnedField&) = delete;
  PetscScalar& operator()(PetscInt i, PetscInt j, PetscInt k) { return a_[k][j][i]; }

 private:
  DM da_;
  ::Vec v_;
  PetscScalar*** a_ = nullptr;
};

template <class F>
void for_owned(DM da, F&& f) {
  PetscInt x0, y0, z0, nx, ny, nz;
  check(DMDAGetCorners(da, &x0, &y0, &z0, &nx, &ny, &nz), "DMDAGetCorners");
  for (PetscInt k = z0; k < z0 + nz; ++k)
    for (PetscInt j = y0; j < y0 + ny; ++j)
      for (PetscInt i = x0; i < x0 + nx; ++i) f(i, j, k);
}

}  // namespace

PressureGrid::PressureGrid(MPI_Comm comm, const FluidGridSpec& spec) : spec_(spec), comm_(comm) {
  const auto& c = spec.cells;
  auto bt = [&](int d) {
    return spec.periodic[static_cast<std::size_t>(d)] ? DM_BOUNDARY_PERIODIC : DM_BOUNDARY_NONE;
  };
  check(DMDACreate3d(comm, bt(0), bt(1), bt(2), DMDA_STENCIL_STAR, c[0], c[1], c[2], PETSC_DECIDE,
                     PETSC_DECIDE, PETSC_DECIDE, 1, 1, nullptr, nullptr, nullptr, &da_),
        "DMDACreate3d");
  check(DMSetUp(da_), "DMSetUp");
  for (FluidField f :
       {FluidField::Permeability, FluidField::Storage, FluidField::Source, FluidField::Pressure})
    vec(f);
  check(DMCreateGlobalVector(da_, &rhs_), "DMCreateGlobalVector");
  check(DMCreateMatrix(da_, &a_), "DMCreateMatrix");
  check(KSPCreate(comm, &ksp_), "KSPCreate");
  check(KSPSetOptionsPrefix(ksp_, "fluid_"), "KSPSetOptionsPrefix");
  // The operator is symmetric positive definite: CG. Up to 2e5 cells block Jacobi with
  // incomplete factorisation is the fastest (measured on the sand_blade grid: 0.26 s against
  // 0.34 s for GAMG per 100 solves); larger grids need multigrid. GAMG rebuilds its
  // interpolation with every new matrix, so that a restart, which starts without the
  // interpolation of earlier steps, continues with the same bits. The options database
  // (-fluid_ksp_type, -fluid_pc_type, ...) overrides all of it.
  check(KSPSetType(ksp_, KSPCG), "KSPSetType");
  PC pc = nullptr;
  check(KSPGetPC(ksp_, &pc), "KSPGetPC");
  const double total_cells = static_cast<double>(c[0]) * c[1] * c[2];
  if (total_cells <= 2.0e5) {
    check(PCSetType(pc, PCBJACOBI), "PCSetType");
    // Incomplete Cholesky per block, shifted to stay positive definite at permeability
    // contrasts of 1e8 (plain ILU(0) meets a zero pivot there), unless told otherwise.
    PetscBool given = PETSC_FALSE;
    check(PetscOptionsHasName(nullptr, "fluid_", "-sub_pc_type", &given), "PetscOptionsHasName");
    if (!given) {
      check(PetscOptionsSetValue(nullptr, "-fluid_sub_pc_type", "icc"), "PetscOptionsSetValue");
      check(PetscOptionsSetValue(nullptr, "-fluid_sub_pc_factor_shift_type", "positive_definite"),
            "PetscOptionsSetValue");
    }
  } else {
    check(PCSetType(pc, PCGAMG), "PCSetType");
    check(PCGAMGSetReuseInterpolation(pc, PETSC_FALSE), "PCGAMGSetReuseInterpolation");
  }
  check(KSPSetTolerances(ksp_, 1e-12, 1e-50, PETSC_DEFAULT, 10000), "KSPSetTolerances");
  // The previous pressure is a good first guess for the next.
  check(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE), "KSPSetInitialGuessNonzero");
  check(KSPSetFromOptions(ksp_), "KSPSetFromOptions");
}

PressureGrid::~PressureGrid() {
  for (Transfer& t : transfers_) {
    VecScatterDestroy(&t.scatter);
    VecDestroy(&t.values);
  }
  SNESDestroy(&snes_);
  for (::Vec* v : {&lower_, &upper_, &residual_, &rhs_, &trial_}) VecDestroy(v);
  KSPDestroy(&ksp_);
  MatDestroy(&a_);
  for (::Vec& v : fields_) VecDestroy(&v);
  DMDestroy(&da_);
}

::Vec PressureGrid::vec(FluidField f) const {
  ::Vec& v = fields_[idx(f)];
  if (v == nullptr) {
    check(DMCreateGlobalVector(da_, &v), "DMCreateGlobalVector");
    check(VecSet(v, 0.0), "VecSet");
  }
  return v;
}

double PressureGrid::face_pressure(const FluidFaceBC& bc, PetscInt i, PetscInt j, PetscInt k, int axis,
                                   PetscInt side) const {
  if (bc.kind == FluidFaceBC::Kind::Pressure) return bc.value;
  Vec3 face = centre(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k));
  face[axis] += 0.5 * static_cast<double>(side) * spec_.spacing[axis];
  return spec_.hydrostatic.pressure_at(face, spec_.gravity, spec_.water_density);
}

Vec3 PressureGrid::centre(int i, int j, int k) const { return spec_.centre(i, j, k); }

void PressureGrid::set(FluidField field, const std::function<double(int, int, int)>& f) {
  if (field == FluidField::Permeability || field == FluidField::Storage) matrix_stale_ = true;
  OwnedField a(da_, vec(field));
  for_owned(da_, [&](PetscInt i, PetscInt j, PetscInt k) {
    a(i, j, k) = f(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k));
  });
}

void PressureGrid::visit(FluidField field, const std::function<void(int, int, int, double)>& f) const {
  const PetscScalar*** a = nullptr;
  check(DMDAVecGetArrayRead(da_, vec(field), &a), "DMDAVecGetArrayRead");
  for_owned(da_, [&](PetscInt i, PetscInt j, PetscInt k) {
    f(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k), a[k][j][i]);
  });
  check(DMDAVecRestoreArrayRead(da_, vec(field), &a), "DMDAVecRestoreArrayRead");
}

void PressureGrid::update(FluidField field, const std::function<double(int, int, int, double)>& f) {
  if (field == FluidField::Permeability || field == FluidField::Storage) matrix_stale_ = true;
  OwnedField a(da_, vec(field));
  for_owned(da_, [&](PetscInt i, PetscInt j, PetscInt k) {
    a(i, j, k) = f(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k), a(i, j, k));
  });
}

CellWindow PressureGrid::owned() const {
  PetscInt x0, y0, z0, nx, ny, nz;
  check(DMDAGetCorners(da_, &x0, &y0, &z0, &nx, &ny, &nz), "DMDAGetCorners");
  CellWindow w;
  w.lo = {static_cast<int>(x0), static_cast<int>(y0), static_cast<int>(z0)};
  w.n = {static_cast<int>(nx), static_cast<int>(ny), static_cast<int>(nz)};
  return w;
}

double PressureGrid::integral(FluidField field) const {
  PetscScalar sum = 0.0;
  check(VecSum(vec(field), &sum), "VecSum");
  return sum * spec_.cell_volume();
}

double PressureGrid::min(FluidField field) const {
  PetscReal v = 0.0;
  check(VecMin(vec(field), nullptr, &v), "VecMin");
  return v;
}

double PressureGrid::max(FluidField field) const {
  PetscReal v = 0.0;
  check(VecMax(vec(field), nullptr, &v), "VecMax");
  return v;
}

// Volume-integrated backward Euler for cell a with neighbours b (outflow positive):
//   (S V/dt) p_a + sum_b T_ab (p_a - p_b + rho_w g.(x_b - x_a))
//                + sum_faces T_f (p_a - p_f + rho_w g.(x_f - x_a)) = (S V/dt) p_a^old - q V + inflow,
// T_ab = A_d kappa_ab / (mu h_d) (face area over centre distance), T_f = 2 A_d kappa_a / (mu h_d).
bool PressureGrid::assemble(double dt) {
  // The matrix depends on permeability, storage and dt only: rebuilt when one changed.
  const bool rebuild = matrix_stale_ || dt != matrix_dt_;
  const Vec3& h = spec_.spacing;
  const double volume = spec_.cell_volume(), mu = spec_.viscosity;
  const double rho_g = spec_.water_density;
  const Vec3& g = spec_.gravity;
  const auto& cells = spec_.cells;
  const LocalField kap(da_, vec(FluidField::Permeability));
  const PetscScalar ***s = nullptr, ***q = nullptr, ***p = nullptr;
  PetscScalar*** rhs = nullptr;
  check(DMDAVecGetArrayRead(da_, vec(FluidField::Storage), &s), "DMDAVecGetArrayRead");
  check(DMDAVecGetArrayRead(da_, vec(FluidField::Source), &q), "DMDAVecGetArrayRead");
  check(DMDAVecGetArrayRead(da_, vec(FluidField::Pressure), &p), "DMDAVecGetArrayRead");
  check(DMDAVecGetArray(da_, rhs_, &rhs), "DMDAVecGetArray");
  if (rebuild) check(MatZeroEntries(a_), "MatZeroEntries");
  for_owned(da_, [&](PetscInt i, PetscInt j, PetscInt k) {
    const PetscInt at[3] = {i, j, k};
    MatStencil row{};
    row.i = i;
    row.j = j;
    row.k = k;
    MatStencil col[7];
    PetscScalar val[7];
    int n = 1;
    double diag = s[k][j][i] * volume / dt;
    double b = diag * p[k][j][i] - q[k][j][i] * volume;
    for (int d = 0; d < 3; ++d) {
      const auto du = static_cast<std::size_t>(d);
      const double area = volume / h[d];
      for (int side = 0; side < 2; ++side) {
        const PetscInt step = side == 0 ? -1 : 1;
        const PetscInt nb = at[d] + step;
        if (!spec_.periodic[du] && (nb < 0 || nb >= cells[du])) {
          const FluidFaceBC& bc = spec_.faces[static_cast<std::size_t>(2 * d + side)];
          if (bc.kind == FluidFaceBC::Kind::Pressure || bc.kind == FluidFaceBC::Kind::Ambient) {
            const double p_face = face_pressure(bc, i, j, k, d, step);
            const double t = 2.0 * area * kap(i, j, k) / (mu * h[d]);
            diag += t;
            b += t * (p_face - rho_g * g[d] * 0.5 * static_cast<double>(step) * h[d]);
          } else if (bc.kind == FluidFaceBC::Kind::Inflow) {
            b += bc.value * area;
          }
          continue;
        }
        PetscInt o[3] = {i, j, k};
        o[d] = nb;
        const double t = area * harmonic(kap(i, j, k), kap(o[0], o[1], o[2])) / (mu * h[d]);
        diag += t;
        b -= t * rho_g * g[d] * static_cast<double>(step) * h[d];
        col[n].i = o[0];
        col[n].j = o[1];
        col[n].k = o[2];
        col[n].c = 0;
        val[n] = -t;
        ++n;
      }
    }
    col[0] = row;
    val[0] = diag;
    if (rebuild) check(MatSetValuesStencil(a_, 1, &row, n, col, val, ADD_VALUES), "MatSetValuesStencil");
    rhs[k][j][i] = b;
  });
  check(DMDAVecRestoreArray(da_, rhs_, &rhs), "DMDAVecRestoreArray");
  check(DMDAVecRestoreArrayRead(da_, vec(FluidField::Pressure), &p), "DMDAVecRestoreArrayRead");
  check(DMDAVecRestoreArrayRead(da_, vec(FluidField::Source), &q), "DMDAVecRestoreArrayRead");
  check(DMDAVecRestoreArrayRead(da_, vec(FluidField::Storage), &s), "DMDAVecRestoreArrayRead");
  if (!rebuild) return false;
  check(MatAssemblyBegin(a_, MAT_FINAL_ASSEMBLY), "MatAssemblyBegin");
  check(MatAssemblyEnd(a_, MAT_FINAL_ASSEMBLY), "MatAssemblyEnd");
  matrix_stale_ = false;
  matrix_dt_ = dt;
  return true;
}

void PressureGrid::set_vapour_pressure(double p_v) {
  bounded_ = true;
  vapour_pressure_ = p_v;
  if (snes_ != nullptr) {
    check(VecSet(lower_, p_v), "VecSet");
    return;
  }
  for (::Vec* v : {&lower_, &upper_, &residual_}) check(DMCreateGlobalVector(da_, v), "DMCreateGlobalVector");
  check(VecSet(lower_, p_v), "VecSet");
  check(VecSet(upper_, PETSC_INFINITY), "VecSet");
  check(SNESCreate(comm_, &snes_), "SNESCreate");
  check(SNESSetOptionsPrefix(snes_, "fluid_"), "SNESSetOptionsPrefix");
  check(SNESSetType(snes_, SNESVINEWTONRSLS), "SNESSetType");
  check(SNESSetFunction(snes_, residual_, &PressureGrid::residual, this), "SNESSetFunction");
  check(SNESSetJacobian(snes_, a_, a_, &PressureGrid::jacobian, this), "SNESSetJacobian");
  check(SNESVISetVariableBounds(snes_, lower_, upper_), "SNESVISetVariableBounds");
  // The problem is linear away from the bound: tight tolerances cost one or two Newton
  // steps per change of the active set.
  check(SNESSetTolerances(snes_, 1e-50, 1e-12, 1e-14, 50, 1000), "SNESSetTolerances");
  KSP inner = nullptr;
  check(SNESGetKSP(snes_, &inner), "SNESGetKSP");
  check(KSPSetTolerances(inner, 1e-12, 1e-50, PETSC_DEFAULT, 10000), "KSPSetTolerances");
  check(SNESSetFromOptions(snes_), "SNESSetFromOptions");
}

// r = A p - b: the assembled linear system; the bound makes it a complementarity problem.
PetscErrorCode PressureGrid::residual(SNES, ::Vec p, ::Vec r, void* ctx) {
  auto* self = static_cast<PressureGrid*>(ctx);
  PetscCall(MatMult(self->a_, p, r));
  PetscCall(VecAXPY(r, -1.0, self->rhs_));
  return 0;
}

PetscErrorCode PressureGrid::jacobian(SNES, ::Vec, Mat, Mat, void*) { return 0; }  // A is constant

double PressureGrid::absolute_tolerance() {
  // Converged at 1e-12 of the right-hand side, or at the rounding level of A p when that
  // is larger (a relative test alone chases rounding once the residual is already small).
  PetscReal rhs_norm = 0.0, a_norm = 0.0, p_norm = 0.0;
  check(VecNorm(rhs_, NORM_2, &rhs_norm), "VecNorm");
  check(MatNorm(a_, NORM_INFINITY, &a_norm), "MatNorm");
  check(VecNorm(vec(FluidField::Pressure), NORM_2, &p_norm), "VecNorm");
  return std::max(1e-12 * rhs_norm, 1e-13 * a_norm * p_norm);
}

int PressureGrid::solve_bounded() {
  // Start from the old pressure projected onto the bound.
  ::Vec pressure = vec(FluidField::Pressure);
  check(VecPointwiseMax(pressure, pressure, lower_), "VecPointwiseMax");
  PetscBool user_atol = PETSC_FALSE;
  check(PetscOptionsHasName(nullptr, "fluid_", "-snes_atol", &user_atol), "PetscOptionsHasName");
  if (!user_atol) {
    PetscReal atol, rtol, stol;
    PetscInt maxit, maxf;
    check(SNESGetTolerances(snes_, &atol, &rtol, &stol, &maxit, &maxf), "SNESGetTolerances");
    check(SNESSetTolerances(snes_, absolute_tolerance(), rtol, stol, maxit, maxf), "SNESSetTolerances");
  }
  check(SNESSolve(snes_, nullptr, pressure), "SNESSolve");
  SNESConvergedReason reason;
  check(SNESGetConvergedReason(snes_, &reason), "SNESGetConvergedReason");
  if (reason < 0)
    throw GuardError(
        std::string("the cavitation-bounded pore-pressure solve did not converge (") +
        SNESConvergedReasons[reason] +
        "); the coupling interval or the time step may be too long for the pore water's stiffness "
        "(see the coupling stability limit in the start-up report), or try -fluid_snes_monitor");
  PetscInt its = 0;
  check(SNESGetLinearSolveIterations(snes_, &its), "SNESGetLinearSolveIterations");
  return static_cast<int>(its);
}

bool PressureGrid::cavitated(double pressure) const {
  // Held at the bound: within a hair of p_v (the solver places active cells exactly).
  return bounded_ && pressure <= vapour_pressure_ + 1e-9 * std::max(1.0, std::abs(vapour_pressure_));
}

double PressureGrid::cavitated_volume() const {
  if (!bounded_) return 0.0;
  double count = 0.0;
  visit(FluidField::Pressure, [&](int, int, int, double p) {
    if (cavitated(p)) count += 1.0;
  });
  double total = 0.0;
  MPI_Allreduce(&count, &total, 1, MPI_DOUBLE, MPI_SUM, comm_);
  return total * spec_.cell_volume();
}

int PressureGrid::step(double dt) {
  const bool new_matrix = assemble(dt);
  if (new_matrix) check(KSPSetOperators(ksp_, a_, a_), "KSPSetOperators");
  // The linear solve first: where it already keeps every cell above the vapour pressure
  // it is the bound-constrained solution too, and costs one Krylov solve instead of an
  // active-set Newton iteration.
  ::Vec pressure = vec(FluidField::Pressure);
  if (bounded_) {
    if (trial_ == nullptr) check(DMCreateGlobalVector(da_, &trial_), "DMCreateGlobalVector");
    check(VecCopy(pressure, trial_), "VecCopy");
  }
  const int its = solve_linear(bounded_ ? trial_ : pressure);
  if (!bounded_) return its;
  PetscReal lowest = 0.0;
  check(VecMin(trial_, nullptr, &lowest), "VecMin");
  if (lowest >= vapour_pressure_) {
    check(VecCopy(trial_, pressure), "VecCopy");
    return its;
  }
  return its + solve_bounded();
}

int PressureGrid::solve_linear(::Vec p) {
  PetscBool user_atol = PETSC_FALSE;
  check(PetscOptionsHasName(nullptr, "fluid_", "-ksp_atol", &user_atol), "PetscOptionsHasName");
  if (!user_atol) {
    PetscReal rtol, atol, dtol;
    PetscInt maxit;
    check(KSPGetTolerances(ksp_, &rtol, &atol, &dtol, &maxit), "KSPGetTolerances");
    check(KSPSetTolerances(ksp_, rtol, absolute_tolerance(), dtol, maxit), "KSPSetTolerances");
  }
  check(KSPSolve(ksp_, rhs_, p), "KSPSolve");
  KSPConvergedReason reason;
  check(KSPGetConvergedReason(ksp_, &reason), "KSPGetConvergedReason");
  if (reason < 0)
    throw GuardError(std::string("the pore-pressure solve diverged (") + KSPConvergedReasons[reason] +
                     "); try -fluid_ksp_type gmres -fluid_pc_type gamg, or check permeability and storage");
  PetscInt its = 0;
  check(KSPGetIterationNumber(ksp_, &its), "KSPGetIterationNumber");
  return static_cast<int>(its);
}

void PressureGrid::compute_gradients() {
  const Vec3& h = spec_.spacing;
  const double mu = spec_.viscosity, rho = spec_.water_density;
  const Vec3& g = spec_.gravity;
  const LocalField p(da_, vec(FluidField::Pressure));
  const LocalField kap(da_, vec(FluidField::Permeability));
  OwnedField gx(da_, vec(FluidField::GradX)), gy(da_, vec(FluidField::GradY)),
      gz(da_, vec(FluidField::GradZ));
  OwnedField qx(da_, vec(FluidField::FluxX)), qy(da_, vec(FluidField::FluxY)),
      qz(da_, vec(FluidField::FluxZ));
  OwnedField* grad[3] = {&gx, &gy, &gz};
  OwnedField* flux[3] = {&qx, &qy, &qz};
  for_owned(da_, [&](PetscInt i, PetscInt j, PetscInt k) {
    const PetscInt at[3] = {i, j, k};
    const double kc = kap(i, j, k), pc = p(i, j, k);
    for (int d = 0; d < 3; ++d) {
      const auto du = static_cast<std::size_t>(d);
      double grad_sum = 0.0, flux_sum = 0.0;
      for (int side = 0; side < 2; ++side) {
        const PetscInt step = side == 0 ? -1 : 1;
        const PetscInt nb = at[d] + step;
        double face_grad = rho * g[d], face_kappa = kc;  // NoFlow: the flux vanishes
        double share = 1.0;  // of the face's driving that falls in this half of the cell
        if (!spec_.periodic[du] && (nb < 0 || nb >= spec_.cells[du])) {
          const FluidFaceBC& bc = spec_.faces[static_cast<std::size_t>(2 * d + side)];
          if (bc.kind == FluidFaceBC::Kind::Pressure || bc.kind == FluidFaceBC::Kind::Ambient) {
            const double p_face = face_pressure(bc, i, j, k, d, step);
            face_grad = static_cast<double>(step) * (p_face - pc) / (0.5 * h[d]);
          } else if (bc.kind == FluidFaceBC::Kind::Inflow && kc > 0.0) {
            // value flows in: the flux along +d is +value on the low face, -value on the high.
            face_grad = rho * g[d] + static_cast<double>(step) * mu * bc.value / kc;
          }
        } else {
          PetscInt o[3] = {i, j, k};
          o[d] = nb;
          const double ko = kap(o[0], o[1], o[2]);
          if (kc > spec_.sealed_permeability && ko > spec_.sealed_permeability) {
            face_grad = static_cast<double>(step) * (p(o[0], o[1], o[2]) - pc) / h[d];
            // The flux is continuous across the face, so each half cell drops the
            // share of the face's driving that its resistance h / (2 kappa) carries:
            // this half's gradient is rho g - mu q / kc. A central difference would give
            // an open cell beside a bed half the bed's drop, which its few grains (the
            // force per solid volume divides by 1 - n) could not bear.
            share = 2.0 * ko / (kc + ko);
          }
          face_kappa = harmonic(kc, ko);
        }
        grad_sum += rho * g[d] + share * (face_grad - rho * g[d]);
        flux_sum += -face_kappa / mu * (face_grad - rho * g[d]);
      }
      (*grad[d])(i, j, k) = 0.5 * grad_sum;
      (*flux[d])(i, j, k) = 0.5 * flux_sum;
    }
  });
}

void PressureGrid::divergence(FluidField fx, FluidField fy, FluidField fz, FluidField out,
                              std::optional<FluidField> face_weight, bool face_open) {
  const Vec3& h = spec_.spacing;
  const LocalField wx(da_, vec(fx)), wy(da_, vec(fy)), wz(da_, vec(fz));
  const LocalField* w[3] = {&wx, &wy, &wz};
  std::optional<LocalField> weight;
  if (face_weight) weight.emplace(da_, vec(*face_weight));
  std::optional<LocalField> open[3];
  if (face_open) {
    open[0].emplace(da_, vec(FluidField::FaceOpenX));
    open[1].emplace(da_, vec(FluidField::FaceOpenY));
    open[2].emplace(da_, vec(FluidField::FaceOpenZ));
  }
  OwnedField o(da_, vec(out));
  for_owned(da_, [&](PetscInt i, PetscInt j, PetscInt k) {
    const PetscInt at[3] = {i, j, k};
    double div = 0.0;
    for (int d = 0; d < 3; ++d) {
      const auto du = static_cast<std::size_t>(d);
      const double wc = (*w[d])(i, j, k);
      for (int side = 0; side < 2; ++side) {
        const PetscInt step = side == 0 ? -1 : 1;
        const PetscInt nb = at[d] + step;
        double face = wc;
        PetscInt n[3] = {i, j, k};
        n[d] = nb;
        const bool inside = spec_.periodic[du] || (nb >= 0 && nb < spec_.cells[du]);
        if (!inside) {
          if (spec_.faces[static_cast<std::size_t>(2 * d + side)].kind == FluidFaceBC::Kind::NoFlow)
            face = 0.0;
        } else {
          const double wn = (*w[d])(n[0], n[1], n[2]);
          face = 0.5 * (wc + wn);
          if (weight) {
            const double a = (*weight)(i, j, k), b = (*weight)(n[0], n[1], n[2]);
            if (a + b > 0.0) face = (a * wc + b * wn) / (a + b);
          }
        }
        // A cell's lower face is its own; its upper face is the next cell's lower one.
        if (face_open && side == 0) face *= (*open[d])(i, j, k);
        if (face_open && side == 1 && inside) face *= (*open[d])(n[0], n[1], n[2]);
        div += static_cast<double>(step) * face / h[d];
      }
    }
    o(i, j, k) = div;
  });
}

PressureGrid::Transfer& PressureGrid::prepare_window(const CellWindow& w, int slot) {
  Transfer& t = transfers_.at(static_cast<std::size_t>(slot));
  // VecScatterCreate is collective: rebuild on every rank when any rank's window moved.
  int changed = t.scatter == nullptr || !(w == t.window) ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &changed, 1, MPI_INT, MPI_MAX, comm_);
  if (changed == 0) return t;
  VecScatterDestroy(&t.scatter);
  VecDestroy(&t.values);
  t.window = w;
  std::vector<PetscInt> ids(w.size());
  const auto& c = spec_.cells;
  for (int k = 0; k < w.n[2]; ++k)
    for (int j = 0; j < w.n[1]; ++j)
      for (int i = 0; i < w.n[0]; ++i) {
        const int at[3] = {w.lo[0] + i, w.lo[1] + j, w.lo[2] + k};
        int g[3];
        for (int d = 0; d < 3; ++d) {
          const int nd = c[static_cast<std::size_t>(d)];
          g[d] = ((at[d] % nd) + nd) % nd;
          if (!spec_.periodic[static_cast<std::size_t>(d)] && g[d] != at[d])
            throw Error("fluid: a cell window reaches outside the grid on a non-periodic axis");
        }
        ids[w.index(i, j, k)] =
            static_cast<PetscInt>(g[0]) + c[0] * (static_cast<PetscInt>(g[1]) + c[1] * g[2]);
      }
  AO ao = nullptr;
  check(DMDAGetAO(da_, &ao), "DMDAGetAO");
  check(AOApplicationToPetsc(ao, static_cast<PetscInt>(ids.size()), ids.data()), "AOApplicationToPetsc");
  IS from = nullptr;
  check(ISCreateGeneral(PETSC_COMM_SELF, static_cast<PetscInt>(ids.size()), ids.data(), PETSC_COPY_VALUES,
                        &from),
        "ISCreateGeneral");
  check(VecCreateSeq(PETSC_COMM_SELF, static_cast<PetscInt>(ids.size()), &t.values), "VecCreateSeq");
  check(VecScatterCreate(vec(FluidField::Pressure), from, t.values, nullptr, &t.scatter), "VecScatterCreate");
  check(ISDestroy(&from), "ISDestroy");
  return t;
}

void PressureGrid::gather(std::span<const FluidField> fields, const CellWindow& w, std::vector<double>& out,
                          int slot) {
  Transfer& t = prepare_window(w, slot);
  const std::size_t n = w.size();
  out.resize(fields.size() * n);
  for (std::size_t f = 0; f < fields.size(); ++f) {
    check(VecScatterBegin(t.scatter, vec(fields[f]), t.values, INSERT_VALUES, SCATTER_FORWARD),
          "VecScatterBegin");
    check(VecScatterEnd(t.scatter, vec(fields[f]), t.values, INSERT_VALUES, SCATTER_FORWARD),
          "VecScatterEnd");
    const PetscScalar* a = nullptr;
    check(VecGetArrayRead(t.values, &a), "VecGetArrayRead");
    std::copy(a, a + n, out.begin() + static_cast<std::ptrdiff_t>(f * n));
    check(VecRestoreArrayRead(t.values, &a), "VecRestoreArrayRead");
  }
}

void PressureGrid::deposit(std::span<const FluidField> fields, const CellWindow& w,
                           const std::vector<double>& values, int slot) {
  Transfer& t = prepare_window(w, slot);
  const std::size_t n = w.size();
  if (values.size() != fields.size() * n) throw Error("fluid: deposit values do not match the window");
  for (std::size_t f = 0; f < fields.size(); ++f) {
    if (fields[f] == FluidField::Permeability || fields[f] == FluidField::Storage) matrix_stale_ = true;
    PetscScalar* a = nullptr;
    check(VecGetArray(t.values, &a), "VecGetArray");
    std::copy(values.begin() + static_cast<std::ptrdiff_t>(f * n),
              values.begin() + static_cast<std::ptrdiff_t>((f + 1) * n), a);
    check(VecRestoreArray(t.values, &a), "VecRestoreArray");
    ::Vec target = vec(fields[f]);
    check(VecSet(target, 0.0), "VecSet");
    check(VecScatterBegin(t.scatter, t.values, target, ADD_VALUES, SCATTER_REVERSE), "VecScatterBegin");
    check(VecScatterEnd(t.scatter, t.values, target, ADD_VALUES, SCATTER_REVERSE), "VecScatterEnd");
  }
}

}  // namespace kerf
