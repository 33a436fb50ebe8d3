#include "kerf/setup/clump_setup.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>

#include "kerf/core/error.hpp"
#include "kerf/core/hash.hpp"
#include "kerf/particles/clump_motion.hpp"
#include "kerf/particles/clump_shape.hpp"
#include "kerf/setup/build_simulation.hpp"

namespace kerf {

namespace {

double unit_from(std::uint64_t bits) { return static_cast<double>(bits >> 11) * 0x1.0p-53; }

/// Uniformly random rotation (Shoemake) from three deviates of (seed, gid).
Quat random_rotation(std::uint64_t seed, std::int64_t gid) {
  std::uint64_t s = splitmix64(seed ^ splitmix64(static_cast<std::uint64_t>(gid)));
  const double u1 = unit_from(s = splitmix64(s)), u2 = unit_from(s = splitmix64(s)),
               u3 = unit_from(splitmix64(s));
  const double a = std::sqrt(1.0 - u1), b = std::sqrt(u1), tau = 2.0 * std::numbers::pi;
  return Quat(a * std::sin(tau * u2), a * std::cos(tau * u2), b * std::sin(tau * u3), b * std::cos(tau * u3))
      .normalized();
}

constexpr int kTetrahedronMembers = 4;

}  // namespace

bool clumps_requested(const Deck& deck) {
  return deck.root().sub("particles").sub("clump").str("shape") != "none";
}

void make_clumps(const Deck& deck, Simulation& sim) {
  const DeckView c = deck.root().sub("particles").sub("clump");
  if (c.str("shape") == "none") return;
  ParticleStore& p = sim.particles;
  // Every rank decides together (the particles may all sit on rank 0 still).
  std::int64_t bonded = -1;
  for (std::size_t i = 0; i < p.n_owned(); ++i)
    if (sim.bonds.model.enabled && sim.bonds.model.bondable[static_cast<std::size_t>(p.material[i])])
      bonded = std::max<std::int64_t>(bonded, p.material[i]);
  bonded = sim.comm.max(bonded);
  if (bonded >= 0)
    throw InputError(c.key_path("shape"), "clumps cannot carry bonds, and material '" +
                                              sim.materials.names()[static_cast<std::size_t>(bonded)] +
                                              "' is bondable (bonds.materials): use spheres for bonded rock");
  const ClumpTemplate tpl = clump_template(tetrahedral_clump(c.real("spacing")));
  const auto seed = static_cast<std::uint64_t>(c.integer("seed"));

  ParticleStore spheres = std::move(p);
  p = ParticleStore{};
  p.enable_clumps();
  const std::size_t n = spheres.n_owned();
  p.reserve(kTetrahedronMembers * n);
  for (std::size_t s = 0; s < n; ++s) {
    const double R = spheres.radius[s];
    const double density = sim.materials[spheres.material[s]].density;
    const Quat q = random_rotation(seed, spheres.gid[s]);
    const std::size_t first = p.n_owned();
    for (int m = 0; m < kTetrahedronMembers; ++m) {
      const std::size_t i = p.add_owned(kTetrahedronMembers * spheres.gid[s] + m, spheres.material[s],
                                        tpl.radii[static_cast<std::size_t>(m)] * R, 1.0, spheres.x[s]);
      p.flags[i] = static_cast<std::uint8_t>(spheres.flags[s] | kFlagClump);
      p.body[i] = spheres.gid[s];
      p.body_offset[i] = tpl.offsets[static_cast<std::size_t>(m)] * R;
      p.body_x[i] = spheres.x[s];
      p.body_q[i] = Vec4(q.w(), q.x(), q.y(), q.z());
      p.body_v[i] = spheres.v[s];
      p.body_mass[i] = density * tpl.volume * R * R * R;
      p.body_inertia[i] = density * tpl.inertia * std::pow(R, 5);
    }
    const BodyRange b{first, p.n_owned()};
    place_members(p, b, spheres.omega[s]);
    for (std::size_t i = b.first; i < b.end; ++i) p.set_list_reference(i);
  }
  sim.next_gid *= kTetrahedronMembers;
  sim.n_global *= kTetrahedronMembers;
  derive_particle_masses(sim);  // members: sphere masses, for contact damping and the time step
}

}  // namespace kerf
