#include "kerf/setup/build_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include "kerf/core/error.hpp"
#include "kerf/core/log.hpp"
#include "kerf/core/number_text.hpp"
#include "kerf/geometry/mesh_wear.hpp"
#include "kerf/geometry/stl_io.hpp"
#include "kerf/geometry/surface.hpp"
#include "kerf/geometry/tool_generators.hpp"
#include "kerf/geometry/triangle_mesh.hpp"
#include "kerf/io/checkpoint.hpp"
#include "kerf/setup/bond_setup.hpp"
#include "kerf/setup/particle_input.hpp"
#include "servo_setup.hpp"

namespace kerf {

namespace {

std::string fmt(double v) { return number_text(v, 6); }

int material_id(const Simulation& sim, const DeckView& view, const std::string& key) {
  const std::string name = view.str(key);
  const int id = sim.materials.id(name);
  if (id >= 0) return id;
  std::string msg = "unknown material '" + name + "'";
  if (auto hint = schema::closest(name, sim.materials.names()))
    msg += "; did you mean '" + *hint + "'?";
  else {
    msg += "; defined materials:";
    for (const auto& n : sim.materials.names()) msg += " " + n;
  }
  throw InputError(view.key_path(key), msg);
}

void configure_materials(const DeckView& root, Simulation& sim) {
  for (const auto& [name, m] : root.entries("materials")) {
    Material mat;
    mat.name = name;
    mat.density = m.real("density");
    mat.youngs_modulus = m.real("youngs_modulus");
    mat.poisson_ratio = m.real("poisson_ratio");
    mat.restitution = m.real("restitution");
    mat.friction = m.real("friction");
    mat.normal_stiffness = m.real("normal_stiffness");
    mat.tangential_stiffness = m.real("tangential_stiffness");
    mat.cohesion = m.real("cohesion");
    mat.adhesion = m.real("adhesion");
    mat.surface_energy = m.real("surface_energy");
    mat.wall_surface_energy = m.real("wall_surface_energy");
    mat.rolling_friction = m.real("rolling_friction");
    mat.crushing = {m.real("crushing_strength"), m.real("crushing_weibull_modulus"),
                    m.real("crushing_reference_diameter"),
                    static_cast<std::uint64_t>(m.integer("crushing_seed"))};
    if (mat.crushing.weibull_modulus > 0.0 && !(mat.crushing.reference_diameter > 0.0))
      throw InputError(m.key_path("crushing_reference_diameter"),
                       "crushing_weibull_modulus " + number_text(mat.crushing.weibull_modulus, 6) +
                           " needs the diameter d0 at which crushing_strength is the characteristic "
                           "strength, > 0 [m]");
    if (sim.model == ContactModel::HertzMindlin && !(mat.youngs_modulus > 0.0))
      throw InputError(m.key_path("youngs_modulus"),
                       "contact.model hertz_mindlin needs youngs_modulus > 0 [Pa]");
    if (sim.model == ContactModel::Linear && !(mat.normal_stiffness > 0.0))
      throw InputError(m.key_path("normal_stiffness"),
                       "contact.model linear needs normal_stiffness > 0 [N/m]");
    sim.materials.add(mat);
  }
  if (sim.materials.size() == 0) throw InputError("materials", "at least one material is required");
  // The laws in force: one per material, or none at all where no material crushes.
  sim.crushing.clear();
  for (int id = 0; id < sim.materials.size(); ++id)
    if (sim.materials[id].crushing.crushes()) {
      for (int k = 0; k < sim.materials.size(); ++k) sim.crushing.push_back(sim.materials[k].crushing);
      break;
    }
  std::vector<PairOverride> overrides;
  for (const DeckView& pair : root.sub("contact").items("pairs")) {
    PairOverride o;
    const auto names = pair.strings("materials");
    for (int k = 0; k < 2; ++k) {
      const int id = sim.materials.id(names[static_cast<std::size_t>(k)]);
      if (id < 0)
        throw InputError(pair.key_path("materials"),
                         "unknown material '" + names[static_cast<std::size_t>(k)] + "'");
      (k == 0 ? o.material_a : o.material_b) = id;
    }
    if (pair.has("restitution")) o.restitution = pair.real("restitution");
    if (pair.has("friction")) o.friction = pair.real("friction");
    if (pair.has("normal_stiffness")) o.normal_stiffness = pair.real("normal_stiffness");
    if (pair.has("tangential_stiffness")) o.tangential_stiffness = pair.real("tangential_stiffness");
    if (pair.has("cohesion")) o.cohesion = pair.real("cohesion");
    if (pair.has("surface_energy")) o.surface_energy = pair.real("surface_energy");
    if (pair.has("rolling_friction")) o.rolling_friction = pair.real("rolling_friction");
    overrides.push_back(o);
  }
  sim.pairs = PairTable(sim.materials, overrides);
  sim.pair_overrides = std::move(overrides);
}

void add_plane(Simulation& sim, std::string name, std::string path, int material, const Vec3& point,
               const Vec3& normal, const Vec3& velocity) {
  auto wall = std::make_unique<PlaneWall>(std::move(name), std::move(path), material, point, normal);
  wall->set_draw_extent(sim.box.lo, sim.box.hi);
  Kinematics k;
  k.velocity = velocity;
  wall->set_kinematics(k);
  sim.surfaces.push_back(std::move(wall));
}

std::vector<PlaneWallItem> configure_walls(const DeckView& root, Simulation& sim) {
  std::vector<PlaneWallItem> planes;
  int index = 0;
  for (const DeckView& w : root.items("walls")) {
    const std::string type = w.str("type");
    const int mat = material_id(sim, w, "material");
    if (type == "plane") {
      const Vec3 n = w.vec3("normal");
      if (!(n.norm() > 0.0)) throw InputError(w.key_path("normal"), "the normal must not be zero");
      std::string name = w.str_or("name", "");
      if (name.empty()) name = "wall" + std::to_string(index);
      planes.push_back({w, sim.surfaces.size()});
      add_plane(sim, name, w.key_path(), mat, w.vec3("point"), n, w.vec3("velocity"));
    } else if (type == "box") {
      const Vec3 lo = w.vec3("lo"), hi = w.vec3("hi");
      for (int d = 0; d < 3; ++d)
        if (!(hi[d] > lo[d])) throw InputError(w.key_path("hi"), "must exceed lo in every component");
      const auto open = w.strings("open");
      static const std::vector<std::string> faces = {"x0", "x1", "y0", "y1", "z0", "z1"};
      for (const auto& f : open)
        if (std::find(faces.begin(), faces.end(), f) == faces.end()) {
          std::string msg = "unknown face '" + f + "'; faces are x0 x1 y0 y1 z0 z1";
          if (auto hint = schema::closest(f, faces)) msg += " (did you mean '" + *hint + "'?)";
          throw InputError(w.key_path("open"), msg);
        }
      for (int d = 0; d < 3; ++d)
        for (int side = 0; side < 2; ++side) {
          const std::string face = faces[static_cast<std::size_t>(2 * d + side)];
          if (std::find(open.begin(), open.end(), face) != open.end()) continue;
          Vec3 point = side == 0 ? lo : hi;
          Vec3 normal = Vec3::Zero();
          normal[d] = side == 0 ? 1.0 : -1.0;
          add_plane(sim, w.str("name") + "_" + face, w.key_path(), mat, point, normal, Vec3::Zero());
        }
    }
    ++index;
  }
  return planes;
}

/// Degrees to radians, in the order the blade always used (bit-identical angles).
double radians(double degrees) { return degrees * std::numbers::pi / 180.0; }

/// The tool's motion: its velocity and the optional rotation (about `reference` unless
/// rotation.center is given).
Kinematics tool_kinematics(const DeckView& t, const Vec3& reference) {
  Kinematics k;
  k.velocity = t.vec3("velocity");
  const DeckView rot = t.sub("rotation");
  if (rot.has("axis")) {
    const Vec3 axis = rot.vec3("axis");
    if (!(axis.norm() > 0.0)) throw InputError(rot.key_path("axis"), "the rotation axis must not be zero");
    k.axis = axis.normalized();
  }
  k.rate = rot.real("rate");
  if (k.rate != 0.0 && !rot.has("axis"))
    throw InputError(rot.key_path("rate"), "a rotation rate needs rotation.axis (the axis to turn about)");
  k.centre = rot.has("center") ? rot.vec3("center") : reference;
  return k;
}

/// An STL file read on rank 0 and sent to every rank (a bad file stops all of them).
MeshData read_tool_stl(const Simulation& sim, const DeckView& t) {
  MeshData m;
  std::vector<Vec3> vertices;
  std::vector<std::array<int, 3>> triangles;
  sim.comm.on_root([&] {
    try {
      StlData stl = read_stl(t.path("file"));
      vertices = std::move(stl.vertices);
      triangles = std::move(stl.triangles);
    } catch (const InputError&) {
      throw;
    } catch (const Error& e) {
      throw InputError(t.key_path("file"), e.what());
    }
  });
  sim.comm.broadcast(vertices);
  sim.comm.broadcast(triangles);
  m.vertices = std::move(vertices);
  m.triangles = std::move(triangles);
  return m;
}

/// The mesh of a mesh tool in its own frame (before position and orientation).
MeshData tool_mesh(const Simulation& sim, const DeckView& t, const std::string& type) {
  if (type == "mesh") {
    MeshData m = read_tool_stl(sim, t);
    for (Vec3& v : m.vertices) v *= t.real("scale");
    return m;
  }
  auto count = [&](const char* key) { return static_cast<int>(t.integer(key)); };
  if (type == "pick")
    return pick_mesh(t.str("tip") == "wedge" ? PickTip::Wedge : PickTip::Cone, t.real("diameter"),
                     radians(t.real("tip_angle")), t.real("length"), count("segments"));
  if (type == "pdc_cutter")
    return pdc_mesh(t.real("diameter"), t.real("thickness"), radians(t.real("back_rake")),
                    t.real("chamfer_width"), radians(t.real("chamfer_angle")), count("segments"));
  if (type == "cutter_head")
    return cutter_head_mesh(count("blades"), t.real("radius"), t.real("blade_length"), t.real("blade_height"),
                            t.real("blade_thickness"), radians(t.real("cutting_angle")), t.real("ring_width"),
                            t.real("ring_thickness"), count("segments"));
  const double seg_t = t.real("segment_thickness") > 0.0 ? t.real("segment_thickness") : t.real("thickness");
  return saw_disc_mesh(t.real("diameter"), t.real("thickness"), count("segments"), t.real("segment_width"),
                       t.real("segment_height"), seg_t, count("sides"));
}

std::unique_ptr<Surface> make_tool(const Simulation& sim, const DeckView& t, int mat) {
  const std::string type = t.str("type");
  if (type == "blade")
    return std::make_unique<BladeTool>(t.str("name"), t.key_path(), mat, t.vec3("edge"), t.real("width"),
                                       t.real("height"), t.real("thickness"), radians(t.real("angle")));
  MeshData m;
  Vec3 reference;
  std::string what;
  try {
    if (type == "mesh_blade") {
      m = blade_mesh(t.vec3("edge"), t.real("width"), t.real("height"), t.real("thickness"),
                     radians(t.real("angle")));
      reference = t.vec3("edge");
      what = "mesh blade";
    } else {
      m = tool_mesh(sim, t, type);
      reference = t.vec3("position");
      place(m, reference, orientation_matrix(t.vec3("orientation")));
      what = type == "mesh" ? "mesh from " + t.path("file").string() : type;
    }
  } catch (const InputError&) {
    throw;
  } catch (const Error& e) {
    throw InputError(t.key_path(), e.what());
  }
  std::shared_ptr<const TriangleMesh> mesh;
  try {
    mesh = std::make_shared<const TriangleMesh>(std::move(m.vertices), std::move(m.triangles));
  } catch (const Error& e) {
    if (type == "mesh") throw InputError(t.key_path("file"), t.path("file").string() + ": " + e.what());
    throw InputError(t.key_path(), e.what());
  }
  return std::make_unique<MeshTool>(t.str("name"), t.key_path(), mat, std::move(mesh), reference, what);
}

void configure_tools(const DeckView& root, Simulation& sim) {
  for (const DeckView& t : root.items("tools")) {
    const int mat = material_id(sim, t, "material");
    std::unique_ptr<Surface> tool = make_tool(sim, t, mat);
    tool->set_kinematics(tool_kinematics(t, tool->rest_reference_point()));
    const DeckView wear = t.sub("wear");
    if (wear.has("coefficient")) {
      auto* mesh_tool = dynamic_cast<MeshTool*>(tool.get());
      if (mesh_tool == nullptr)
        throw InputError(wear.key_path("coefficient"),
                         "wear is counted per triangle: type blade has none; use type mesh_blade (the same "
                         "blade as a mesh)");
      mesh_tool->enable_wear({wear.real("coefficient"), wear.real("flat_depth")});
    }
    sim.surfaces.push_back(std::move(tool));
  }
  // Surface names are series.csv column prefixes: they must be unique.
  for (std::size_t a = 0; a < sim.surfaces.size(); ++a)
    for (std::size_t b = a + 1; b < sim.surfaces.size(); ++b)
      if (sim.surfaces[a]->name() == sim.surfaces[b]->name())
        throw InputError(
            sim.surfaces[b]->key_path(),
            "name '" + sim.surfaces[b]->name() + "' is already used by " + sim.surfaces[a]->key_path());
}

}  // namespace

void configure_simulation(const Deck& deck, const Comm& comm, Simulation& sim) {
  const DeckView root = deck.root();
  sim.comm = comm;
  sim.name = root.str_or("name", "");
  sim.gravity = root.vec3("gravity");

  const DeckView dom = root.sub("domain");
  sim.box.lo = dom.vec3("lo");
  sim.box.hi = dom.vec3("hi");
  const auto per = dom.bool3("periodic");
  sim.box.periodic = {per[0], per[1], per[2]};
  for (int d = 0; d < 3; ++d)
    if (!(sim.box.hi[d] > sim.box.lo[d]))
      throw InputError(dom.key_path("hi"), "must exceed domain.lo in every component (axis " +
                                               std::to_string(d) + ": " + fmt(sim.box.hi[d]) +
                                               " <= " + fmt(sim.box.lo[d]) + ")");

  const DeckView contact = root.sub("contact");
  sim.model = contact_model_from_name(contact.str("model"));
  sim.skin = contact.real("skin");

  configure_materials(root, sim);
  // The rolling torque is history only where some contact resists rolling, so that runs
  // without it keep the plain law's history and speed.
  sim.contact_history =
      dispatch_contact_model(sim.model, [](auto law) { return decltype(law)::kHistorySize; }) +
      (sim.pairs.rolling() ? kRollingHistory : 0);
  sim.pair_history_stride = sim.contact_history;
  const std::vector<PlaneWallItem> planes = configure_walls(root, sim);
  configure_tools(root, sim);
  configure_servo_walls(planes, sim);
  (void)material_id(sim, root.sub("particles"), "material");

  const DeckView out = root.sub("output");
  sim.output.series_interval = out.integer("series_interval");
  sim.output.vtk_interval = out.integer("vtk_interval");
  sim.output.checkpoint_interval = out.integer("checkpoint_interval");
  sim.output.checkpoint_keep = static_cast<int>(out.integer("checkpoint_keep"));
  sim.output.progress_seconds = out.real("progress_seconds");

  const DeckView guards = root.sub("guards");
  sim.guards.warn_overlap = guards.real("warn_overlap");
  sim.guards.max_overlap = guards.real("max_overlap");
  if (sim.guards.warn_overlap > sim.guards.max_overlap)
    throw InputError(
        guards.key_path("warn_overlap"),
        fmt(sim.guards.warn_overlap) + " is above guards.max_overlap = " + fmt(sim.guards.max_overlap) +
            ": the warning comes at or before the stop (allowed: 0 < warn_overlap <= max_overlap)");
  sim.guards.initial_overlap = guards.real("initial_overlap");
  sim.guards.max_speed = guards.real("max_speed");
  sim.guards.max_contact_step = guards.real("max_contact_step");

  const DeckView par = root.sub("parallel");
  sim.balance.block_bins = static_cast<int>(par.integer("block_bins"));
  sim.balance.threshold = par.real("rebalance_threshold");
  sim.balance.interval = par.integer("rebalance_interval");

  const DeckView time = root.sub("time");
  sim.local_damping = time.real("local_damping");
  if (time.integer("steps") > 0 && time.real("duration") > 0.0)
    throw InputError(time.key_path("steps"), "set time.steps or time.duration, not both");
}

void load_particles_from_file(const Deck& deck, Simulation& sim) {
  const DeckView part = deck.root().sub("particles");
  const std::string key = part.key_path("file");
  if (!part.has("file")) throw InputError(key, "particles.source is 'file' but no file is given");
  const std::filesystem::path file = part.path("file");
  const int mat = sim.materials.id(part.str("material"));
  const Vec3 v0 = part.vec3("velocity");
  const auto ext = file.extension().string();
  if (ext == ".h5" || ext == ".hdf5") {
    if (!std::filesystem::exists(file)) throw InputError(key, "file not found: " + file.string());
    HistoryRecords pairs, surfs;
    pairs.stride = sim.pair_history_stride;
    surfs.stride = sim.surface_history_stride();
    const CheckpointMeta meta = read_checkpoint(sim.comm, file, sim.particles, pairs, surfs);
    auto& p = sim.particles;
    for (std::size_t i = 0; i < p.n_owned(); ++i) {
      p.material[i] = mat;
      p.v[i] = v0;
      p.omega[i].setZero();
      p.f[i].setZero();
      p.torque[i].setZero();
      p.x_list_ref[i] = p.x[i];
      p.flags[i] = kFlagNone;
    }
    sim.next_gid = meta.next_gid;
    sim.n_global = meta.n_particles;
  } else {
    std::vector<SphereRecord> spheres;
    std::string error;
    sim.comm.on_root([&] { spheres = read_sphere_csv(file, key); });
    // Rank 0 validated the file; the others learn the count.
    std::int64_t n = static_cast<std::int64_t>(spheres.size());
    n = sim.comm.sum(n);
    sim.n_global = n;
    sim.next_gid = n;
    if (sim.comm.root()) assign_spatial_ids(spheres, sim.box);
    for (const auto& s : spheres)
      sim.particles.add_owned(s.gid, mat, s.radius, 1.0, s.x, s.has_velocity ? s.v : v0);
  }
  derive_particle_masses(sim);
  // Every particle must start inside the box (a periodic axis wraps it in).
  std::int64_t outside = -1;
  Vec3 where = Vec3::Zero();
  for (std::size_t i = 0; i < sim.particles.n_owned(); ++i)
    if (!sim.box.inside(sim.particles.x[i])) {
      outside = sim.particles.gid[i];
      where = sim.particles.x[i];
      break;
    }
  const std::int64_t any = sim.comm.max(outside);
  if (any >= 0) {
    std::ostringstream msg;
    msg << "particle " << any << " lies outside domain [" << sim.box.lo.transpose() << "] - ["
        << sim.box.hi.transpose() << "]";
    if (outside == any) msg << " at (" << where.transpose() << ")";
    throw InputError(key, msg.str());
  }
  if (sim.n_global == 0) throw InputError(key, "no particles in " + file.string());
}

void derive_particle_masses(Simulation& sim) {
  // A clump member's own sphere mass stands for the body at its contacts (damping, time
  // step); the body's mass and inertia live in body_mass and body_inertia.
  auto& p = sim.particles;
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    const double m = sphere_mass(sim.materials[p.material[i]].density, p.radius[i]);
    p.mass[i] = m;
    p.inv_mass[i] = 1.0 / m;
    p.inv_inertia[i] = 1.0 / sphere_inertia(m, p.radius[i]);
  }
}

