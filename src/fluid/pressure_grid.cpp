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

}  // namespace

PressureGrid::PressureGrid(MPI_Comm comm, const FluidGridSpec& spec) : spec_(spec), comm_(comm) {
  const auto& c = spec.cells;
  check(
      DMDACreate3d(comm, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DM_BOUNDARY_NONE, DMDA_STENCIL_STAR, c[0], c[1],
                   c[2], PETSC_DECIDE, PETSC_DECIDE, PETSC_DECIDE, 1, 1, nullptr, nullptr, nullptr, &da_),
      "DMDACreate3d");
  check(DMSetUp(da_), "DMSetUp");
  for (::Vec* v : {&kappa_, &storage_, &source_, &pressure_, &rhs_}) {
    check(DMCreateGlobalVector(da_, v), "DMCreateGlobalVector");
    check(VecSet(*v, 0.0), "VecSet");
  }
  check(DMCreateMatrix(da_, &a_), "DMCreateMatrix");
  check(KSPCreate(comm, &ksp_), "KSPCreate");
  check(KSPSetOptionsPrefix(ksp_, "fluid_"), "KSPSetOptionsPrefix");
  // The operator is symmetric positive definite: CG with a multigrid preconditioner is
  // the default; the options database may override both.
  check(KSPSetType(ksp_, KSPCG), "KSPSetType");
  PC pc = nullptr;
  check(KSPGetPC(ksp_, &pc), "KSPGetPC");
  check(PCSetType(pc, PCGAMG), "PCSetType");
  check(KSPSetTolerances(ksp_, 1e-12, 1e-50, PETSC_DEFAULT, 10000), "KSPSetTolerances");
  // The previous pressure is a good first guess for the next.
  check(KSPSetInitialGuessNonzero(ksp_, PETSC_TRUE), "KSPSetInitialGuessNonzero");
  check(KSPSetFromOptions(ksp_), "KSPSetFromOptions");
}

PressureGrid::~PressureGrid() {
  SNESDestroy(&snes_);
  for (::Vec* v : {&lower_, &upper_, &residual_}) VecDestroy(v);
  KSPDestroy(&ksp_);
  MatDestroy(&a_);
  for (::Vec* v : {&kappa_, &storage_, &source_, &pressure_, &rhs_}) VecDestroy(v);
  DMDestroy(&da_);
}

::Vec PressureGrid::vec(FluidField f) const {
  switch (f) {
    case FluidField::Permeability:
      return kappa_;
    case FluidField::Storage:
      return storage_;
    case FluidField::Source:
      return source_;
    case FluidField::Pressure:
      return pressure_;
  }
  return nullptr;
}

void PressureGrid::set(FluidField field, const std::function<double(int, int, int)>& f) {
  if (field == FluidField::Permeability || field == FluidField::Storage) matrix_stale_ = true;
  PetscInt x0, y0, z0, nx, ny, nz;
  check(DMDAGetCorners(da_, &x0, &y0, &z0, &nx, &ny, &nz), "DMDAGetCorners");
  PetscScalar*** a = nullptr;
  check(DMDAVecGetArray(da_, vec(field), &a), "DMDAVecGetArray");
  for (PetscInt k = z0; k < z0 + nz; ++k)
    for (PetscInt j = y0; j < y0 + ny; ++j)
      for (PetscInt i = x0; i < x0 + nx; ++i)
        a[k][j][i] = f(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k));
  check(DMDAVecRestoreArray(da_, vec(field), &a), "DMDAVecRestoreArray");
}

void PressureGrid::visit(FluidField field, const std::function<void(int, int, int, double)>& f) const {
  PetscInt x0, y0, z0, nx, ny, nz;
  check(DMDAGetCorners(da_, &x0, &y0, &z0, &nx, &ny, &nz), "DMDAGetCorners");
  const PetscScalar*** a = nullptr;
  check(DMDAVecGetArrayRead(da_, vec(field), &a), "DMDAVecGetArrayRead");
  for (PetscInt k = z0; k < z0 + nz; ++k)
    for (PetscInt j = y0; j < y0 + ny; ++j)
      for (PetscInt i = x0; i < x0 + nx; ++i)
        f(static_cast<int>(i), static_cast<int>(j), static_cast<int>(k), a[k][j][i]);
  check(DMDAVecRestoreArrayRead(da_, vec(field), &a), "DMDAVecRestoreArrayRead");
}

double PressureGrid::integral(FluidField field) const {
  PetscScalar sum = 0.0;
  check(VecSum(vec(field), &sum), "VecSum");
  const double h = spec_.cell_size;
  return sum * h * h * h;
}

