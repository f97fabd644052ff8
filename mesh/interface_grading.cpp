// SPDX-License-Identifier: MIT
/// @file The graded size function: a uniform grid of sphere centres (CSR lists), exact minimum over
/// the 27 cells around a point.
#include "mesh/interface_grading.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "mesh/grid_neighbourhood.hpp"

namespace packforge::mesh {

InterfaceGrading::InterfaceGrading(const Pack& pack, const GapDecision& decision, double element_size,
                                   double elements_per_circle, double grading)
    : domain_(pack.domain), h_(element_size), grading_(grading) {
  double largest = 0, smallest_size = h_;
  for (std::size_t i = 0; i < pack.size(); ++i) {
    const double r = decision.radii[i];
    if (r <= 0) continue;
    const double s = std::min(h_, 2 * std::numbers::pi * r / elements_per_circle);
    spheres_.push_back({domain_.wrap(decision.centres[i]), r, s});
    largest = std::max(largest, r);
    smallest_size = std::min(smallest_size, s);
  }
  // A sphere whose centre is farther than `reach` along one axis has its surface farther than
  // (h - s_min) / grading: its size there is at least h, so it cannot lower the minimum.
  const double reach = largest + (h_ - smallest_size) / grading_;
  const Vec3 e = domain_.edge_lengths();
  for (int a = 0; a < 3; ++a) {
    cells_[a] = std::max(1, static_cast<int>(std::floor(e[a] / reach)));
    cell_size_[a] = e[a] / cells_[a];  // >= reach
  }
  // Counting sort of the spheres by cell.
  const std::size_t total = static_cast<std::size_t>(cells_[0]) * cells_[1] * cells_[2];
  std::vector<std::size_t> cell_of(spheres_.size());
  cell_start_.assign(total + 1, 0);
  const Vec3 lo = domain_.lower();
  for (std::size_t k = 0; k < spheres_.size(); ++k) {
    std::array<int, 3> c{};
    for (int a = 0; a < 3; ++a)
      c[a] = std::clamp(static_cast<int>(std::floor((spheres_[k].centre[a] - lo[a]) / cell_size_[a])), 0, cells_[a] - 1);
    cell_of[k] = cell_index(c);
    ++cell_start_[cell_of[k] + 1];
  }
  for (std::size_t k = 0; k < total; ++k) cell_start_[k + 1] += cell_start_[k];
  order_.resize(spheres_.size());
  std::vector<std::uint32_t> next(cell_start_.begin(), cell_start_.end() - 1);
  for (std::size_t k = 0; k < spheres_.size(); ++k) order_[next[cell_of[k]]++] = static_cast<std::uint32_t>(k);
}

std::size_t InterfaceGrading::cell_index(const std::array<int, 3>& c) const {
  return (static_cast<std::size_t>(c[2]) * cells_[1] + c[1]) * cells_[0] + c[0];
}

double InterfaceGrading::size_at(const Vec3& x) const {
  double size = h_;
  if (spheres_.empty()) return size;
  const Vec3 p = domain_.wrap(x);
  const Vec3 lo = domain_.lower();
  std::array<int, 3> home{};
  for (int a = 0; a < 3; ++a)
    home[a] = std::clamp(static_cast<int>(std::floor((p[a] - lo[a]) / cell_size_[a])), 0, cells_[a] - 1);
  const GridNeighbourhood g = grid_neighbourhood(home, cells_, domain_.periodic_axes());
  for (int i = 0; i < g.count[0]; ++i)
    for (int j = 0; j < g.count[1]; ++j)
      for (int k = 0; k < g.count[2]; ++k) {
        const std::size_t cell = cell_index({g.index[0][i], g.index[1][j], g.index[2][k]});
        for (std::uint32_t q = cell_start_[cell]; q < cell_start_[cell + 1]; ++q) {
          const Sphere& s = spheres_[order_[q]];
          const double distance = std::abs(norm(domain_.minimum_image(p - s.centre)) - s.radius);
          size = std::min(size, s.surface_size + grading_ * distance);
        }
      }
  return size;
}

}  // namespace packforge::mesh
