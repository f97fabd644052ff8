// SPDX-License-Identifier: MIT
/// @file Small moves of particles away from grazing contact with the faces, edges and corners of
/// a periodic domain, part of the gap policy: a move changes no volume.
#pragma once

#include <cstddef>
#include <vector>

#include "packer/pack.hpp"

namespace packforge::mesh {

/// When a sphere and a periodic feature (face plane, edge line, corner point) are too close to
/// tangency for the mesh: the band of centre distances d to the feature that is refused.
struct TangencyBand {
  /// A sphere that crosses a feature crosses it at this angle at least, radians: d <= r cos(angle).
  /// A face cut at a grazing angle leaves a binder (or particle) wedge of that angle, which no
  /// tetrahedron can fill with larger dihedral angles.
  double crossing_angle = 0.5236;  // 30 degrees
  /// A sphere that misses a feature misses it by this fraction of its surface element size
  /// min(h, 2 pi r / n) at least: d >= r + clearance_fraction * size.
  double clearance_fraction = 0.3;
};

/// Whether a centre at distance @p d from a feature is in the refused band of a sphere of radius
/// @p r whose surface elements have size @p surface_size (world units).
bool in_tangency_band(double d, double r, double surface_size, const TangencyBand& band);

/// What nudge_off_periodic_features did.
struct NudgeResult {
  std::vector<Vec3> centres;  ///< per particle, world units (unmoved ones as in the pack)
  std::size_t moved = 0;      ///< particles moved
  std::size_t stuck = 0;      ///< particles in a band that no allowed move takes out of it
  double largest_move = 0;    ///< world units
};

/// Moves each resolved sphere that is in the tangency band of a periodic feature by the smallest
/// displacement, among 98 directions (the primitive integer vectors of [-2, 2]^3) and a ladder of
/// 16 lengths up to the band width, that takes it
/// out of every band without bringing it closer than r_i + r_j + @p pair_gap to any neighbour it
/// was farther from (and without bringing it closer at all to one it was already nearer to).
/// Spheres that no move frees are left in place ("stuck": the shrink rule then clears them).
/// Rigid walls are not features here (the wall rule of the gap policy shrinks instead).
/// @param pack the pack (centres, domain)
/// @param radii per particle, the radius r_i in the neighbour test (0: not meshed), world units
/// @param band_radii per particle, the radius in the band test (the radius to mesh, <= radii)
/// @param surface_size per particle, its surface element size, world units
/// @param pair_gap the smallest gap a move may leave to a neighbour, world units
NudgeResult nudge_off_periodic_features(const Pack& pack, const std::vector<double>& radii,
                                        const std::vector<double>& band_radii,
                                        const std::vector<double>& surface_size, double pair_gap,
                                        const TangencyBand& band = {});

/// Calls visit(d) with the distance from @p centre to every periodic face plane, edge line and
/// corner point of @p domain (the faces at both ends of each periodic axis and their meets).
template <class Visit>
void for_each_periodic_feature(const Domain& domain, const Vec3& centre, Visit&& visit) {
  const auto periodic = domain.periodic_axes();
  const Vec3 lo = domain.lower(), up = domain.upper();
  for (int mask = 1; mask < 8; ++mask) {
    bool usable = true;
    for (int a = 0; a < 3; ++a) usable = usable && (!(mask >> a & 1) || periodic[a]);
    if (!usable) continue;
    for (int ends = 0; ends < 8; ++ends) {
      bool canonical = true;  // each feature once: ends bits only on the axes in mask
      for (int a = 0; a < 3; ++a) canonical = canonical && ((mask >> a & 1) || !(ends >> a & 1));
      if (!canonical) continue;
      double d2 = 0;
      for (int a = 0; a < 3; ++a) {
        if (!(mask >> a & 1)) continue;
        const double d = (ends >> a & 1) ? up[a] - centre[a] : centre[a] - lo[a];
        d2 += d * d;
      }
      visit(std::sqrt(d2));
    }
  }
}

}  // namespace packforge::mesh