// Volume-integrated backward Euler for cell a with neighbours b (outflow positive):
//   (S V/dt) p_a + sum_b T_ab (p_a - p_b + rho_w g.(x_b - x_a))
//                + sum_faces T_f (p_a - p_f + rho_w g.(x_f - x_a)) = (S V/dt) p_a^old - q V + inflow,
// T_ab = h kappa_ab / mu (face area h^2 over distance h), T_f = 2 h kappa_a / mu.
bool PressureGrid::assemble(double dt) {
  // The matrix depends on permeability, storage and dt only: rebuilt when one changed.
  const bool rebuild = matrix_stale_ || dt != matrix_dt_;
  const double h = spec_.cell_size, volume = h * h * h, mu = spec_.viscosity;
  const double rho_g = spec_.water_density;
  const Vec3& g = spec_.gravity;
  const auto& cells = spec_.cells;
  ::Vec kappa_local = nullptr;
  check(DMGetLocalVector(da_, &kappa_local), "DMGetLocalVector");
  check(DMGlobalToLocalBegin(da_, kappa_, INSERT_VALUES, kappa_local), "DMGlobalToLocalBegin");
  check(DMGlobalToLocalEnd(da_, kappa_, INSERT_VALUES, kappa_local), "DMGlobalToLocalEnd");
  const PetscScalar ***kap = nullptr, ***s = nullptr, ***q = nullptr, ***p = nullptr;
  PetscScalar*** rhs = nullptr;
  check(DMDAVecGetArrayRead(da_, kappa_local, &kap), "DMDAVecGetArrayRead");
  check(DMDAVecGetArrayRead(da_, storage_, &s), "DMDAVecGetArrayRead");
  check(DMDAVecGetArrayRead(da_, source_, &q), "DMDAVecGetArrayRead");
  check(DMDAVecGetArrayRead(da_, pressure_, &p), "DMDAVecGetArrayRead");
  check(DMDAVecGetArray(da_, rhs_, &rhs), "DMDAVecGetArray");
  if (rebuild) check(MatZeroEntries(a_), "MatZeroEntries");
  PetscInt x0, y0, z0, nx, ny, nz;
  check(DMDAGetCorners(da_, &x0, &y0, &z0, &nx, &ny, &nz), "DMDAGetCorners");
  for (PetscInt k = z0; k < z0 + nz; ++k)
    for (PetscInt j = y0; j < y0 + ny; ++j)
      for (PetscInt i = x0; i < x0 + nx; ++i) {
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
        for (int d = 0; d < 3; ++d)
          for (int side = 0; side < 2; ++side) {
            const PetscInt step = side == 0 ? -1 : 1;
            const PetscInt nb = at[d] + step;
            if (nb < 0 || nb >= cells[static_cast<std::size_t>(d)]) {
              const FluidFaceBC& bc = spec_.faces[static_cast<std::size_t>(2 * d + side)];
              if (bc.kind == FluidFaceBC::Kind::Pressure || bc.kind == FluidFaceBC::Kind::Ambient) {
                Vec3 face = centre(i, j, k);
                face[d] += 0.5 * static_cast<double>(step) * h;
                const double p_face = bc.kind == FluidFaceBC::Kind::Pressure
                                          ? bc.value
                                          : spec_.hydrostatic.pressure_at(face, g, rho_g);
                const double t = 2.0 * h * kap[k][j][i] / mu;
                diag += t;
                b += t * (p_face - rho_g * g[d] * 0.5 * static_cast<double>(step) * h);
              } else if (bc.kind == FluidFaceBC::Kind::Inflow) {
                b += bc.value * h * h;
              }
              continue;
            }
            PetscInt o[3] = {i, j, k};
            o[d] = nb;
            const double t = h * harmonic(kap[k][j][i], kap[o[2]][o[1]][o[0]]) / mu;
            diag += t;
            b -= t * rho_g * g[d] * static_cast<double>(step) * h;
            col[n].i = o[0];
            col[n].j = o[1];
            col[n].k = o[2];
            col[n].c = 0;
            val[n] = -t;
            ++n;
          }
        col[0] = row;
        val[0] = diag;
        if (rebuild)
          check(MatSetValuesStencil(a_, 1, &row, n, col, val, INSERT_VALUES), "MatSetValuesStencil");
        rhs[k][j][i] = b;
      }
  check(DMDAVecRestoreArray(da_, rhs_, &rhs), "DMDAVecRestoreArray");
  check(DMDAVecRestoreArrayRead(da_, pressure_, &p), "DMDAVecRestoreArrayRead");
  check(DMDAVecRestoreArrayRead(da_, source_, &q), "DMDAVecRestoreArrayRead");
  check(DMDAVecRestoreArrayRead(da_, storage_, &s), "DMDAVecRestoreArrayRead");
  check(DMDAVecRestoreArrayRead(da_, kappa_local, &kap), "DMDAVecRestoreArrayRead");
  check(DMRestoreLocalVector(da_, &kappa_local), "DMRestoreLocalVector");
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

int PressureGrid::solve_bounded() {
  // Start from the old pressure projected onto the bound. Converged when the residual
  // is 1e-12 of the right-hand side (unless -fluid_snes_atol is given): a relative test
  // alone chases rounding once the first residual is already small.
  check(VecPointwiseMax(pressure_, pressure_, lower_), "VecPointwiseMax");
  PetscBool user_atol = PETSC_FALSE;
  check(PetscOptionsHasName(nullptr, "fluid_", "-snes_atol", &user_atol), "PetscOptionsHasName");
  if (!user_atol) {
    PetscReal rhs_norm = 0.0;
    check(VecNorm(rhs_, NORM_2, &rhs_norm), "VecNorm");
    PetscReal atol, rtol, stol;
    PetscInt maxit, maxf;
    check(SNESGetTolerances(snes_, &atol, &rtol, &stol, &maxit, &maxf), "SNESGetTolerances");
    check(SNESSetTolerances(snes_, 1e-12 * rhs_norm, rtol, stol, maxit, maxf), "SNESSetTolerances");
  }
  check(SNESSolve(snes_, nullptr, pressure_), "SNESSolve");
  SNESConvergedReason reason;
  check(SNESGetConvergedReason(snes_, &reason), "SNESGetConvergedReason");
  if (reason < 0)
    throw Error(std::string("fluid: the cavitation-bounded pressure solve did not converge (") +
                SNESConvergedReasons[reason] + "); try -fluid_snes_monitor to see why");
  PetscInt its = 0;
  check(SNESGetLinearSolveIterations(snes_, &its), "SNESGetLinearSolveIterations");
  return static_cast<int>(its);
}

double PressureGrid::cavitated_volume() const {
  if (!bounded_) return 0.0;
  PetscInt x0, y0, z0, nx, ny, nz;
  check(DMDAGetCorners(da_, &x0, &y0, &z0, &nx, &ny, &nz), "DMDAGetCorners");
  const PetscScalar*** p = nullptr;
  check(DMDAVecGetArrayRead(da_, pressure_, &p), "DMDAVecGetArrayRead");
  double count = 0.0;
  // Held at the bound: within a hair of p_v (the solver places active cells exactly).
  const double tol = 1e-9 * std::max(1.0, std::abs(vapour_pressure_));
  for (PetscInt k = z0; k < z0 + nz; ++k)
    for (PetscInt j = y0; j < y0 + ny; ++j)
      for (PetscInt i = x0; i < x0 + nx; ++i)
        if (p[k][j][i] <= vapour_pressure_ + tol) count += 1.0;
  check(DMDAVecRestoreArrayRead(da_, pressure_, &p), "DMDAVecRestoreArrayRead");
  double total = 0.0;
  MPI_Allreduce(&count, &total, 1, MPI_DOUBLE, MPI_SUM, comm_);
  const double h = spec_.cell_size;
  return total * h * h * h;
}

Vec3 PressureGrid::centre(PetscInt i, PetscInt j, PetscInt k) const {
  const double h = spec_.cell_size;
  return spec_.lo +
         h * Vec3(static_cast<double>(i) + 0.5, static_cast<double>(j) + 0.5, static_cast<double>(k) + 0.5);
}

int PressureGrid::step(double dt) {
  const bool new_matrix = assemble(dt);
  if (bounded_) return solve_bounded();
  if (new_matrix) check(KSPSetOperators(ksp_, a_, a_), "KSPSetOperators");
  check(KSPSolve(ksp_, rhs_, pressure_), "KSPSolve");
  KSPConvergedReason reason;
  check(KSPGetConvergedReason(ksp_, &reason), "KSPGetConvergedReason");
  if (reason < 0)
    throw Error(std::string("fluid: the pressure solve diverged (") + KSPConvergedReasons[reason] +
                "); try -fluid_ksp_type gmres -fluid_pc_type gamg, or check permeability and storage");
  PetscInt its = 0;
  check(KSPGetIterationNumber(ksp_, &its), "KSPGetIterationNumber");
  return static_cast<int>(its);
}

}  // namespace kerf
