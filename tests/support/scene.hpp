#pragma once
// A small simulation built in a test: a deck (YAML text) for materials, walls, tools and
// controls, plus spheres placed by the test; advanced by the real step loop.
#include <memory>
#include <string>
#include <vector>

#include "engine.hpp"
#include "kerf/core/deck.hpp"
#include "kerf/setup/bond_setup.hpp"
#include "kerf/setup/build_simulation.hpp"
#include "kerf/setup/clump_setup.hpp"
#include "kerf/setup/deck_schema.hpp"
#include "kerf/setup/particle_input.hpp"

namespace kerf::test {

struct Sphere {
  Vec3 x = Vec3::Zero();
  double radius = 1e-3;
  Vec3 v = Vec3::Zero();
  Vec3 omega = Vec3::Zero();
  std::uint8_t flags = 0;
};

class Scene {
 public:
  Scene(const std::string& yaml, const std::vector<Sphere>& spheres,
        const std::vector<std::string>& overrides = {})
      : deck_(Deck::from_string(yaml, overrides, run_deck_schema())) {
    configure_simulation(deck_, Comm(MPI_COMM_WORLD), sim_);
    const int mat = sim_.materials.id(deck_.root().sub("particles").str("material"));
    if (sim_.comm.root()) {
      std::int64_t gid = 0;
      for (const Sphere& s : spheres) {
        const std::size_t i = sim_.particles.add_owned(gid++, mat, s.radius, 1.0, s.x, s.v, s.omega);
        sim_.particles.flags[i] = s.flags;
      }
    }
    sim_.n_global = static_cast<std::int64_t>(spheres.size());
    sim_.next_gid = sim_.n_global;
    derive_particle_masses(sim_);
    configure_bonds(deck_, sim_);
    make_clumps(deck_, sim_);
    finalize_particle_dependent(deck_, sim_);
    finalize_bonds(deck_, sim_);
    sim_.steps_to_run = requested_steps(deck_, sim_.dt());
    engine_ = std::make_unique<Engine>(sim_);
    engine_->start();
  }

  Simulation& sim() { return sim_; }
  Engine& engine() { return *engine_; }
  double dt() const { return sim_.dt(); }
  void run(std::int64_t steps) {
    for (std::int64_t k = 0; k < steps; ++k) engine_->step();
  }
  /// Index of the owned particle with this gid (single-rank scenes).
  std::size_t index(std::int64_t gid) const {
    for (std::size_t i = 0; i < sim_.particles.n_owned(); ++i)
      if (sim_.particles.gid[i] == gid) return i;
    return static_cast<std::size_t>(-1);
  }

 private:
  Deck deck_;
  Simulation sim_;
  std::unique_ptr<Engine> engine_;
};

}  // namespace kerf::test
