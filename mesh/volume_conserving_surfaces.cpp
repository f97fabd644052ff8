// SPDX-License-Identifier: MIT
/// @file Volume-conserving particle surfaces: interface nodes moved outward by a multiple of their
/// chord sag, solved per particle for the exact sphere volume, within the mesh's quality bounds.
#include "mesh/volume_conserving_surfaces.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <span>
#include <unordered_map>

#include "mesh/mesh_quality.hpp"
#include "packer/errors.hpp"
#include "packer/pack_measures.hpp"

namespace packforge::mesh {
namespace {

constexpr double kDegree = std::numbers::pi / 180;
/// Rounds of holding back the nodes of failing tetrahedra before alpha is halved instead.
constexpr int kHoldBackRounds = 4;
/// Largest factor by which the others' alpha may grow once some nodes are held back.
constexpr double kLargestAlphaGrowth = 2.0;
/// Cap on the in-plane factor R / rho of a cap-circle node (rho >= R / 2 at crossings steeper
/// than 30 deg, which the gap policy's nudge ensures; a flatter one moves less than first order).
constexpr double kLargestInPlaneFactor = 2.0;

/// Items grouped by a key in 0..keys-1, in compressed rows: items of key k are
/// item[start[k] .. start[k+1]).
struct Rows {
  std::vector<std::uint32_t> start, item;
  auto row(std::size_t k) const {
    return std::span<const std::uint32_t>(item.data() + start[k], start[k + 1] - start[k]);
  }
};

template <class KeysOf>
Rows group_rows(std::size_t keys, std::size_t items, KeysOf&& keys_of) {
  Rows rows;
  rows.start.assign(keys + 1, 0);
  for (std::size_t i = 0; i < items; ++i) keys_of(i, [&](std::size_t k) { ++rows.start[k + 1]; });
  for (std::size_t k = 0; k < keys; ++k) rows.start[k + 1] += rows.start[k];
  rows.item.resize(rows.start[keys]);
  std::vector<std::uint32_t> fill(rows.start.begin(), rows.start.end() - 1);
  for (std::size_t i = 0; i < items; ++i) {
    keys_of(i, [&](std::size_t k) { rows.item[fill[k]++] = static_cast<std::uint32_t>(i); });
  }
  return rows;
}

double signed_volume(const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d) {
  const Vec3 u = b - a, v = c - a, w = d - a;
  return (u.x * (v.y * w.z - v.z * w.y) - u.y * (v.x * w.z - v.z * w.x) + u.z * (v.x * w.y - v.y * w.x)) / 6.0;
}

/// Union-find over the periodic pairs: nodes related by translations across the faces.
class PeriodicGroups {
 public:
  explicit PeriodicGroups(const TetMesh& mesh) {
    for (const auto& p : mesh.periodic_pairs) unite(p.slave, p.master);
    for (const auto& [node, parent] : parent_) members_[find(node)].push_back(node);
    for (auto& [root, list] : members_) std::sort(list.begin(), list.end());
  }
  /// The nodes translated from @p node (itself included), sorted; just @p node when unpaired.
  std::vector<std::uint32_t> members(std::uint32_t node) {
    if (!parent_.count(node)) return {node};
    return members_.at(find(node));
  }

 private:
  std::uint32_t find(std::uint32_t n) {
    auto it = parent_.find(n);
    if (it == parent_.end()) return parent_[n] = n;
    while (it->second != n) {
      const std::uint32_t up = it->second;
      const std::uint32_t grand = parent_[up];
      it->second = grand;  // path halving
      n = grand;
      it = parent_.find(n);
    }
    return n;
  }
  void unite(std::uint32_t a, std::uint32_t b) {
    const std::uint32_t ra = find(a), rb = find(b);
    if (ra != rb) parent_[std::max(ra, rb)] = std::min(ra, rb);
  }
  std::unordered_map<std::uint32_t, std::uint32_t> parent_;
  std::unordered_map<std::uint32_t, std::vector<std::uint32_t>> members_;
};

constexpr std::int32_t kNoParticle = -1;
constexpr std::int32_t kShared = -2;  // a node of two particles' interfaces

/// A node of one particle's surface that may move: its displacement at alpha = 1.
struct Mover {
  std::uint32_t node;
  Vec3 move;
  bool active = true;  ///< false once held back for the quality bound
};

}  // namespace

std::vector<double> particle_volumes(const TetMesh& mesh) {
  std::vector<double> volumes(mesh.particle_count, 0.0);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    const std::int32_t p = mesh.tet_particle[t];
    if (p >= 0 && static_cast<std::size_t>(p) < volumes.size()) volumes[p] += tet_volume(mesh, t);
  }
  return volumes;
}

