// SPDX-License-Identifier: MIT
/// @file Gap sites from the near pairs (PairSearch) and the periodic faces, edges and corners;
/// sizes by a hash grid.
#include "mesh/gap_sizing.hpp"

#include <algorithm>
#include <cmath>

#include "packer/pair_search.hpp"

namespace packforge::mesh {

GapSizing::GapSizing(const Pack& pack, const GapDecision& decision, double element_size, double floor_fraction,
                     double floor_gaps)
    : domain_(pack.domain), h_(element_size), floor_(floor_fraction * element_size), cell_(element_size) {
  if (decision.min_gap > 0) floor_ = std::min(floor_, floor_gaps * decision.min_gap);
  std::vector<Site> found;
  if (pack.size() > 1) {
    PairSearch search(pack, 1.0, 0.5 * h_);
    search.for_each_pair([&](const NearPair& p) {
      const double ri = decision.radii[p.i], rj = decision.radii[p.j];
      if (ri <= 0 || rj <= 0) return;
      const double gap = p.distance - ri - rj;
      if (gap >= 0.5 * h_) return;
      const Vec3 unit = p.displacement * (1.0 / p.distance);
      found.push_back({domain_.wrap(pack.centres[p.i] + unit * (ri + 0.5 * gap)), gap, ri * rj / (ri + rj), floor_});
    });
  }
  // Periodic faces, edges and corners: a sphere whose surface passes within h/2 of the feature,
  // outside it or inside (a cap). Near tangency the separation grows as rho^2 / (2 r) along
  // the feature as between two spheres, so the same size rule applies with r_red = r. These
  // sites take no floor: the gap policy's nudge leaves a sphere this near a feature only where no
  // move freed it, which is rare, and the tetrahedra there are bounded by surfaces on every side
  // (no flip or new node can mend them); pair gaps, thousands of them, keep the floor.
  const auto periodic = domain_.periodic_axes();
  const Vec3 lo = domain_.lower(), up = domain_.upper();
  for (std::size_t i = 0; i < pack.size(); ++i) {
    const double r = decision.radii[i];
    if (r <= 0) continue;
    const Vec3 c = domain_.wrap(pack.centres[i]);
    for (int mask = 1; mask < 8; ++mask) {
      bool usable = true;
      for (int a = 0; a < 3; ++a) usable = usable && (!(mask >> a & 1) || periodic[a]);
      if (!usable) continue;
      for (int ends = 0; ends < 8; ++ends) {
        if (ends & ~mask) continue;  // each feature once
        Vec3 foot = c;
        for (int a = 0; a < 3; ++a) {
          if (mask >> a & 1) foot[a] = (ends >> a & 1) ? up[a] : lo[a];
        }
        const double gap = std::abs(norm(c - foot) - r);
        if (gap >= 0.5 * h_) continue;
        found.push_back({domain_.wrap(foot), gap, r, 0.0});
      }
    }
  }
  for (const auto& s : found) cell_ = std::max(cell_, std::sqrt(s.r_red * std::max(h_ - 2 * s.gap, 0.0)));
  for (const auto& s : found) add(s);
}

std::int64_t GapSizing::key(int i, int j, int k) const {
  return (static_cast<std::int64_t>(i) * 73856093) ^ (static_cast<std::int64_t>(j) * 19349663) ^
         (static_cast<std::int64_t>(k) * 83492791);
}

void GapSizing::add(const Site& site) {
  const Vec3& centre = site.centre;
  const auto index = static_cast<std::uint32_t>(sites_.size());
  sites_.push_back(site);
  grid_.emplace(key(static_cast<int>(std::floor(centre.x / cell_)), static_cast<int>(std::floor(centre.y / cell_)),
                    static_cast<int>(std::floor(centre.z / cell_))),
                index);
}

double GapSizing::size_at(const Vec3& x) const {
  double size = h_;
  if (sites_.empty()) return size;
  const Vec3 p = domain_.wrap(x);
  const int ci = static_cast<int>(std::floor(p.x / cell_)), cj = static_cast<int>(std::floor(p.y / cell_)),
            ck = static_cast<int>(std::floor(p.z / cell_));
  // Sites across a periodic face sit in cells at the other end of the grid: visit the wrapped
  // neighbours too (the grid is in wrapped coordinates).
  const Vec3 e = domain_.edge_lengths();
  const auto periodic = domain_.periodic_axes();
  const int n[3] = {static_cast<int>(std::floor(e.x / cell_)), static_cast<int>(std::floor(e.y / cell_)),
                    static_cast<int>(std::floor(e.z / cell_))};
  auto wrap_cell = [&](int c, int a) {
    if (!periodic[a]) return c;
    if (c < 0) return n[a];
    if (c > n[a]) return 0;
    return c;
  };
  for (int di = -1; di <= 1; ++di)
    for (int dj = -1; dj <= 1; ++dj)
      for (int dk = -1; dk <= 1; ++dk) {
        auto range = grid_.equal_range(key(wrap_cell(ci + di, 0), wrap_cell(cj + dj, 1), wrap_cell(ck + dk, 2)));
        for (auto it = range.first; it != range.second; ++it) {
          const Site& s = sites_[it->second];
          const double rho2 = norm2(domain_.minimum_image(p - s.centre));
          size = std::min(size, std::max(s.floor, 2 * (s.gap + rho2 / (2 * s.r_red))));
        }
      }
  return size;
}

}  // namespace packforge::mesh
