#pragma once
// The optional parts of a contact, applied by every law after its own normal and
// tangential force: linear cohesion and rolling resistance (doc/physics.md).
#include "kerf/contact/contact_batch.hpp"
#include "kerf/contact/rolling_resistance.hpp"

namespace kerf {

/// Lane l, after the law: fn is the law's normal force, k_n its normal tangent stiffness.
/// Writes b.fn[l]. Cohesion is the recoverable linear cohesion F_c = k_c pi a^2 with the
/// contact area of a^2 = R* delta, plus the DMT pull-off 2 pi Gamma R*, constant while
/// the grains touch, for either law. Neither needs history, so a contact that forms again
/// sticks again. The linear term vanishes with the overlap, the DMT one does not: it is
/// the one that gives a bed of lightly loaded grains a macroscopic cohesion. Friction and
/// rolling caps use the law's |F_n| without them: cohesion pulls the grains together but
/// adds no shear strength of its own.
template <ContactFeatures F, int W>
[[gnu::always_inline]] inline void apply_contact_features(ContactBatch<W>& b, int l, double fn, double k_n,
                                                          double dt) {
  if constexpr (F.cohesion)
    b.fn[l] = fn - b.cohesion_pi[l] * (b.r_eff[l] * b.overlap[l]) - b.pull_off_2pi[l] * b.r_eff[l];
  else
    b.fn[l] = fn;
  if constexpr (F.rolling) rolling_resistance_lane(b, l, k_n, std::abs(fn), dt);
}

}  // namespace kerf
