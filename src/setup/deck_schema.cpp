#include "kerf/setup/deck_schema.hpp"

#include <string>
#include <utility>
#include <vector>

#include "kerf/contact/contact_models.hpp"

namespace kerf {

namespace {

using schema::Section;
using schema::Type;

std::vector<std::string> contact_model_names() {
  std::vector<std::string> out;
  for (const auto& m : kContactModels) out.emplace_back(m.name);
  return out;
}

void declare_domain(Section& root) {
  Section& d = root.record("domain",
                           "The simulation box. Particles that leave it across a "
                           "non-periodic face are removed (and counted).");
  d.required = true;
  d.param("lo", Type::Vec3).unit_("m").required_().doc_("lower corner");
  d.param("hi", Type::Vec3).unit_("m").required_().doc_("upper corner (each component > lo)");
  d.param("periodic", Type::Bool3)
      .default_("[false, false, false]")
      .doc_("periodic axes x, y, z (a periodic axis needs at least 3 interaction ranges)");
}

void declare_time(Section& root) {
  Section& t = root.record("time", "Time stepping (velocity Verlet).");
  t.param("local_damping", Type::Real)
      .unit_("-")
      .default_("0")
      .non_negative()
      .max_(1.0, true)
      .doc_(
          "Cundall local damping alpha: each force and torque component loses alpha |F| against its "
          "velocity (quasi-static tests; 0 in dynamic runs)");
  t.param("dt", Type::Real)
      .unit_("s")
      .default_("0")
      .non_negative()
      .doc_("time step; 0 = dt_fraction times the critical time of the contact law");
  t.param("dt_fraction", Type::Real)
      .unit_("-")
      .default_("0")
      .min_(0.0)
      .max_(1.0)
      .doc_(
          "time step as a fraction of the law's critical time when dt = 0; 0 = the law's "
          "default (hertz_mindlin 0.2 of the Rayleigh time, linear 0.1 of sqrt(m/k))");
  t.param("allow_unstable_dt", Type::Bool)
      .default_("false")
      .doc_(
          "run even if dt exceeds the law's stable fraction (hertz_mindlin 0.3, linear 0.2); "
          "a warning is printed");
  t.param("steps", Type::Int)
      .unit_("-")
      .default_("0")
      .non_negative()
      .doc_("number of steps to run (set steps or duration)");
  t.param("duration", Type::Real)
      .unit_("s")
      .default_("0")
      .non_negative()
      .doc_("simulated time to run; steps = ceil(duration / dt)");
}

void declare_materials(Section& root) {
  Section& m = root.named_map("materials", "Named materials of particles, walls and tools.");
  m.param("density", Type::Real).unit_("kg/m^3").required_().positive().doc_("solid density");
  m.param("youngs_modulus", Type::Real)
      .unit_("Pa")
      .default_("0")
      .non_negative()
      .doc_("Young's modulus (hertz_mindlin needs it > 0)");
  m.param("poisson_ratio", Type::Real)
      .unit_("-")
      .default_("0.3")
      .min_(-1.0, true)
      .max_(0.5, true)
      .doc_("Poisson's ratio");
  m.param("restitution", Type::Real)
      .unit_("-")
      .default_("0.5")
      .min_(0.0, true)
      .max_(1.0)
      .doc_("normal coefficient of restitution");
  m.param("friction", Type::Real)
      .unit_("-")
      .default_("0.5")
      .non_negative()
      .doc_("Coulomb friction coefficient");
  m.param("normal_stiffness", Type::Real)
      .unit_("N/m")
      .default_("0")
      .non_negative()
      .doc_("linear law: normal spring stiffness (the linear law needs it > 0)");
  m.param("tangential_stiffness", Type::Real)
      .unit_("N/m")
      .default_("0")
      .non_negative()
      .doc_("linear law: tangential spring stiffness; 0 = 2/7 of normal_stiffness");
  m.param("cohesion", Type::Real)
      .unit_("Pa")
      .default_("0")
      .non_negative()
      .doc_(
          "cohesion energy density k_c with other particles: attractive normal force k_c pi R* delta "
          "while touching, recoverable (clay); pairs mix as sqrt(k_c,i k_c,j)");
  m.param("adhesion", Type::Real)
      .unit_("Pa")
      .default_("0")
      .non_negative()
      .doc_("k_c of a particle of this material on a wall or tool (the surface's value is not used)");
  m.param("surface_energy", Type::Real)
      .unit_("J/m^2")
      .default_("0")
      .non_negative()
      .doc_(
          "DMT surface energy Gamma with other particles: attractive normal force 2 pi Gamma R* while "
          "touching, whatever the overlap, recoverable (clay; the cohesion a bed's triaxial measures); "
          "pairs mix as sqrt(Gamma_i Gamma_j)");
  m.param("wall_surface_energy", Type::Real)
      .unit_("J/m^2")
      .default_("0")
      .non_negative()
      .doc_("Gamma of a particle of this material on a wall or tool (the surface's value is not used)");
  m.param("rolling_friction", Type::Real)
      .unit_("-")
      .default_("0")
      .non_negative()
      .doc_(
          "rolling resistance mu_r (Ai et al. elastic-plastic spring, torque cap mu_r R* |F_n|); pairs "
          "use the mean, a particle on a wall or tool its own value");
  m.param("crushing_strength", Type::Real)
      .unit_("Pa")
      .default_("0")
      .non_negative()
      .doc_(
          "grain crushing strength sigma_c of the single-grain crushing test: a grain of diameter d "
          "crushes into unresolved fines and leaves the run when one contact's elastic normal force "
          "reaches sigma_c d^2 (series.csv 'crushed'; doc/physics.md \"Grain crushing\"); held grains "
          "and clump members never crush; 0 = never");
  m.param("crushing_weibull_modulus", Type::Real)
      .unit_("-")
      .default_("0")
      .non_negative()
      .doc_(
          "Weibull modulus m of the grains' crushing strengths (McDowell and Bolton): each grain's own "
          "sigma = crushing_strength (d/d0)^(-3/m) (-ln U)^(1/m), U uniform from its id, so that a "
          "fraction exp(-(d/d0)^3 (sigma/crushing_strength)^m) of grains of diameter d survives sigma; "
          "0 = every grain has crushing_strength");
  m.param("crushing_reference_diameter", Type::Real)
      .unit_("m")
      .default_("0")
      .non_negative()
      .doc_(
          "d0: the diameter whose characteristic strength is crushing_strength (needed with a Weibull "
          "modulus)");
  m.param("crushing_seed", Type::Int)
      .default_("1")
      .non_negative()
      .doc_("seed of the grains' Weibull strengths");
}

void declare_contact(Section& root) {
  Section& c = root.record("contact", "Contact law and neighbor search.");
  c.param("model", Type::Choice)
      .choices_(contact_model_names())
      .default_("hertz_mindlin")
      .doc_("contact law for particle-particle and particle-surface contacts");
  c.param("skin", Type::Real)
      .unit_("m")
      .default_("0")
      .non_negative()
      .doc_(
          "Verlet skin; lists are rebuilt when anything moved more than skin/2; 0 = 0.1 "
          "times the mean particle diameter, raised where bonds are on to hold the widest bond "
          "gap (bonds.gap_ratio times the largest pair's r_a + r_b) within 0.9 skin");
  Section& pair = c.list("pairs", "Per material pair overrides of the mixing rules.");
  pair.param("materials", Type::StringList).length_(2).required_().doc_("the two material names");
  pair.param("restitution", Type::Real).unit_("-").min_(0.0, true).max_(1.0).doc_("restitution");
  pair.param("friction", Type::Real).unit_("-").non_negative().doc_("friction coefficient");
  pair.param("normal_stiffness", Type::Real).unit_("N/m").positive().doc_("linear law k_n");
  pair.param("tangential_stiffness", Type::Real).unit_("N/m").positive().doc_("linear law k_t");
  pair.param("cohesion", Type::Real)
      .unit_("Pa")
      .non_negative()
      .doc_("cohesion k_c of any contact of the two materials (particle-particle and particle-surface)");
  pair.param("surface_energy", Type::Real)
      .unit_("J/m^2")
      .non_negative()
      .doc_(
          "DMT surface energy Gamma of any contact of the two materials (particle-particle and "
          "particle-surface)");
  pair.param("rolling_friction", Type::Real).unit_("-").non_negative().doc_("rolling resistance mu_r");
}

void declare_particles(Section& root) {
  Section& p = root.record("particles",
                           "Initial particles: from a file, or generated and "
                           "settled (then saved to OUT/bed.h5 for reuse).");
  p.required = true;
  p.param("source", Type::Choice)
      .choices_({"file", "generate"})
      .default_("file")
      .doc_("where the particles come from");
  p.param("file", Type::Path)
      .doc_("CSV with header x,y,z,radius (one sphere per line) or a kerf HDF5 bed/checkpoint");
  p.param("material", Type::String).required_().doc_("material name of the particles");
  p.param("velocity", Type::Vec3).unit_("m/s").default_("[0, 0, 0]").doc_("initial velocity");
  Section& hold = p.list("hold",
                         "Boxes whose grains are held in place for the whole run, from its start (a clamp, "
                         "as a cutting rig holds its rock sample): they bond and touch like the others but "
                         "never move (doc/physics.md \"Held grains\"). Not with particles.clump.");
  hold.param("lo", Type::Vec3)
      .unit_("m")
      .required_()
      .doc_("lower corner (a grain is held if its centre is inside)");
  hold.param("hi", Type::Vec3).unit_("m").required_().doc_("upper corner");
  // Required when source is generate: checked by the sample preparation, not here.
  Section& g = p.record("generate", "Sample preparation (source: generate).");
  g.param("method", Type::Choice)
      .choices_({"growth"})
      .default_("growth")
      .doc_(
          "growth: place the particle count of the target porosity at random in a "
          "stretched region, grow their radii to size, compact and settle under gravity "
          "(doc/physics.md \"Sample preparation\")");
  g.param("region_lo", Type::Vec3).unit_("m").doc_("lower corner of the bed (required)");
  g.param("region_hi", Type::Vec3).unit_("m").doc_("upper corner of the bed (required)");
  g.param("radius_min", Type::Real).unit_("m").positive().doc_("smallest radius (required)");
  g.param("radius_max", Type::Real)
      .unit_("m")
      .positive()
      .doc_("largest radius (>= radius_min); radii are uniform in between");
  g.param("porosity", Type::Real)
      .unit_("-")
      .default_("0.4")
      .min_(0.0, true)
      .max_(1.0, true)
      .doc_("target porosity of the region (sets the particle count)");
  g.param("seed", Type::Int).default_("1").non_negative().doc_("random seed");
  g.param("settle_time", Type::Real)
      .unit_("s")
      .default_("0.05")
      .non_negative()
      .doc_("simulated settling time under gravity after placement");
  g.param("growth_friction", Type::Real)
      .unit_("-")
      .default_("0")
      .non_negative()
      .doc_(
          "friction while the radii grow (less gives a denser bed); settling uses the "
          "material's friction");
  g.param("youngs_modulus", Type::Real)
      .unit_("Pa")
      .default_("0")
      .non_negative()
      .doc_(
          "Young's modulus of every material while the bed grows and settles (hertz_mindlin; a "
          "stiff rock is packed as a soft granular bed, its radii then shrink by the largest overlap "
          "ratio so no contact is loaded, and its bonds are made on that packing); 0 = the materials' own");
  g.param("reuse", Type::Bool)
      .default_("true")
      .doc_("reuse OUT/bed.h5 if it was generated with the same settings");
  Section& f = g.record("fine",
                        "A graded bed: finer grains in a band of the region (where the tool cuts), "
                        "the region's radius_min/radius_max elsewhere; each part gets the particle "
                        "count of the porosity (doc/physics.md \"Sample preparation\").");
  f.param("region_lo", Type::Vec3)
      .unit_("m")
      .doc_("lower corner of the fine band (with region_hi: the band is on)");
  f.param("region_hi", Type::Vec3).unit_("m").doc_("upper corner of the fine band");
  f.param("radius_min", Type::Real)
      .unit_("m")
      .positive()
      .doc_("smallest fine radius (required with the band)");
  f.param("radius_max", Type::Real)
      .unit_("m")
      .positive()
      .doc_(
          "largest fine radius (>= radius_min, <= the region's radius_min; or both fine radii the "
          "region's own: a fully fine bed placed band first)");
  Section& c = p.record("clump",
                        "Rigid clumps for grain shape: at the start of a fresh run each initial sphere "
                        "becomes a clump inscribed in it, at a random orientation (doc/physics.md "
                        "\"Clumps\").");
  c.param("shape", Type::Choice)
      .choices_({"none", "tetrahedron"})
      .default_("none")
      .doc_("none: spheres; tetrahedron: four equal spheres at the corners of a regular tetrahedron");
  c.param("spacing", Type::Real)
      .unit_("-")
      .default_("0.8")
      .min_(0.1)
      .max_(1.0)
      .doc_("centre distance of two members over the member diameter (below 1 they overlap)");
  c.param("seed", Type::Int).default_("1").non_negative().doc_("seed of the random orientations");
}

void declare_walls(Section& root) {
  Section& w = root.variant_list("walls", "type", "Fixed or moving rigid walls.");
  Section& plane = w.variant("plane", "an infinite plane acting on the side its normal points to");
  plane.param("name", Type::String).doc_("name in series.csv (default wall<N>)");
  plane.param("point", Type::Vec3).unit_("m").required_().doc_("a point on the plane");
  plane.param("normal", Type::Vec3).unit_("-").required_().doc_("normal towards the particles");
  plane.param("material", Type::String).required_().doc_("material name");
  plane.param("velocity", Type::Vec3)
      .unit_("m/s")
      .default_("[0, 0, 0]")
      .doc_("prescribed velocity (a servo wall: its velocity after servo.until)");
  Section& servo =
      plane.record("servo",
                   "Stress control (PFC-style servo): each step the wall moves along its normal at "
                   "v = G (stress * area - F), F the normal force of the particles on it, G = "
                   "relaxation / (K dt + C) with K and C the summed normal stiffness and damping "
                   "coefficient of its contacts, |v| <= max_speed (doc/physics.md \"Servo walls\"). "
                   "Off unless servo.stress is given.");
  servo.param("stress", Type::Real)
      .unit_("Pa")
      .positive()
      .doc_("compressive normal stress the wall holds; absent: no servo (the wall moves at velocity)");
  servo.param("area", Type::Real).unit_("m^2").positive().doc_("loaded area (give area or area_from)");
  servo.param("area_from", Type::StringList)
      .length_(4)
      .doc_(
          "four plane walls [a0, a1, b0, b1], two facing pairs perpendicular to this wall: area = gap(a0, "
          "a1) * "
          "gap(b0, b1) at their current poses (a prism between lateral walls: the area follows their "
          "motion)");
  servo.param("relaxation", Type::Real)
      .unit_("-")
      .default_("0.5")
      .positive()
      .max_(1.0)
      .doc_(
          "alpha of the gain: the fraction of the force error one step would close against still particles");
  servo.param("max_speed", Type::Real)
      .unit_("m/s")
      .default_("0.1")
      .positive()
      .doc_("largest wall speed (also the speed at which a wall that touches nothing approaches)");
  servo.param("until", Type::Real)
      .unit_("s")
      .positive()
      .doc_(
          "the servo holds until this time, then the wall moves at velocity from where it is; absent: "
          "always");
  Section& box = w.variant("box", "the inner faces of a box: one plane wall per face");
  box.param("name", Type::String).default_("box").doc_("prefix of the face names (<name>_x0 ...)");
  box.param("lo", Type::Vec3).unit_("m").required_().doc_("lower corner");
  box.param("hi", Type::Vec3).unit_("m").required_().doc_("upper corner");
  box.param("open", Type::StringList)
      .default_("[z1]")
      .doc_("faces left open, out of x0 x1 y0 y1 z0 z1 (default: open top)");
  box.param("material", Type::String).required_().doc_("material name");
}

/// Keys every mesh tool has: its name, where it is put and how it moves.
void declare_mesh_placement(Section& v, const std::string& default_name) {
  v.param("name", Type::String).default_(default_name).doc_("name in series.csv");
  v.param("position", Type::Vec3)
      .unit_("m")
      .default_("[0, 0, 0]")
      .doc_(
          "where the tool's own origin is at t = 0; the torque is reported about it (a rotating tool's about "
          "its rotation center)");
  v.param("orientation", Type::Vec3)
      .unit_("deg")
      .default_("[0, 0, 0]")
      .doc_("rotations of the tool's frame about x, then y, then z (fixed axes)");
  v.param("velocity", Type::Vec3).unit_("m/s").default_("[0, 0, 0]").doc_("prescribed velocity");
  v.param("material", Type::String).required_().doc_("material name");
}

void declare_blade_keys(Section& blade, const std::string& default_name) {
  blade.param("name", Type::String).default_(default_name).doc_("name in series.csv");
  blade.param("edge", Type::Vec3)
      .unit_("m")
      .required_()
      .doc_("midpoint of the cutting edge (lower edge of the working face) at t = 0");
  blade.param("width", Type::Real).unit_("m").required_().positive().doc_("width along y");
  blade.param("height", Type::Real).unit_("m").required_().positive().doc_("length up the face");
  blade.param("thickness", Type::Real).unit_("m").default_("0.001").positive().doc_("plate thickness");
  blade.param("angle", Type::Real)
      .unit_("deg")
      .default_("60")
      .min_(0.0, true)
      .max_(180.0, true)
      .doc_("blade angle from the horizontal; the working face looks along +x");
  blade.param("velocity", Type::Vec3).unit_("m/s").default_("[1, 0, 0]").doc_("prescribed velocity");
  blade.param("material", Type::String).required_().doc_("material name");
}

void declare_tools(Section& root) {
  Section& t = root.variant_list("tools", "type",
                                 "Rigid tools with prescribed motion: the analytic blade, or triangle meshes "
                                 "(an STL file or a built-in shape; doc/physics.md \"Mesh tools\").");
  Section& rot = t.record("rotation",
                          "Rotation of any tool at a constant rate about an axis through a centre that moves "
                          "with the tool's velocity (circular cutting, sawing: rotation plus haul).");
  rot.param("rate", Type::Real)
      .unit_("rad/s")
      .default_("0")
      .doc_("angular rate about the axis, right-handed; 0 = no rotation");
  rot.param("axis", Type::Vec3).unit_("-").doc_("rotation axis (any length but zero; required with a rate)");
  rot.param("center", Type::Vec3)
      .unit_("m")
      .doc_("a point on the axis at t = 0 (default: the blade's edge, a mesh tool's position)");
  Section& wear =
      t.record("wear",
               "Archard wear of a mesh tool, per triangle (doc/physics.md \"Tool wear\"): each "
               "contact wears dV = coefficient F_n |v_t| dt off the triangles it touches. Off unless "
               "wear.coefficient is given; not for type blade (no triangles).");
  wear.param("coefficient", Type::Real)
      .unit_("1/Pa")
      .positive()
      .doc_("dimensional Archard coefficient K = k / H (m^3 worn per N m of normal force times sliding)");
  wear.param("flat_depth", Type::Real)
      .unit_("m")
      .default_("1e-6")
      .positive()
      .doc_("worn depth (volume / area) from which a triangle counts into <name>_wear_flat_area");
  Section& blade = t.variant("blade", "a rectangular cutting blade (closed cuboid plate)");
  declare_blade_keys(blade, "blade");
  Section& mblade = t.variant("mesh_blade",
                              "the blade's cuboid plate as a triangle mesh (the same keys and shape as type "
                              "blade, through the mesh contact)");
  declare_blade_keys(mblade, "mesh_blade");

  Section& mesh = t.variant("mesh", "a triangle mesh read from an STL file (ASCII or binary)");
  declare_mesh_placement(mesh, "tool");
  mesh.param("file", Type::Path)
      .required_()
      .doc_("STL file; identical corners are welded into shared vertices");
  mesh.param("scale", Type::Real)
      .unit_("-")
      .default_("1")
      .positive()
      .doc_("factor from the file's units to metres (0.001 for a file in mm)");

  Section& pick =
      t.variant("pick", "a point-attack pick or chisel: tip at position, body along the tool's +z");
  declare_mesh_placement(pick, "pick");
  pick.param("tip", Type::Choice)
      .choices_({"cone", "wedge"})
      .default_("cone")
      .doc_("cone: conical point on a round shank; wedge: chisel edge along y on a square shank");
  pick.param("diameter", Type::Real)
      .unit_("m")
      .required_()
      .positive()
      .doc_("shank diameter (wedge: its width)");
  pick.param("tip_angle", Type::Real)
      .unit_("deg")
      .default_("80")
      .min_(0.0, true)
      .max_(180.0, true)
      .doc_("apex angle of the cone, or angle between the wedge's faces");
  pick.param("length", Type::Real).unit_("m").required_().positive().doc_("shank length behind the tip");
  pick.param("segments", Type::Int).default_("32").min_(3).doc_("facets around the cone");

  Section& pdc =
      t.variant("pdc_cutter",
                "a PDC cutter: a cylinder whose cutting face looks along +x, raked back; position is "
                "the cutting tip (the lowest point of the face's rim and of the cutter)");
  declare_mesh_placement(pdc, "pdc");
  pdc.param("diameter", Type::Real).unit_("m").required_().positive().doc_("cutter diameter");
  pdc.param("thickness", Type::Real).unit_("m").required_().positive().doc_("cutter length along its axis");
  pdc.param("back_rake", Type::Real)
      .unit_("deg")
      .default_("20")
      .min_(-90.0, true)
      .max_(90.0, true)
      .doc_(
          "back-rake angle: the face normal is (cos b, 0, -sin b) before orientation (the body rises behind "
          "the face)");
  pdc.param("chamfer_width", Type::Real)
      .unit_("m")
      .default_("0")
      .non_negative()
      .doc_("radial width of the chamfer on the face's rim; 0 = none");
  pdc.param("chamfer_angle", Type::Real)
      .unit_("deg")
      .default_("45")
      .min_(0.0, true)
      .max_(90.0, true)
      .doc_("angle of the chamfer to the face (its depth along the axis is width tan(angle))");
  pdc.param("segments", Type::Int).default_("48").min_(3).doc_("facets around the cylinder");

  Section& head =
      t.variant("cutter_head",
                "the cutter head of a cutter-suction dredger: flat blades on a ring about the tool's "
                "+z; give rotation.axis along that axis (the blades face the way a positive rate "
                "turns them)");
  declare_mesh_placement(head, "cutter_head");
  head.param("blades", Type::Int).default_("6").min_(1).doc_("number of blades, evenly spaced");
  head.param("radius", Type::Real)
      .unit_("m")
      .required_()
      .positive()
      .doc_("radius of the blades' cutting edges");
  head.param("blade_length", Type::Real)
      .unit_("m")
      .required_()
      .positive()
      .doc_("blade length along the axis");
  head.param("blade_height", Type::Real)
      .unit_("m")
      .required_()
      .positive()
      .doc_("blade length from the cutting edge inwards, up its face");
  head.param("blade_thickness", Type::Real).unit_("m").required_().positive().doc_("blade plate thickness");
  head.param("cutting_angle", Type::Real)
      .unit_("deg")
      .default_("45")
      .min_(0.0, true)
      .max_(180.0, true)
      .doc_("angle of the blade's face to the cutting direction (the tangent)");
  head.param("ring_width", Type::Real).unit_("m").required_().positive().doc_("radial width of the ring");
  head.param("ring_thickness", Type::Real)
      .unit_("m")
      .required_()
      .positive()
      .doc_("axial thickness of the ring (below z = 0 of the tool's frame)");
  head.param("segments", Type::Int).default_("64").min_(3).doc_("facets around the ring");

  Section& saw = t.variant(
      "saw_disc", "a diamond saw disc about the tool's +z, centred at position, with segments on its rim");
  declare_mesh_placement(saw, "saw");
  saw.param("diameter", Type::Real)
      .unit_("m")
      .required_()
      .positive()
      .doc_("disc diameter (without segments)");
  saw.param("thickness", Type::Real).unit_("m").required_().positive().doc_("disc thickness");
  saw.param("segments", Type::Int).default_("24").min_(0).doc_("number of segments, evenly spaced");
  saw.param("segment_width", Type::Real)
      .unit_("m")
      .required_()
      .positive()
      .doc_("segment length along the rim");
  saw.param("segment_height", Type::Real)
      .unit_("m")
      .required_()
      .positive()
      .doc_("how far a segment stands beyond the rim");
  saw.param("segment_thickness", Type::Real)
      .unit_("m")
      .default_("0")
      .non_negative()
      .doc_("segment thickness along the axis; 0 = the disc's thickness");
  saw.param("sides", Type::Int).default_("96").min_(3).doc_("facets around the disc");
}

void declare_output(Section& root) {
  Section& o = root.record("output", "What is written to the output folder and how often.");
  o.param("series_interval", Type::Int)
      .unit_("steps")
      .default_("100")
      .min_(1)
      .doc_("rows of series.csv (forces are means over the interval)");
  o.param("vtk_interval", Type::Int)
      .unit_("steps")
      .default_("0")
      .non_negative()
      .doc_("VTK particle and surface files; 0 = off");
  o.param("checkpoint_interval", Type::Int)
      .unit_("steps")
      .default_("0")
      .non_negative()
      .doc_("HDF5 checkpoints; 0 = only at the end");
  o.param("checkpoint_keep", Type::Int).default_("2").min_(1).doc_("checkpoints kept on disk");
  o.param("progress_seconds", Type::Real)
      .unit_("s")
      .default_("5")
      .non_negative()
      .doc_("wall time between progress lines; 0 = off");
}

void declare_guards(Section& root) {
  Section& g = root.record("guards", "Limits that stop a run with a diagnostic.");
  g.param("warn_overlap", Type::Real)
      .unit_("-")
      .default_("0.1")
      .positive()
      .max_(1.0)
      .doc_(
          "overlap / smaller radius past which kerf warns once, naming the contact: the contact law is "
          "then outside its small-strain range there (run.json records the first such step and the "
          "run's largest overlap)");
  g.param("max_overlap", Type::Real)
      .unit_("-")
      .default_("0.3")
      .positive()
      .max_(1.0)
      .doc_(
          "largest overlap / smaller radius of a contact during the run: past it the run stops (at least "
          "guards.warn_overlap)");
  g.param("initial_overlap", Type::Real)
      .unit_("-")
      .default_("0.05")
      .non_negative()
      .max_(1.0)
      .doc_("largest overlap / radius of a particle with a wall or tool at the start");
  g.param("max_speed", Type::Real)
      .unit_("m/s")
      .default_("0")
      .non_negative()
      .doc_("largest particle speed; 0 = 20 x max(1 m/s, tool speeds, sqrt(2 g H))");
  g.param("max_contact_step", Type::Real)
      .unit_("-")
      .default_("0.7")
      .positive()
      .max_(2.0)
      .doc_(
          "largest dt sqrt(k_n / m*) at the deepest particle and surface contacts (one contact's "
          "explicit limit is 2)");
}

void declare_parallel(Section& root) {
  Section& p = root.record("parallel", "Domain decomposition.");
  p.param("block_bins", Type::Int)
      .default_("2")
      .min_(1)
      .doc_("bins per block edge; blocks are the units METIS assigns to ranks");
  p.param("rebalance_threshold", Type::Real)
      .unit_("-")
      .default_("1.25")
      .min_(1.0)
      .doc_("repartition when max/mean rank compute time exceeds this");
  p.param("rebalance_interval", Type::Int)
      .unit_("steps")
      .default_("2000")
      .min_(1)
      .doc_("steps between load-balance checks");
}

void declare_fluid(Section& root) {
  Section& f = root.record("fluid",
                           "Pore water: a finite-volume Darcy/porosity pressure grid coupled to the "
                           "particles (doc/physics.md \"Pore water\").");
  f.param("mode", Type::Choice)
      .choices_({"off", "drained", "darcy", "auto"})
      .default_("off")
      .doc_(
          "off: dry; drained: submerged, buoyancy only; darcy: pore pressure solved; auto: darcy "
          "unless the pore-Peclet number and the dilatancy pressure ratio both say drained");
  f.param("water_depth", Type::Real)
      .unit_("m")
      .default_("0")
      .non_negative()
      .doc_("depth of the top of the domain (along -gravity) below the water surface");
  f.param("atmospheric_pressure", Type::Real)
      .unit_("Pa")
      .default_("101325")
      .positive()
      .doc_("absolute pressure at the water surface");
  f.param("density", Type::Real).unit_("kg/m^3").default_("1000").positive().doc_("water density");
  f.param("viscosity", Type::Real).unit_("Pa s").default_("1.0e-3").positive().doc_("dynamic viscosity");
  f.param("compressibility", Type::Real)
      .unit_("1/Pa")
      .default_("4.5e-10")
      .positive()
      .doc_("water compressibility beta_f (storage n beta_f)");
  f.param("skeleton_compressibility", Type::Real)
      .unit_("1/Pa")
      .default_("0")
      .non_negative()
      .doc_("added to the storage term");
  f.param("cell_size", Type::Real)
      .unit_("m")
      .default_("0")
      .non_negative()
      .doc_(
          "target edge of the pressure cells (each axis is split evenly); 0 = 3 mean particle "
          "diameters; at least 2 mean diameters");
  f.param("kernel_width", Type::Real)
      .unit_("m")
      .default_("0")
      .non_negative()
      .doc_("half-width of the coarse-graining kernel; 0 = 2 mean particle diameters");
  f.param("coupling_interval", Type::Int)
      .unit_("steps")
      .default_("10")
      .min_(0)
      .doc_(
          "DEM steps between pressure solves; checked against the coupling stability limit; 0 = "
          "that limit (from the densest cell at the start; half of it in a bonded bed), at most 10");
  f.param("allow_unstable_coupling", Type::Bool)
      .default_("false")
      .doc_("run even if coupling_interval exceeds the stability limit (a warning is printed)");
  f.param("closure", Type::Choice)
      .choices_({"darcy", "ergun", "di_felice"})
      .default_("darcy")
      .doc_("drag closure (darcy is consistent with the Kozeny-Carman permeability)");
  f.param("grain_drag", Type::Choice)
      .choices_({"grain_size", "permeability"})
      .default_("grain_size")
      .doc_(
          "Darcy drag on a grain's own motion relative to the skeleton: Kozeny-Carman at the grain's own "
          "diameter (scaled grains feel the drag of their size), or the cell permeability "
          "(permeability_diameter's, before 2026-12-21)");
  f.param("skeleton_faces", Type::Choice)
      .choices_({"mean", "solid_weighted"})
      .default_("mean")
      .doc_(
          "skeleton velocity on a cell face for the grains' strain rate: the mean of the two cells', or "
          "their mean weighted by the grains' solid fraction (a dense layer moving into open water then "
          "strains none of its own cells; doc/pore_water.md)");
  f.param("tool_faces", Type::Choice)
      .choices_({"cell_fraction", "face_share"})
      .default_("face_share")
      .doc_(
          "grains' flux across a cell face a tool partly covers, for their strain rate: the face's own open "
          "part times the two cells' mean skeleton velocity (a bulldozed layer then strains exactly what the "
          "tool displaces), or each cell's skeleton velocity times its free part, averaged over the two "
          "cells (cell_fraction, the default before 2026-12-24: a compression of (1 - f) U / 2h stays in the "
          "cell ahead of a tool face; doc/pore_water.md)");
  f.param("permeability", Type::Real)
      .unit_("m^2")
      .default_("0")
      .non_negative()
      .doc_("fixed permeability of packed cells; 0 = Kozeny-Carman from the cell porosity");
  f.param("permeability_diameter", Type::Real)
      .unit_("m")
      .default_("0")
      .non_negative()
      .doc_(
          "grain diameter in Kozeny-Carman (the real soil's, when the particles are scaled); "
          "0 = the mean particle diameter");
  f.param("sphericity", Type::Real)
      .unit_("-")
      .default_("1")
      .positive()
      .max_(1.0)
      .doc_("grain sphericity in Kozeny-Carman");
  f.param("permeability_max", Type::Real)
      .unit_("m^2")
      .default_("1.0e-6")
      .positive()
      .doc_("cap on the permeability of open water");
  f.param("porosity_min", Type::Real)
      .unit_("-")
      .default_("0.2")
      .positive()
      .max_(1.0, true)
      .doc_("porosity is clamped to [porosity_min, 1]");
  f.param("skeleton_fraction", Type::Real)
      .unit_("-")
      .default_("0.1")
      .positive()
      .max_(1.0, true)
      .doc_("solid fraction above which the skeleton velocity is the cell's solid velocity");
  f.param("cavitation", Type::Bool).default_("true").doc_("bound the pressure below by the vapour pressure");
  f.param("vapour_pressure", Type::Real)
      .unit_("Pa")
      .default_("2340")
      .positive()
      .doc_("absolute vapour pressure of the pore water");
  f.param("cut_depth", Type::Real)
      .unit_("m")
      .default_("0")
      .non_negative()
      .doc_("cut depth for the Peclet number; 0 = bed top minus the lowest tool point");
  f.param("dilatancy", Type::Real)
      .unit_("-")
      .default_("0.1")
      .non_negative()
      .doc_("volumetric strain of the sheared layer assumed by fluid.mode auto");
  f.param("inflow_flux", Type::Real)
      .unit_("m/s")
      .default_("0")
      .doc_("Darcy flux into the grid through every face of type inflow");
  f.param("petsc_options", Type::String)
      .doc_("PETSc options for the pressure solver, prefix fluid_ (e.g. \"-fluid_pc_type hypre\")");
  Section& b = f.record("boundary", "Pore-water condition of each non-periodic face of the domain.");
  for (const char* face : {"x_lo", "x_hi", "y_lo", "y_hi", "z_lo", "z_hi"})
    b.param(face, Type::Choice)
        .choices_({"no_flow", "ambient", "inflow"})
        .default_(std::string(face) == "z_hi" ? "ambient" : "no_flow")
        .doc_("no_flow, ambient (open water at the hydrostatic pressure) or inflow (fluid.inflow_flux)");
}

void declare_bond_strengths(Section& s, bool joint) {
  for (const auto& [key, symbol] : {std::pair{"tensile", "sigma_c"}, std::pair{"shear", "tau_c"}}) {
    const std::string name = std::string(key) + "_strength";
    s.param(name, Type::Real)
        .unit_("Pa")
        .default_("0")
        .non_negative()
        .doc_("mean " + std::string(key) + " strength " + symbol + " of the bonds");
    s.param(name + "_sd", Type::Real)
        .unit_("Pa")
        .default_("0")
        .non_negative()
        .doc_("standard deviation of " + std::string(symbol) +
              " (normal, truncated at 3 sd; at most the mean)");
  }
  s.param("friction_angle", Type::Real)
      .unit_("deg")
      .default_(joint ? "-1" : "0")
      .min_(joint ? -1.0 : 0.0)
      .max_(89.0)
      .doc_(joint ? "phi of the joint bonds' shear limit; -1 = the rock's"
                  : "phi of the Mohr-Coulomb shear limit tau_c - sigma tan(phi): compression (sigma < 0) "
                    "strengthens a bond in shear; 0 = tau_c alone");
}

void declare_bonds(Section& root) {
  Section& b = root.record("bonds",
                           "Bonded-particle model (rock): bonds made at the start between close particles, "
                           "broken in tension or shear (doc/physics.md \"Bonds\").");
  b.param("model", Type::Choice)
      .choices_({"none", "parallel", "contact"})
      .default_("none")
      .doc_(
          "none; parallel: Potyondy-Cundall parallel bond (force, bending and twisting moment); contact: "
          "force-only bond, breaks when F_n or |F_s| reaches the strength times the bond area");
  b.param("materials", Type::StringList)
      .default_("[]")
      .doc_("particle materials that bond (a bond needs both); empty = the particles' material");
  b.param("gap_ratio", Type::Real)
      .unit_("-")
      .default_("0.05")
      .non_negative()
      .max_(0.5)
      .doc_("bond pairs whose gap is at most gap_ratio (r_a + r_b) at the start (must fit in contact.skin)");
  b.param("radius_multiplier", Type::Real)
      .unit_("-")
      .default_("1")
      .positive()
      .doc_("lambda: bond radius = lambda min(r_a, r_b)");
  b.param("modulus", Type::Real)
      .unit_("Pa")
      .default_("0")
      .non_negative()
      .doc_("bond modulus Ebar_c: normal stiffness per area kn = Ebar_c / (r_a + r_b) (required)");
  b.param("stiffness_ratio", Type::Real)
      .unit_("-")
      .default_("1")
      .positive()
      .doc_("kn / ks of the bonds (Poisson's ratio rises with it)");
  declare_bond_strengths(b, false);
  b.param("seed", Type::Int).default_("1").non_negative().doc_("random seed of the strength scatter");
  b.param("damping", Type::Real)
      .unit_("-")
      .default_("0")
      .non_negative()
      .max_(1.0)
      .doc_(
          "zeta: a dashpot on each bond, the ratio of critical damping of the bond's normal and shear "
          "stiffness against the pair's reduced mass (2 zeta sqrt(m* k Abar) on the relative velocity at "
          "the bond); added to the bond's elastic loads, not stored with them nor seen by the strength "
          "check; 0 = undamped bonds (doc/physics.md \"Bonds\")");

  Section& j = b.list("joints", "Joint sets: bonds that cross one of the set's planes get its properties.");
  j.param("name", Type::String).doc_("name (default joint<N>)");
  j.param("normal", Type::Vec3).unit_("-").doc_("plane normal (or give dip and dip_direction)");
  j.param("dip", Type::Real).unit_("deg").min_(0.0).max_(90.0).doc_("dip of the planes from the horizontal");
  j.param("dip_direction", Type::Real)
      .unit_("deg")
      .min_(0.0)
      .max_(360.0)
      .doc_("azimuth of the dip, clockwise from +y (north) towards +x (east)");
  j.param("origin", Type::Vec3).unit_("m").default_("[0, 0, 0]").doc_("a point on the first plane");
  j.param("spacing", Type::Real).unit_("m").required_().positive().doc_("distance between planes");
  j.param("count", Type::Int).default_("1").min_(1).doc_("number of planes");
  j.param("friction", Type::Real)
      .unit_("-")
      .default_("-1")
      .min_(-1.0)
      .doc_(
          "friction coefficient of the contacts across the joint, bonded or after the bond broke; "
          "-1 = the materials'");
  declare_bond_strengths(j, true);
  j.param("modulus", Type::Real)
      .unit_("Pa")
      .default_("0")
      .non_negative()
      .doc_("bond modulus; 0 = the rock's");
  j.param("stiffness_ratio", Type::Real)
      .unit_("-")
      .default_("0")
      .non_negative()
      .doc_("kn / ks; 0 = the rock's");

  Section& r = b.list("damage_regions", "Boxes whose damage series.csv reports (damage_<name>).");
  r.param("name", Type::String).required_().doc_("column suffix");
  r.param("lo", Type::Vec3).unit_("m").required_().doc_("lower corner");
  r.param("hi", Type::Vec3).unit_("m").required_().doc_("upper corner");
}

Section build() {
  Section root;
  root.doc =
      "A kerf run deck (YAML, SI units). A top-level `include: FILE` (or a list of files, relative to the "
      "deck's folder) merges each file's keys where the deck gives nothing, maps key by key: a calibrated "
      "material from `cases/materials/` (its `materials:` and `bonds:`) is one line.";
  root.param("name", Type::String).doc_("case name (default: the name of the deck's folder)");
  root.param("gravity", Type::Vec3).unit_("m/s^2").default_("[0, 0, -9.81]").doc_("gravity");
  declare_domain(root);
  declare_time(root);
  declare_materials(root);
  declare_contact(root);
  declare_particles(root);
  declare_walls(root);
  declare_tools(root);
  declare_fluid(root);
  declare_bonds(root);
  declare_output(root);
  declare_guards(root);
  declare_parallel(root);
  return root;
}

}  // namespace

const schema::Section& run_deck_schema() {
  static const Section root = build();
  return root;
}

}  // namespace kerf
