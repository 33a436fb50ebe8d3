// The coupling module against exact results: the smoothing kernel, the drag closures,
// the coupling stability map, a rigid translation (no pressure), a slab rising through
// open water (no pressure in it with solid-weighted faces) and steady flow through
// a packed column (Darcy with Kozeny-Carman, Ergun). Runs on 1 and 2 ranks: particles
// are dealt out over the ranks and the grid is decomposed by PETSc on its own.
#include <gtest/gtest.h>
#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "kerf/coupling/coupling_limit.hpp"
#include "kerf/coupling/drag_closure.hpp"
#include "kerf/coupling/pore_coupling.hpp"
#include "kerf/coupling/smoothing_kernel.hpp"

namespace kerf {
namespace {

int rank() {
  int r = 0;
  MPI_Comm_rank(MPI_COMM_WORLD, &r);
  return r;
}
int ranks() {
  int n = 1;
  MPI_Comm_size(MPI_COMM_WORLD, &n);
  return n;
}

double global_sum(double v) {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return v;
}
double global_max(double v) {
  MPI_Allreduce(MPI_IN_PLACE, &v, 1, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  return v;
}

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

/// Keeps every ranks()-th particle of a list on this rank (all ranks hold the same list).
ParticleStore deal(const std::vector<Vec3>& x, double radius, const Vec3& v = Vec3::Zero()) {
  ParticleStore p;
  for (std::size_t i = 0; i < x.size(); ++i)
    if (static_cast<int>(i % static_cast<std::size_t>(ranks())) == rank())
      p.add_owned(static_cast<std::int64_t>(i), 0, radius, 1.0, x[i], v);
  return p;
}

TEST(SmoothingKernel, WeightsSumToOneAndStayInsideClosedAxes) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-0.5, 10.5), b(0.2, 4.0);
  for (int trial = 0; trial < 200; ++trial) {
    const double pos = u(rng), half = b(rng);
    for (bool periodic : {false, true}) {
      const KernelSpan1D s = kernel_span_1d(pos, half, 10, periodic);
      double sum = 0.0;
      for (int c = 0; c < s.count; ++c) {
        EXPECT_GE(s.w[c], 0.0);
        sum += s.w[c];
      }
      EXPECT_NEAR(sum, 1.0, 1e-14);
      if (!periodic) {
        EXPECT_GE(s.first, 0);
        EXPECT_LE(s.first + s.count, 10);
      }
    }
  }
}

// The kernel has a physical width: a cell's value is the exact integral of the same
// smooth field, so 2 x 2 x 2 cells of a grid of half the size add up to the coarse cell.
TEST(SmoothingKernel, FieldDoesNotDependOnTheCellSize) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const Vec3 x(0.31 * 8, 0.77 * 8, 0.52 * 8);  // in coarse cells, grid of 8^3
  const double half = 1.3;                     // coarse cells
  double worst = 0.0;
  for (int trial = 0; trial < 20; ++trial) {
    const Vec3 p = x + Vec3(u(rng), u(rng), u(rng));
    KernelSpan1D coarse[3], fine[3];
    for (int d = 0; d < 3; ++d) {
      coarse[d] = kernel_span_1d(p[d], half, 8, false);
      fine[d] = kernel_span_1d(2.0 * p[d], 2.0 * half, 16, false);
    }
    for (int d = 0; d < 3; ++d)
      for (int c = 0; c < coarse[d].count; ++c) {
        const int cell = coarse[d].first + c;
        double sum = 0.0;
        for (int f = 0; f < fine[d].count; ++f)
          if ((fine[d].first + f) / 2 == cell) sum += fine[d].w[f];
        worst = std::max(worst, std::abs(sum - coarse[d].w[c]));
      }
  }
  EXPECT_LT(worst, 1e-14);
}

