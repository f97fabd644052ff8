// SPDX-License-Identifier: MIT
/// @file The reflex-edge test of a sphere patch.
#include "mesh/sphere_surface_flips.hpp"

#include <cmath>

namespace packforge::mesh {
namespace {

Vec3 cross(const Vec3& a, const Vec3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

}  // namespace

bool is_reflex_edge(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 n = cross(b - a, c - a);
  const double scale = norm(n) * std::sqrt(norm2(d - a));
  // Relative tolerance: co-planar quadruples (flat patches, exact ties) are not flipped back and forth.
  return dot(n, d - a) > 1e-10 * scale;
}

}  // namespace packforge::mesh
