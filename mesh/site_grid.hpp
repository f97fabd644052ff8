// SPDX-License-Identifier: MIT
/// @file A uniform grid of points over the domain's box (CSR lists), searched over the 3 x 3 x 3
/// cells around a query point: the lookup of the size fields (gap_sizing, interface_grading).
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "packer/domain.hpp"

namespace packforge::mesh {

/// Cells at least @p min_width wide that divide the domain's edges exactly, so that on a
/// periodic axis the last cell's neighbour is the first (a partial last cell would put a point
/// just across the face two cells away); widened by 1.25 at a time while there would be more
/// than kMaxCells. A caller stores its points' data in order() and reads, for a query point, the
/// ranges of the cells around it.
class SiteGrid {
 public:
  static constexpr double kMaxCells = 4194304;  // 2^22

  SiteGrid() = default;
  /// @param points positions inside the domain's box (wrapped), world units
  SiteGrid(const Domain& domain, double min_width, const std::vector<Vec3>& points);

  /// The points' indices ordered by cell: cell k holds positions [start(k), start(k + 1)) of it.
  const std::vector<std::uint32_t>& order() const { return order_; }

  /// Calls @p visit(first, last) for the position range of each distinct cell around @p x (a
  /// wrapped point): the cell and its two neighbours on each axis, wrapped on a periodic axis and
  /// cut at the ends of the others.
  template <class Visit>
  void for_each_range_around(const Vec3& x, Visit&& visit) const {
    std::array<std::array<int, 3>, 3> index{};
    std::array<int, 3> count{};
    for (int a = 0; a < 3; ++a) {
      const int c = cell_along(x, a);
      for (int d = -1; d <= 1; ++d) {
        int n = c + d;
        if (periodic_[a]) {
          n = (n % cells_[a] + cells_[a]) % cells_[a];
        } else if (n < 0 || n >= cells_[a]) {
          continue;
        }
        // Fewer than three cells on a periodic axis would visit one twice.
        const auto end = index[a].begin() + count[a];
        if (std::find(index[a].begin(), end, n) == end) index[a][count[a]++] = n;
      }
    }
    for (int i = 0; i < count[0]; ++i)
      for (int j = 0; j < count[1]; ++j)
        for (int k = 0; k < count[2]; ++k) {
          const std::size_t cell = flat({index[0][i], index[1][j], index[2][k]});
          visit(cell_start_[cell], cell_start_[cell + 1]);
        }
  }

 private:
  int cell_along(const Vec3& x, int a) const {
    return std::clamp(static_cast<int>(std::floor((x[a] - lower_[a]) / width_[a])), 0, cells_[a] - 1);
  }
  std::size_t flat(const std::array<int, 3>& c) const {
    return (static_cast<std::size_t>(c[2]) * cells_[1] + c[1]) * cells_[0] + c[0];
  }

  std::array<bool, 3> periodic_{};
  Vec3 lower_;
  std::array<int, 3> cells_{1, 1, 1};
  std::array<double, 3> width_{1, 1, 1};
  std::vector<std::uint32_t> cell_start_{0, 0};
  std::vector<std::uint32_t> order_;
};

}  // namespace packforge::mesh
