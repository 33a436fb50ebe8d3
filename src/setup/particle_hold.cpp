#include "kerf/setup/particle_hold.hpp"

#include "kerf/core/error.hpp"
#include "kerf/core/number_text.hpp"

namespace kerf {

std::vector<HoldBox> read_hold_boxes(const Deck& deck) {
  std::vector<HoldBox> boxes;
  for (const DeckView& item : deck.root().sub("particles").items("hold")) {
    HoldBox b{item.vec3("lo"), item.vec3("hi")};
    for (int d = 0; d < 3; ++d)
      if (!(b.hi[d] > b.lo[d])) throw InputError(item.key_path("hi"), "must exceed lo in every component");
    boxes.push_back(b);
  }
  return boxes;
}

std::int64_t hold_particles(const std::vector<HoldBox>& boxes, ParticleStore& p, const Comm& comm) {
  // Per box, then (last) every grain now fixed, once each: one sum over the ranks for both.
  std::vector<std::int64_t> held(boxes.size() + 1, 0);
  for (std::size_t i = 0; i < p.n_owned(); ++i) {
    bool inside = false;
    for (std::size_t k = 0; k < boxes.size(); ++k) {
      const Vec3& x = p.x[i];
      if ((x.array() >= boxes[k].lo.array()).all() && (x.array() < boxes[k].hi.array()).all()) {
        ++held[k];
        inside = true;
      }
    }
    if (inside) {
      p.flags[i] |= kFlagFixed;
      p.v[i] = Vec3::Zero();
      p.omega[i] = Vec3::Zero();
    }
    if (p.flags[i] & kFlagFixed) ++held.back();
  }
  comm.sum_in_place(held);
  for (std::size_t k = 0; k < boxes.size(); ++k)
    if (held[k] == 0)
      throw InputError("particles.hold[" + std::to_string(k) + "]",
                       "holds no particle: no grain's centre lies between lo " + vec_text(boxes[k].lo) +
                           " and hi " + vec_text(boxes[k].hi));
  return held.back();
}

std::int64_t count_held(const ParticleStore& p, const Comm& comm) {
  std::int64_t n = 0;
  for (std::size_t i = 0; i < p.n_owned(); ++i)
    if (p.flags[i] & kFlagFixed) ++n;
  return comm.sum(n);
}

}  // namespace kerf
