// SPDX-License-Identifier: MIT
/// @file Lawson flips on a sphere patch: an edge map, a work stack, the reflex test of
/// mesh/sphere_surface_flips.hpp.
#include "sphere_patch_lawson.hpp"

#include <algorithm>
#include <map>
#include <utility>

#include "mesh/sphere_surface_flips.hpp"

namespace packforge::mesh::testing {
namespace {

Vec3 cross(const Vec3& a, const Vec3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

using Edge = std::pair<std::uint32_t, std::uint32_t>;
Edge key(std::uint32_t a, std::uint32_t b) { return std::minmax(a, b); }

// The corner of triangle t opposite to edge (a, b).
int opposite_corner(const std::array<std::uint32_t, 3>& t, std::uint32_t a, std::uint32_t b) {
  for (int k = 0; k < 3; ++k) if (t[k] != a && t[k] != b) return k;
  return -1;
}

}  // namespace

std::size_t make_sphere_patch_convex(const std::vector<Vec3>& nodes, std::vector<std::array<std::uint32_t, 3>>& triangles,
                                     const Vec3& centre) {
  std::map<Edge, std::array<std::int64_t, 2>> edges;  // edge -> its triangles (-1: none)
  auto attach = [&](std::size_t t) {
    const auto& f = triangles[t];
    for (int k = 0; k < 3; ++k) {
      auto [it, inserted] = edges.try_emplace(key(f[k], f[(k + 1) % 3]), std::array<std::int64_t, 2>{-1, -1});
      (it->second[0] < 0 ? it->second[0] : it->second[1]) = static_cast<std::int64_t>(t);
    }
  };
  auto detach = [&](std::size_t t) {
    const auto& f = triangles[t];
    for (int k = 0; k < 3; ++k) {
      auto it = edges.find(key(f[k], f[(k + 1) % 3]));
      for (auto& side : it->second) if (side == static_cast<std::int64_t>(t)) side = -1;
      if (it->second[0] < 0 && it->second[1] < 0) edges.erase(it);
      else if (it->second[0] < 0) std::swap(it->second[0], it->second[1]);
    }
  };
  for (std::size_t t = 0; t < triangles.size(); ++t) attach(t);

  std::vector<Edge> stack;
  for (const auto& [e, sides] : edges) if (sides[1] >= 0) stack.push_back(e);
  auto outward = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c) {
    const Vec3 n = cross(nodes[b] - nodes[a], nodes[c] - nodes[a]);
    return dot(n, (nodes[a] + nodes[b] + nodes[c]) * (1.0 / 3.0) - centre) > 0;
  };
  std::size_t flips = 0;
  // Each flip removes a reflex edge and, on a sphere, strictly increases the volume enclosed by
  // the patch with the centre, so the loop ends; the cap guards against floating-point ties.
  const std::size_t cap = 20 * triangles.size() + 100;
  while (!stack.empty() && flips < cap) {
    const Edge e = stack.back();
    stack.pop_back();
    auto it = edges.find(e);
    if (it == edges.end() || it->second[1] < 0) continue;
    const auto t0 = static_cast<std::size_t>(it->second[0]), t1 = static_cast<std::size_t>(it->second[1]);
    // Orient so that t0 = (a, b, c) and t1 = (b, a, d).
    const auto& f0 = triangles[t0];
    const int kc = opposite_corner(f0, e.first, e.second);
    const std::uint32_t c = f0[kc], a = f0[(kc + 1) % 3], b = f0[(kc + 2) % 3];
    const std::uint32_t d = triangles[t1][opposite_corner(triangles[t1], a, b)];
    if (!is_reflex_edge(nodes[a], nodes[b], nodes[c], nodes[d])) continue;
    if (edges.count(key(c, d))) continue;                     // the new edge exists already
    if (!outward(a, d, c) || !outward(d, b, c)) continue;     // the flip would fold a triangle
    detach(t0);
    detach(t1);
    triangles[t0] = {a, d, c};
    triangles[t1] = {d, b, c};
    attach(t0);
    attach(t1);
    ++flips;
    for (Edge next : {key(a, d), key(d, b), key(b, c), key(c, a)}) stack.push_back(next);
  }
  return flips;
}

}  // namespace packforge::mesh::testing
