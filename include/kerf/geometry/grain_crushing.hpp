#pragma once
// Grain crushing: a grain pressed harder than its material's crushing strength allows
// breaks into fines too small to resolve and leaves the run (doc/physics.md "Grain
// crushing").
//
// The criterion is that of the single-grain crushing test (Jaeger 1967; McDowell and
// Bolton 1998): a grain of diameter d fails when a contact's normal force reaches
// sigma d^2, sigma the grain's strength (crushing_law.hpp: the material's
// `crushing_strength`, or with a Weibull modulus the grain's own). The force is the
// contact law's elastic part at the contact's overlap, so damping in an impact does not
// crush. Each
// owned grain is judged on all its contacts, with grains and with surfaces, on the rank
// that owns it, from the same operations on any rank count.
#include <cstdint>
#include <span>
#include <vector>

#include "kerf/contact/crushing_law.hpp"
#include "kerf/contact/pair_coeffs.hpp"
#include "kerf/core/box.hpp"
#include "kerf/geometry/surface_contacts.hpp"
#include "kerf/particles/pair_list.hpp"
#include "kerf/particles/particle_store.hpp"

namespace kerf {

/// The contact law's elastic normal force at an overlap (Law::elastic_normal_force).
using ElasticNormalForce = double (*)(const PairCoeffs& c, double r_eff, double overlap);

/// Whether the owned grain i may crush: its material has a strength, it is not held in
/// place, not a clump member (a clump breaks as a body, which kerf does not model) and not
/// already marked.
bool can_crush(const ParticleStore& p, std::size_t i, std::span<const CrushingLaw> laws);

/// The owned grains that one of their contacts presses past sigma d^2, in ascending index
/// order, into `crushed` (cleared first). `laws` holds one CrushingLaw per material.
void find_crushed_grains(const ParticleStore& p, const PairList& pairs, const PairTable& table,
                         const Box& box, const SurfaceSet& surfaces,
                         const std::vector<SurfaceList>& surface_lists, std::span<const CrushingLaw> laws,
                         ElasticNormalForce force, std::vector<std::uint32_t>& crushed);

}  // namespace kerf
