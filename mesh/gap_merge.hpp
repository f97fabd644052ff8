// SPDX-License-Identifier: MIT
/// @file The "merge" gap policy's geometry: which near pairs are joined by a neck, the necks'
/// exact volumes, and the merged bodies (connected components of the necks). No meshing library.
///
/// A neck joins particles i and j whose surface gap d - r_i - r_j is below g_min: the cylinder of
/// radius a = f min(r_i, r_j) on the segment between their centres, less the two spheres. Where
/// the cylinder meets a sphere the binder sees an angle of 90 deg + asin(a / r) (the sphere's
/// tangent against the cylinder wall), not the near-zero wedge of two touching spheres, and the
/// binder next to the neck wall is g + a^2 / (2 r_red) thick (r_red = r_i r_j / (r_i + r_j)).
///
/// The neck belongs to one particle, its owner (the larger; the lower index on a tie): the
/// owner's body is its sphere and the neck, and the other particle keeps its whole sphere, so the
/// split between the two particle tags is the other sphere's surface inside the neck (a cap of
/// area 2 pi r (r - sqrt(r^2 - a^2)), about pi a^2). Between particles of different materials that
/// cap is the material interface (an AP/Al contact); within one material it is no interface.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "packer/pack.hpp"
#include "packer/vec3.hpp"

namespace packforge::mesh {

/// A neck of the merge policy.
struct Neck {
  std::uint32_t owner = 0;  ///< particle whose body holds the neck (pack index)
  std::uint32_t other = 0;  ///< the particle the neck ends on (pack index)
  /// Minimum image of c_other - c_owner at the meshed centres, world units.
  Vec3 axis;
  double radius = 0;  ///< a, world units
  double volume = 0;  ///< of the cylinder outside both spheres, world units cubed
};

/// The volume of the cylinder of radius @p a on the segment between two sphere centres at
/// distance @p d, outside both spheres (radii @p ri, @p rj), world units cubed:
/// pi a^2 d - V_i - V_j with V = (2 pi / 3) (r^3 - (r^2 - a^2)^(3/2)), the part of the cylinder
/// inside one sphere on the far side of its centre's cross-section (exact when the spheres do not
/// overlap; for a slight overlap it is the neck less the lens, which lies inside the cylinder).
/// @pre 0 < a < min(ri, rj), d > max(ri, rj)
double neck_volume(double ri, double rj, double d, double a);

/// Whether @p x (relative to the owner's centre, world units) lies in the neck's cylinder,
/// ignoring the spheres: 0 <= x.u <= |axis| and distance to the axis <= radius.
bool in_neck_cylinder(const Neck& neck, const Vec3& x);

/// A near pair offered to the merge policy: particles i and j, minimum-image centre distance.
struct MergeCandidate {
  std::uint32_t i = 0, j = 0;
  double distance = 0;
};

/// Which near pairs the merge policy joins.
struct MergePlan {
  std::vector<MergeCandidate> joined;    ///< pairs that get a neck
  std::vector<MergeCandidate> unmerged;  ///< pairs below g_min whose neck was refused: shrunk instead
};

/// Chooses the pairs to join among @p pairs: every pair of meshed particles (radius > 0) with
/// surface gap below @p min_gap, taken in order of increasing gap, is joined unless its neck
/// (radius @p neck_fraction min(r_i, r_j)) would
/// - pass within min_gap of a third sphere (the neck would cut it), or
/// - meet another neck on one of its spheres: the two necks' circles on that sphere must be apart
///   by half their angular radii again (asin(a / r) each), so that the binder between them is a
///   band, not a sliver, or
/// - come within a + g_min of a periodic face plane (bodies cross periodic faces through their
///   spheres only: a face cutting a neck's wall or its junctions with the spheres gave
///   OpenCASCADE edges of large tolerance).
/// A refused pair is in MergePlan::unmerged (the caller shrinks it, as the shrink policy would).
/// @param pack the pack at the meshed centres (domain, centres)
/// @param radii per particle, the radius to mesh (0: not meshed), world units
/// @param pairs candidate pairs (minimum image), any order
/// @param min_gap g_min, world units
/// @param neck_fraction f in a = f min(r_i, r_j)
MergePlan plan_merges(const Pack& pack, const std::vector<double>& radii, const std::vector<MergeCandidate>& pairs,
                      double min_gap, double neck_fraction);

/// The necks of @p joined at radii @p radii (after any shrinking) and @p pack's centres.
std::vector<Neck> build_necks(const Pack& pack, const std::vector<double>& radii,
                              const std::vector<MergeCandidate>& joined, double neck_fraction);

/// The merged bodies: connected components of the necks (union-find with path halving).
struct MergedBodies {
  std::vector<std::int32_t> body;  ///< per particle: body index, -1 for a particle with no neck
  std::size_t count = 0;           ///< bodies of two or more particles
  std::size_t largest = 0;         ///< particles in the largest body
};

/// The bodies that @p necks make of @p particle_count particles; body indices in order of each
/// body's smallest particle index.
MergedBodies merged_bodies(std::size_t particle_count, const std::vector<Neck>& necks);

}  // namespace packforge::mesh
