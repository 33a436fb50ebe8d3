#pragma once
// Rigid surfaces particles touch: walls (infinite planes) and tools (a blade now,
// triangle meshes later). A surface is a shape with prescribed kinematics; the force
// and torque the particles exert on it are accumulated for output.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "kerf/core/vec3.hpp"

namespace kerf {

/// Prescribed rigid motion: translation at constant velocity from t = 0. The pose at
/// time t is formed as start + velocity * t (never incrementally) so it does not drift.
struct Kinematics {
  Vec3 velocity = Vec3::Zero();
  Vec3 offset(double t) const { return velocity * t; }
};

class Surface {
 public:
  Surface(std::string name, std::string key_path, int material, bool is_tool)
      : name_(std::move(name)), key_path_(std::move(key_path)), material_(material), is_tool_(is_tool) {}
  virtual ~Surface() = default;
  Surface(const Surface&) = delete;
  Surface& operator=(const Surface&) = delete;

  const std::string& name() const { return name_; }
  const std::string& key_path() const { return key_path_; }  ///< deck path, for errors
  int material() const { return material_; }
  bool is_tool() const { return is_tool_; }
  const Kinematics& kinematics() const { return kin_; }
  void set_kinematics(const Kinematics& k) { kin_ = k; }

  /// Moves the surface to its pose at time t. A servo-held wall (servo_wall.hpp) keeps
  /// the pose the engine integrated for it.
  void set_time(double t) {
    if (!servo_held_) offset_ = kin_.offset(t);
  }
  const Vec3& offset() const { return offset_; }
  /// Hands the pose to a servo: from now on only set_pose moves the surface.
  void hold_by_servo() { servo_held_ = true; }
  bool servo_held() const { return servo_held_; }
  /// A servo-held surface's pose and the velocity of its material (contact damping).
  void set_pose(const Vec3& offset, const Vec3& velocity) {
    offset_ = offset;
    kin_.velocity = velocity;
  }

  /// Signed distance from point c to the surface displaced by `offset` (negative inside a
  /// solid tool or behind a wall), with the unit normal pointing from the surface
  /// towards c and the nearest surface point.
  virtual double signed_distance(const Vec3& c, const Vec3& offset, Vec3& normal, Vec3& point) const = 0;
  double signed_distance(const Vec3& c, Vec3& normal, Vec3& point) const {
    return signed_distance(c, offset_, normal, point);
  }
  /// Velocity of the surface material at a point on it.
  Vec3 velocity_at(const Vec3& /*point*/) const { return kin_.velocity; }
  /// Point about which the torque is reported, at the current pose.
  virtual Vec3 reference_point() const { return offset_; }
  /// Triangulated shape at the current pose for visual output (may be empty).
  virtual void triangulate(std::vector<Vec3>& points, std::vector<std::array<int, 3>>& tris) const = 0;
  virtual std::string describe() const = 0;

  // Force and torque the particles exert on the surface during the current step
  // (this rank's share; the step loop reduces over ranks).
  Vec3 step_force = Vec3::Zero();
  Vec3 step_torque = Vec3::Zero();

 private:
  std::string name_;
  std::string key_path_;
  int material_;
  bool is_tool_;
  Kinematics kin_;
  Vec3 offset_ = Vec3::Zero();
  bool servo_held_ = false;
};

/// Infinite plane through `point` with unit `normal` pointing into the particle side.
class PlaneWall final : public Surface {
 public:
  PlaneWall(std::string name, std::string key_path, int material, const Vec3& point, const Vec3& normal);
  double signed_distance(const Vec3& c, const Vec3& offset, Vec3& normal, Vec3& point) const override;
  Vec3 reference_point() const override { return point_ + offset(); }
  void triangulate(std::vector<Vec3>& points, std::vector<std::array<int, 3>>& tris) const override;
  std::string describe() const override;
  const Vec3& point() const { return point_; }    ///< at the deck pose (offset 0)
  const Vec3& normal() const { return normal_; }  ///< unit, towards the particles
  /// Extent used only for drawing the (infinite) plane.
  void set_draw_extent(const Vec3& lo, const Vec3& hi) {
    draw_lo_ = lo;
    draw_hi_ = hi;
  }

 private:
  Vec3 point_, normal_;
  Vec3 draw_lo_ = Vec3::Zero(), draw_hi_ = Vec3::Zero();
};

/// Rigid rectangular blade: a closed cuboid plate of width w (along y), height h (up its
/// working face) and thickness t, tilted at `angle` from the horizontal. The working face
/// looks along +x and upwards, normal (sin a, 0, cos a); up the face is (-cos a, 0, sin a);
/// the plate lies behind the face. `edge` is the midpoint of the cutting edge (the lower
/// edge of the working face).
class BladeTool final : public Surface {
 public:
  BladeTool(std::string name, std::string key_path, int material, const Vec3& edge, double width,
            double height, double thickness, double angle_rad);
  double signed_distance(const Vec3& c, const Vec3& offset, Vec3& normal, Vec3& point) const override;
  Vec3 reference_point() const override { return edge_ + offset(); }
  void triangulate(std::vector<Vec3>& points, std::vector<std::array<int, 3>>& tris) const override;
  std::string describe() const override;
  /// The 8 corners at the current pose (tests, overlap checks).
  std::array<Vec3, 8> corners() const;

 private:
  Vec3 edge_;
  Vec3 e_up_, e_width_, e_normal_;  ///< local axes
  double width_, height_, thickness_;
};

}  // namespace kerf
