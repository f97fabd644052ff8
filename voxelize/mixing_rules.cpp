// SPDX-License-Identifier: MIT
/// @file Maxwell-Garnett, Bruggeman and Hashin-Shtrikman formulas with input checks.
#include "voxelize/mixing_rules.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>

#include "packer/errors.hpp"

namespace packforge::voxelize {
namespace {

void check_phase(const Phase& p) {
  if (!(p.conductivity > 0) || !std::isfinite(p.conductivity)) {
    throw ScenarioError(fmt::format("mixing rule: conductivity must be positive, got {}", p.conductivity));
  }
  if (!(p.fraction >= 0 && p.fraction <= 1)) {
    throw ScenarioError(fmt::format("mixing rule: volume fraction must be in [0, 1], got {}", p.fraction));
  }
}

void check_blend(const std::vector<Phase>& phases) {
  if (phases.empty()) throw ScenarioError("mixing rule: no phases");
  double total = 0;
  for (const auto& p : phases) {
    check_phase(p);
    total += p.fraction;
  }
  if (std::abs(total - 1) > 1e-9) {
    throw ScenarioError(fmt::format("mixing rule: volume fractions sum to {}, not 1", total));
  }
}

/// The smallest and largest conductivity of a blend: the bracket of every mixing rule's answer.
std::pair<double, double> conductivity_range(const std::vector<Phase>& phases) {
  const auto [least, most] = std::minmax_element(
      phases.begin(), phases.end(), [](const Phase& a, const Phase& b) { return a.conductivity < b.conductivity; });
  return {least->conductivity, most->conductivity};
}

}  // namespace

double maxwell_garnett(double matrix_conductivity, const std::vector<Phase>& inclusions) {
  check_phase({0, matrix_conductivity});
  double sum = 0, total = 0;
  for (const auto& p : inclusions) {
    check_phase(p);
    total += p.fraction;
    sum += p.fraction * (p.conductivity - matrix_conductivity) / (p.conductivity + 2 * matrix_conductivity);
  }
  if (total >= 1) throw ScenarioError(fmt::format("Maxwell-Garnett: inclusion fraction {} leaves no matrix", total));
  return matrix_conductivity * (1 + 2 * sum) / (1 - sum);
}

double bruggeman(const std::vector<Phase>& phases) {
  check_blend(phases);
  auto [lo, hi] = conductivity_range(phases);
  // The residual sum f_j (k_j - k)/(k_j + 2k) decreases strictly in k, positive at min k_j and
  // negative at max k_j: bisection always converges.
  auto residual = [&](double k) {
    double s = 0;
    for (const auto& p : phases) s += p.fraction * (p.conductivity - k) / (p.conductivity + 2 * k);
    return s;
  };
  for (int it = 0; it < 200 && hi - lo > 1e-15 * hi; ++it) {
    const double mid = 0.5 * (lo + hi);
    (residual(mid) > 0 ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

Bounds hashin_shtrikman_bounds(const std::vector<Phase>& phases) {
  check_blend(phases);
  const auto [kmin, kmax] = conductivity_range(phases);
  auto bound = [&](double k0) {
    double s = 0;
    for (const auto& p : phases) s += p.fraction / (p.conductivity + 2 * k0);
    return 1 / s - 2 * k0;
  };
  return {bound(kmin), bound(kmax)};
}

}  // namespace packforge::voxelize
