#include "kerf/coupling/pore_coupling.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <numeric>
#include <optional>
#include <sstream>

#include "kerf/core/error.hpp"
#include "kerf/coupling/smoothing_kernel.hpp"

namespace kerf {

namespace {

using Clock = std::chrono::steady_clock;
double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

double sphere_volume(double r) { return 4.0 / 3.0 * std::numbers::pi * r * r * r; }

/// Round to the nearest whole number, for |x| < 2^51: adding 1.5 * 2^52 leaves no
/// fractional bits (cheaper than nearbyint, a library call on baseline x86-64; strict
/// IEEE arithmetic, which the build keeps, forbids folding the pair away).
double whole(double x) {
  constexpr double kShift = 6755399441055744.0;  // 1.5 * 2^52
  return (x + kShift) - kShift;
}

double smoothstep(double t) {
  t = std::clamp(t, 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Fields moved to the particles' ranks for interpolation, in this order; the Darcy
// closure needs no flux (its drag does not depend on the relative speed).
constexpr FluidField kInterpolated[] = {FluidField::Porosity,  FluidField::ForceX,    FluidField::ForceY,
                                        FluidField::ForceZ,    FluidField::VelocityX, FluidField::VelocityY,
                                        FluidField::VelocityZ, FluidField::FluxX,     FluidField::FluxY,
                                        FluidField::FluxZ};
constexpr std::size_t kNumInterpolated = std::size(kInterpolated);
constexpr FluidField kDeposited[] = {FluidField::SolidVolume, FluidField::SolidFluxX, FluidField::SolidFluxY,
                                     FluidField::SolidFluxZ};

/// The least free part a face weight divides by (a cell the tool all but fills).
constexpr double kFreePartMin = 1e-3;

// Trilinear weights of a point over the 8 surrounding cell centres of a window.
struct Stencil {
  std::size_t index[8];
  double weight[8];
};

FluidGridSpec sealed_by_tools(FluidGridSpec g, double tool_permeability) {
  g.sealed_permeability = tool_permeability;
  return g;
}

// The owned cells and one ring around them, inside the grid on a closed axis.
CellWindow ring_around(const CellWindow& own, const FluidGridSpec& g) {
  CellWindow ring;
  for (std::size_t d = 0; d < 3; ++d) {
    const int lo = own.lo[d] - 1, hi = own.lo[d] + own.n[d] + 1;
    ring.lo[d] = g.periodic[d] ? lo : std::max(lo, 0);
    ring.n[d] = (g.periodic[d] ? hi : std::min(hi, g.cells[d])) - ring.lo[d];
  }
  return ring;
}

}  // namespace

PoreCoupling::PoreCoupling(MPI_Comm comm, const CouplingSpec& spec)
    : spec_(spec),
      comm_(comm),
      grid_(std::make_unique<PressureGrid>(comm, sealed_by_tools(spec.grid, spec.tool_permeability))) {
  if (spec_.cavitation) grid_->set_vapour_pressure(spec_.vapour_pressure);
}

void PoreCoupling::set_hydrostatic_pressure() {
  const FluidGridSpec& g = spec_.grid;
  grid_->set(FluidField::Pressure, [&](int i, int j, int k) {
    return g.hydrostatic.pressure_at(grid_->centre(i, j, k), g.gravity, g.water_density);
  });
}

double PoreCoupling::cell_permeability(double n, double flux) const {
  const KozenyCarman& kc = spec_.permeability;
  if (spec_.closure == DragClosure::Darcy || kc.fixed > 0.0 || n >= 1.0) return kc(n);
  // Darcy's law with the closure's momentum exchange: -grad p = beta q / n^2, so
  // kappa = n^2 mu / beta, beta = c (1 - n) / V_p of a grain of the permeability diameter.
  DragInput in;
  in.porosity = n;
  in.permeability = kc(n);
  in.diameter = kc.diameter * kc.sphericity;
  in.volume = std::numbers::pi / 6.0 * in.diameter * in.diameter * in.diameter;
  in.speed = flux / n;
  in.viscosity = spec_.grid.viscosity;
  in.density = spec_.grid.water_density;
  const double beta = drag_coefficient(spec_.closure, in) * (1.0 - n) / in.volume;
  return std::min(n * n * in.viscosity / beta, kc.kappa_max);
}

CellWindow PoreCoupling::clamp_window(const std::array<double, 3>& lo_cell,
                                      const std::array<double, 3>& hi_cell) const {
  CellWindow w;
  for (std::size_t d = 0; d < 3; ++d) {
    int lo = static_cast<int>(std::floor(lo_cell[d]));
    int hi = static_cast<int>(std::floor(hi_cell[d]));
    const int n = spec_.grid.cells[d];
    if (!spec_.grid.periodic[d]) {
      lo = std::clamp(lo, 0, n - 1);
      hi = std::clamp(hi, 0, n - 1);
    }
    w.lo[d] = lo;
    w.n[d] = std::max(0, hi - lo + 1);
  }
  return w;
}

CellWindow PoreCoupling::particle_window(const ParticleStore& p) const {
  const FluidGridSpec& g = spec_.grid;
  std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
  for (std::size_t i = 0; i < p.n_owned(); ++i)
    for (std::size_t d = 0; d < 3; ++d) {
      const double u =
          (p.x[i][static_cast<int>(d)] - g.lo[static_cast<int>(d)]) / g.spacing[static_cast<int>(d)];
      const double reach = std::max(spec_.kernel_half_width / g.spacing[static_cast<int>(d)], 0.5);
      lo[d] = std::min(lo[d], u - reach);
      hi[d] = std::max(hi[d], u + reach);
    }
  if (p.n_owned() == 0) return CellWindow{};
  return clamp_window(lo, hi);
}

void PoreCoupling::coarse_grain(const ParticleStore& p, std::span<const ToolShape> tools, double dt_couple) {
  const auto t0 = Clock::now();
  const FluidGridSpec& g = spec_.grid;
  const CellWindow w = window_ = particle_window(p);
  const std::size_t nw = w.size();
  std::vector<double> dep(4 * nw, 0.0);
  // Every contribution is rounded to a whole number of quanta (2^-50 of a full cell),
  // and whole numbers below 2^53 add exactly in any order: the deposit is the same bits
  // whichever rank holds which particle, so a restart, whose partition differs, and any
  // rank count deposit identically.
  const double volume = g.cell_volume();
  const double q_volume = std::ldexp(volume, -50), q_flux = std::ldexp(volume * spec_.velocity_scale, -50);
  spans_.clear();  // kept for interpolate(): the grains do not move in between
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    KernelSpan1D span[3];
    for (int d = 0; d < 3; ++d) {
      const double u = (p.x[i][d] - g.lo[d]) / g.spacing[d];
      kernel_span_1d(u, spec_.kernel_half_width / g.spacing[d], g.cells[static_cast<std::size_t>(d)],
                     g.periodic[static_cast<std::size_t>(d)], span[d]);
      spans_.store(span[d]);
    }
    const double vp = sphere_volume(p.radius[i]);
    const double units[4] = {vp / q_volume, vp * p.v[i][0] / q_flux, vp * p.v[i][1] / q_flux,
                             vp * p.v[i][2] / q_flux};
    for (int c = 0; c < span[2].count; ++c)
      for (int b = 0; b < span[1].count; ++b) {
        const double wzy = span[2].w[c] * span[1].w[b];
        for (int a = 0; a < span[0].count; ++a) {
          const double wt = wzy * span[0].w[a];
          const std::size_t at =
              w.index(span[0].first + a - w.lo[0], span[1].first + b - w.lo[1], span[2].first + c - w.lo[2]);
          dep[at] += whole(wt * units[0]);
          dep[nw + at] += whole(wt * units[1]);
          dep[2 * nw + at] += whole(wt * units[2]);
          dep[3 * nw + at] += whole(wt * units[3]);
        }
      }
  }
  grid_->deposit(kDeposited, w, dep);
  grid_->update(FluidField::SolidVolume, [&](int, int, int, double v) { return v * q_volume; });
  for (FluidField f : {FluidField::SolidFluxX, FluidField::SolidFluxY, FluidField::SolidFluxZ})
    grid_->update(f, [&](int, int, int, double v) { return v * q_flux; });

  // Cell properties on the owned cells.
  const CellWindow own = grid_->owned();
  std::vector<double> vs(own.size()), jx(own.size()), jy(own.size()), jz(own.size());
  auto at = [&](int i, int j, int k) { return own.index(i - own.lo[0], j - own.lo[1], k - own.lo[2]); };
  grid_->visit(FluidField::SolidVolume, [&](int i, int j, int k, double v) { vs[at(i, j, k)] = v; });
  grid_->visit(FluidField::SolidFluxX, [&](int i, int j, int k, double v) { jx[at(i, j, k)] = v; });
  grid_->visit(FluidField::SolidFluxY, [&](int i, int j, int k, double v) { jy[at(i, j, k)] = v; });
  grid_->visit(FluidField::SolidFluxZ, [&](int i, int j, int k, double v) { jz[at(i, j, k)] = v; });
  // The tools' fractions and openness, from their shapes alone; the water they displace
  // is handed over below, once the grains' strain is known.
  const bool displaces = dt_couple > 0.0;
  ToolCells tc = tool_cells(g, own, tools, displaces, &tool_cache_);
  const std::vector<double>& tool = tc.fraction;
  auto is_tool = [&](std::size_t a) { return !(tc.openness[a] > 0.0); };
  // The grains' porosity: the drag, the cell force and Kozeny-Carman see the packing as
  // the grains make it; the tool takes its share of the cell through the storage of the
  // free part and the openness below.
  auto porosity = [&](std::size_t a) { return std::clamp(1.0 - vs[a] / volume, spec_.porosity_min, 1.0); };
  auto free_part = [&](std::size_t a) { return is_tool(a) ? 1.0 : 1.0 - tool[a]; };
  grid_->set(FluidField::Porosity, [&](int i, int j, int k) { return porosity(at(i, j, k)); });
  // The inertial closures make the permeability depend on the flux: the last solve's.
  std::vector<double> q2(own.size(), 0.0);
  if (spec_.closure != DragClosure::Darcy && spec_.permeability.fixed <= 0.0)
    for (FluidField q : {FluidField::FluxX, FluidField::FluxY, FluidField::FluxZ})
      grid_->visit(q, [&](int i, int j, int k, double v) { q2[at(i, j, k)] += v * v; });
  // A cell closes smoothly as the tool fills it, so that a tool thinner than a cell
  // still stops the water.
  grid_->set(FluidField::Permeability, [&](int i, int j, int k) {
    const std::size_t a = at(i, j, k);
    if (is_tool(a)) return spec_.tool_permeability;
    return std::max(tc.openness[a] * cell_permeability(porosity(a), std::sqrt(q2[a])),
                    spec_.tool_permeability);
  });
  // Only the water is compressible: the storage of the free part. A tool cell keeps its
  // whole storage, which holds its decoupled pressure still and the matrix regular.
  grid_->set(FluidField::Storage, [&](int i, int j, int k) {
    const std::size_t a = at(i, j, k);
    return free_part(a) * (porosity(a) * spec_.compressibility + spec_.skeleton_compressibility);
  });
  const double s = spec_.skeleton_fraction;
  // How much of a skeleton a cell's grains make: 0 below half the skeleton fraction (a
  // suspended grain moves through still water), 1 from it on.
  auto skeleton = [&](std::size_t a) { return smoothstep((vs[a] / volume - 0.5 * s) / (0.5 * s)); };
  // The skeleton velocity of the grains alone, scaled by the free part for the strain
  // rate: the grains, the tool and the water together fill the cell, so the water's
  // source is div((1 - f) w) - df/dt (the tool's part added below).
  auto velocity = [&](int axis, const std::vector<double>& flux, bool scaled) {
    return [&, axis, scaled](int i, int j, int k) {
      const std::size_t a = at(i, j, k);
      if (!(vs[a] > 0.0)) return 0.0;
      const double wa = flux[a] / vs[a] * skeleton(a);
      return scaled ? (1.0 - tool[a]) * wa : wa;
    };
  };
  // Without tools the scale is exactly 1, so the source is the same bits as before. With
  // the tools' face shares the free part is the face's, not the cells'.
  const bool face_shares = spec_.tool_face_shares && !tools.empty();
  grid_->set(FluidField::VelocityX, velocity(0, jx, !face_shares));
  grid_->set(FluidField::VelocityY, velocity(1, jy, !face_shares));
  grid_->set(FluidField::VelocityZ, velocity(2, jz, !face_shares));
  if (face_shares) {
    const std::array<std::vector<double>, 3> share = face_tool_shares(g, own, tools, tc, &face_cache_);
    const FluidField open[3] = {FluidField::FaceOpenX, FluidField::FaceOpenY, FluidField::FaceOpenZ};
    for (std::size_t d = 0; d < 3; ++d)
      grid_->set(open[d], [&, d](int i, int j, int k) { return 1.0 - share[d][at(i, j, k)]; });
  }
  std::optional<FluidField> face_weight;
  if (spec_.solid_weighted_faces) {
    // The grains' solid fraction of the part the tool leaves free (grains pushed along by
    // a tool weigh as much as those ahead of it, so a bulldozed layer still strains
    // nothing), faded out with the skeleton as w is (a cell whose few grains have no w
    // takes no share of the face).
    face_weight = FluidField::SkeletonWeight;
    grid_->set(FluidField::SkeletonWeight, [&](int i, int j, int k) {
      const std::size_t a = at(i, j, k);
      return skeleton(a) * vs[a] / (volume * std::max(1.0 - tool[a], kFreePartMin));
    });
  }
  grid_->divergence(FluidField::VelocityX, FluidField::VelocityY, FluidField::VelocityZ, FluidField::Source,
                    face_weight, face_shares);
  if (!tools.empty() && displaces) {
    // A closing cell hands over its tool's displacement net of its grains' strain, which
    // for a cell on a neighbouring rank comes from that rank (the ring around the owned
    // cells, inside the grid on a closed axis).
    const CellWindow ring = ring_around(own, g);
    static constexpr FluidField kSource[] = {FluidField::Source};
    std::vector<double> q_ring;
    grid_->gather(kSource, ring, q_ring, 2);
    hand_over(own, tc, [&](int i, int j, int k) {
      const int cell[3] = {i, j, k};
      int off[3];
      for (std::size_t d = 0; d < 3; ++d) {
        // On a periodic axis, the cell's image within the ring's span.
        const int n = g.cells[d];
        off[d] = cell[d] - ring.lo[d];
        if (g.periodic[d]) off[d] = ((off[d] % n) + n) % n;
      }
      return q_ring[ring.index(off[0], off[1], off[2])] * dt_couple;
    });
  }
  if (!tools.empty()) {
    grid_->set(FluidField::VelocityX, velocity(0, jx, false));
    grid_->set(FluidField::VelocityY, velocity(1, jy, false));
    grid_->set(FluidField::VelocityZ, velocity(2, jz, false));
    grid_->update(FluidField::Source, [&](int i, int j, int k, double q) {
      const std::size_t a = at(i, j, k);
      // A closing cell's own strain rate fades with its openness (a closed one holds no
      // water to move); a tool entering the cell, or closing a neighbour, squeezes water
      // out of it, as a compression does.
      return is_tool(a) ? 0.0 : tc.openness[a] * q - (displaces ? tc.displaced[a] / dt_couple : 0.0);
    });
  }

  double densest = 1.0;
  skeleton_porosity_sum_ = skeleton_cells_ = 0.0;
  skeleton_centres_max_ = Vec3::Constant(-1e300);
  skeleton_centres_min_ = Vec3::Constant(1e300);
  for (std::size_t a = 0; a < own.size(); ++a) {
    if (is_tool(a) || vs[a] / volume < s) continue;
    const double n = porosity(a);
    skeleton_porosity_sum_ += n;
    skeleton_cells_ += 1.0;
    densest = std::min(densest, n);
    const int k = own.lo[2] + static_cast<int>(a / (static_cast<std::size_t>(own.n[0]) * own.n[1]));
    const int j = own.lo[1] + static_cast<int>((a / static_cast<std::size_t>(own.n[0])) % own.n[1]);
    const int i = own.lo[0] + static_cast<int>(a % static_cast<std::size_t>(own.n[0]));
    skeleton_centres_max_ = skeleton_centres_max_.cwiseMax(grid_->centre(i, j, k));
    skeleton_centres_min_ = skeleton_centres_min_.cwiseMin(grid_->centre(i, j, k));
  }
  stats_.densest_porosity = densest;
  stats_.seconds_coarse_grain += seconds_since(t0);
}

double PoreCoupling::densest_porosity() const {
  double n = stats_.densest_porosity;
  MPI_Allreduce(MPI_IN_PLACE, &n, 1, MPI_DOUBLE, MPI_MIN, comm_);
  return n;
}

CouplingMode PoreCoupling::mode_at(double n) const {
  CouplingMode m;
  m.h = spec_.grid.spacing.minCoeff();
  m.rho_solid = spec_.grain_density;
  m.porosity = n;
  m.storage = n * spec_.compressibility + spec_.skeleton_compressibility;
  m.kappa = cell_permeability(n, 0.0);
  m.mu = spec_.grid.viscosity;
  // Momentum exchange per unit volume at rest, beta = c (1 - n) / V_p, for a grain of the
  // permeability diameter (for the Darcy closure exactly n^2 mu / kappa).
  DragInput in;
  in.porosity = n;
  in.permeability = spec_.grain_size_drag ? grain_size_permeability(n, spec_.mean_grain_diameter) : m.kappa;
  in.diameter = spec_.grain_size_drag ? spec_.mean_grain_diameter
                                      : spec_.permeability.diameter * spec_.permeability.sphericity;
  in.volume = std::numbers::pi / 6.0 * in.diameter * in.diameter * in.diameter;
  in.viscosity = m.mu;
  in.density = spec_.grid.water_density;
  m.exchange =
      n < 1.0 ? drag_coefficient(spec_.closure, in) * (1.0 - n) / in.volume : 0.0;  // n = 1: no skeleton
  return m;
}

double PoreCoupling::skeleton_top(const Vec3& up) const {
  // The centre of the farthest skeleton cell along `up`: the bed surface to half a cell,
  // blind to a stray grain above it.
  double top = -1e300;
  for (int c = 0; c < 8; ++c) {
    const Vec3 x((c & 1) ? skeleton_centres_max_[0] : skeleton_centres_min_[0],
                 (c & 2) ? skeleton_centres_max_[1] : skeleton_centres_min_[1],
                 (c & 4) ? skeleton_centres_max_[2] : skeleton_centres_min_[2]);
    if (skeleton_cells_ > 0.0) top = std::max(top, x.dot(up));
  }
  MPI_Allreduce(MPI_IN_PLACE, &top, 1, MPI_DOUBLE, MPI_MAX, comm_);
  return top;
}

double PoreCoupling::mean_skeleton_porosity() const {
  double mine[2] = {skeleton_porosity_sum_, skeleton_cells_}, all[2] = {0.0, 0.0};
  MPI_Allreduce(mine, all, 2, MPI_DOUBLE, MPI_SUM, comm_);
  return all[1] > 0.0 ? all[0] / all[1] : 0.0;
}

namespace {

Stencil stencil_at(const FluidGridSpec& g, const CellWindow& w, const Vec3& x) {
  int c0[3], c1[3];
  double t[3];
  for (int d = 0; d < 3; ++d) {
    const auto du = static_cast<std::size_t>(d);
    const double u = (x[d] - g.lo[d]) / g.spacing[d] - 0.5;
    int i0 = static_cast<int>(std::floor(u));
    t[d] = u - i0;
    int i1 = i0 + 1;
    if (!g.periodic[du]) {
      const int n = g.cells[du];
      if (i0 < 0) i0 = i1 = 0;
      if (i1 > n - 1) i0 = i1 = n - 1;
    }
    // Window offsets; a point the window cannot hold takes the nearest window cell.
    c0[d] = std::clamp(i0 - w.lo[d], 0, w.n[d] - 1);
    c1[d] = std::clamp(i1 - w.lo[d], 0, w.n[d] - 1);
  }
  Stencil s;
  int m = 0;
  for (int c = 0; c < 2; ++c)
    for (int b = 0; b < 2; ++b)
      for (int a = 0; a < 2; ++a, ++m) {
        s.index[m] = w.index(a ? c1[0] : c0[0], b ? c1[1] : c0[1], c ? c1[2] : c0[2]);
        s.weight[m] = (a ? t[0] : 1.0 - t[0]) * (b ? t[1] : 1.0 - t[1]) * (c ? t[2] : 1.0 - t[2]);
      }
  return s;
}

double apply(const Stencil& s, const std::vector<double>& values, std::size_t field, std::size_t n) {
  double sum = 0.0;
  for (int m = 0; m < 8; ++m) sum += s.weight[m] * values[field * n + s.index[m]];
  return sum;
}

}  // namespace

void PoreCoupling::cell_forces() {
  grid_->compute_gradients();
  // Force on the grains per unit solid volume. The water has no inertia, so in each
  // cell its pressure gradient, its weight and the drag of the grains balance:
  //   n (grad p - rho_w g) = drag on the water = -(drag on the grains);
  // the grains also feel (1 - n) grad p, so per unit solid volume
  //   f = (-grad p + n rho_w g) / (1 - n),
  // the buoyancy -rho_w g in still water. The grains of a cell get f with the deposit's
  // kernel weights (its transpose), so together they take exactly the cell's
  // -grad p + n rho_w g and a bed takes the whole pressure drop across it.
  const CellWindow own = grid_->owned();
  auto at = [&](int i, int j, int k) { return own.index(i - own.lo[0], j - own.lo[1], k - own.lo[2]); };
  std::vector<double> n(own.size());
  grid_->visit(FluidField::Porosity, [&](int i, int j, int k, double v) { n[at(i, j, k)] = v; });
  const FluidField grads[3] = {FluidField::GradX, FluidField::GradY, FluidField::GradZ};
  const FluidField forces[3] = {FluidField::ForceX, FluidField::ForceY, FluidField::ForceZ};
  const double rho_w = spec_.grid.water_density;
  for (int d = 0; d < 3; ++d) {
    const double weight = rho_w * spec_.grid.gravity[d];
    std::vector<double> f(own.size());
    grid_->visit(grads[d], [&](int i, int j, int k, double grad) {
      const std::size_t a = at(i, j, k);
      // -rho_w g - (grad p - rho_w g) / (1 - n): the buoyancy exactly, and the flow's
      // drag bounded in nearly empty cells, whose grains then see at most 1000 times
      // the cell's Darcy gradient.
      f[a] = -weight - (grad - weight) / std::max(1.0 - n[a], 1.0e-3);
    });
    grid_->set(forces[d], [&](int i, int j, int k) { return f[at(i, j, k)]; });
  }
}

double PoreCoupling::grain_size_permeability(double porosity, double diameter) const {
  KozenyCarman own = spec_.permeability;
  own.diameter = diameter;
  own.fixed = 0.0;
  return own(porosity);
}

void PoreCoupling::interpolate(ParticleStore& p) {
  const auto t0 = Clock::now();
  cell_forces();
  // The grains have not moved since coarse_grain(): its window and spans still hold.
  const bool stored = spans_.count() == 3 * p.n_owned();
  const CellWindow w = stored ? window_ : particle_window(p);
  const std::span<const FluidField> fields(kInterpolated,
                                           spec_.closure == DragClosure::Darcy ? 7 : kNumInterpolated);
  grid_->gather(fields, w, window_values_);
  const std::size_t nw = w.size(), nf = fields.size();
  // Cell-major, so that a cell's fields share a cache line in the loop below.
  cell_major_.resize(window_values_.size());
  for (std::size_t f = 0; f < nf; ++f)
    for (std::size_t at = 0; at < nw; ++at) cell_major_[at * nf + f] = window_values_[f * nw + at];
  const FluidGridSpec& g = spec_.grid;
  double cell[kNumInterpolated] = {};
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    KernelSpan1D span[3];
    for (int d = 0; d < 3; ++d)
      if (stored)
        spans_.load(3 * i + static_cast<std::size_t>(d), span[d]);
      else
        kernel_span_1d((p.x[i][d] - g.lo[d]) / g.spacing[d], spec_.kernel_half_width / g.spacing[d],
                       g.cells[static_cast<std::size_t>(d)], g.periodic[static_cast<std::size_t>(d)],
                       span[d]);
    std::fill(std::begin(cell), std::end(cell), 0.0);
    for (int c = 0; c < span[2].count; ++c)
      for (int b = 0; b < span[1].count; ++b)
        for (int a = 0; a < span[0].count; ++a) {
          const double wt = span[2].w[c] * span[1].w[b] * span[0].w[a];
          const std::size_t at =
              w.index(span[0].first + a - w.lo[0], span[1].first + b - w.lo[1], span[2].first + c - w.lo[2]);
          const double* v = &cell_major_[at * nf];
          for (std::size_t f = 0; f < nf; ++f) cell[f] += wt * v[f];
        }
    const double n = std::clamp(cell[0], spec_.porosity_min, 1.0);
    const Vec3 force(cell[1], cell[2], cell[3]), wv(cell[4], cell[5], cell[6]), q(cell[7], cell[8], cell[9]);
    const double vp = sphere_volume(p.radius[i]);
    // The grain's own drag acts on its motion relative to the skeleton (held: c w; each
    // step: -c v); the water's flow through the skeleton is in the cell force.
    DragInput in;
    in.porosity = n;
    in.permeability =
        spec_.grain_size_drag ? grain_size_permeability(n, 2.0 * p.radius[i]) : spec_.permeability(n);
    in.diameter = 2.0 * p.radius[i];
    in.volume = vp;
    in.speed = (wv + q / n - p.v[i]).norm();
    in.viscosity = g.viscosity;
    in.density = g.water_density;
    const double c = drag_coefficient(spec_.closure, in);
    p.fluid_force[i] = vp * force + c * wv;
    p.fluid_drag[i] = c;
  }
  stats_.seconds_interpolate += seconds_since(t0);
}

void PoreCoupling::exchange(ParticleStore& p, std::span<const ToolShape> tools, double dt_couple) {
  coarse_grain(p, tools, dt_couple);
  const auto t0 = Clock::now();
  stats_.iterations = grid_->step(dt_couple);
  stats_.p_min = grid_->min(FluidField::Pressure);
  stats_.p_max = grid_->max(FluidField::Pressure);
  stats_.cavitated_volume = grid_->cavitated_volume();
  stats_.seconds_solve += seconds_since(t0);
  watch_oscillation(dt_couple);
  interpolate(p);
  ++stats_.exchanges;
}

void PoreCoupling::take_watched_cells() {
  if (!watched_cells_.empty()) return;  // the owned cells and their still water do not change
  const FluidGridSpec& g = spec_.grid;
  grid_->visit(FluidField::Pressure, [&](int i, int j, int k, double) {
    // The still water's pressure there, and not less than the vapour pressure: a cell's
    // scale for a swing no stable exchange makes.
    const double still = g.hydrostatic.pressure_at(grid_->centre(i, j, k), g.gravity, g.water_density);
    watched_ambient_.push_back(std::max(still, spec_.cavitation ? spec_.vapour_pressure : 0.0));
    watched_cells_.push_back({i, j, k});
  });
}

void PoreCoupling::visit_watch(const std::function<void(int, int, int, double, int, int)>& f) const {
  if (!watch_.started()) return;
  const auto change = watch_.last_change();
  const auto flips = watch_.flips();
  const auto longest = watch_.longest_by_cell();
  for (std::size_t c = 0; c < watched_cells_.size(); ++c)
    f(watched_cells_[c][0], watched_cells_[c][1], watched_cells_[c][2], change[c], flips[c], longest[c]);
}

void PoreCoupling::restore_watch(const std::function<std::array<double, 3>(int, int, int)>& state) {
  take_watched_cells();
  take_watched_pressures();
  std::vector<double> change;
  std::vector<int> flips, longest;
  for (const std::array<int, 3>& c : watched_cells_) {
    const std::array<double, 3> s = state(c[0], c[1], c[2]);
    change.push_back(s[0]);
    flips.push_back(static_cast<int>(s[1]));
    longest.push_back(static_cast<int>(s[2]));
  }
  watch_.restore(watched_pressure_, change, flips, longest);
  int mine = watch_.longest_run(), all = 0;
  MPI_Allreduce(&mine, &all, 1, MPI_INT, MPI_MAX, comm_);
  stats_.oscillation_flips = all;
}

void PoreCoupling::take_watched_pressures() {
  watched_pressure_.clear();
  grid_->visit(FluidField::Pressure, [&](int, int, int, double v) { watched_pressure_.push_back(v); });
}

void PoreCoupling::watch_oscillation(double dt_couple) {
  take_watched_cells();
  take_watched_pressures();
  const std::optional<OscillationAlarm> alarm = watch_.observe(watched_pressure_, watched_ambient_);
  // One reduction: the worst swing over its ambient (0 if none) and the longest run of flips.
  double local[2] = {alarm ? std::abs(alarm->change) / alarm->ambient : 0.0,
                     static_cast<double>(watch_.longest_run())};
  double global[2] = {0.0, 0.0};
  MPI_Allreduce(local, global, 2, MPI_DOUBLE, MPI_MAX, comm_);
  stats_.oscillation_flips = static_cast<int>(global[1]);
  if (global[0] <= 0.0) return;
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  struct {
    double swing;
    int rank;
  } mine{local[0], rank}, worst{};
  MPI_Allreduce(&mine, &worst, 1, MPI_DOUBLE_INT, MPI_MAXLOC, comm_);
  // The owner's cell, its change, ambient pressure and flips, to every rank.
  double cell[7] = {};
  if (rank == worst.rank) {
    const std::array<int, 3>& c = watched_cells_[alarm->cell];
    cell[0] = c[0];
    cell[1] = c[1];
    cell[2] = c[2];
    cell[3] = alarm->change;
    cell[4] = alarm->ambient;
    cell[5] = alarm->flips;
    cell[6] = watched_pressure_[alarm->cell];
  }
  MPI_Bcast(cell, 7, MPI_DOUBLE, worst.rank, comm_);
  const Vec3 x =
      grid_->centre(static_cast<int>(cell[0]), static_cast<int>(cell[1]), static_cast<int>(cell[2]));
  std::ostringstream msg;
  msg.precision(4);
  msg << "the pore pressure oscillates with growing amplitude in cell (" << cell[0] << ", " << cell[1] << ", "
      << cell[2] << ") at (" << x.transpose() << ") m: its change flipped sign at each of the last "
      << cell[5] << " exchanges, larger each time, and is now " << cell[3] << " Pa (pressure " << cell[6]
      << " Pa), more than " << OscillationWatch::kSwingShare << " of the still water's " << cell[4]
      << " Pa there. An exchange every " << dt_couple
      << " s is unstable for this bed (the start-up estimate can lie above the true limit, on bonded "
         "rock by 1.4-1.75 times: "
         "doc/pore_water.md); a smaller fluid.coupling_interval keeps it stable";
  throw GuardError(msg.str());
}

std::vector<Vec3> PoreCoupling::tool_forces(std::span<const ToolShape> tools) {
  const FluidGridSpec& g = spec_.grid;
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  const double h_max = g.spacing.maxCoeff(), h_min = g.spacing.minCoeff();
  const double offset = 1.5 * h_max;
  // Rank 0 samples every tool from one window around all of them.
  CellWindow w;
  if (rank == 0 && !tools.empty()) {
    std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (const ToolShape& t : tools)
      for (const Vec3& x : t.points)
        for (std::size_t d = 0; d < 3; ++d) {
          const int di = static_cast<int>(d);
          const double u = (x[di] - g.lo[di]) / g.spacing[di];
          const double reach = offset / g.spacing[di] + 1.0;
          lo[d] = std::min(lo[d], u - reach);
          hi[d] = std::max(hi[d], u + reach);
        }
    w = clamp_window(lo, hi);
  }
  std::vector<double> values;
  constexpr FluidField kPressure[] = {FluidField::Pressure};
  grid_->gather(kPressure, w, values, 1);
  std::vector<double> out(3 * tools.size(), 0.0);
  if (rank == 0) {
    const Vec3 hi = g.hi();
    for (std::size_t t = 0; t < tools.size(); ++t) {
      const ToolShape& tool = tools[t];
      Vec3 force = Vec3::Zero();
      for (const auto& tri : tool.triangles) {
        const Vec3 &a = tool.points[static_cast<std::size_t>(tri[0])],
                   &b = tool.points[static_cast<std::size_t>(tri[1])],
                   &c = tool.points[static_cast<std::size_t>(tri[2])];
        Vec3 normal = (b - a).cross(c - a);
        const double area = 0.5 * normal.norm();
        if (!(area > 0.0)) continue;
        normal.normalize();
        const Vec3 centroid = (a + b + c) / 3.0;
        if (tool.signed_distance(centroid + 1e-3 * h_min * normal) < 0.0) normal = -normal;
        const double edge = std::max({(b - a).norm(), (c - b).norm(), (a - c).norm()});
        const int m = std::max(1, static_cast<int>(std::ceil(edge / (0.5 * h_min))));
        const double sub_area = area / (m * m);
        auto sample = [&](double s1, double s2) {
          const Vec3 x = a + s1 / m * (b - a) + s2 / m * (c - a);
          // One period of a tool that reaches across a periodic axis; faces lying on the
          // period's bounds (to a thousandth of a cell) are inside a tool that spans it.
          for (int d = 0; d < 3; ++d) {
            const double tol = 1e-3 * g.spacing[d];
            if (g.periodic[static_cast<std::size_t>(d)] && (x[d] <= g.lo[d] + tol || x[d] >= hi[d] - tol))
              return;
          }
          const Vec3 probe = x + offset * normal;
          const Stencil st = stencil_at(g, w, probe);
          const double excess =
              apply(st, values, 0, w.size()) - g.hydrostatic.pressure_at(probe, g.gravity, g.water_density);
          const double p_surface = g.hydrostatic.pressure_at(x, g.gravity, g.water_density) + excess;
          force -= p_surface * sub_area * normal;
        };
        for (int i = 0; i < m; ++i)
          for (int j = 0; i + j < m; ++j) {
            sample(i + 1.0 / 3.0, j + 1.0 / 3.0);
            if (i + j + 1 < m) sample(i + 2.0 / 3.0, j + 2.0 / 3.0);
          }
      }
      for (int d = 0; d < 3; ++d) out[3 * t + static_cast<std::size_t>(d)] = force[d];
    }
  }
  MPI_Bcast(out.data(), static_cast<int>(out.size()), MPI_DOUBLE, 0, comm_);
  std::vector<Vec3> forces(tools.size());
  for (std::size_t t = 0; t < tools.size(); ++t) forces[t] = Vec3(out[3 * t], out[3 * t + 1], out[3 * t + 2]);
  return forces;
}

void add_held_fluid_forces(ParticleStore& p) {
  for (std::size_t i = 0; i < p.n_owned(); ++i) p.f[i] += p.fluid_force[i] - p.fluid_drag[i] * p.v[i];
}

}  // namespace kerf