// Bonded packings: several bonds per grain and the rotational modes (bending, and the
// shear force's lever arm on 2/5 m r^2) make the stable step a fraction of the one-bond
// time. Measured (doc/physics.md "Bonds"): a simple cubic lattice (6 bonds per grain,
// undamped) is stable at 0.6 and blows up at 0.65; a random packing with up to 12 bonds
// per grain scales that by sqrt(6/12), to about 0.43.
constexpr double kBondDefaultDtFraction = 0.15;
constexpr double kBondMaxDtFraction = 0.4;

// Smallest cohesive contact time of any particle with any partner it can touch: the other
// particles' materials (with the largest radius, whose R* is stiffest) and the surfaces'.
template <class Law>
double cohesive_reference_time(const Simulation& sim, double& r_crit) {
  const auto& p = sim.particles;
  const int n = sim.pairs.size();
  std::vector<char> partner(static_cast<std::size_t>(n), 0), surface(static_cast<std::size_t>(n), 0);
  for (std::size_t i = 0; i < p.n_owned(); ++i) partner[static_cast<std::size_t>(p.material[i])] = 1;
  for (int b = 0; b < n; ++b)
    partner[static_cast<std::size_t>(b)] =
        sim.comm.max(partner[static_cast<std::size_t>(b)] ? 1.0 : 0.0) > 0.0;
  for (const auto& s : sim.surfaces) surface[static_cast<std::size_t>(s->material())] = 1;
  double t_min = INFINITY, r_min = 0.0;
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    const int a = p.material[i];
    const double r = p.radius[i];
    for (int b = 0; b < n; ++b) {
      double t = INFINITY;
      if (partner[static_cast<std::size_t>(b)])
        t = Law::cohesive_reference_time(sim.pairs(a, b), r * sim.max_radius / (r + sim.max_radius),
                                         p.mass[i]);
      if (surface[static_cast<std::size_t>(b)])
        t = std::min(t, Law::cohesive_reference_time(sim.pairs.surface(a, b), r, p.mass[i]));
      if (t < t_min) {
        t_min = t;
        r_min = r;
      }
    }
  }
  const double t = sim.comm.min(t_min);
  r_crit = sim.comm.max(t_min == t ? r_min : 0.0);
  return t;
}

