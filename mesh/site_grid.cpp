// SPDX-License-Identifier: MIT
/// @file The grid's cells and the counting sort of the points into them.
#include "mesh/site_grid.hpp"

#include <cmath>

namespace packforge::mesh {

SiteGrid::SiteGrid(const Domain& domain, double min_width, const std::vector<Vec3>& points)
    : periodic_(domain.periodic_axes()), lower_(domain.lower()) {
  const Vec3 e = domain.edge_lengths();
  for (double width = min_width;; width *= 1.25) {
    double total = 1;
    for (int a = 0; a < 3; ++a) {
      cells_[a] = std::max(1, static_cast<int>(std::floor(e[a] / width)));
      width_[a] = e[a] / cells_[a];  // >= width
      total *= cells_[a];
    }
    if (total <= kMaxCells) break;
  }
  // Counting sort by cell.
  std::vector<std::size_t> cell_of(points.size());
  cell_start_.assign(static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2] + 1, 0);
  for (std::size_t k = 0; k < points.size(); ++k) {
    cell_of[k] = flat({cell_along(points[k], 0), cell_along(points[k], 1), cell_along(points[k], 2)});
    ++cell_start_[cell_of[k] + 1];
  }
  for (std::size_t k = 1; k < cell_start_.size(); ++k) cell_start_[k] += cell_start_[k - 1];
  std::vector<std::uint32_t> next(cell_start_.begin(), cell_start_.end() - 1);
  order_.resize(points.size());
  for (std::size_t k = 0; k < points.size(); ++k) order_[next[cell_of[k]]++] = static_cast<std::uint32_t>(k);
}

}  // namespace packforge::mesh
