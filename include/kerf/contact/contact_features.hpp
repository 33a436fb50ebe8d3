#pragma once
// The optional parts of a contact, applied by every law after its own normal and
// tangential force: linear cohesion and rolling resistance (doc/physics.md).
#include "kerf/contact/contact_batch.hpp"
#include "kerf/contact/rolling_resistance.hpp"

namespace kerf {

/// Lane l, after the law: fn is the law's normal force, k_n its normal tangent stiffness.
/// Writes b.fn[l]. Cohesion is the recoverable linear cohesion F_c = k_c pi a^2 with the
/// contact area of a^2 = R* delta, for either law: it needs no history, so a contact that
/// forms again sticks again. Friction and rolling caps use the law's |F_n| without it:
/// cohesion pulls the grains together but adds no shear strength of its own.
template <ContactFeatures F, int W>
inline void apply_contact_features(ContactBatch<W>& b, int l, double fn, double k_n, double dt) {
  if constexpr (F.cohesion)
    b.fn[l] = fn - b.cohesion_pi[l] * (b.r_eff[l] * b.overlap[l]);
  else
    b.fn[l] = fn;
  if constexpr (F.rolling) rolling_resistance_lane(b, l, k_n, std::abs(fn), dt);
}

}  // namespace kerf
