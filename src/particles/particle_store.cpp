#include "kerf/particles/particle_store.hpp"

#include <algorithm>
#include <numbers>
#include <type_traits>

namespace kerf {

void ParticleStore::resize(std::size_t n) {
  const std::size_t old = size();
  // Eigen vectors are not zeroed by value-initialisation: new entries of every Vec3
  // field start at zero like the scalar ones (a dry run never writes fluid_force).
  for_each_field([n, old](const FieldInfo&, auto& column) {
    column.resize(n);
    using T = typename std::decay_t<decltype(column)>::value_type;
    if constexpr (std::is_same_v<T, Vec3> || std::is_same_v<T, Vec4>)
      for (std::size_t i = old; i < n; ++i) column[i].setZero();
  });
  if (n_owned_ > n) n_owned_ = n;
}

void ParticleStore::enable_clumps() {
  if (clumps_) return;
  clumps_ = true;
  const std::size_t n = size();
  body.assign(n, -1);
  body_mass.assign(n, 0.0);
  for (auto* column : {&body_offset, &body_x, &body_v, &body_inertia, &body_x_ref})
    column->assign(n, Vec3::Zero());
  body_q.assign(n, Vec4::Zero());
}

void ParticleStore::reserve(std::size_t n) {
  for_each_field([n](const FieldInfo&, auto& column) { column.reserve(n); });
}

std::size_t ParticleStore::add_owned(std::int64_t id, std::int32_t mat, double r, double m, const Vec3& pos,
                                     const Vec3& vel, const Vec3& w) {
  const std::size_t i = n_owned_;
  resize(i + 1);
  gid[i] = id;
  material[i] = mat;
  flags[i] = kFlagNone;
  radius[i] = r;
  mass[i] = m;
  inv_mass[i] = 1.0 / m;
  inv_inertia[i] = 1.0 / sphere_inertia(m, r);
  x[i] = pos;
  v[i] = vel;
  omega[i] = w;
  f[i].setZero();
  torque[i].setZero();
  x_list_ref[i] = pos;
  image[i] = Int3{0, 0, 0};
  if (clumps_) body[i] = -1;
  n_owned_ = i + 1;
  return i;
}

void ParticleStore::compact_owned(std::span<const std::uint8_t> keep) {
  std::size_t out = 0;
  for (std::size_t i = 0; i < n_owned_; ++i) {
    if (!keep[i]) continue;
    if (out != i) copy_entry(i, out);
    ++out;
  }
  n_owned_ = out;
  resize(out);
}

void ParticleStore::permute_owned(std::span<const std::size_t> order) {
  const std::size_t n = order.size();
  for_each_field([&](const FieldInfo&, auto& column) {
    auto old = column;
    column.resize(n);
    for (std::size_t k = 0; k < n; ++k) column[k] = old[order[k]];
  });
  n_owned_ = n;
}

void ParticleStore::copy_entry(std::size_t from, std::size_t to) {
  for_each_field([from, to](const FieldInfo&, auto& column) { column[to] = column[from]; });
}

std::size_t ParticleStore::bytes_allocated() const {
  std::size_t bytes = 0;
  const_cast<ParticleStore*>(this)->for_each_field(
      [&bytes](const FieldInfo&, auto& column) { bytes += column.capacity() * sizeof(column[0]); });
  return bytes;
}

double sphere_mass(double density, double radius) {
  return density * (4.0 / 3.0) * std::numbers::pi * radius * radius * radius;
}

double sphere_inertia(double mass, double radius) { return 0.4 * mass * radius * radius; }

}  // namespace kerf