VolumeConservationReport conserve_particle_volumes(TetMesh& mesh, const std::vector<Vec3>& centres,
                                                   const std::vector<double>& radii, const std::vector<bool>& leave,
                                                   std::optional<double> bound_deg) {
  const std::size_t particles = mesh.particle_count, node_count = mesh.nodes.size();
  verify(centres.size() == particles && radii.size() == particles && (leave.empty() || leave.size() == particles),
         "one centre, radius and leave flag per particle of the mesh");
  for (auto p : mesh.tet_particle) verify(p < static_cast<std::int32_t>(particles), "tetrahedron particle in range");
  VolumeConservationReport report;

  // The bounds: by default the mesh's smallest dihedral angle now, and always its smallest
  // radius ratio, which the step then keeps (with the dihedral bound alone, the 500-sphere
  // pack's smallest radius ratio fell from 0.066 to 0.043 at 12 elements per circle).
  const QualityReport quality = measure_quality(mesh);
  double bound = quality.min_dihedral_deg * kDegree;
  const double ratio_bound = quality.min_radius_ratio;
  if (bound_deg) bound = *bound_deg * kDegree;
  report.min_dihedral_bound_deg = bound / kDegree;
  report.min_radius_ratio_bound = ratio_bound;

  // Which particle's interface each node is on, the sides of the domain it lies on, and the sum
  // of squared lengths of its incident interface edges (each edge seen from both triangles).
  std::vector<std::int32_t> owner(node_count, kNoParticle);
  std::vector<std::uint8_t> sides(node_count, 0);
  std::vector<double> edge_square_sum(node_count, 0.0);
  std::vector<std::uint32_t> edge_count(node_count, 0);
  std::vector<bool> shared(particles, false);
  auto claim = [&](std::uint32_t n, std::int32_t p) {
    if (owner[n] == kNoParticle) owner[n] = p;
    else if (owner[n] != p) owner[n] = kShared;
  };
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    const auto& tri = mesh.triangles[f];
    const std::int32_t tag = mesh.triangle_tag[f];
    if (!is_interface_tag(tag)) {
      for (auto n : tri) sides[n] |= static_cast<std::uint8_t>(1u << tag);
      continue;
    }
    const std::int32_t p = mesh.triangle_particle[f];
    verify(p >= 0 && static_cast<std::size_t>(p) < particles, "interface triangle particle in range");
    if (is_contact_tag(tag)) {  // the other particle's surface: both particles share these nodes
      shared[p] = true;
      for (auto n : tri) owner[n] = kShared;
      continue;
    }
    for (int k = 0; k < 3; ++k) {
      claim(tri[k], p);
      const std::uint32_t a = tri[k], b = tri[(k + 1) % 3];
      const double e2 = norm2(mesh.nodes[a] - mesh.nodes[b]);
      edge_square_sum[a] += e2;
      edge_square_sum[b] += e2;
      ++edge_count[a];
      ++edge_count[b];
    }
  }
  // Each particle's interface nodes (sorted, unique) and its tetrahedra; each node's tetrahedra.
  const Rows particle_nodes = group_rows(particles, node_count, [&](std::size_t n, auto&& add) {
    if (owner[n] >= 0) add(static_cast<std::size_t>(owner[n]));
  });
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    if (!is_interface_tag(mesh.triangle_tag[f]) || is_contact_tag(mesh.triangle_tag[f])) continue;
    for (auto n : mesh.triangles[f]) {
      if (owner[n] == kShared) shared[mesh.triangle_particle[f]] = true;
    }
  }
  const Rows particle_tets = group_rows(particles, mesh.tets.size(), [&](std::size_t t, auto&& add) {
    if (mesh.tet_particle[t] >= 0) add(static_cast<std::size_t>(mesh.tet_particle[t]));
  });
  const Rows node_tets = group_rows(node_count, mesh.tets.size(), [&](std::size_t t, auto&& add) {
    for (auto n : mesh.tets[t]) add(n);
  });
  PeriodicGroups groups(mesh);
  const auto periodic = mesh.domain.periodic_axes();
  constexpr std::uint8_t kPlanarSides = 0x7e;  // bits 1..6: x_min .. z_max
  const std::uint8_t cylinder_bit = static_cast<std::uint8_t>(1u << static_cast<int>(Side::cylinder_wall));

  std::vector<std::int32_t> mover_of(node_count, -1);  // index into the current particle's movers
  std::vector<std::uint32_t> tet_stamp(mesh.tets.size(), 0);
  std::vector<double> threshold(mesh.tets.size(), 0.0);  // least dihedral angle of a touched one
  std::vector<double> ratio_threshold(mesh.tets.size(), 0.0);  // and its least radius ratio
  std::uint32_t stamp = 0;

  for (std::size_t p = 0; p < particles; ++p) {
    const auto tets = particle_tets.row(p);
    if (tets.empty() || radii[p] <= 0) continue;
    const double R = radii[p], target = sphere_volume(R);
    auto volume_with = [&](const std::vector<Mover>& movers, double alpha) {
      double v = 0;
      for (auto t : tets) {
        Vec3 x[4];
        for (int k = 0; k < 4; ++k) {
          const std::uint32_t n = mesh.tets[t][k];
          x[k] = mesh.nodes[n];
          if (const std::int32_t m = mover_of[n]; m >= 0 && movers[m].active) x[k] += movers[m].move * alpha;
        }
        v += signed_volume(x[0], x[1], x[2], x[3]);
      }
      return v;
    };
    const double before = volume_with({}, 0) / target - 1;
    report.largest_error_before = std::max(report.largest_error_before, std::abs(before));
    auto keep_as_is = [&] { report.largest_error_after = std::max(report.largest_error_after, std::abs(before)); };
    if ((!leave.empty() && leave[p]) || shared[p]) {
      ++report.left_with_necks;
      keep_as_is();
      continue;
    }

    // The movers: free nodes radially, nodes on one periodic face within it; a periodic group
    // moves as one (the first member's direction, the members' mean sag).
    const Vec3 centre = centres[p];
    const auto nodes = particle_nodes.row(p);
    bool on_wall = false;
    for (auto n : nodes) {
      const std::uint8_t s = sides[n];
      if (s & cylinder_bit) on_wall = true;
      for (int a = 0; a < 3; ++a) {
        if ((s >> (1 + 2 * a) & 3u) && !periodic[a]) on_wall = true;
      }
    }
    if (on_wall) {
      ++report.left_on_walls;
      keep_as_is();
      continue;
    }
    auto movable_axis = [&](std::uint32_t n) -> int {  // -2: fixed; -1: free; 0..2: within that face
      if (owner[n] != static_cast<std::int32_t>(p) || edge_count[n] == 0) return -2;
      const std::uint8_t s = sides[n] & kPlanarSides;
      if (s == 0) return (sides[n] & cylinder_bit) ? -2 : -1;
      if (std::popcount(static_cast<unsigned>(s)) != 1) return -2;
      return (std::countr_zero(static_cast<unsigned>(s)) - 1) / 2;
    };
    std::vector<Mover> movers;
    for (auto n : nodes) {
      if (mover_of[n] >= 0) continue;  // already taken with its periodic group
      const int axis = movable_axis(n);
      if (axis == -2) continue;
      const std::vector<std::uint32_t> group = axis >= 0 ? groups.members(n) : std::vector<std::uint32_t>{n};
      double sag = 0;
      bool movable = true;
      for (auto m : group) {
        movable = movable && movable_axis(m) == axis;
        if (movable) sag += edge_square_sum[m] / edge_count[m] / (8 * R);
      }
      if (!movable) continue;
      sag /= static_cast<double>(group.size());
      // The direction from the centre of the periodic image the node belongs to.
      const Vec3 x = mesh.nodes[group.front()];
      Vec3 w = mesh.domain.minimum_image(x - centre);
      Vec3 move;
      if (axis < 0) {
        move = w * (sag / norm(w));
      } else {
        w[axis] = 0;
        const double rho = norm(w);
        if (!(rho > 0)) continue;
        move = w * (sag * std::min(R / rho, kLargestInPlaneFactor) / rho);
        move[axis] = 0;  // exactly within the face
      }
      for (auto m : group) {
        mover_of[m] = static_cast<std::int32_t>(movers.size());
        movers.push_back({m, move});
      }
    }
    if (movers.empty()) {
      keep_as_is();
      continue;
    }

    // The tetrahedra whose shape the movers change (the particle's and the binder's beside it).
    ++stamp;
    std::vector<std::uint32_t> touched;
    for (const auto& m : movers) {
      for (auto t : node_tets.row(m.node)) {
        if (tet_stamp[t] != stamp) {
          tet_stamp[t] = stamp;
          touched.push_back(t);
          // A tetrahedron already below a bound must not get worse than it is.
          const auto& v = mesh.tets[t];
          const Vec3 &a = mesh.nodes[v[0]], &b = mesh.nodes[v[1]], &c = mesh.nodes[v[2]], &d = mesh.nodes[v[3]];
          threshold[t] = std::min(bound, smallest_dihedral_angle(a, b, c, d));
          ratio_threshold[t] = std::min(ratio_bound, radius_ratio(a, b, c, d));
        }
      }
    }
    // Whether tetrahedron t keeps the bound at alpha (with mover @p skip held too, if >= 0).
    auto keeps_bound = [&](std::uint32_t t, double alpha, std::int32_t skip) {
      Vec3 x[4];
      for (int k = 0; k < 4; ++k) {
        const std::uint32_t n = mesh.tets[t][k];
        x[k] = mesh.nodes[n];
        if (const std::int32_t m = mover_of[n]; m >= 0 && m != skip && movers[m].active) x[k] += movers[m].move * alpha;
      }
      return signed_volume(x[0], x[1], x[2], x[3]) > 0 && smallest_dihedral_angle(x[0], x[1], x[2], x[3]) >= threshold[t] &&
             radius_ratio(x[0], x[1], x[2], x[3]) >= ratio_threshold[t];
    };
    // The tetrahedra that break the bound at alpha.
    auto failing = [&](double alpha) {
      std::vector<std::uint32_t> bad;
      for (auto t : touched) {
        if (!keeps_bound(t, alpha, -1)) bad.push_back(t);
      }
      return bad;
    };
    // Holds back, in each failing tetrahedron, the one mover (longest move first) whose holding
    // mends it, or all its movers when none alone does; a periodic group as a whole.
    auto hold_back = [&](const std::vector<std::uint32_t>& bad, double alpha) {
      for (auto t : bad) {
        if (keeps_bound(t, alpha, -1)) continue;  // mended by what an earlier one held back
        std::vector<std::int32_t> in_tet;
        for (auto n : mesh.tets[t]) {
          if (const std::int32_t m = mover_of[n]; m >= 0 && movers[m].active) in_tet.push_back(m);
        }
        std::sort(in_tet.begin(), in_tet.end(), [&](std::int32_t a, std::int32_t b) {
          return norm2(movers[a].move) > norm2(movers[b].move) || (norm2(movers[a].move) == norm2(movers[b].move) && a < b);
        });
        const auto mends = std::find_if(in_tet.begin(), in_tet.end(), [&](std::int32_t m) { return keeps_bound(t, alpha, m); });
        if (mends != in_tet.end()) in_tet = {*mends};
        for (auto m : in_tet) {
          for (auto g : groups.members(movers[m].node)) {
            if (const std::int32_t k = mover_of[g]; k >= 0) movers[k].active = false;
          }
        }
      }
    };
    // Secant iterations on V(alpha) = target; V is a cubic in alpha, nearly linear.
    auto solve = [&]() -> double {
      double a0 = 0, f0 = volume_with(movers, 0) - target, a1 = 1, f1 = volume_with(movers, 1) - target;
      for (int k = 0; k < 30 && std::abs(f1) > 1e-13 * target && f1 != f0; ++k) {
        const double a2 = a1 - f1 * (a1 - a0) / (f1 - f0);
        a0 = a1;
        f0 = f1;
        a1 = a2;
        f1 = volume_with(movers, a1) - target;
      }
      return std::isfinite(a1) ? a1 : 0.0;
    };
    const double free_alpha = solve();
    double alpha = free_alpha;
    std::vector<std::uint32_t> bad = failing(alpha);
    bool held = false;
    for (int round = 0; round < kHoldBackRounds && !bad.empty(); ++round) {
      held = true;
      hold_back(bad, alpha);
      // The others make up for the held nodes, but by at most kLargestAlphaGrowth times their
      // own move: a few nodes must not carry a whole particle's deficit as spikes.
      alpha = std::clamp(solve(), -kLargestAlphaGrowth * std::abs(free_alpha), kLargestAlphaGrowth * std::abs(free_alpha));
      bad = failing(alpha);
    }
    for (int halving = 0; !bad.empty() && alpha != 0; ++halving) {
      alpha = halving < 40 ? alpha / 2 : 0.0;  // at 0 every node is where it was
      bad = failing(alpha);
    }
    const double after = volume_with(movers, alpha) / target - 1;
    // Short of the target: halved, or every node held back.
    const bool limited = std::abs(after) > 1e-9;
    for (auto& m : movers) {
      if (m.active && alpha != 0) {
        const Vec3 d = m.move * alpha;
        mesh.nodes[m.node] += d;
        ++report.moved_nodes;
        report.largest_move = std::max(report.largest_move, norm(d));
      }
      mover_of[m.node] = -1;
    }
    ++report.particles;
    report.held_back += held && !limited;
    if (limited) {
      ++report.limited;
      report.largest_limited_error = std::max(report.largest_limited_error, std::abs(after));
    }
    report.largest_error_after = std::max(report.largest_error_after, std::abs(after));
  }
  return report;
}

}  // namespace packforge::mesh