TEST(DragClosure, LimitsMatchTheirFormulas) {
  DragInput in;
  in.diameter = 0.5e-3;
  in.volume = std::numbers::pi / 6.0 * std::pow(in.diameter, 3);
  in.viscosity = 1.0e-3;
  in.density = 1000.0;
  // Darcy: c (1 - n) / V = n^2 mu / kappa.
  in.porosity = 0.4;
  in.permeability = 2.47e-10;
  EXPECT_NEAR(drag_coefficient(DragClosure::Darcy, in) * 0.6 / in.volume, 0.16e-3 / 2.47e-10,
              1e-6 * 0.16e-3 / 2.47e-10);
  // Ergun at rest: 150 (1 - n)^2 mu / (n D^2) per unit volume.
  const double ergun = 150.0 * 0.36 * 1.0e-3 / (0.4 * 0.25e-6);
  EXPECT_NEAR(drag_coefficient(DragClosure::Ergun, in) * 0.6 / in.volume, ergun, 1e-9 * ergun);
  // Di Felice for a lone sphere (n = 1) at vanishing Reynolds number: Dallavalle's
  // C_d = 4.8^2 / Re, 0.96 of Stokes' 3 pi mu D.
  in.porosity = 1.0;
  in.speed = 1e-12;
  const double stokes = 3.0 * std::numbers::pi * in.viscosity * in.diameter;
  EXPECT_NEAR(drag_coefficient(DragClosure::DiFelice, in) / stokes, 0.96, 1e-4);
}

// Drained limit (no storage): the mode is the same at every wavenumber and grows once
// the held Darcy force over-corrects: 1 - (1 - a^N) / n^2 < -1.
TEST(CouplingLimit, DrainedLimitHasItsClosedForm) {
  CouplingMode m;
  m.h = 1e-3;
  m.rho_solid = 2650.0;
  m.porosity = 0.4;
  m.storage = 0.0;
  m.kappa = 1e-10;
  m.mu = 1e-3;
  m.exchange = m.porosity * m.porosity * m.mu / m.kappa;
  const double dt = 1e-6;
  const double a = 1.0 - m.exchange * dt / (m.rho_solid * (1.0 - m.porosity));
  const double n_exact = std::log(1.0 - 2.0 * m.porosity * m.porosity) / std::log(a);
  const long n_max = max_coupling_interval(m, dt);
  EXPECT_EQ(n_max, static_cast<long>(std::floor(n_exact)));
  EXPECT_LE(coupling_amplification(m, dt, n_max), 1.0);
  EXPECT_GT(coupling_amplification(m, dt, n_max + 1), 1.0);
  // Loose packings (n^2 > 1/2) cannot over-correct in this limit.
  m.porosity = 0.75;
  m.exchange = m.porosity * m.porosity * m.mu / m.kappa;
  EXPECT_GE(max_coupling_interval(m, dt, 1000), 1000);
}

// An impermeable bed of 5 mm cells without drag: only the water's spring holds the mode.
CouplingMode undrained_mode() {
  CouplingMode m;
  m.h = 5e-3;
  m.porosity = 0.4;
  m.storage = 0.4 * 4.5e-10;
  m.kappa = 1e-30;
  m.exchange = 0.0;
  return m;
}

// Undrained limit (impermeable, no drag): the water is a spring of modulus 1/S over the
// shortest resolved wave, k = 1/h, acting on the solid mass rho' = rho_s (1 - n):
// omega^2 = k^2 / (rho' S); a force held for T is stable while T < 2 h sqrt(rho' S).
TEST(CouplingLimit, UndrainedLimitIsTheSpringOfTheWater) {
  const CouplingMode m = undrained_mode();
  const double dt = 1e-8;
  const double t_spring = 2.0 * m.h * std::sqrt(m.rho_solid * (1.0 - m.porosity) * m.storage);
  const double t_max = static_cast<double>(max_coupling_interval(m, dt)) * dt;
  EXPECT_NEAR(t_max / t_spring, 1.0, 0.02);
}

// The advised interval: the limit itself, or the share asked of it (bonded beds), never
// under one step while the limit allows one, never above the limit.
TEST(CouplingLimit, AdvisedIntervalIsTheShareOfTheLimit) {
  const CouplingMode m = undrained_mode();
  for (const double dt : {1e-8, 1e-7, 1e-6, 2e-6, 3e-6, 1e-5}) {
    const CouplingLimit whole = coupling_limit(m, dt, 7);
    const CouplingLimit half = coupling_limit(m, dt, 7, 0.5);
    EXPECT_EQ(whole.advised, whole.max_interval) << dt;
    EXPECT_EQ(half.max_interval, whole.max_interval) << dt;
    EXPECT_EQ(half.step, 7) << dt;
    if (whole.max_interval >= 1) {
      EXPECT_EQ(half.advised, std::max(1L, whole.max_interval / 2)) << dt;
    } else {
      EXPECT_EQ(half.advised, whole.max_interval) << dt;  // nothing to advise: even 1 step is too long
    }
  }
  EXPECT_GT(coupling_limit(m, 1e-8, 0).max_interval, 100);  // the loop saw a limit to halve
  EXPECT_EQ(coupling_limit(m, 3e-6, 0, 0.5).advised, 1);    // a limit of 1 step stays 1
  EXPECT_LT(coupling_limit(m, 1e-5, 0).max_interval, 1);    // and one that allows no step
}

