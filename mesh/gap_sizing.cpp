// SPDX-License-Identifier: MIT
/// @file Gap sites from the near pairs (PairSearch) and the periodic faces, edges and corners;
/// sizes by a uniform grid of the sites.
#include "mesh/gap_sizing.hpp"

#include <algorithm>
#include <cmath>

#include "mesh/grid_neighbourhood.hpp"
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
  // (the grid stays small when every gap is near h / 2), and coarsened if it would exceed 2^22 cells.
  for (const auto& s : found) cell_ = std::max(cell_, std::sqrt(s.r_red * std::max(h_ - 2 * s.gap, 0.0)));
  periodic_ = domain_.periodic_axes();
  lower_ = domain_.lower();
  const Vec3 e = domain_.edge_lengths();
  for (;;) {
    double total = 1;
    for (int a = 0; a < 3; ++a) {
      cells_[a] = std::max(1, static_cast<int>(std::floor(e[a] / cell_)));
      cell_width_[a] = e[a] / cells_[a];
      total *= cells_[a];
    }
    if (total <= 4194304.0) break;
    cell_ *= 1.25;
  }
  // Counting sort of the sites by cell.
  auto flat = [this](const Vec3& x) {
    return (static_cast<std::size_t>(cell_along(x, 2)) * cells_[1] + cell_along(x, 1)) * cells_[0] + cell_along(x, 0);
  };
  cell_start_.assign(static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2] + 1, 0);
  for (const auto& s : found) ++cell_start_[flat(s.centre) + 1];
  for (std::size_t k = 1; k < cell_start_.size(); ++k) cell_start_[k] += cell_start_[k - 1];
  std::vector<std::uint32_t> next(cell_start_.begin(), cell_start_.end() - 1);
  sites_.resize(found.size());
  for (const auto& s : found) sites_[next[flat(s.centre)]++] = s;
}

int GapSizing::cell_along(const Vec3& x, int a) const {
  return std::clamp(static_cast<int>(std::floor((x[a] - lower_[a]) / cell_width_[a])), 0, cells_[a] - 1);
}

double GapSizing::size_at(const Vec3& x) const {
  double size = h_;
  if (sites_.empty()) return size;
  const Vec3 p = domain_.wrap(x);
  // The neighbouring cells: wrapped on a periodic axis (sites across a periodic face sit at the
  // other end of the grid), cut at the ends of the others.
  const GridNeighbourhood g =
      grid_neighbourhood({cell_along(p, 0), cell_along(p, 1), cell_along(p, 2)}, cells_, periodic_);
  for (int i = 0; i < g.count[0]; ++i)
    for (int j = 0; j < g.count[1]; ++j)
      for (int k = 0; k < g.count[2]; ++k) {
        const std::size_t cell =
            (static_cast<std::size_t>(g.index[2][k]) * cells_[1] + g.index[1][j]) * cells_[0] + g.index[0][i];
        for (std::uint32_t q = cell_start_[cell]; q < cell_start_[cell + 1]; ++q) {
          const Site& s = sites_[q];
          const double rho2 = norm2(domain_.minimum_image(p - s.centre));
          size = std::min(size, std::max(s.floor, 2 * (s.gap + rho2 / (2 * s.r_red))));
        }
      }
  return size;
}

}  // namespace packforge::mesh
