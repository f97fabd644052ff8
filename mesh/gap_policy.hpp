// SPDX-License-Identifier: MIT
/// @file The near-contact policy of the mesh stage: which particles are meshed, and at what radius,
/// so that no gap is thinner than the mesh can resolve; and the homogenized binder for the
/// particles below the cutoff.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "mesh/gap_merge.hpp"
#include "mesh/mesh_options.hpp"
#include "mesh/tet_mesh.hpp"
#include "packer/pack.hpp"

namespace packforge::mesh {

/// A material's volume fraction at each step of the policy (fractions of the domain volume).
struct MaterialFraction {
  std::string material;
  double in_pack = 0;   ///< every particle of the pack
  double resolved = 0;  ///< particles at or above the cutoff, original radii
  /// Resolved particles at their meshed (shrunk) radii, plus the necks they own under the merge
  /// policy: the exact target of the mesh.
  double meshed = 0;
  double necks = 0;     ///< the necks' part of meshed (merge policy; 0 under shrink)
  /// (meshed - resolved) / resolved, 0 when nothing is resolved: the change the gap policy made.
  double relative_change = 0;
};

/// What the gap policy decided.
struct GapDecision {
  double min_gap = 0;                  ///< g_min applied, world units
  std::vector<double> radii;           ///< per pack particle: radius to mesh, 0 when not meshed
  /// Per pack particle: centre to mesh (wrapped into a periodic domain), world units; differs from
  /// the pack's where a particle was nudged off a periodic face, edge or corner.
  std::vector<Vec3> centres;
  std::vector<std::int32_t> material;  ///< per pack particle: index into materials (>= 1)
  std::vector<MeshMaterial> materials; ///< [0] the binder (blended when particles were cut off)
  std::vector<MaterialFraction> fractions;  ///< per material, [0] the binder (1 - particles)
  std::size_t shrunk = 0;    ///< particles whose radius was reduced
  std::size_t cut_off = 0;   ///< particles below the cutoff diameter
  std::size_t dropped = 0;   ///< resolved particles that shrank to nothing
  std::size_t nudged = 0;    ///< particles moved off grazing contact with a periodic feature
  std::size_t stuck = 0;     ///< particles near tangency that no move freed (shrunk instead)
  double largest_nudge = 0;  ///< longest such move, world units
  double largest_relative_change = 0;  ///< max over particle materials of |relative_change|

  // The merge policy (empty or 0 under shrink).
  GapPolicy policy = GapPolicy::shrink;  ///< the policy applied
  std::vector<Neck> necks;               ///< one per joined pair, at the meshed radii and centres
  std::vector<std::int32_t> body;        ///< per particle: merged body index, -1 without a neck
  std::size_t bodies = 0;        ///< merged bodies (two or more particles)
  std::size_t largest_body = 0;  ///< particles in the largest merged body
  std::size_t unmerged = 0;      ///< pairs below g_min whose neck was refused (shrunk instead)
  double neck_fraction = 0;      ///< neck radius / smaller radius of its pair, as applied
  /// Pairs closer than this were joined (or, refused, shrunk apart to min_gap), world units.
  double merge_gap = 0;
};

/// Applies the cutoff and the gap policy of @p options (shrink or merge) to @p pack.
///
/// First, each sphere whose surface grazes a periodic face, edge or corner (periodic_nudge.hpp:
/// crossing it at less than 30 degrees, or missing it by less than 0.3 surface elements) is moved
/// by the smallest step that frees it without closing any gap below the largest g_min; moves change
/// no volume. After the shrink (or merge) at the chosen g_min, the spheres in a band at their meshed
/// radii are nudged again, closing no gap below that g_min (up to three rounds of nudge and shrink):
/// of 5 000 spheres at phi 0.4, 12 stay in a band (108 with the first pass alone).
/// Then shrinking solves, in one pass over the near pairs (PairSearch, minimum image), for radii
/// r_i' <= r_i with r_i' + r_j' <= d_ij - g for every pair, sharing each pair's deficit in
/// proportion to the radii; rigid walls need r_i' <= clearance_i - g; a sphere whose surface
/// passes within g/2 of a periodic face, edge or corner (a near-tangency that would leave a sliver
/// disc on the face) is shrunk to clear it by g/2.
/// Under the merge policy the pairs closer than g are joined by necks instead (gap_merge.hpp:
/// plan_merges; the pairs it refuses are shrunk as above), and walls and periodic features are
/// cleared as above. The necks add volume, the shrinking removes some; with the default g_min,
/// when the largest change of a material exceeds max_fraction_change, first the neck fraction is
/// lowered (bisection, towards kSmallestNeckFraction) until the necks alone are within it, then
/// the gap the refused pairs, walls and periodic features are shrunk to (min_gap) is bisected as
/// under shrink; pairs closer than the unreduced g (merge_gap) are still joined.
/// @param pack a well-formed pack (check_well_formed)
/// @param options element_size, min_gap, cutoff_diameter, default_gap_fraction, max_fraction_change
/// @throws ScenarioError for invalid options
GapDecision apply_gap_policy(const Pack& pack, const MeshOptions& options);

/// The thinnest neck the merge policy's volume budget may choose, as a fraction of the smaller
/// radius: below it the binder groove beside the neck wall (a^2 / (2 r_red) thick) gets thinner
/// than the surface elements by far, and the mesh grows slivers there.
inline constexpr double kSmallestNeckFraction = 0.15;

/// The binder blended with unresolved particles: density by volume, heat capacity by mass,
/// conductivity by the Maxwell-Garnett (Maxwell-Eucken) rule for spherical inclusions
/// (k = k_m (1 + 2 S) / (1 - S), S = sum_i f_i (k_i - k_m) / (k_i + 2 k_m)).
/// @param binder properties of the matrix, SI
/// @param inclusions properties of each unresolved material, SI
/// @param fractions volume fraction of each inclusion within the binder region (sum < 1)
MaterialProperties blend_properties(const MaterialProperties& binder,
                                    const std::vector<MaterialProperties>& inclusions,
                                    const std::vector<double>& fractions);

}  // namespace packforge::mesh