CouplingSpec column_spec(const std::array<int, 3>& cells, double h) {
  CouplingSpec spec;
  spec.grid.cells = cells;
  spec.grid.spacing = Vec3::Constant(h);
  spec.grid.hydrostatic.p_ref = 1.0e5;
  spec.cavitation = false;
  return spec;
}

// A non-uniform packing translated rigidly through an undrained grid: the coarse-grained
// porosity of every cell changes, but the skeleton does not deform, so no pressure.
TEST(Coupling, RigidTranslationMakesNoPressure) {
  CouplingSpec spec = column_spec({8, 4, 4}, 2.5e-3);
  spec.grid.periodic = {true, true, false};
  spec.kernel_half_width = 2.0e-3;
  spec.permeability.fixed = 1e-20;  // undrained: any spurious source would show
  const double r = 0.5e-3;
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> ux(0.0, 0.02), uy(0.0, 0.01), uz(r, 0.01 - r), keep(0.0, 1.0);
  std::vector<Vec3> x;
  for (int tries = 0; tries < 200000 && x.size() < 900; ++tries) {
    const Vec3 c(ux(rng), uy(rng), uz(rng));
    if (c[0] > 0.01 && keep(rng) < 0.6) continue;  // denser in the first half
    bool free = true;
    for (const Vec3& o : x) {
      Vec3 d = c - o;
      d[0] -= 0.02 * std::round(d[0] / 0.02);
      d[1] -= 0.01 * std::round(d[1] / 0.01);
      if (d.squaredNorm() < 4.0 * r * r) {
        free = false;
        break;
      }
    }
    if (free) x.push_back(c);
  }
  const Vec3 speed(0.2, 0.0, 0.0);
  ParticleStore p = deal(x, r, speed);
  PoreCoupling coupling(MPI_COMM_WORLD, spec);
  coupling.set_hydrostatic_pressure();
  const double dt = 2.5e-4;  // 50 um of travel per exchange
  std::vector<double> n_first;
  coupling.coarse_grain(p, {});
  coupling.grid().visit(FluidField::Porosity, [&](int, int, int, double n) { n_first.push_back(n); });
  const double solid = global_sum(static_cast<double>(p.n_owned()) * sphere_volume(r));
  // The deposit conserves solid volume exactly (the field holds volume per cell).
  const double deposited = coupling.grid().integral(FluidField::SolidVolume) / spec.grid.cell_volume();
  EXPECT_NEAR(deposited, solid, 1e-12 * solid);
  const double n_mean = 1.0 - solid / (0.02 * 0.01 * 0.01);
  double max_excess = 0.0, porosity_change = 0.0;
  for (int step = 0; step < 20; ++step) {
    coupling.exchange(p, {}, dt);
    for (std::size_t i = 0; i < p.n_owned(); ++i) {
      p.x[i] += speed * dt;
      if (p.x[i][0] >= 0.02) p.x[i][0] -= 0.02;
    }
    coupling.grid().visit(FluidField::Pressure, [&](int, int, int, double v) {
      max_excess = std::max(max_excess, std::abs(v - 1.0e5));
    });
  }
  std::size_t c = 0;
  coupling.grid().visit(FluidField::Porosity, [&](int, int, int, double n) {
    porosity_change = std::max(porosity_change, std::abs(n - n_first[c++]));
  });
  max_excess = global_max(max_excess);
  porosity_change = global_max(porosity_change);
  const double compression = 0.001 / (n_mean * spec.compressibility);
  EXPECT_GT(porosity_change, 0.02);  // the cells did see the packing move through
  EXPECT_LT(max_excess, 0.01 * compression) << "0.1% compression would give " << compression << " Pa";
  if (rank() == 0)
    std::printf(
        "rigid translation: max |p - p0| %.3g Pa against %.3g Pa for a 0.1%% compression, porosity change "
        "%.3f\n",
        max_excess, compression, porosity_change);
}

