// SPDX-License-Identifier: MIT
/// @file Edge removal and 2-3 flips on TetMesh: node-to-tetrahedra incidence, the ring of an
/// edge, the dynamic program over the triangulations of the ring polygon.
#include "mesh/tet_flips.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <functional>
#include <numbers>
#include <optional>
#include <unordered_map>
#include <unordered_set>
#include <vector>

#include "mesh/mesh_quality.hpp"
#include "mesh/sphere_surface_flips.hpp"
#include "packer/errors.hpp"

namespace packforge::mesh {
namespace {

using Tet = std::array<std::uint32_t, 4>;

Vec3 cross(const Vec3& a, const Vec3& b) { return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x}; }

std::uint64_t edge_key(std::uint32_t a, std::uint32_t b) {
  if (a > b) std::swap(a, b);
  return static_cast<std::uint64_t>(a) << 32 | b;
}

std::array<std::uint32_t, 3> face_key(std::uint32_t a, std::uint32_t b, std::uint32_t c) {
  std::array<std::uint32_t, 3> f{a, b, c};
  std::sort(f.begin(), f.end());
  return f;
}
struct FaceHash {
  std::size_t operator()(const std::array<std::uint32_t, 3>& f) const {
    return std::hash<std::uint64_t>{}((static_cast<std::uint64_t>(f[0]) << 42) ^ (static_cast<std::uint64_t>(f[1]) << 21) ^ f[2]);
  }
};

// The ring of an edge holds at most this many tetrahedra for removal: larger rings rarely have a
// better triangulation (Shewchuk 2002, Sec. 3) and the dynamic program is cubic in it.
constexpr int kLargestRing = 7;
// A ring polygon (a closed ring's, or a half ring's on one side of a surface) has at most this many nodes.
constexpr int kLargestPolygon = 8;
// The cavity of a new node holds at most this many tetrahedra.
constexpr std::size_t kLargestCavity = 48;

class Improver {
 public:
  explicit Improver(TetMesh& mesh) : mesh_(mesh), node_tets_(mesh.nodes.size()), alive_(mesh.tets.size(), 1) {
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
      for (auto v : mesh.tets[t]) node_tets_[v].push_back(static_cast<std::uint32_t>(t));
    }
    for (const auto& f : mesh.triangles) {
      for (int k = 0; k < 3; ++k) constrained_.insert(edge_key(f[k], f[(k + 1) % 3]));
      constrained_faces_.insert(face_key(f[0], f[1], f[2]));
    }
  }

  /// Smallest dihedral angle of (a, b, c, d) in radians; -1 unless positively oriented (relative
  /// to the cube of the longest edge, so that a flat tetrahedron is never accepted).
  double quality(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d) const {
    return quality_of(mesh_.nodes[a], mesh_.nodes[b], mesh_.nodes[c], mesh_.nodes[d]);
  }
  static double quality_of(const Vec3& pa, const Vec3& pb, const Vec3& pc, const Vec3& pd) {
    const double six_volume = dot(pb - pa, cross(pc - pa, pd - pa));
    const double longest2 = std::max({norm2(pb - pa), norm2(pc - pa), norm2(pd - pa), norm2(pc - pb), norm2(pd - pb),
                                      norm2(pd - pc)});
    if (!(six_volume > 1e-12 * longest2 * std::sqrt(longest2))) return -1;
    return smallest_dihedral_angle(pa, pb, pc, pd);
  }
  double quality(const Tet& t) const { return quality(t[0], t[1], t[2], t[3]); }
  double quality(std::size_t t) const { return quality(mesh_.tets[t]); }
  bool alive(std::size_t t) const { return alive_[t] != 0; }

  /// A flip found around a tetrahedron: the tetrahedra it removes and those it puts in.
  struct Flip {
    double quality = -1;  // smallest dihedral angle after, radians
    std::vector<std::uint32_t> removed;
    std::vector<Tet> added;  // kNewNode stands for new_node
    // (material, particle) of each added tetrahedron; empty: the region of the removed ones.
    std::vector<std::array<std::int32_t, 2>> added_region;
    bool edge_removal = false;
    std::optional<Vec3> new_node;
  };
  static constexpr std::uint32_t kNewNode = 0xffffffffu;

