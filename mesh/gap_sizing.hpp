// SPDX-License-Identifier: MIT
/// @file A mesh size function that refines thin gaps: between near particles, and between a
/// particle and a periodic face, edge or corner it nearly touches (or crosses shallowly).
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "mesh/gap_policy.hpp"
#include "mesh/site_grid.hpp"
#include "packer/pack.hpp"

namespace packforge::mesh {

/// Target element size near thin gaps, world units, evaluated in O(1) through a uniform grid of
/// the gap sites (CSR lists over the cells that hold sites).
///
/// The tetrahedra bridging a gap of local width w between surface triangles of size s have
/// dihedral angles of order w / s, so the size is held at s = 2 w(rho), where
/// w(rho) = g + rho^2 / (2 r_red) is the separation of the two surfaces at distance rho from the
/// gap's axis (r_red = r_i r_j / (r_i + r_j); r_red = r for a sphere and a face), never above
/// element_size. Between two particles the size is never below a floor, the smaller of
/// floor_fraction * element_size and floor_gaps * g_min: the thinnest gaps (the gap policy
/// leaves hundreds at g_min exactly) then have elements at most floor_gaps times their width,
/// whatever the pack and the gap the volume budget allowed (with the floor at h / 4 alone, a
/// gap of h / 50 had 4.8 deg tetrahedra). Near a periodic face, edge or corner there is no floor.
class GapSizing {
 public:
  /// Elements across the thinnest pair gaps: the floor in units of g_min.
  static constexpr double kFloorGaps = 7;

  /// @param pack the pack (centres), @param decision its meshed radii and min_gap,
  /// @param element_size the global size h, world units
  /// @param floor_fraction the largest floor as a fraction of h
  /// @param floor_gaps the floor in units of decision.min_gap (when that is > 0)
  GapSizing(const Pack& pack, const GapDecision& decision, double element_size, double floor_fraction = 0.25,
            double floor_gaps = kFloorGaps);

  /// The target size at @p x (world units), h away from every gap.
  double size_at(const Vec3& x) const;
  /// Number of gap sites found.
  std::size_t sites() const { return sites_.size(); }

 private:
  struct Site {
    Vec3 centre;
    double gap, r_red;
    double floor;  // the smallest size here, world units
  };
  const Domain& domain_;
  double h_, floor_, cell_;
  SiteGrid grid_;
  std::vector<Site> sites_;  // in grid_.order()
};

}  // namespace packforge::mesh
