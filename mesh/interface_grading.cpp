// SPDX-License-Identifier: MIT
/// @file The graded size function: exact minimum over the spheres in the 27 grid cells around a
/// point (site_grid).
#include "mesh/interface_grading.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace packforge::mesh {

InterfaceGrading::InterfaceGrading(const Pack& pack, const GapDecision& decision, double element_size,
                                   double elements_per_circle, double grading)
    : domain_(pack.domain), h_(element_size), grading_(grading) {
  std::vector<Sphere> spheres;
  double largest = 0, smallest_size = h_;
  for (std::size_t i = 0; i < pack.size(); ++i) {
    const double r = decision.radii[i];
    if (r <= 0) continue;
    const double s = std::min(h_, 2 * std::numbers::pi * r / elements_per_circle);
    spheres.push_back({domain_.wrap(decision.centres[i]), r, s});
    largest = std::max(largest, r);
    smallest_size = std::min(smallest_size, s);
  }
  // A sphere whose centre is farther than `reach` along one axis has its surface farther than
  // (h - s_min) / grading: its size there is at least h, so it cannot lower the minimum.
  const double reach = largest + (h_ - smallest_size) / grading_;
  std::vector<Vec3> centres;
  for (const auto& s : spheres) centres.push_back(s.centre);
  grid_ = SiteGrid(domain_, reach, centres);
  for (std::uint32_t k : grid_.order()) spheres_.push_back(spheres[k]);
}

double InterfaceGrading::size_at(const Vec3& x) const {
  double size = h_;
  if (spheres_.empty()) return size;
  const Vec3 p = domain_.wrap(x);
  grid_.for_each_range_around(p, [&](std::uint32_t first, std::uint32_t last) {
    for (std::uint32_t q = first; q < last; ++q) {
      const Sphere& s = spheres_[q];
      const double distance = std::abs(norm(domain_.minimum_image(p - s.centre)) - s.radius);
      size = std::min(size, s.surface_size + grading_ * distance);
    }
  });
  return size;
}

}  // namespace packforge::mesh
