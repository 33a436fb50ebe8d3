#pragma once
// Coarse-graining kernel (../shared/PHYSICS.md "Pore water"; doc/physics.md "Coupling").
//
// A particle's volume is spread over the cells with the separable biweight kernel
//   K(s) = 15/16 (1 - s^2)^2,  s = (x - x_p) / b,  |s| < 1,
// of half-width b, a physical length from the deck, so the coarse-grained field does not
// change with the cell size. Each cell receives the exact integral of the kernel over
// its extent (the kernel's antiderivative is a polynomial), so the weights of a particle
// sum to one; on a closed grid edge the part of the kernel beyond the edge goes to the
// edge cell, so no volume is lost through a wall.
#include <cmath>
#include <cstddef>

namespace kerf {

/// Antiderivative of the biweight kernel from -1: 0 at s <= -1, 1 at s >= 1.
inline double biweight_cdf(double s) {
  if (s <= -1.0) return 0.0;
  if (s >= 1.0) return 1.0;
  const double s2 = s * s;
  return 0.5 + 15.0 / 16.0 * s * (1.0 - 2.0 / 3.0 * s2 + 0.2 * s2 * s2);
}

/// 1D weights of a particle at coordinate u (in cells from the grid edge) with kernel
/// half-width b (in cells) over the cells first .. first + count - 1. On a closed axis
/// of n cells the weights are folded into cells 0 and n - 1; `periodic` leaves indices
/// outside [0, n) for the caller to wrap.
struct KernelSpan1D {
  static constexpr int kMax = 16;  ///< support of at most 16 cells per axis
  int first = 0;
  int count = 0;
  double w[kMax] = {};
};

/// Fills `span` in place (the hot loops keep three spans per grain on the stack; a
/// returned copy of the 144-byte struct stalled on store forwarding).
inline void kernel_span_1d(double u, double b, int n, bool periodic, KernelSpan1D& span) {
  int lo = static_cast<int>(std::floor(u - b));
  int hi = static_cast<int>(std::floor(u + b));
  if (!periodic) {
    lo = lo < 0 ? 0 : (lo > n - 1 ? n - 1 : lo);
    hi = hi < 0 ? 0 : (hi > n - 1 ? n - 1 : hi);
  }
  if (hi - lo + 1 > KernelSpan1D::kMax) hi = lo + KernelSpan1D::kMax - 1;
  span.first = lo;
  span.count = hi - lo + 1;
  double left = (!periodic && lo == 0) ? 0.0 : biweight_cdf((lo - u) / b);
  for (int c = lo; c <= hi; ++c) {
    const double right = (!periodic && c == n - 1) ? 1.0 : biweight_cdf((c + 1 - u) / b);
    span.w[c - lo] = right - left;
    left = right;
  }
}

inline KernelSpan1D kernel_span_1d(double u, double b, int n, bool periodic) {
  KernelSpan1D span;
  kernel_span_1d(u, b, n, periodic, span);
  return span;
}

}  // namespace kerf
