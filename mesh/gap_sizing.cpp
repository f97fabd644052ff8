// SPDX-License-Identifier: MIT
/// @file Gap sites from the near pairs (PairSearch) and the periodic faces, edges and corners;
/// sizes by a uniform grid of the sites.
#include "mesh/gap_sizing.hpp"

#include <algorithm>
#include <cmath>

#include "packer/pair_search.hpp"

namespace packforge::mesh {

GapSizing::GapSizing(const Pack& pack, const GapDecision& decision, double element_size, double floor_fraction,
                     double floor_gaps)
    : domain_(pack.domain), h_(element_size), floor_(floor_fraction * element_size), cell_(0.25 * element_size) {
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
  // Cells at least as wide as the largest reach sqrt(r_red (h - 2 g)) of a site: beyond it
  // rho^2 >= r_red (h - 2 g), so the site's size 2 (g + rho^2 / (2 r_red)) >= h cannot lower the
  // minimum, and the 27 cells around a point see every site that can. No narrower than h / 4
  // (the grid stays small when every gap is near h / 2); SiteGrid coarsens it past 2^22 cells.
  for (const auto& s : found) cell_ = std::max(cell_, std::sqrt(s.r_red * std::max(h_ - 2 * s.gap, 0.0)));
  std::vector<Vec3> centres;
  for (const auto& s : found) centres.push_back(s.centre);
  grid_ = SiteGrid(domain_, cell_, centres);
  for (std::uint32_t k : grid_.order()) sites_.push_back(found[k]);
}

double GapSizing::size_at(const Vec3& x) const {
  double size = h_;
  if (sites_.empty()) return size;
  const Vec3 p = domain_.wrap(x);
  // The sites in the cells around p (across a periodic face too).
  grid_.for_each_range_around(p, [&](std::uint32_t first, std::uint32_t last) {
    for (std::uint32_t q = first; q < last; ++q) {
      const Site& s = sites_[q];
      const double rho2 = norm2(domain_.minimum_image(p - s.centre));
      size = std::min(size, std::max(s.floor, 2 * (s.gap + rho2 / (2 * s.r_red))));
    }
  });
  return size;
}

}  // namespace packforge::mesh