  /// The best flip of an edge or a face of tetrahedron @p t that raises the smallest angle of the
  /// tetrahedra it replaces; quality -1 when there is none.
  Flip best_flip(std::size_t t) const {
    Flip best;
    const Tet& v = mesh_.tets[t];
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) {
        Flip f = remove_edge(v[i], v[j]);
        if (f.quality > best.quality) best = std::move(f);
      }
    for (int skip = 0; skip < 4; ++skip) {
      Flip f = flip_face(t, skip);
      if (f.quality > best.quality) best = std::move(f);
    }
    return best;
  }

  void apply(Flip flip) {
    if (flip.new_node) {
      const auto index = static_cast<std::uint32_t>(mesh_.nodes.size());
      mesh_.nodes.push_back(*flip.new_node);
      node_tets_.emplace_back();
      for (Tet& n : flip.added) std::replace(n.begin(), n.end(), kNewNode, index);
    }
    if (flip.added_region.empty()) {
      flip.added_region.assign(flip.added.size(), {mesh_.tet_material[flip.removed.front()], mesh_.tet_particle[flip.removed.front()]});
    }
    for (auto t : flip.removed) {
      alive_[t] = 0;
      for (auto v : mesh_.tets[t]) std::erase(node_tets_[v], t);
      free_.push_back(t);
    }
    for (std::size_t k = 0; k < flip.added.size(); ++k) {
      const Tet& n = flip.added[k];
      const auto [material, particle] = flip.added_region[k];
      std::uint32_t t;
      if (!free_.empty()) {
        t = free_.back();
        free_.pop_back();
        mesh_.tets[t] = n;
        mesh_.tet_material[t] = material;
        mesh_.tet_particle[t] = particle;
        alive_[t] = 1;
      } else {
        t = static_cast<std::uint32_t>(mesh_.tets.size());
        mesh_.tets.push_back(n);
        mesh_.tet_material.push_back(material);
        mesh_.tet_particle.push_back(particle);
        alive_.push_back(1);
      }
      for (auto v : n) node_tets_[v].push_back(t);
    }
  }

  /// Drops the slots of removed tetrahedra (every flip adds at least as many as it removes but the
  /// 3-2 flip, which frees one).
  void compact() {
    std::size_t out = 0;
    for (std::size_t t = 0; t < mesh_.tets.size(); ++t) {
      if (!alive_[t]) continue;
      mesh_.tets[out] = mesh_.tets[t];
      mesh_.tet_material[out] = mesh_.tet_material[t];
      mesh_.tet_particle[out] = mesh_.tet_particle[t];
      ++out;
    }
    mesh_.tets.resize(out);
    mesh_.tet_material.resize(out);
    mesh_.tet_particle.resize(out);
    alive_.assign(out, 1);
    free_.clear();
  }


  /// A new node inside tetrahedron @p t, where no flip helps (all four nodes of a sliver on
  /// surfaces, between two triangulations too close for any other connection): the cavity of
  /// tetrahedra around t whose circumspheres hold the node (Bowyer-Watson), never across a
  /// triangle or into another region, shrunk until every face of its boundary sees the node; the
  /// node then moves inside the cavity to raise the smallest angle (compass search). Quality -1
  /// when the smallest angle of the cavity does not rise.
  Flip insert_node(std::size_t t) const {
    Flip out;
    const Tet& v = mesh_.tets[t];
    Vec3 p = (mesh_.nodes[v[0]] + mesh_.nodes[v[1]] + mesh_.nodes[v[2]] + mesh_.nodes[v[3]]) * 0.25;
    std::vector<std::uint32_t> cavity{static_cast<std::uint32_t>(t)};
    auto in_cavity = [&](std::int64_t s) { return std::find(cavity.begin(), cavity.end(), s) != cavity.end(); };
    for (std::size_t k = 0; k < cavity.size() && cavity.size() < kLargestCavity; ++k) {
      for (int i = 0; i < 4; ++i) {
        const std::int64_t nb = neighbour(cavity[k], i);
        if (nb < 0 || in_cavity(nb) || !same_region(static_cast<std::uint32_t>(nb), cavity[k]) ||
            on_triangle(cavity[k], i)) {
          continue;
        }
        if (in_circumsphere(static_cast<std::uint32_t>(nb), p)) cavity.push_back(static_cast<std::uint32_t>(nb));
      }
    }
    // The boundary faces: (tetrahedron, corner opposite the face); the new tetrahedra are those
    // tetrahedra with that corner replaced by the new node.
    std::vector<std::pair<std::uint32_t, int>> faces;
    auto star = [&](const Vec3& x) {
      double q = std::numbers::pi;
      for (const auto& [c, i] : faces) {
        std::array<Vec3, 4> w;
        for (int k = 0; k < 4; ++k) w[k] = k == i ? x : mesh_.nodes[mesh_.tets[c][k]];
        q = std::min(q, quality_of(w[0], w[1], w[2], w[3]));
        if (q < 0) return q;
      }
      return q;
    };
    for (int round = 0;; ++round) {
      faces.clear();
      for (auto c : cavity)
        for (int i = 0; i < 4; ++i) if (!in_cavity(neighbour(c, i))) faces.emplace_back(c, i);
      // A face the node does not see: drop its tetrahedron from the cavity (never t itself).
      std::int64_t blind = -1;
      for (const auto& [c, i] : faces) {
        std::array<Vec3, 4> w;
        for (int k = 0; k < 4; ++k) w[k] = k == i ? p : mesh_.nodes[mesh_.tets[c][k]];
        if (quality_of(w[0], w[1], w[2], w[3]) < 0) {
          blind = c;
          break;
        }
      }
      if (blind < 0) break;
      if (blind == static_cast<std::int64_t>(t) || round > 16) return out;
      std::erase(cavity, static_cast<std::uint32_t>(blind));
      if (!connected(cavity)) return out;
    }
    double before = std::numbers::pi;
    for (auto c : cavity) before = std::min(before, quality(c));
    // Compass search: the node moves by a step in one of the six axis directions when that
    // raises the smallest angle; the step halves when no direction does.
    double q = star(p);
    double step = 0.25 * std::cbrt(std::abs(dot(mesh_.nodes[v[1]] - mesh_.nodes[v[0]],
                                                 cross(mesh_.nodes[v[2]] - mesh_.nodes[v[0]], mesh_.nodes[v[3]] - mesh_.nodes[v[0]])))) +
                  1e-3 * std::sqrt(norm2(mesh_.nodes[v[1]] - mesh_.nodes[v[0]]));
    static const Vec3 axes[6] = {{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
    for (int it = 0; it < 60 && step > 0; ++it) {
      bool moved = false;
      for (const Vec3& u : axes) {
        const Vec3 x = p + u * step;
        const double qx = star(x);
        if (qx > q) {
          p = x;
          q = qx;
          moved = true;
        }
      }
      if (!moved) step *= 0.5;
    }
    if (q <= before + 1e-9) return out;
    Flip made;
    made.removed = cavity;
    for (const auto& [c, i] : faces) {
      Tet n = mesh_.tets[c];
      n[i] = kNewNode;
      made.added.push_back(n);
    }
    // A triangle or a triangle's edge inside the cavity (reached round it) would be lost.
    if (!keeps_constraints(made)) return out;
    made.quality = q;
    made.new_node = p;
    return made;
  }
 private:
  bool same_region(std::uint32_t s, std::uint32_t t) const {
    return mesh_.tet_material[s] == mesh_.tet_material[t] && mesh_.tet_particle[s] == mesh_.tet_particle[t];
  }
  // The tetrahedron across the face of tetrahedron t opposite its corner i, -1 on a boundary.
  std::int64_t neighbour(std::uint32_t t, int i) const {
    const Tet& v = mesh_.tets[t];
    std::array<std::uint32_t, 3> f{};
    int k = 0;
    for (int j = 0; j < 4; ++j) if (j != i) f[k++] = v[j];
    for (auto s : node_tets_[f[0]]) {
      if (s == t) continue;
      const Tet& w = mesh_.tets[s];
      if (std::find(w.begin(), w.end(), f[1]) != w.end() && std::find(w.begin(), w.end(), f[2]) != w.end()) return s;
    }
    return -1;
  }
  // Whether every triangle and triangle edge of the tetrahedra a flip removes is still an edge or
  // a face of those it adds (but the dropped ones, which a surface flip replaces).
  bool keeps_constraints(const Flip& flip, const std::vector<std::uint64_t>& dropped_edges = {},
                         const std::vector<std::array<std::uint32_t, 3>>& dropped_faces = {}) const {
    auto dropped_edge = [&](std::uint64_t e) { return std::find(dropped_edges.begin(), dropped_edges.end(), e) != dropped_edges.end(); };
    auto dropped_face = [&](const std::array<std::uint32_t, 3>& f) {
      return std::find(dropped_faces.begin(), dropped_faces.end(), f) != dropped_faces.end();
    };
    std::unordered_set<std::uint64_t> edges;
    std::unordered_set<std::array<std::uint32_t, 3>, FaceHash> faces;
    for (const Tet& n : flip.added) {
      for (int i = 0; i < 4; ++i) {
        for (int j = i + 1; j < 4; ++j) edges.insert(edge_key(n[i], n[j]));
        faces.insert(face_key(n[(i + 1) % 4], n[(i + 2) % 4], n[(i + 3) % 4]));
      }
    }
    for (auto t : flip.removed) {
      const Tet& v = mesh_.tets[t];
      for (int i = 0; i < 4; ++i) {
        for (int j = i + 1; j < 4; ++j) {
          const std::uint64_t e = edge_key(v[i], v[j]);
          if (constrained_.count(e) && !edges.count(e) && !dropped_edge(e)) return false;
        }
        const auto f = face_key(v[(i + 1) % 4], v[(i + 2) % 4], v[(i + 3) % 4]);
        if (constrained_faces_.count(f) && !faces.count(f) && !dropped_face(f)) return false;
      }
    }
    return true;
  }
  // Whether the face of tetrahedron t opposite its corner i is one of the mesh's triangles.
  bool on_triangle(std::uint32_t t, int i) const {
    const Tet& v = mesh_.tets[t];
    std::array<std::uint32_t, 3> f{};
    int k = 0;
    for (int j = 0; j < 4; ++j) if (j != i) f[k++] = v[j];
    return constrained_faces_.count(face_key(f[0], f[1], f[2])) > 0;
  }
  // Whether x lies strictly inside the circumsphere of tetrahedron t.
  bool in_circumsphere(std::uint32_t t, const Vec3& x) const {
    const Tet& v = mesh_.tets[t];
    const Vec3 a = mesh_.nodes[v[0]];
    const Vec3 u = mesh_.nodes[v[1]] - a, w = mesh_.nodes[v[2]] - a, z = mesh_.nodes[v[3]] - a;
    const double six_volume = dot(u, cross(w, z));
    if (six_volume <= 0) return false;
    const Vec3 o = (cross(w, z) * norm2(u) + cross(z, u) * norm2(w) + cross(u, w) * norm2(z)) * (1.0 / (2 * six_volume));
    return norm2(x - a - o) < norm2(o);
  }
  // Whether the tetrahedra of a cavity are connected through shared faces.
  bool connected(const std::vector<std::uint32_t>& cavity) const {
    if (cavity.empty()) return false;
    std::vector<std::uint32_t> reached{cavity.front()};
    for (std::size_t k = 0; k < reached.size(); ++k) {
      for (int i = 0; i < 4; ++i) {
        const std::int64_t nb = neighbour(reached[k], i);
        if (nb < 0 || std::find(cavity.begin(), cavity.end(), nb) == cavity.end()) continue;
        if (std::find(reached.begin(), reached.end(), nb) == reached.end()) reached.push_back(static_cast<std::uint32_t>(nb));
      }
    }
    return reached.size() == cavity.size();
  }
  bool has_edge(std::uint32_t a, std::uint32_t b) const {
    for (auto t : node_tets_[a]) {
      const Tet& v = mesh_.tets[t];
      if (std::find(v.begin(), v.end(), b) != v.end()) return true;
    }
    return false;
  }

  // Edge removal: the ring p_0 .. p_{n-1} around edge (a, b) becomes, for each triangle (x, y, z)
  // of a triangulation of the ring polygon, the tetrahedra (a, x, y, z) and (b, x, y, z).
  Flip remove_edge(std::uint32_t a, std::uint32_t b) const {
    Flip out;
    if (constrained_.count(edge_key(a, b))) return out;
    std::vector<std::uint32_t> ring;
    for (auto t : node_tets_[a]) {
      const Tet& v = mesh_.tets[t];
      if (std::find(v.begin(), v.end(), b) != v.end()) ring.push_back(t);
    }
    const int n = static_cast<int>(ring.size());
    if (n < 3 || n > kLargestRing) return out;
    for (auto t : ring) if (!same_region(t, ring.front())) return out;
    // Each ring tetrahedron joins two consecutive ring vertices; walk them in order.
    auto others = [&](std::uint32_t t) {
      std::array<std::uint32_t, 2> o{};
      int k = 0;
      for (auto x : mesh_.tets[t]) if (x != a && x != b) o[k++] = x;
      return o;
    };
    std::vector<std::uint32_t> p;
    std::vector<char> used(ring.size(), 0);
    auto first = others(ring[0]);
    p.push_back(first[0]);
    p.push_back(first[1]);
    used[0] = 1;
    while (static_cast<int>(p.size()) < n) {
      bool found = false;
      for (int k = 0; k < n && !found; ++k) {
        if (used[k]) continue;
        const auto o = others(ring[k]);
        if (o[0] == p.back() || o[1] == p.back()) {
          p.push_back(o[0] == p.back() ? o[1] : o[0]);
          used[k] = 1;
          found = true;
        }
      }
      if (!found) return out;  // not a closed ring: the edge is on a surface
    }
    {
      // The last tetrahedron must close the ring from p_{n-1} back to p_0.
      int last = -1;
      for (int k = 0; k < n; ++k) if (!used[k]) last = k;
      const auto o = others(ring[last]);
      if (!((o[0] == p.back() && o[1] == p[0]) || (o[1] == p.back() && o[0] == p[0]))) return out;
    }
    double before = std::numbers::pi;
    for (auto t : ring) before = std::min(before, quality(t));
    const RingTriangulation best = triangulate_ring(a, b, p);
    if (best.quality <= before + 1e-9) return out;
    out.quality = best.quality;
    out.added = best.tets;
    out.removed = ring;
    out.edge_removal = true;
    return out;
  }

  /// A triangulation of a ring polygon around an edge: the smallest dihedral angle of its
  /// tetrahedra (radians, -1 when there is none) and the tetrahedra.
  struct RingTriangulation {
    double quality = -1;
    std::vector<Tet> tets;
  };

  // The triangulation of the polygon p_0 .. p_{n-1} (2 <= n <= kLargestPolygon) round edge
  // (a, b) that maximizes the smallest angle of the tetrahedra (a, x, y, z) and (b, x, y, z) over
  // its triangles (x, y, z), by dynamic programming (Shewchuk 2002, Sec. 3); the tetrahedra
  // (a, b, p_i, p_{i+1}) are the ring's. A diagonal (p_x, p_z) that is an edge elsewhere already
  // makes it fail; the chord (p_0, p_{n-1}) is the caller's (a ring edge when the ring is closed,
  // the new surface edge when it is a half ring).
  RingTriangulation triangulate_ring(std::uint32_t a, std::uint32_t b, const std::vector<std::uint32_t>& p) const {
    RingTriangulation out;
    const int n = static_cast<int>(p.size());
    if (n < 2 || n > kLargestPolygon) return out;
    if (n == 2) {
      out.quality = std::numbers::pi;
      return out;
    }
    // The orientation of (a, x, y, z) for ring positions x < y < z has the sign tau of (a, b, p_0, p_1).
    const Vec3 &pa = mesh_.nodes[a], &pb = mesh_.nodes[b];
    const bool tau = dot(pb - pa, cross(mesh_.nodes[p[0]] - pa, mesh_.nodes[p[1]] - pa)) > 0;
    auto pair_of = [&](int x, int y, int z) {
      const Tet ta = tau ? Tet{a, p[x], p[y], p[z]} : Tet{a, p[x], p[z], p[y]};
      const Tet tb = tau ? Tet{b, p[x], p[z], p[y]} : Tet{b, p[x], p[y], p[z]};
      return std::array<Tet, 2>{ta, tb};
    };
    // q[x][z]: the best smallest angle over triangulations of the sub-polygon p_x .. p_z.
    double q[kLargestPolygon][kLargestPolygon];
    int choice[kLargestPolygon][kLargestPolygon];
    for (int x = 0; x + 1 < n; ++x) q[x][x + 1] = std::numbers::pi;
    for (int span = 2; span < n; ++span)
      for (int x = 0; x + span < n; ++x) {
        const int z = x + span;
        q[x][z] = -1;
        choice[x][z] = -1;
        for (int y = x + 1; y < z; ++y) {
          const double sub = std::min(q[x][y], q[y][z]);
          if (sub <= q[x][z]) continue;
          const auto pair = pair_of(x, y, z);
          const double here = std::min({sub, quality(pair[0]), quality(pair[1])});
          if (here > q[x][z]) {
            q[x][z] = here;
            choice[x][z] = y;
          }
        }
      }
    if (q[0][n - 1] < 0) return out;
    // New edges (p_x, p_z) must not exist elsewhere already (the ring would not be a ball).
    std::vector<std::array<int, 2>> todo{{0, n - 1}};
    while (!todo.empty()) {
      const auto [x, z] = todo.back();
      todo.pop_back();
      if (z - x < 2) continue;
      const int y = choice[x][z];
      if (!(x == 0 && z == n - 1) && has_edge(p[x], p[z])) return RingTriangulation{};
      const auto pair = pair_of(x, y, z);
      out.tets.push_back(pair[0]);
      out.tets.push_back(pair[1]);
      todo.push_back({x, y});
      todo.push_back({y, z});
    }
    out.quality = q[0][n - 1];
    return out;
  }

  // The two nodes of ring tetrahedron t other than a and b.
  std::array<std::uint32_t, 2> others_of(std::uint32_t t, std::uint32_t a, std::uint32_t b) const {
    std::array<std::uint32_t, 2> o{};
    int k = 0;
    for (auto x : mesh_.tets[t]) if (x != a && x != b && k < 2) o[k++] = x;
    return o;
  }

  // The ring polygon from -> .. -> to of the tetrahedra round edge (a, b) on one side of a
  // surface: each joins two consecutive polygon nodes; empty unless they form one chain.
  std::vector<std::uint32_t> half_ring(std::uint32_t a, std::uint32_t b, const std::vector<std::uint32_t>& tets,
                                       std::uint32_t from, std::uint32_t to) const {
    std::vector<std::uint32_t> p{from};
    std::vector<char> used(tets.size(), 0);
    while (p.back() != to) {
      if (p.size() > tets.size()) return {};
      bool found = false;
      for (std::size_t k = 0; k < tets.size() && !found; ++k) {
        if (used[k]) continue;
        const auto o = others_of(tets[k], a, b);
        if (o[0] == p.back() || o[1] == p.back()) {
          p.push_back(o[0] == p.back() ? o[1] : o[0]);
          used[k] = 1;
          found = true;
        }
      }
      if (!found) return {};
    }
    if (p.size() != tets.size() + 1) return {};
    return p;
  }

  static double six_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
    return dot(b - a, cross(c - a, d - a));
  }
  double six_volume(const Tet& t) const {
    return six_volume(mesh_.nodes[t[0]], mesh_.nodes[t[1]], mesh_.nodes[t[2]], mesh_.nodes[t[3]]);
  }

 public:
  /// The flip of surface edge (a, b) between the triangles (a, b, c) and (b, a, d) of region
  /// (material, particle), outward normals, d outside the plane of (a, b, c): the triangles become
  /// (a, d, c) and (d, b, c), and the tetrahedron (a, b, c, d) passes from the outer region to the
  /// inner one. Both half rings of tetrahedra round (a, b) are replaced by the best triangulations of
  /// their ring polygons c .. d (the edge removal of an open ring), so that (a, b) is gone and no
  /// sliver (a, b, c, d) is made. Quality -1 when a side has no valid triangulation, the new edge
  /// (c, d) is an edge of the inner region already, or the volumes of the two regions would not
  /// change by exactly that of (a, b, c, d).
  Flip flip_surface_edge(std::uint32_t a, std::uint32_t b, std::uint32_t c, std::uint32_t d, std::int32_t material,
                         std::int32_t particle) const {
    Flip out;
    std::vector<std::uint32_t> inner, outer;
    for (auto t : node_tets_[a]) {
      const Tet& v = mesh_.tets[t];
      if (std::find(v.begin(), v.end(), b) == v.end()) continue;
      (mesh_.tet_material[t] == material && mesh_.tet_particle[t] == particle ? inner : outer).push_back(t);
    }
    if (inner.empty() || outer.empty()) return out;
    for (auto t : outer) if (!same_region(t, outer.front())) return out;
    // (c, d) may be an edge already, of the fold (a, b, c, d) and of outer tetrahedra round it,
    // where it stays (it becomes a surface edge); an inner one would join the particle across the fold.
    for (auto t : node_tets_[c]) {
      const Tet& v = mesh_.tets[t];
      if (std::find(v.begin(), v.end(), d) != v.end() && !same_region(t, outer.front())) return out;
    }
    const auto p_in = half_ring(a, b, inner, c, d), p_out = half_ring(a, b, outer, c, d);
    if (p_in.size() < 3 || p_out.size() < 2) return out;
    const RingTriangulation t_in = triangulate_ring(a, b, p_in), t_out = triangulate_ring(a, b, p_out);
    if (t_in.quality <= 0 || t_out.quality <= 0) return out;
    // The tetrahedra must tile the two sides again: the inner side grows by (a, b, c, d), the outer
    // one shrinks by it (a triangulation of a non-convex ring polygon can be valid tetrahedron by
    // tetrahedron and still overlap).
    double v_in = 0, v_out = 0, n_in = 0, n_out = 0;
    for (auto t : inner) v_in += six_volume(mesh_.tets[t]);
    for (auto t : outer) v_out += six_volume(mesh_.tets[t]);
    for (const Tet& t : t_in.tets) n_in += six_volume(t);
    for (const Tet& t : t_out.tets) n_out += six_volume(t);
    const double fold = std::abs(six_volume(mesh_.nodes[a], mesh_.nodes[b], mesh_.nodes[c], mesh_.nodes[d]));
    const double tol = 1e-9 * (v_in + v_out);
    if (std::abs(n_in - (v_in + fold)) > tol || std::abs(n_out - (v_out - fold)) > tol) return out;
    out.removed = inner;
    out.removed.insert(out.removed.end(), outer.begin(), outer.end());
    out.added = t_in.tets;
    out.added.insert(out.added.end(), t_out.tets.begin(), t_out.tets.end());
    out.added_region.assign(t_in.tets.size(), {material, particle});
    out.added_region.resize(out.added.size(), {mesh_.tet_material[outer.front()], mesh_.tet_particle[outer.front()]});
    // Every other triangle and triangle edge stays.
    if (!keeps_constraints(out, {edge_key(a, b)}, {face_key(a, b, c), face_key(a, b, d)})) return Flip{};
    out.quality = std::min(t_in.quality, t_out.quality);
    return out;
  }

  /// Makes the sphere patches convex (make_sphere_patches_convex).
  ConvexPatchReport convexify_patches(const std::vector<std::int32_t>& triangle_patch, const std::vector<Vec3>& centres) {
    ConvexPatchReport report;
    auto& triangles = mesh_.triangles;
    // Edge -> its triangles; an edge of more than two (on a curve where surfaces meet) is never flipped.
    struct Sides {
      std::int64_t t[2] = {-1, -1};
      int count = 0;
    };
    std::unordered_map<std::uint64_t, Sides> edges;
    edges.reserve(2 * triangles.size());
    for (std::size_t t = 0; t < triangles.size(); ++t) {
      for (int k = 0; k < 3; ++k) {
        Sides& s = edges[edge_key(triangles[t][k], triangles[t][(k + 1) % 3])];
        if (s.count < 2) s.t[s.count] = static_cast<std::int64_t>(t);
        ++s.count;
      }
    }
    // The patch edge (x, y) as (a, b, c, d, t0, t1): t0 = (a, b, c) and t1 = (b, a, d) in cyclic
    // order; nullopt unless both triangles are of one patch and consistently oriented.
    struct Quad {
      std::uint32_t a, b, c, d;
      std::size_t t0, t1;
    };
    auto quad_of = [&](std::uint64_t key) -> std::optional<Quad> {
      const auto it = edges.find(key);
      if (it == edges.end() || it->second.count != 2) return std::nullopt;
      const auto t0 = static_cast<std::size_t>(it->second.t[0]), t1 = static_cast<std::size_t>(it->second.t[1]);
      if (triangle_patch[t0] < 0 || triangle_patch[t0] != triangle_patch[t1]) return std::nullopt;
      const auto x = static_cast<std::uint32_t>(key >> 32), y = static_cast<std::uint32_t>(key & 0xffffffffu);
      const auto& f = triangles[t0];
      const auto& g = triangles[t1];
      int k = 0;
      while (f[k] == x || f[k] == y) ++k;
      Quad q{f[(k + 1) % 3], f[(k + 2) % 3], f[k], 0, t0, t1};
      int j = 0;
      while (g[j] == x || g[j] == y) ++j;
      q.d = g[j];
      if (g[(j + 1) % 3] != q.b) return std::nullopt;  // t1 must run b -> a
      return q;
    };
    auto reflex = [&](const Quad& q) {
      return is_reflex_edge(mesh_.nodes[q.a], mesh_.nodes[q.b], mesh_.nodes[q.c], mesh_.nodes[q.d]);
    };
    std::vector<std::uint64_t> stack;
    for (const auto& [key, sides] : edges) {
      const auto q = quad_of(key);
      if (!q) continue;
      stack.push_back(key);
      report.reflex_before += reflex(*q);
    }
    std::sort(stack.begin(), stack.end());  // the order of the hash map is not the same everywhere
    auto outward = [&](std::uint32_t a, std::uint32_t b, std::uint32_t c, const Vec3& centre) {
      const Vec3 n = cross(mesh_.nodes[b] - mesh_.nodes[a], mesh_.nodes[c] - mesh_.nodes[a]);
      return dot(n, (mesh_.nodes[a] + mesh_.nodes[b] + mesh_.nodes[c]) * (1.0 / 3.0) - centre) > 0;
    };
    // Each flip strictly increases the volume inside a patch (Lawson's argument on a sphere), so
    // the loop ends; the cap guards against floating-point ties.
    const std::size_t cap = 20 * triangles.size() + 100;
    std::size_t tries = 0;
    while (!stack.empty() && tries++ < cap) {
      const std::uint64_t key = stack.back();
      stack.pop_back();
      const auto q = quad_of(key);
      if (!q || !reflex(*q)) continue;
      const Vec3& centre = centres[static_cast<std::size_t>(triangle_patch[q->t0])];
      if (!outward(q->a, q->d, q->c, centre) || !outward(q->d, q->b, q->c, centre)) continue;
      const std::int32_t particle = mesh_.triangle_particle[q->t0];
      // The inner region: the tetrahedra of that particle (its material from any of them).
      std::int32_t material = -1;
      for (auto t : node_tets_[q->a]) if (mesh_.tet_particle[t] == particle) material = mesh_.tet_material[t];
      if (material < 0) continue;
      Flip flip = flip_surface_edge(q->a, q->b, q->c, q->d, material, particle);
      if (flip.quality < 0) continue;
      apply(std::move(flip));
      ++report.flips;
      // The triangles, their edge map and the constraints.
      const auto [a, b, c, d, t0, t1] = *q;
      triangles[t0] = {a, d, c};
      triangles[t1] = {d, b, c};
      edges.erase(edge_key(a, b));
      edges[edge_key(c, d)] = Sides{{static_cast<std::int64_t>(t0), static_cast<std::int64_t>(t1)}, 2};
      auto move_side = [&](std::uint32_t x, std::uint32_t y, std::size_t from, std::size_t to) {
        Sides& s = edges[edge_key(x, y)];
        for (auto& side : s.t) if (side == static_cast<std::int64_t>(from)) side = static_cast<std::int64_t>(to);
      };
      move_side(a, d, t1, t0);
      move_side(b, c, t0, t1);
      constrained_.erase(edge_key(a, b));
      constrained_.insert(edge_key(c, d));
      constrained_faces_.erase(face_key(a, b, c));
      constrained_faces_.erase(face_key(a, b, d));
      constrained_faces_.insert(face_key(a, d, c));
      constrained_faces_.insert(face_key(d, b, c));
      for (auto next : {edge_key(a, d), edge_key(d, b), edge_key(b, c), edge_key(c, a)}) stack.push_back(next);
    }
    for (const auto& [key, sides] : edges) {
      const auto q = quad_of(key);
      if (q) report.reflex_after += reflex(*q);
    }
    return report;
  }

 private:

  // 2-3 flip of the face of tetrahedron t opposite its corner `skip`: with the neighbour across it,
  // (a, b, c, d) + (a, b, c, e) become (a, b, e, d), (b, c, e, d), (c, a, e, d).
  Flip flip_face(std::size_t t, int skip) const {
    Flip out;
    const Tet& v = mesh_.tets[t];
    std::array<std::uint32_t, 3> f{};
    int k = 0;
    for (int i = 0; i < 4; ++i) if (i != skip) f[k++] = v[i];
    const std::uint32_t d = v[skip];
    std::int64_t other = -1;
    for (auto s : node_tets_[f[0]]) {
      if (s == t) continue;
      const Tet& w = mesh_.tets[s];
      if (std::find(w.begin(), w.end(), f[1]) != w.end() && std::find(w.begin(), w.end(), f[2]) != w.end()) {
        other = s;
        break;
      }
    }
    if (other < 0 || !same_region(static_cast<std::uint32_t>(t), static_cast<std::uint32_t>(other)) ||
        constrained_faces_.count(face_key(f[0], f[1], f[2]))) {
      return out;
    }
    std::uint32_t e = 0;
    for (auto x : mesh_.tets[other]) if (x != f[0] && x != f[1] && x != f[2]) e = x;
    auto [a, b, c] = f;
    if (quality(a, b, c, d) < 0) std::swap(a, b);
    if (has_edge(d, e)) return out;
    const double before = std::min(quality(t), quality(static_cast<std::size_t>(other)));
    const Tet n1{a, b, e, d}, n2{b, c, e, d}, n3{c, a, e, d};
    const double after = std::min({quality(n1), quality(n2), quality(n3)});
    if (after <= before + 1e-9) return out;
    out.quality = after;
    out.removed = {static_cast<std::uint32_t>(t), static_cast<std::uint32_t>(other)};
    out.added = {n1, n2, n3};
    return out;
  }

  TetMesh& mesh_;
  std::vector<std::vector<std::uint32_t>> node_tets_;
  std::vector<char> alive_;
  std::vector<std::uint32_t> free_;
  std::unordered_set<std::uint64_t> constrained_;  // edges of the triangles
  std::unordered_set<std::array<std::uint32_t, 3>, FaceHash> constrained_faces_;  // the triangles
};

}  // namespace

