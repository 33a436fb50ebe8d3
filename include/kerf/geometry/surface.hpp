#pragma once
// Rigid surfaces particles touch: walls (infinite planes) and tools (the analytic blade
// and triangle meshes, kerf/geometry/triangle_mesh.hpp). A surface is a shape at rest
// with prescribed kinematics (kinematics.hpp); the force and torque the particles exert
// on it are accumulated for output.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "kerf/core/vec3.hpp"
#include "kerf/geometry/kinematics.hpp"

namespace kerf {

class TriangleMesh;
class MeshWear;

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
  /// Sets the motion (and, for a rotating one, how far the shape reaches from the axis).
  void set_kinematics(const Kinematics& k);

  /// Moves the surface to its pose at time t. A servo-held wall (servo_wall.hpp) keeps
  /// the pose the engine integrated for it.
  void set_time(double t) {
    time_ = t;
    if (!servo_held_) offset_ = kin_.offset(t);
    if (kin_.rotating()) pose_ = kin_.pose(t);
  }
  /// The time of the pose it is at.
  double time() const { return time_; }
  const Vec3& offset() const { return offset_; }
  /// The pose now (translation only: offset() alone).
  Pose pose() const;
  /// The pose at time t: from the kinematics, or for a servo-held surface its pose now
  /// carried on at its current velocity.
  Pose pose_at(double t) const;
  /// Hands the pose to a servo: from now on only set_pose moves the surface.
  void hold_by_servo() { servo_held_ = true; }
  bool servo_held() const { return servo_held_; }
  /// A servo-held surface's pose and the velocity of its material (contact damping).
  void set_pose(const Vec3& offset, const Vec3& velocity) {
    offset_ = offset;
    kin_.velocity = velocity;
  }

  /// Signed distance from point c to the rest shape displaced by `offset` (negative
  /// inside a solid tool or behind a wall), with the unit normal pointing from the
  /// surface towards c and the nearest surface point.
  virtual double signed_distance(const Vec3& c, const Vec3& offset, Vec3& normal, Vec3& point) const = 0;
  /// The same at any pose: a rotating pose maps c to the rest frame and the answer back.
  double signed_distance_at(const Vec3& c, const Pose& pose, Vec3& normal, Vec3& point) const;
  double signed_distance(const Vec3& c, Vec3& normal, Vec3& point) const {
    if (kin_.rotating()) return signed_distance_at(c, pose_, normal, point);
    return signed_distance(c, offset_, normal, point);
  }
  /// Velocity of the surface material at a point on it: v + omega x (point - centre).
  Vec3 velocity_at(const Vec3& point) const {
    if (!kin_.rotating()) return kin_.velocity;
    return kin_.velocity_at(point, pose_.centre);
  }
  /// Point about which the torque is reported, at the current pose: the shape's own
  /// reference point, or the rotation centre of a rotating surface (so that the power is
  /// F . v + T . omega).
  Vec3 reference_point() const {
    if (kin_.rotating()) return pose_.centre;
    return rest_reference_point() + offset_;
  }
  /// Reference point of the shape at t = 0.
  virtual Vec3 rest_reference_point() const { return Vec3::Zero(); }
  /// Triangulated shape at the current pose for visual output (may be empty).
  void triangulate(std::vector<Vec3>& points, std::vector<std::array<int, 3>>& tris) const;
  /// Triangulated rest shape displaced by `offset`.
  virtual void triangulate_at(const Vec3& offset, std::vector<Vec3>& points,
                              std::vector<std::array<int, 3>>& tris) const = 0;
  /// Largest distance of any point of the shape (at rest) from the line through `centre`
  /// along unit `axis`; infinite for unbounded shapes.
  virtual double reach_from_axis(const Vec3& centre, const Vec3& axis) const = 0;
  /// The triangle mesh of a mesh tool (its contacts go through the mesh loop), else null.
  virtual const TriangleMesh* mesh() const { return nullptr; }
  /// The wear accounting of a mesh tool with tools[].wear, else null.
  virtual MeshWear* wear() { return nullptr; }
  virtual const MeshWear* wear() const { return nullptr; }
  virtual std::string describe() const = 0;

  /// Fastest speed of any point of the surface [m/s].
  double max_speed() const;
  /// An upper bound of how far any point of the surface has moved since time t0 (the
  /// list-rebuild criterion): the translation plus |omega| (t - t0) times the reach.
  double max_shift_since(double t0) const;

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
  double time_ = 0.0;
  Vec3 offset_ = Vec3::Zero();
  bool servo_held_ = false;
  Pose pose_;                ///< current pose, kept up to date for rotating surfaces only
  double axis_reach_ = 0.0;  ///< reach_from_axis of the rotation (rotating surfaces)
};

/// Infinite plane through `point` with unit `normal` pointing into the particle side.
class PlaneWall final : public Surface {
 public:
  PlaneWall(std::string name, std::string key_path, int material, const Vec3& point, const Vec3& normal);
  using Surface::signed_distance;
  double signed_distance(const Vec3& c, const Vec3& offset, Vec3& normal, Vec3& point) const override;
  Vec3 rest_reference_point() const override { return point_; }
  void triangulate_at(const Vec3& offset, std::vector<Vec3>& points,
                      std::vector<std::array<int, 3>>& tris) const override;
  double reach_from_axis(const Vec3& centre, const Vec3& axis) const override;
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
  using Surface::signed_distance;
  double signed_distance(const Vec3& c, const Vec3& offset, Vec3& normal, Vec3& point) const override;
  Vec3 rest_reference_point() const override { return edge_; }
  void triangulate_at(const Vec3& offset, std::vector<Vec3>& points,
                      std::vector<std::array<int, 3>>& tris) const override;
  double reach_from_axis(const Vec3& centre, const Vec3& axis) const override;
  std::string describe() const override;
  /// The 8 corners at the current pose (tests, overlap checks).
  std::array<Vec3, 8> corners() const;
  /// The 8 corners of the rest shape displaced by `offset`: index s*4 + u*2 + w with s
  /// (0 working face, 1 back), u (0 cutting edge, 1 top), w (0 at -width/2, 1 at +width/2).
  std::array<Vec3, 8> corners_at(const Vec3& offset) const;

 private:
  Vec3 edge_;
  Vec3 e_up_, e_width_, e_normal_;  ///< local axes
  double width_, height_, thickness_;
};

}  // namespace kerf