/// A coupling started from still water after one exchange of length T with the grains p.
std::unique_ptr<PoreCoupling> after_one_exchange(const CouplingSpec& spec, ParticleStore& p,
                                                 std::span<const ToolShape> tools, double T) {
  auto coupling = std::make_unique<PoreCoupling>(MPI_COMM_WORLD, spec);
  coupling->set_hydrostatic_pressure();
  coupling->exchange(p, tools, T);
  return coupling;
}

// A dense slab rising rigidly through open water, open above and below: its pores keep
// their water, so no pressure should rise in it. With the plain mean of the two cells'
// skeleton velocities on the faces, the slab's top cell takes half of the water the slab
// displaces above it (a compression) and its bottom cell half of what flows in below it
// (a suction). Weighted by the grains' solid fraction, that water is the open cells'.
TEST(Coupling, SlabRisingThroughOpenWaterStrainsNoneOfItsCells) {
  constexpr double d = 0.5e-3, U = 0.01, mu = 1.0e-3;
  const double h = 3.0 * d, z_slab = 5 * h;
  CouplingSpec spec = column_spec({2, 2, 16}, h);
  spec.grid.periodic = {true, true, false};
  spec.grid.faces[4] = {FluidFaceBC::Kind::Ambient, 0.0};
  spec.grid.faces[5] = {FluidFaceBC::Kind::Ambient, 0.0};
  spec.kernel_half_width = 2.0 * d;
  spec.permeability.diameter = d;
  spec.porosity_min = 0.1;
  std::vector<Vec3> x;
  for (int k = 0; k < 18; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) x.emplace_back((i + 0.5) * d, (j + 0.5) * d, z_slab + (k + 0.5) * d);
  const double n_slab = 1.0 - std::numbers::pi / 6.0;
  const double kappa = spec.permeability(n_slab);
  const double scale = mu * U * h / kappa;  // the Darcy pressure of the slab's speed over a cell
  auto slab_excess = [&](bool weighted) {
    CouplingSpec s = spec;
    s.solid_weighted_faces = weighted;
    ParticleStore p = deal(x, 0.5 * d, Vec3(0.0, 0.0, U));
    const auto coupling = after_one_exchange(s, p, {}, 1e-4);
    std::vector<double> porosity;
    coupling->grid().visit(FluidField::Porosity, [&](int, int, int, double n) { porosity.push_back(n); });
    double worst = 0.0;
    std::size_t c = 0;
    coupling->grid().visit(FluidField::Pressure, [&](int, int, int, double v) {
      if (porosity[c++] < 0.7) worst = std::max(worst, std::abs(v - 1.0e5));
    });
    return global_max(worst);
  };
  const double mean = slab_excess(false), weighted = slab_excess(true);
  EXPECT_GT(mean, 0.1 * scale) << "the plain mean's dipole in the slab's surface cells";
  EXPECT_LT(weighted, 0.01 * scale) << "a Darcy pressure of " << scale << " Pa over a cell";
  if (rank() == 0)
    std::printf(
        "slab in open water: largest |p - p0| in it %.3g Pa (mean faces), %.3g Pa (solid-weighted); "
        "mu U h / kappa %.3g Pa\n",
        mean, weighted, scale);
}