ConvexPatchReport make_sphere_patches_convex(TetMesh& mesh, const std::vector<std::int32_t>& triangle_patch,
                                             const std::vector<Vec3>& centres) {
  verify(triangle_patch.size() == mesh.triangles.size(), "one patch index per triangle");
  Improver improver(mesh);
  const ConvexPatchReport report = improver.convexify_patches(triangle_patch, centres);
  improver.compact();
  return report;
}

FlipReport improve_by_flips(TetMesh& mesh, double target_deg, int passes) {
  FlipReport report;
  const double target = target_deg * std::numbers::pi / 180;
  Improver improver(mesh);
  auto below_target = [&](double* smallest) {
    std::vector<std::pair<double, std::uint32_t>> bad;
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
      if (!improver.alive(t)) continue;
      const double q = improver.quality(t);
      if (smallest) *smallest = std::min(*smallest, q);
      if (q < target) bad.emplace_back(q, static_cast<std::uint32_t>(t));
    }
    std::sort(bad.begin(), bad.end());
    return bad;
  };
  double smallest = std::numbers::pi;
  auto bad = below_target(&smallest);
  report.candidates = bad.size();
  report.min_dihedral_before_deg = smallest * 180 / std::numbers::pi;
  for (int pass = 0; pass < passes && !bad.empty(); ++pass) {
    std::size_t made = 0;
    for (const auto& [q, t] : bad) {
      // A flip may have removed or replaced this tetrahedron (its slot reused) since the sweep.
      if (!improver.alive(t) || improver.quality(t) >= target) continue;
      auto flip = improver.best_flip(t);
      if (flip.quality < 0) flip = improver.insert_node(t);
      if (flip.quality < 0) continue;
      ++(flip.new_node ? report.nodes_inserted : flip.edge_removal ? report.edge_removals : report.face_flips);
      improver.apply(std::move(flip));
      ++made;
    }
    if (made == 0) break;
    bad = below_target(nullptr);
  }
  improver.compact();
  smallest = std::numbers::pi;
  report.remaining = below_target(&smallest).size();
  report.min_dihedral_after_deg = smallest * 180 / std::numbers::pi;
  return report;
}

}  // namespace packforge::mesh
