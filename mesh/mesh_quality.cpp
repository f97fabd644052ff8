// SPDX-License-Identifier: MIT
/// @file Dihedral angles and radius ratios of tetrahedra.
#include "mesh/mesh_quality.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace packforge::mesh {
namespace {

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}

}  // namespace

std::array<double, 6> dihedral_cosines(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 p[4] = {a, b, c, d};
  // The angle at edge (i, j) is between the faces containing it, opposite vertices k and l:
  // pi minus the angle between the outward normals of the faces opposite k and l.
  static constexpr int edges[6][4] = {{0, 1, 2, 3}, {0, 2, 1, 3}, {0, 3, 1, 2},
                                      {1, 2, 0, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}};
  std::array<double, 6> cosines{};
  for (int e = 0; e < 6; ++e) {
    const Vec3& pi = p[edges[e][0]];
    const Vec3& pj = p[edges[e][1]];
    const Vec3& pk = p[edges[e][2]];
    const Vec3& pl = p[edges[e][3]];
    const Vec3 edge = pj - pi;
    // Components of (pk - pi) and (pl - pi) normal to the edge; their angle is the dihedral angle.
    const double e2 = norm2(edge);
    const Vec3 u = (pk - pi) - edge * (dot(pk - pi, edge) / e2);
    const Vec3 v = (pl - pi) - edge * (dot(pl - pi, edge) / e2);
    const double denominator = norm(u) * norm(v);
    cosines[e] = denominator > 0 ? std::clamp(dot(u, v) / denominator, -1.0, 1.0) : 1.0;
  }
  return cosines;
}

std::array<double, 6> dihedral_angles(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  std::array<double, 6> angles = dihedral_cosines(a, b, c, d);
  for (double& x : angles) x = std::acos(x);
  return angles;
}

double smallest_dihedral_angle(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const auto cosines = dihedral_cosines(a, b, c, d);
  return std::acos(*std::max_element(cosines.begin(), cosines.end()));
}

double radius_ratio(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u = b - a, v = c - a, w = d - a;
  const double six_volume = dot(u, cross(v, w));
  if (six_volume <= 0) return 0;
  const double area = 0.5 * (norm(cross(u, v)) + norm(cross(u, w)) + norm(cross(v, w)) +
                             norm(cross(c - b, d - b)));
  const double r_in = 0.5 * six_volume / area;  // 3 V / A
  // Circumcentre offset from a: (|u|^2 v x w + |v|^2 w x u + |w|^2 u x v) / (2 u . (v x w)).
  const Vec3 o = (cross(v, w) * norm2(u) + cross(w, u) * norm2(v) + cross(u, v) * norm2(w)) * (1.0 / (2 * six_volume));
  return 3 * r_in / norm(o);
}

QualityReport measure_quality(const TetMesh& mesh) {
  QualityReport q;
  q.tets = mesh.tets.size();
  double sum = 0;
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const auto& v = mesh.tets[t];
    const Vec3 &a = mesh.nodes[v[0]], &b = mesh.nodes[v[1]], &c = mesh.nodes[v[2]], &d = mesh.nodes[v[3]];
    if (tet_volume(mesh, t) <= 0) ++q.inverted;
    // The extreme angles from the extreme cosines (acos decreases): two acos per tetrahedron.
    const auto cosines = dihedral_cosines(a, b, c, d);
    const auto [smallest, largest] = std::minmax_element(cosines.begin(), cosines.end());
    q.min_dihedral_deg = std::min(q.min_dihedral_deg, std::acos(*largest) * 180 / std::numbers::pi);
    q.max_dihedral_deg = std::max(q.max_dihedral_deg, std::acos(*smallest) * 180 / std::numbers::pi);
    const double rho = radius_ratio(a, b, c, d);
    q.min_radius_ratio = std::min(q.min_radius_ratio, rho);
    sum += rho;
    ++q.radius_ratio_histogram[std::min<std::size_t>(9, static_cast<std::size_t>(std::max(0.0, rho) * 10))];
  }
  if (q.tets > 0) q.mean_radius_ratio = sum / static_cast<double>(q.tets);
  return q;
}

}  // namespace packforge::mesh
