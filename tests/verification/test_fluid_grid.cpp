// Verification of the pore-pressure grid alone (no particles), on any rank count:
// - Terzaghi 1D consolidation: a column under an instantaneous load, drained at the top,
//   impermeable at the bottom. U(T) = 1 - mean excess pressure / initial excess must
//   match U = 1 - sum_m 2/M^2 exp(-M^2 T), M = pi (2m + 1) / 2, T = c_v t / H^2, within
//   1% at T = 0.05, 0.2, 0.5, 1.0.
// - Undrained uniform compression (no-flow faces): p - p0 = -eps_v / (n beta_f) within 1%.
// - Steady flow through two layers whose permeabilities differ by 1e8: the pressure
//   profile of the series resistance, to solver tolerance.
// - Still water: with gravity and ambient (hydrostatic) faces the steady pressure is
//   hydrostatic at every cell, and a hydrostatic column with one open face stays at rest.
// - Cavitation: a fast-dilating sample at 0 m and 100 m water depth clamps at the vapour
//   pressure; the pressure deficit scales with p0 - p_v; with a drained face only the
//   far part cavitates.
#include <gtest/gtest.h>
#include <petscsys.h>

#include <cmath>
#include <numbers>

#include "kerf/fluid/pressure_grid.hpp"

namespace kerf {
namespace {

double terzaghi_u(double time_factor) {
  double sum = 0.0;
  for (int m = 0; m < 500; ++m) {
    const double big_m = std::numbers::pi * (2 * m + 1) / 2.0;
    sum += 2.0 / (big_m * big_m) * std::exp(-big_m * big_m * time_factor);
  }
  return 1.0 - sum;
}

TEST(Terzaghi, DegreeOfConsolidationMatchesSeries) {
  constexpr int kCells = 200;
  constexpr double kHeight = 1.0, kMu = 1.0e-3, kKappa = 1.0e-12, kStorage = 1.0e-9;  // c_v = 1 m^2/s
  const double c_v = kKappa / (kMu * kStorage);
  FluidGridSpec spec;
  spec.cells = {1, 1, kCells};
  spec.spacing = Vec3::Constant(kHeight / kCells);
  spec.viscosity = kMu;
  spec.faces[5] = {FluidFaceBC::Kind::Pressure, 0.0};  // drained top (excess pressure 0)
  PressureGrid grid(PETSC_COMM_WORLD, spec);
  grid.set(FluidField::Permeability, [&](int, int, int) { return kKappa; });
  grid.set(FluidField::Storage, [&](int, int, int) { return kStorage; });
  grid.set(FluidField::Source, [](int, int, int) { return 0.0; });
  constexpr double kP0 = 1.0e5;
  grid.set(FluidField::Pressure, [&](int, int, int) { return kP0; });
  const double volume = kHeight * spec.spacing[0] * spec.spacing[0];

  const double dt = 1.0e-4 * kHeight * kHeight / c_v;
  double t = 0.0;
  for (const double target : {0.05, 0.2, 0.5, 1.0}) {
    const double t_end = target * kHeight * kHeight / c_v;
    while (t < t_end - 0.5 * dt) {
      grid.step(dt);
      t += dt;
    }
    const double u = 1.0 - grid.integral(FluidField::Pressure) / (kP0 * volume);
    const double ref = terzaghi_u(target);
    EXPECT_NEAR(u, ref, 0.01 * ref) << "T = " << target;
    if (PetscGlobalRank == 0)
      std::printf("T = %.2f: U = %.5f, series %.5f (error %.2e)\n", target, u, ref, std::abs(u - ref) / ref);
  }
}

TEST(FluidGrid, UndrainedCompressionRaisesPressureByStrainOverStorage) {
  constexpr double kPorosity = 0.4, kBetaWater = 4.5e-10, kRate = -1.0e-3;  // compression, 1/s
  FluidGridSpec spec;
  spec.cells = {6, 5, 4};
  spec.spacing = Vec3::Constant(0.01);
  PressureGrid grid(PETSC_COMM_WORLD, spec);  // all faces no-flow
  grid.set(FluidField::Permeability, [](int, int, int) { return 1.0e-11; });
  grid.set(FluidField::Storage, [&](int, int, int) { return kPorosity * kBetaWater; });
  grid.set(FluidField::Source, [&](int, int, int) { return kRate; });
  constexpr double kP0 = 1.0e5;
  grid.set(FluidField::Pressure, [&](int, int, int) { return kP0; });
  const double dt = 1.0e-3;
  for (int n = 0; n < 1000; ++n) grid.step(dt);
  const double eps_v = kRate * 1000 * dt;
  const double expected = -eps_v / (kPorosity * kBetaWater);
  grid.visit(FluidField::Pressure, [&](int i, int j, int k, double p) {
    EXPECT_NEAR(p - kP0, expected, 0.01 * expected) << "cell " << i << " " << j << " " << k;
  });
}

TEST(FluidGrid, SteadyFlowThroughLayersWithContrast1e8) {
  constexpr int kCells = 40;
  constexpr double kLength = 0.4, kMu = 1.0e-3, kOpen = 1.0e-10, kTight = 1.0e-18, kPin = 3.0e5;
  FluidGridSpec spec;
  spec.cells = {2, 2, kCells};
  spec.spacing = Vec3::Constant(kLength / kCells);
  spec.viscosity = kMu;
  spec.faces[4] = {FluidFaceBC::Kind::Pressure, kPin};
  spec.faces[5] = {FluidFaceBC::Kind::Pressure, 0.0};
  PressureGrid grid(PETSC_COMM_WORLD, spec);
  const auto kappa = [&](int k) { return k < kCells / 2 ? kOpen : kTight; };
  grid.set(FluidField::Permeability, [&](int, int, int k) { return kappa(k); });
  grid.set(FluidField::Storage, [](int, int, int) { return 0.0; });  // steady: no storage
  grid.set(FluidField::Source, [](int, int, int) { return 0.0; });
  grid.set(FluidField::Pressure, [](int, int, int) { return 0.0; });
  grid.step(1.0);
  // Darcy flux through the series resistance mu (L/2 / k_open + L/2 / k_tight).
  const double half = 0.5 * kLength;
  const double flux = kPin / (kMu * (half / kOpen + half / kTight));
  grid.visit(FluidField::Pressure, [&](int, int, int k, double p) {
    const double z = (k + 0.5) * spec.spacing[0];
    const double exact = z < half ? kPin - flux * kMu * z / kOpen : flux * kMu * (kLength - z) / kTight;
    EXPECT_NEAR(p, exact, 1e-6 * kPin) << "cell " << k;
  });
}

FluidGridSpec still_water_spec(bool all_faces_open) {
  FluidGridSpec spec;
  spec.cells = {3, 3, 10};
  spec.spacing = Vec3::Constant(0.01);
  spec.gravity = Vec3(0.0, 0.0, -9.81);
  // 30 m of water above the top of the grid (z = 0.1 m).
  spec.hydrostatic.x_ref = Vec3(0.0, 0.0, 0.1);
  spec.hydrostatic.p_ref = 101325.0 + 1000.0 * 9.81 * 30.0;
  for (int f = 0; f < 6; ++f)
    if (all_faces_open || f == 5) spec.faces[static_cast<std::size_t>(f)] = {FluidFaceBC::Kind::Ambient, 0.0};
  return spec;
}

double hydrostatic_at(const FluidGridSpec& spec, int i, int j, int k) {
  const Vec3 x = spec.lo + spec.spacing[0] * Vec3(i + 0.5, j + 0.5, k + 0.5);
  return spec.hydrostatic.pressure_at(x, spec.gravity, spec.water_density);
}

TEST(FluidGrid, AmbientFacesGiveHydrostaticPressure) {
  const FluidGridSpec spec = still_water_spec(true);
  PressureGrid grid(PETSC_COMM_WORLD, spec);
  grid.set(FluidField::Permeability, [](int, int, int k) { return k < 5 ? 1.0e-11 : 1.0e-13; });
  grid.set(FluidField::Storage, [](int, int, int) { return 0.0; });
  grid.set(FluidField::Source, [](int, int, int) { return 0.0; });
  grid.set(FluidField::Pressure, [](int, int, int) { return 0.0; });
  grid.step(1.0);
  grid.visit(FluidField::Pressure, [&](int i, int j, int k, double p) {
    EXPECT_NEAR(p, hydrostatic_at(spec, i, j, k), 1e-9 * spec.hydrostatic.p_ref) << i << " " << j << " " << k;
  });
}

TEST(FluidGrid, HydrostaticColumnStaysAtRest) {
  const FluidGridSpec spec = still_water_spec(false);
  PressureGrid grid(PETSC_COMM_WORLD, spec);
  grid.set(FluidField::Permeability, [](int, int, int) { return 1.0e-11; });
  grid.set(FluidField::Storage, [](int, int, int) { return 0.4 * 4.5e-10; });
  grid.set(FluidField::Source, [](int, int, int) { return 0.0; });
  grid.set(FluidField::Pressure, [&](int i, int j, int k) { return hydrostatic_at(spec, i, j, k); });
  for (int n = 0; n < 10; ++n) grid.step(1.0e-3);
  grid.visit(FluidField::Pressure, [&](int i, int j, int k, double p) {
    EXPECT_NEAR(p, hydrostatic_at(spec, i, j, k), 1e-9 * spec.hydrostatic.p_ref) << i << " " << j << " " << k;
  });
}

struct DilationResult {
  double deficit = 0.0;    ///< integral of (p0 - p) dV
  double cavitated = 0.0;  ///< cavitated volume
  double volume = 0.0;
  double min_p = 1e300, max_p = -1e300;
};

/// A 4 x 4 x 8 block dilating at 1e-2 1/s for 0.1 s; without the bound the pressure
/// would fall by 2.8 MPa. `drained_top` keeps p0 on the top face.
DilationResult dilate(double p0, bool drained_top) {
  constexpr double kVapour = 2300.0, kStorage = 0.4 * 4.5e-10, kRate = 1.0e-2;
  FluidGridSpec spec;
  spec.cells = {4, 4, 8};
  spec.spacing = Vec3::Constant(0.005);
  if (drained_top) spec.faces[5] = {FluidFaceBC::Kind::Pressure, p0};
  PressureGrid grid(PETSC_COMM_WORLD, spec);
  grid.set_vapour_pressure(kVapour);
  grid.set(FluidField::Permeability, [](int, int, int) { return 1.0e-14; });
  grid.set(FluidField::Storage, [&](int, int, int) { return kStorage; });
  grid.set(FluidField::Source, [&](int, int, int) { return kRate; });
  grid.set(FluidField::Pressure, [&](int, int, int) { return p0; });
  for (int n = 0; n < 100; ++n) grid.step(1.0e-3);
  DilationResult r;
  r.volume = 4 * 4 * 8 * std::pow(spec.spacing[0], 3);
  r.deficit = p0 * r.volume - grid.integral(FluidField::Pressure);
  r.cavitated = grid.cavitated_volume();
  grid.visit(FluidField::Pressure, [&](int, int, int, double p) {
    r.min_p = std::min(r.min_p, p);
    r.max_p = std::max(r.max_p, p);
  });
  double lo = r.min_p, hi = r.max_p;
  MPI_Allreduce(&lo, &r.min_p, 1, MPI_DOUBLE, MPI_MIN, PETSC_COMM_WORLD);
  MPI_Allreduce(&hi, &r.max_p, 1, MPI_DOUBLE, MPI_MAX, PETSC_COMM_WORLD);
  return r;
}

TEST(FluidGrid, CavitationClampsAtVapourPressureAndDepthSetsTheDeficit) {
  constexpr double kVapour = 2300.0, kAtm = 101325.0;
  const double p_shallow = kAtm, p_deep = kAtm + 1000.0 * 9.81 * 100.0;
  const DilationResult a = dilate(p_shallow, false), b = dilate(p_deep, false);
  for (const DilationResult* r : {&a, &b}) {
    EXPECT_NEAR(r->min_p, kVapour, 1e-6 * kAtm);  // held at the bound, never below
    EXPECT_NEAR(r->max_p, kVapour, 1e-6 * kAtm);  // no flow in: all of it cavitates
    EXPECT_NEAR(r->cavitated, r->volume, 1e-12);
  }
  // The suction available is p0 - p_v: deeper water, proportionally more.
  EXPECT_NEAR(b.deficit / a.deficit, (p_deep - kVapour) / (p_shallow - kVapour),
              0.01 * b.deficit / a.deficit);
}

TEST(FluidGrid, DrainedFaceLimitsCavitationToTheFarPart) {
  constexpr double kVapour = 2300.0, kAtm = 101325.0;
  const DilationResult r = dilate(kAtm, true);
  EXPECT_GE(r.min_p, kVapour - 1e-6 * kAtm);
  EXPECT_GT(r.cavitated, 0.0);
  EXPECT_LT(r.cavitated, r.volume);
  EXPECT_LT(r.max_p, kAtm);  // every cell dilates below ambient
}

}  // namespace
}  // namespace kerf
