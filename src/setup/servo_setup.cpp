#include "servo_setup.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <string>

#include "kerf/core/error.hpp"
#include "kerf/core/number_text.hpp"
#include "kerf/core/schema.hpp"

namespace kerf {

namespace {

constexpr double kParallelTolerance = 1e-9;  ///< |1 - |n_a . n_b||, |n_a . n_b| of "perpendicular"

/// The surface index of a wall named in area_from: a plane wall, not this wall itself.
int area_wall(const Simulation& sim, const DeckView& servo, const std::string& name, std::size_t self) {
  std::vector<std::string> planes;
  for (const auto& s : sim.surfaces)
    if (dynamic_cast<const PlaneWall*>(s.get()) != nullptr) planes.push_back(s->name());
  const std::string key = servo.key_path("area_from");
  for (std::size_t k = 0; k < sim.surfaces.size(); ++k) {
    if (sim.surfaces[k]->name() != name) continue;
    if (dynamic_cast<const PlaneWall*>(sim.surfaces[k].get()) == nullptr)
      throw InputError(key, "'" + name + "' is a tool, not a plane wall; area_from names plane walls");
    if (k == self)
      throw InputError(key, "'" + name + "' is this wall itself; area_from names the walls beside it");
    return static_cast<int>(k);
  }
  std::string msg = "unknown wall '" + name + "'";
  if (auto hint = schema::closest(name, planes)) msg += "; did you mean '" + *hint + "'?";
  msg += " (plane walls:";
  for (const auto& n : planes) msg += " " + n;
  throw InputError(key, msg + ")");
}

ServoSpec read_spec(const Simulation& sim, const DeckView& wall, std::size_t self, const Vec3& normal) {
  const DeckView servo = wall.sub("servo");
  ServoSpec spec;
  spec.stress = servo.real("stress");
  spec.relaxation = servo.real("relaxation");
  spec.max_speed = servo.real("max_speed");
  const bool has_area = servo.has("area"), has_from = servo.has("area_from");
  if (has_area && has_from)
    throw InputError(servo.key_path("area_from"), "give servo.area or servo.area_from, not both");
  if (!has_area && !has_from)
    throw InputError(servo.key_path("area"),
                     "a servo wall needs its loaded area: servo.area [m^2] (> 0) or servo.area_from "
                     "(four plane walls: two facing pairs)");
  if (has_area) spec.area = servo.real("area");
  if (has_from) {
    const auto names = servo.strings("area_from");
    for (std::size_t k = 0; k < 4; ++k) spec.area_from[k] = area_wall(sim, servo, names[k], self);
    for (std::size_t pair = 0; pair < 2; ++pair) {
      const auto& a =
          dynamic_cast<const PlaneWall&>(*sim.surfaces[static_cast<std::size_t>(spec.area_from[2 * pair])]);
      const auto& b = dynamic_cast<const PlaneWall&>(
          *sim.surfaces[static_cast<std::size_t>(spec.area_from[2 * pair + 1])]);
      const std::string key = servo.key_path("area_from");
      if (std::abs(1.0 + a.normal().dot(b.normal())) > kParallelTolerance)
        throw InputError(key, "'" + a.name() + "' and '" + b.name() +
                                  "' must face each other (opposite normals), their normals are " +
                                  vec_text(a.normal()) + " and " + vec_text(b.normal()));
      if (std::abs(a.normal().dot(normal)) > kParallelTolerance)
        throw InputError(key, "'" + a.name() + "' (normal " + vec_text(a.normal()) +
                                  ") is not perpendicular to this wall's normal " + vec_text(normal) +
                                  ": the area_from walls bound the loaded face");
      if (!(plane_gap(a, b) > 0.0))
        throw InputError(key, "'" + b.name() + "' lies behind '" + a.name() + "' (gap " +
                                  number_text(plane_gap(a, b), 6) + " m): a pair must enclose the particles");
    }
    const auto& a0 =
        dynamic_cast<const PlaneWall&>(*sim.surfaces[static_cast<std::size_t>(spec.area_from[0])]);
    const auto& b0 =
        dynamic_cast<const PlaneWall&>(*sim.surfaces[static_cast<std::size_t>(spec.area_from[2])]);
    if (std::abs(a0.normal().dot(b0.normal())) > kParallelTolerance)
      throw InputError(servo.key_path("area_from"), "the pairs '" + a0.name() + "' and '" + b0.name() +
                                                        "' are not perpendicular to each other (normals " +
                                                        vec_text(a0.normal()) + " and " +
                                                        vec_text(b0.normal()) + ")");
  }
  const Vec3 velocity = wall.vec3("velocity");
  if (servo.has("until")) {
    spec.until = servo.real("until");
    spec.velocity = velocity;
  } else if (velocity.norm() > 0.0) {
    throw InputError(wall.key_path("velocity"),
                     "a servo wall is moved by its servo; velocity " + vec_text(velocity) +
                         " m/s applies only after servo.until (set servo.until [s], or remove velocity)");
  }
  return spec;
}

}  // namespace

void configure_servo_walls(const std::vector<PlaneWallItem>& planes, Simulation& sim) {
  for (const PlaneWallItem& item : planes) {
    const DeckView servo = item.deck.sub("servo");
    if (!servo.has("stress")) {
      for (const char* key : {"area", "area_from", "until"})
        if (servo.has(key))
          throw InputError(servo.key_path(key),
                           std::string("servo.") + key +
                               " is set but servo.stress is not: give the stress the wall "
                               "holds [Pa] (> 0), or remove the servo block");
      continue;
    }
    auto& plane = dynamic_cast<PlaneWall&>(*sim.surfaces[item.surface]);
    ServoWall w;
    w.surface = item.surface;
    w.normal = plane.normal();
    w.spec = read_spec(sim, item.deck, item.surface, w.normal);
    plane.hold_by_servo();
    plane.set_pose(Vec3::Zero(), Vec3::Zero());
    sim.servos.push_back(w);
  }
}

}  // namespace kerf
