// SPDX-License-Identifier: MIT
/// @file Element quality of a tetrahedral mesh, computed here (gmsh 4.8 has no
/// getElementQualities): dihedral angles and the radius ratio.
#pragma once

#include <array>
#include <cstddef>

#include "mesh/tet_mesh.hpp"

namespace packforge::mesh {

/// Quality figures over all tetrahedra.
struct QualityReport {
  std::size_t tets = 0;
  std::size_t inverted = 0;          ///< tetrahedra with volume <= 0
  double min_dihedral_deg = 180;     ///< smallest dihedral angle, degrees
  double max_dihedral_deg = 0;       ///< largest dihedral angle, degrees
  double min_radius_ratio = 1;       ///< smallest 3 r_in / r_circ (1 for a regular tetrahedron)
  double mean_radius_ratio = 0;
  /// Counts of radius ratios in [0, 0.1), [0.1, 0.2), ..., [0.9, 1].
  std::array<std::size_t, 10> radius_ratio_histogram{};
};

/// The cosines of the six dihedral angles of a tetrahedron (a, b, c, d), in [-1, 1] (1 where an
/// edge or a face is degenerate).
std::array<double, 6> dihedral_cosines(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// The six dihedral angles of a tetrahedron (a, b, c, d), in radians.
std::array<double, 6> dihedral_angles(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// The smallest dihedral angle of (a, b, c, d), radians: the arc cosine of the largest cosine,
/// one acos instead of six (acos is decreasing, so the value is the minimum of dihedral_angles).
double smallest_dihedral_angle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// 3 r_in / r_circ of a tetrahedron: 1 when regular, 0 when flat (Shewchuk's "radius ratio").
double radius_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d);

/// Quality figures of every tetrahedron of @p mesh.
QualityReport measure_quality(const TetMesh& mesh);

}  // namespace packforge::mesh
