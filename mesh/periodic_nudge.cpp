// SPDX-License-Identifier: MIT
/// @file The nudge of the gap policy: a ladder search over 26 directions per sphere.
#include "mesh/periodic_nudge.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numeric>

#include "packer/pair_search.hpp"

namespace packforge::mesh {

bool in_tangency_band(double d, double r, double surface_size, const TangencyBand& band) {
  return d > r * std::cos(band.crossing_angle) && d < r + band.clearance_fraction * surface_size;
}

NudgeResult nudge_off_periodic_features(const Pack& pack, const std::vector<double>& radii,
                                        const std::vector<double>& band_radii,
                                        const std::vector<double>& surface_size, double pair_gap,
                                        const TangencyBand& band) {
  const Domain& domain = pack.domain;
  NudgeResult out;
  out.centres.resize(pack.size());
  for (std::size_t i = 0; i < pack.size(); ++i) out.centres[i] = domain.wrap(pack.centres[i]);
  const auto periodic = domain.periodic_axes();
  if (!periodic[0] && !periodic[1] && !periodic[2]) return out;

  auto in_band = [&](std::size_t i, const Vec3& c) {
    bool bad = false;
    for_each_periodic_feature(domain, c, [&](double d) { bad = bad || in_tangency_band(d, band_radii[i], surface_size[i], band); });
    return bad;
  };
  // The largest move: the band's width, r (1 - cos angle) + clearance.
  double widest = 0;
  for (std::size_t i = 0; i < pack.size(); ++i) {
    if (band_radii[i] > 0) {
      widest = std::max(widest, band_radii[i] * (1 - std::cos(band.crossing_angle)) + band.clearance_fraction * surface_size[i]);
    }
  }
  // Neighbours that a move of at most `widest` could bring within pair_gap, found once.
  std::vector<std::vector<std::uint32_t>> near(pack.size());
  if (pack.size() > 1) {
    PairSearch search(pack, 1.0, pair_gap + 2 * widest);
    search.for_each_pair([&](const NearPair& p) {
      near[p.i].push_back(p.j);
      near[p.j].push_back(p.i);
    });
  }
  // The primitive integer vectors of [-2, 2]^3 (98 directions, about 20 deg apart): the 26 of
  // [-1, 1]^3 first, so that a move along an axis or a diagonal wins a tie of lengths.
  std::vector<Vec3> directions;
  for (int extent = 1; extent <= 2; ++extent)
    for (int x = -extent; x <= extent; ++x)
      for (int y = -extent; y <= extent; ++y)
        for (int z = -extent; z <= extent; ++z) {
          const int largest = std::max({std::abs(x), std::abs(y), std::abs(z)});
          if (largest != extent || std::gcd(std::gcd(std::abs(x), std::abs(y)), std::abs(z)) != 1) continue;
          const Vec3 u{static_cast<double>(x), static_cast<double>(y), static_cast<double>(z)};
          bool moves_only_periodic = true;  // a move along a rigid axis could reach a wall
          for (int a = 0; a < 3; ++a) moves_only_periodic = moves_only_periodic && (u[a] == 0 || periodic[a]);
          if (moves_only_periodic) directions.push_back(u * (1.0 / norm(u)));
        }
  constexpr int kSteps = 16;

  for (std::size_t i = 0; i < pack.size(); ++i) {
    if (band_radii[i] <= 0 || !in_band(i, out.centres[i])) continue;
    const double reach = band_radii[i] * (1 - std::cos(band.crossing_angle)) + band.clearance_fraction * surface_size[i];
    auto allowed = [&](const Vec3& c) {
      for (std::uint32_t j : near[i]) {
        if (radii[j] <= 0) continue;
        const double before = norm(domain.minimum_image(out.centres[j] - out.centres[i]));
        const double after = norm(domain.minimum_image(out.centres[j] - c));
        if (after < std::min(before, radii[i] + radii[j] + pair_gap)) return false;
      }
      return true;
    };
    bool freed = false;
    for (int step = 1; step <= kSteps && !freed; ++step) {
      const double length = reach * step / kSteps;
      for (const Vec3& u : directions) {
        const Vec3 c = domain.wrap(out.centres[i] + u * length);
        if (in_band(i, c) || !allowed(c)) continue;
        out.centres[i] = c;
        out.largest_move = std::max(out.largest_move, length);
        ++out.moved;
        freed = true;
        break;
      }
    }
    if (!freed) ++out.stuck;
  }
  return out;
}

}  // namespace packforge::mesh