// A plate (the half-space z < Z) pushes a layer of grains up an undrained column at its
// own speed U: grains, tool and the water in the pores move together, so no pressure
// should rise anywhere. With each cell's free part on the faces, the face inside the
// plate carries half of the partly filled cell's grain flux into the plate, and the cell
// ahead is left with a compression of (1 - f) U / 2h; with the faces' own open part the
// grains strain exactly what the plate displaces. Once with the plate's face in a cell
// it barely enters (f = 0.05, open), once past the cell's closing (f = 0.5, handed over).
TEST(Coupling, PlatePushingItsGrainsStrainsNoCellWithFaceShares) {
  constexpr double d = 0.5e-3, U = 0.01, T = 1e-4;
  const double h = 3.0 * d;
  CouplingSpec spec = column_spec({2, 2, 16}, h);
  spec.grid.periodic = {true, true, false};
  spec.grid.faces[5] = {FluidFaceBC::Kind::Ambient, 0.0};
  spec.kernel_half_width = 2.0 * d;
  spec.permeability.fixed = 1e-20;  // undrained: any spurious source shows
  for (const double fill : {0.05, 0.5}) {
    const double z_plate = (3.0 + fill) * h;
    std::vector<Vec3> x;
    for (int k = 0; z_plate + (k + 1) * d <= 16 * h; ++k)
      for (int j = 0; j < 6; ++j)
        for (int i = 0; i < 6; ++i) x.emplace_back((i + 0.5) * d, (j + 0.5) * d, z_plate + (k + 0.5) * d);
    ToolShape plate;
    plate.distance = [z_plate](const Vec3& at, Vec3& normal) {
      normal = Vec3::UnitZ();
      return at[2] - z_plate;
    };
    plate.previous_distance = [z_plate, U, T](const Vec3& at, Vec3& normal) {
      normal = Vec3::UnitZ();
      return at[2] - (z_plate - U * T);
    };
    plate.velocity = Vec3(0.0, 0.0, U);
    plate.max_speed = U;
    plate.time = T;
    const ToolShape tools[] = {plate};
    auto largest_excess = [&](bool face_shares) {
      CouplingSpec s = spec;
      s.tool_face_shares = face_shares;
      ParticleStore p = deal(x, 0.5 * d, Vec3(0.0, 0.0, U));
      const auto coupling = after_one_exchange(s, p, tools, T);
      double worst = 0.0;
      coupling->grid().visit(FluidField::Pressure, [&](int, int, int k, double v) {
        if (k > 3) worst = std::max(worst, std::abs(v - 1.0e5));  // the cells ahead of the plate
      });
      return global_max(worst);
    };
    // The residue's pressure over one interval in a cell of porosity about 0.48.
    const double residue = (1.0 - fill) * U / (2.0 * h) * T / (0.48 * spec.compressibility);
    const double cells = largest_excess(false), faces = largest_excess(true);
    EXPECT_GT(cells, 0.2 * residue) << "fill " << fill;
    EXPECT_LT(faces, 1e-6 * residue) << "fill " << fill;
    if (rank() == 0)
      std::printf(
          "plate pushing its grains, f = %.2f: largest |p - p0| ahead of it %.4g Pa (cells' free parts), "
          "%.4g Pa (faces' open parts); the residue (1 - f) U T / 2h n beta_f %.4g Pa\n",
          fill, cells, faces, residue);
  }
}

struct ColumnResult {
  double gradient = 0.0;     ///< -dp/dz over the bed interior [Pa/m]
  double porosity = 0.0;     ///< exact porosity of the lattice
  double bed_force = 0.0;    ///< sum of fluid forces on the grains, along z [N]
  double drop_area = 0.0;    ///< (p below the bed - p above) x cross-section [N]
  double bed_grain = 0.0;    ///< mean fluid force along z on a grain of the bed [N]
  double loose_grain = 0.0;  ///< the same on the loose grains above it [N]
};

