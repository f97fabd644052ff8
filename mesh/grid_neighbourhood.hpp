// SPDX-License-Identifier: MIT
/// @file The cells around a cell of a uniform grid over the domain, as the size fields' site
/// grids search them (gap_sizing, interface_grading): on each axis the cell and its two
/// neighbours, wrapped on a periodic axis and cut at the ends of the others.
#pragma once

#include <algorithm>
#include <array>

namespace packforge::mesh {

/// On each axis a, the distinct cell indices index[a][0 .. count[a]): fewer than three when the
/// grid has fewer than three cells on a periodic axis (a wrapped neighbour would repeat one) or
/// the cell is at an end of a bounded axis.
struct GridNeighbourhood {
  std::array<std::array<int, 3>, 3> index{};
  std::array<int, 3> count{};
};

/// The neighbourhood of cell @p cell in a grid of @p cells per axis.
inline GridNeighbourhood grid_neighbourhood(const std::array<int, 3>& cell, const std::array<int, 3>& cells,
                                            const std::array<bool, 3>& periodic) {
  GridNeighbourhood g;
  for (int a = 0; a < 3; ++a) {
    for (int d = -1; d <= 1; ++d) {
      int n = cell[a] + d;
      if (periodic[a]) {
        n = (n % cells[a] + cells[a]) % cells[a];
      } else if (n < 0 || n >= cells[a]) {
        continue;
      }
      const auto end = g.index[a].begin() + g.count[a];
      if (std::find(g.index[a].begin(), end, n) == end) g.index[a][g.count[a]++] = n;
    }
  }
  return g;
}

}  // namespace packforge::mesh
