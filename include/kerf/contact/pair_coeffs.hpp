#pragma once
// Coefficients of one material pair, precomputed once so a contact kernel does a table
// lookup instead of mixing materials per contact.
//
// Mixing rules (doc/physics.md "Material pairs"), for materials i and j:
//   effective modulus   1/E* = (1 - nu_i^2)/E_i + (1 - nu_j^2)/E_j
//   effective shear     1/G* = (2 - nu_i)/G_i + (2 - nu_j)/G_j
//   restitution         e = min(e_i, e_j)     (the lossier surface governs)
//   friction            mu = min(mu_i, mu_j)  (the smoother surface governs; as Yade)
//   linear stiffness    k = 2 k_i k_j / (k_i + k_j)  (same material gives k_i)
// A deck may override restitution, friction and the linear stiffnesses per pair.
#include <optional>
#include <vector>

#include "kerf/contact/material.hpp"

namespace kerf {

struct PairCoeffs {
  double e_star = 0.0;  ///< Pa
  double g_star = 0.0;  ///< Pa
  double restitution = 1.0;
  double friction = 0.0;
  /// beta = ln e / sqrt(ln^2 e + pi^2): -1 < beta <= 0, 0 for e = 1.
  double beta = 0.0;
  /// -2 sqrt(5/6) beta: Hertz-Mindlin damping is damp_hertz * sqrt(S m*).
  double damp_hertz = 0.0;
  /// sqrt(S_t/S_n) = sqrt(4 G*/E*) for Hertz-Mindlin.
  double sqrt_st_over_sn = 0.0;
  double kn = 0.0;  ///< N/m, linear law
  double kt = 0.0;  ///< N/m, linear law
  /// zeta = -beta: linear damping c = 2 zeta sqrt(m* k).
  double zeta = 0.0;
};

struct PairOverride {
  int material_a = -1, material_b = -1;
  std::optional<double> restitution, friction, normal_stiffness, tangential_stiffness;
};

double damping_beta(double restitution);

class PairTable {
 public:
  PairTable() = default;
  PairTable(const MaterialTable& materials, const std::vector<PairOverride>& overrides);
  const PairCoeffs& operator()(int a, int b) const { return table_[static_cast<std::size_t>(a * n_ + b)]; }
  int size() const { return n_; }

 private:
  int n_ = 0;
  std::vector<PairCoeffs> table_;
};

}  // namespace kerf