// Simple cubic lattice of touching 0.5 mm grains, 6 x 6 across a periodic column and 24
// layers high, with open water above and below; a Darcy flux enters at the bottom.
// `loose` grains (up to 4) may lie in the open cell on top of the bed, not touching it.
ColumnResult packed_column(DragClosure closure, double flux, int exchanges, int loose = 0) {
  constexpr double d = 0.5e-3;
  constexpr int across = 6, layers = 24;
  const double h = 3.0 * d, z_bed = 4 * h;
  CouplingSpec spec = column_spec({2, 2, 24 + 8}, h);
  spec.grid.periodic = {true, true, false};
  spec.grid.faces[4] = {FluidFaceBC::Kind::Inflow, flux};
  spec.grid.faces[5] = {FluidFaceBC::Kind::Ambient, 0.0};
  spec.kernel_half_width = 2.0 * d;
  spec.permeability.diameter = d;
  spec.porosity_min = 0.1;
  spec.closure = closure;
  std::vector<Vec3> x;
  for (int k = 0; k < layers; ++k)
    for (int j = 0; j < across; ++j)
      for (int i = 0; i < across; ++i) x.emplace_back((i + 0.5) * d, (j + 0.5) * d, z_bed + (k + 0.5) * d);
  const std::size_t n_bed = x.size();
  for (int g = 0; g < loose; ++g)
    x.emplace_back((0.25 + 0.5 * (g % 2)) * across * d, (0.25 + 0.5 * (g / 2)) * across * d,
                   z_bed + layers * d + 0.75 * h);
  ParticleStore p = deal(x, 0.5 * d);
  PoreCoupling coupling(MPI_COMM_WORLD, spec);
  coupling.set_hydrostatic_pressure();
  for (int e = 0; e < exchanges; ++e) coupling.exchange(p, {}, 1.0);  // steady: storage is negligible
  ColumnResult out;
  out.porosity = 1.0 - std::numbers::pi / 6.0;
  // Fit the cells at least two cells inside the bed (beyond the kernel's reach).
  double sz = 0, sp = 0, szz = 0, szp = 0, cnt = 0, below = 0, above = 0;
  const double top = z_bed + layers * d;
  coupling.grid().visit(FluidField::Pressure, [&](int i, int j, int k, double v) {
    const double z = (k + 0.5) * h;
    if (i == 0 && j == 0 && k == 1) below = v;
    if (i == 0 && j == 0 && k == 30) above = v;
    if (z < z_bed + 2 * h || z > top - 2 * h || i != 0 || j != 0) return;
    sz += z;
    sp += v;
    szz += z * z;
    szp += z * v;
    cnt += 1;
  });
  double sums[6] = {sz, sp, szz, szp, cnt, below + above};
  MPI_Allreduce(MPI_IN_PLACE, sums, 5, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  below = global_sum(below);
  above = global_sum(above);
  out.gradient = -(sums[4] * sums[3] - sums[0] * sums[1]) / (sums[4] * sums[2] - sums[0] * sums[0]);
  // Open-water cells carry no drop: the pressure below minus above is the bed's.
  out.drop_area = (below - above) * (across * d) * (across * d);
  double fz = 0.0, f_loose = 0.0;
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    const double f = p.fluid_force[i][2] - p.fluid_drag[i] * p.v[i][2];
    fz += f;
    if (static_cast<std::size_t>(p.gid[i]) >= n_bed) f_loose += f;
  }
  out.bed_force = global_sum(fz);
  f_loose = global_sum(f_loose);
  out.bed_grain = (out.bed_force - f_loose) / static_cast<double>(n_bed);
  out.loose_grain = loose > 0 ? f_loose / loose : 0.0;
  return out;
}

TEST(Coupling, PackedColumnFollowsDarcyWithKozenyCarman) {
  constexpr double d = 0.5e-3, mu = 1e-3, q = 1e-3;
  const ColumnResult r = packed_column(DragClosure::Darcy, q, 2);
  const double n = r.porosity;
  const double kappa = d * d * n * n * n / (180.0 * (1.0 - n) * (1.0 - n));
  const double expected = mu * q / kappa;
  EXPECT_NEAR(r.gradient / expected, 1.0, 0.05) << "kerf " << r.gradient << " Pa/m, Darcy-KC " << expected;
  // The grains take the whole drop: the fluid force on the bed is the drop times the area.
  // The grains take the whole drop: the fluid force on the bed is the drop times the area.
  EXPECT_NEAR(r.bed_force / r.drop_area, 1.0, 0.01);
  if (rank() == 0)
    std::printf("Darcy-KC column: gradient %.6g Pa/m (expected %.6g, ratio %.4f), bed force / drop %.4f\n",
                r.gradient, expected, r.gradient / expected, r.bed_force / r.drop_area);
}

// Loose grains on top of a bed, in a cell of open water, bear their own drag: far less
// than a bed grain's share of the drop (Darcy at n ~ 0.85 against 0.48: about a tenth).
// The bed cell's drop is its own; were half of it given to the open cell (a central
// difference), the few grains there would take more than a bed grain's load (1.1 times).
TEST(Coupling, LooseGrainsAboveABedBearOnlyTheirOwnDrag) {
  const ColumnResult r = packed_column(DragClosure::Darcy, 1e-3, 2, 4);
  EXPECT_GT(r.bed_grain, 0.0);
  EXPECT_LT(r.loose_grain, 0.25 * r.bed_grain)
      << "loose " << r.loose_grain << " N, bed " << r.bed_grain << " N";
  EXPECT_NEAR(r.bed_force / r.drop_area, 1.0, 0.01);  // the drop is still taken in full
  if (rank() == 0)
    std::printf("loose grains: %.4g N each, bed grains %.4g N (ratio %.3f), all grains / drop %.4f\n",
                r.loose_grain, r.bed_grain, r.loose_grain / r.bed_grain, r.bed_force / r.drop_area);
}

