#pragma once
// Small fixed-size vector types. Eigen does the arithmetic; kerf fixes the names.
#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>
#include <cstdint>

namespace kerf {

using Vec3 = Eigen::Vector3d;
using Vec4 = Eigen::Vector4d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;
/// Periodic image offset of a particle copy, in box lengths per axis.
using Int3 = std::array<std::int32_t, 3>;

}  // namespace kerf