void finalize_particle_dependent(const Deck& deck, Simulation& sim) {
  const auto& p = sim.particles;
  double r_max = 0.0, r_sum = 0.0;
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    r_max = std::max(r_max, p.radius[i]);
    r_sum += p.radius[i];
  }
  sim.max_radius = sim.comm.max(r_max);
  r_sum = sim.comm.sum(r_sum);
  double reach = 0.0;
  if (p.has_clumps())
    for (std::size_t i = 0; i < p.n_owned(); ++i)
      if (p.is_member(i)) reach = std::max(reach, p.body_offset[i].norm());
  sim.clump_reach = sim.comm.max(reach);
  if (!(sim.skin > 0.0)) sim.skin = 0.1 * 2.0 * r_sum / static_cast<double>(sim.n_global);

  // The critical time is the smallest over particles: each with its material, size and
  // its stiffest partner (another particle or a surface).
  std::vector<double> max_kn(static_cast<std::size_t>(sim.materials.size()), 0.0);
  for (int a = 0; a < sim.materials.size(); ++a)
    for (int b = 0; b < sim.materials.size(); ++b)
      max_kn[static_cast<std::size_t>(a)] = std::max(max_kn[static_cast<std::size_t>(a)], sim.pairs(a, b).kn);
  TimeStepChoice& ts = sim.time_step;
  double default_fraction = 0.0, r_crit = 0.0;
  dispatch_contact_model(sim.model, [&](auto law) {
    using Law = decltype(law);
    double t_min = INFINITY;
    for (std::size_t i = 0; i < p.n_owned(); ++i) {
      const int m = p.material[i];
      const double t =
          Law::reference_time(sim.materials[m], p.radius[i], p.mass[i], max_kn[static_cast<std::size_t>(m)]);
      if (t < t_min) {
        t_min = t;
        r_crit = p.radius[i];
      }
    }
    ts.reference_time = sim.comm.min(t_min);
    r_crit = sim.comm.max(t_min == ts.reference_time ? r_crit : 0.0);
    ts.reference_name = Law::kReferenceTimeName;
    ts.max_fraction = Law::kMaxDtFraction;
    default_fraction = Law::kDefaultDtFraction;
    if constexpr (requires { Law::cohesive_reference_time(PairCoeffs{}, 1.0, 1.0); }) {
      if (!sim.pairs.cohesive()) return;
      double r_coh = 0.0;
      const double t_coh = cohesive_reference_time<Law>(sim, r_coh);
      if (Law::kCohesiveMaxDtFraction * t_coh < ts.max_fraction * ts.reference_time) {
        ts.reference_time = t_coh;
        ts.reference_name = "cohesive contact time sqrt(m / k_n) at the pull-off overlap";
        ts.max_fraction = Law::kCohesiveMaxDtFraction;
        default_fraction = Law::kCohesiveDefaultDtFraction;
        r_crit = r_coh;
      }
    }
  });
  // Bonds add their axial stiffness kn Abar: where that limits the step more than the
  // contact law does, the bond time is the reference (doc/physics.md "Bonds").
  const double t_bond = bond_reference_time(sim);
  if (kBondMaxDtFraction * t_bond < ts.max_fraction * ts.reference_time) {
    ts.reference_time = t_bond;
    ts.reference_name = "bond time sqrt(m / (kn Abar))";
    // A dashpot of zeta shortens the stable step of an oscillator by sqrt(1 + zeta^2) - zeta.
    const double zeta = sim.bonds.model.damping;
    ts.max_fraction = kBondMaxDtFraction * (std::sqrt(1.0 + zeta * zeta) - zeta);
    default_fraction = kBondDefaultDtFraction;
    double r_min = INFINITY;
    for (std::size_t i = 0; i < p.n_owned(); ++i)
      if (sim.bonds.model.bondable[static_cast<std::size_t>(p.material[i])])
        r_min = std::min(r_min, p.radius[i]);
    r_crit = sim.comm.min(r_min);
  }
  const DeckView time = deck.root().sub("time");
  const double dt = time.real("dt");
  const double fraction = time.real("dt_fraction");
  if (dt > 0.0) {
    ts.dt = dt;
  } else {
    ts.dt = (fraction > 0.0 ? fraction : default_fraction) * ts.reference_time;
  }
  ts.fraction = ts.dt / ts.reference_time;
  if (ts.fraction > ts.max_fraction) {
    const std::string what = "dt = " + fmt(ts.dt) + " s is " + fmt(ts.fraction) + " of the " +
                             ts.reference_name + " (" + fmt(ts.reference_time) + " s, particle radius " +
                             fmt(r_crit) + " m); the stable limit is " + fmt(ts.max_fraction);
    if (!time.flag("allow_unstable_dt"))
      throw InputError(time.key_path(dt > 0.0 ? "dt" : "dt_fraction"),
                       what + " (set time.allow_unstable_dt: true to run anyway)");
    ts.forced_unstable = true;
    log::warn(what + ": running anyway because time.allow_unstable_dt is set");
  }

  if (!(sim.guards.max_speed > 0.0)) {
    double v = 1.0;
    for (const auto& s : sim.surfaces) v = std::max(v, s->max_speed());
    for (const ServoWall& w : sim.servos) v = std::max({v, w.spec.max_speed, w.spec.velocity.norm()});
    v = std::max(v, std::sqrt(2.0 * sim.gravity.norm() * sim.box.length().maxCoeff()));
    sim.guards.max_speed = 20.0 * v;
  }
}