TEST(Coupling, PackedColumnFollowsErgunAtHigherFlux) {
  constexpr double d = 0.5e-3, mu = 1e-3, rho = 1000.0, q = 0.05;  // Re_p = 25
  const ColumnResult r = packed_column(DragClosure::Ergun, q, 30);
  const double n = r.porosity, s = 1.0 - n;
  const double expected =
      150.0 * s * s * mu * q / (n * n * n * d * d) + 1.75 * s * rho * q * q / (n * n * n * d);
  EXPECT_NEAR(r.gradient / expected, 1.0, 0.05) << "kerf " << r.gradient << " Pa/m, Ergun " << expected;
  EXPECT_NEAR(r.bed_force / r.drop_area, 1.0, 0.01);
  if (rank() == 0)
    std::printf("Ergun column: gradient %.6g Pa/m (expected %.6g, ratio %.4f), bed force / drop %.4f\n",
                r.gradient, expected, r.gradient / expected, r.bed_force / r.drop_area);
}

// A scaled model: 0.5 mm grains with the permeability of a sand ten times finer. The
// grain's own drag from the cell permeability is that of the fine sand; with
// fluid.grain_drag: grain_size it is Kozeny-Carman's at the grain's own diameter, 100
// times smaller, and so is the exchange coefficient of the stability estimate. The flow
// through the skeleton (the cell force) does not change.
TEST(Coupling, GrainSizeDragIsThatOfTheGrainsOwnDiameter) {
  constexpr double d = 0.5e-3;
  CouplingSpec spec = column_spec({2, 2, 12}, 3.0 * d);
  spec.grid.periodic = {true, true, false};
  spec.kernel_half_width = 2.0 * d;
  spec.permeability.diameter = 0.1 * d;
  spec.porosity_min = 0.1;
  spec.mean_grain_diameter = d;
  std::vector<Vec3> x;
  for (int k = 0; k < 16; ++k)
    for (int j = 0; j < 6; ++j)
      for (int i = 0; i < 6; ++i) x.emplace_back((i + 0.5) * d, (j + 0.5) * d, 2.0 * d + (k + 0.5) * d);
  auto run = [&](bool grain_size) {
    CouplingSpec s = spec;
    s.grain_size_drag = grain_size;
    ParticleStore p = deal(x, 0.5 * d, Vec3(0.0, 0.0, 0.01));
    PoreCoupling coupling(MPI_COMM_WORLD, s);
    coupling.set_hydrostatic_pressure();
    coupling.exchange(p, {}, 1e-4);
    return std::make_pair(p, coupling.mode_at(0.4).exchange);
  };
  const auto [cell, cell_exchange] = run(false);
  const auto [own, own_exchange] = run(true);
  ASSERT_GT(cell.n_owned(), 0u);
  for (std::size_t i = 0; i < cell.n_owned(); ++i) {
    ASSERT_GT(cell.fluid_drag[i], 0.0);
    EXPECT_NEAR(own.fluid_drag[i] / cell.fluid_drag[i], 0.01, 1e-12) << i;
    // The held force is the cell force plus c w, and w is the lattice's speed two grains
    // inside it: there, without c w, the two agree.
    const double z = cell.x[i][2] - 2.0 * d;
    if (z < 2.0 * d || z > 14.0 * d) continue;
    const Vec3 cell_part = cell.fluid_force[i] - cell.fluid_drag[i] * Vec3(0.0, 0.0, 0.01);
    const Vec3 own_part = own.fluid_force[i] - own.fluid_drag[i] * Vec3(0.0, 0.0, 0.01);
    EXPECT_LT((cell_part - own_part).norm(), 1e-9 * (cell_part.norm() + 1e-12)) << i;
  }
  EXPECT_NEAR(own_exchange / cell_exchange, 0.01, 1e-12);
}

}  // namespace
}  // namespace kerf