void check_initial_overlaps(Simulation& sim) {
  const auto& p = sim.particles;
  struct Worst {
    double ratio = 0.0;
    std::int64_t gid = -1;
    int surface = -1;
  } worst;
  for (std::size_t s = 0; s < sim.surfaces.size(); ++s) {
    Vec3 n, pt;
    for (std::size_t i = 0; i < p.n_owned(); ++i) {
      const double d = sim.surfaces[s]->signed_distance(p.x[i], n, pt);
      const double ratio = (p.radius[i] - d) / p.radius[i];
      if (ratio > worst.ratio) worst = {ratio, p.gid[i], static_cast<int>(s)};
    }
  }
  const double global = sim.comm.max(worst.ratio);
  if (global <= sim.guards.initial_overlap) return;
  // The rank holding the worst case names it; everyone throws the same error.
  std::int64_t gid = worst.ratio == global ? worst.gid : -1;
  std::int64_t surf = worst.ratio == global ? worst.surface : -1;
  gid = sim.comm.max(gid);
  surf = sim.comm.max(surf);
  const Surface& s = *sim.surfaces[static_cast<std::size_t>(surf)];
  throw InputError(s.key_path(), "'" + s.name() + "' overlaps particle " + std::to_string(gid) + " by " +
                                     fmt(global) +
                                     " of its radius at the start; the limit is "
                                     "guards.initial_overlap = " +
                                     fmt(sim.guards.initial_overlap));
}

std::int64_t requested_steps(const Deck& deck, double dt) {
  const DeckView time = deck.root().sub("time");
  if (time.integer("steps") > 0) return time.integer("steps");
  const double duration = time.real("duration");
  if (duration > 0.0) return static_cast<std::int64_t>(std::ceil(duration / dt - 1e-9));
  return 0;
}

}  // namespace kerf
