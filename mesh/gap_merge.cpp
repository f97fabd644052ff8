// SPDX-License-Identifier: MIT
/// @file Necks of the merge policy: the choice of the joined pairs, their volumes, the bodies.
#include "mesh/gap_merge.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <tuple>

#include "packer/pair_search.hpp"

namespace packforge::mesh {
namespace {

// The part of a cylinder of radius a through a sphere's centre that lies inside the sphere, on
// one side of the centre: integral of 2 pi rho sqrt(r^2 - rho^2) over rho in [0, a].
double half_cylinder_in_sphere(double r, double a) {
  return 2.0 * std::numbers::pi / 3.0 * (r * r * r - std::pow(r * r - a * a, 1.5));
}

// Distance from p to the segment [a, b].
double distance_to_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = norm2(ab);
  const double t = len2 > 0 ? std::clamp(dot(p - a, ab) / len2, 0.0, 1.0) : 0.0;
  return norm(p - (a + ab * t));
}

struct NeckSite {
  Vec3 direction;  // unit, from the sphere's centre to the neck
  double angular_radius;
};

}  // namespace

double neck_volume(double ri, double rj, double d, double a) {
  return std::numbers::pi * a * a * d - half_cylinder_in_sphere(ri, a) - half_cylinder_in_sphere(rj, a);
}

bool in_neck_cylinder(const Neck& neck, const Vec3& x) {
  const double length = norm(neck.axis);
  const double t = dot(x, neck.axis) / length;
  if (t < 0 || t > length) return false;
  return norm2(x) - t * t <= neck.radius * neck.radius;
}

MergePlan plan_merges(const Pack& pack, const std::vector<double>& radii, const std::vector<MergeCandidate>& pairs,
                      double min_gap, double neck_fraction) {
  const Domain& domain = pack.domain;
  struct Near {
    MergeCandidate pair;
    double gap;
  };
  std::vector<Near> near;
  for (const auto& p : pairs) {
    const double ri = radii[p.i], rj = radii[p.j];
    if (ri <= 0 || rj <= 0) continue;
    const double gap = p.distance - ri - rj;
    if (gap < min_gap) near.push_back({p, gap});
  }
  // Closest pairs first: where two necks compete for one sphere, the tighter contact keeps its.
  std::sort(near.begin(), near.end(), [](const Near& a, const Near& b) {
    return std::tie(a.gap, a.pair.i, a.pair.j) < std::tie(b.gap, b.pair.i, b.pair.j);
  });
  MergePlan plan;
  if (near.empty()) return plan;
  const PairSearch search(pack, 1.0, 0.0);
  std::vector<std::vector<NeckSite>> sites(pack.size());
  for (const auto& [p, gap] : near) {
    const double ri = radii[p.i], rj = radii[p.j];
    const double a = neck_fraction * std::min(ri, rj);
    const Vec3 ci = pack.centres[p.i];
    const Vec3 offset = domain.minimum_image(pack.centres[p.j] - ci);
    const double d = norm(offset);
    const Vec3 u = offset * (1.0 / d);
    // The neck's part outside both spheres lies between the circles where the cylinder meets them.
    const Vec3 start = ci + u * std::sqrt(ri * ri - a * a), end = ci + u * (d - std::sqrt(rj * rj - a * a));
    const Vec3 middle = (start + end) * 0.5;
    const double half = 0.5 * norm(end - start);
    bool refused = false;
    search.for_each_near(middle, half + a + min_gap, p.i, [&](const NearPair& n) {
      if (refused || n.j == p.i || n.j == p.j || radii[n.j] <= 0) return;
      // n.displacement is the minimum image of c_k - middle (wrapped).
      const Vec3 ck = middle + n.displacement;
      refused = distance_to_segment(ck, start, end) < radii[n.j] + a + min_gap;
    });
    // A periodic face meets a neck's wall at asin(|u . n|) at least, grazes it when the axis runs
    // along the face, and cuts the junctions of wall and spheres when it passes near them; on
    // the 500-sphere benchmark pack such cuts gave OpenCASCADE edges of large tolerance (a domain
    // face no longer flat) even at 30 degrees and more. So no neck comes within a + g of a
    // periodic face plane: bodies cross periodic faces through their spheres only.
    const auto periodic = domain.periodic_axes();
    const Vec3 wrapped = domain.wrap(start), lower = domain.lower(), edges = domain.edge_lengths();
    for (int k = 0; k < 3 && !refused; ++k) {
      if (!periodic[k]) continue;
      const double x0 = wrapped[k], x1 = x0 + (end - start)[k];
      const double low = std::min(x0, x1) - a - min_gap, high = std::max(x0, x1) + a + min_gap;
      for (int m = -1; m <= 2 && !refused; ++m) {
        const double plane = lower[k] + m * edges[k];
        refused = low <= plane && plane <= high;
      }
    }
    const NeckSite at_i{u, std::asin(a / ri)}, at_j{u * -1.0, std::asin(a / rj)};
    auto clear = [](const std::vector<NeckSite>& taken, const NeckSite& s) {
      for (const auto& t : taken) {
        const double angle = std::acos(std::clamp(dot(t.direction, s.direction), -1.0, 1.0));
        if (angle < 1.5 * (t.angular_radius + s.angular_radius)) return false;
      }
      return true;
    };
    refused = refused || !clear(sites[p.i], at_i) || !clear(sites[p.j], at_j);
    if (refused) {
      plan.unmerged.push_back(p);
      continue;
    }
    sites[p.i].push_back(at_i);
    sites[p.j].push_back(at_j);
    plan.joined.push_back(p);
  }
  return plan;
}

std::vector<Neck> build_necks(const Pack& pack, const std::vector<double>& radii,
                              const std::vector<MergeCandidate>& joined, double neck_fraction) {
  std::vector<Neck> necks;
  necks.reserve(joined.size());
  for (const auto& p : joined) {
    const double ri = radii[p.i], rj = radii[p.j];
    if (ri <= 0 || rj <= 0) continue;
    const bool i_owns = ri > rj || (ri == rj && p.i < p.j);
    Neck neck;
    neck.owner = i_owns ? p.i : p.j;
    neck.other = i_owns ? p.j : p.i;
    neck.axis = pack.domain.minimum_image(pack.centres[neck.other] - pack.centres[neck.owner]);
    neck.radius = neck_fraction * std::min(ri, rj);
    neck.volume = neck_volume(radii[neck.owner], radii[neck.other], norm(neck.axis), neck.radius);
    necks.push_back(neck);
  }
  return necks;
}

MergedBodies merged_bodies(std::size_t particle_count, const std::vector<Neck>& necks) {
  std::vector<std::uint32_t> parent(particle_count);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t x) {
    while (parent[x] != x) {
      parent[x] = parent[parent[x]];
      x = parent[x];
    }
    return x;
  };
  std::vector<bool> necked(particle_count, false);
  for (const auto& n : necks) {
    necked[n.owner] = necked[n.other] = true;
    const std::uint32_t a = find(n.owner), b = find(n.other);
    // The smaller index is the root, so that a body's root is its smallest particle.
    if (a != b) parent[std::max(a, b)] = std::min(a, b);
  }
  MergedBodies out;
  out.body.assign(particle_count, -1);
  std::vector<std::int32_t> index_of_root(particle_count, -1);
  std::vector<std::size_t> size;
  for (std::uint32_t i = 0; i < particle_count; ++i) {
    if (!necked[i]) continue;
    const std::uint32_t root = find(i);
    if (index_of_root[root] < 0) {
      index_of_root[root] = static_cast<std::int32_t>(size.size());
      size.push_back(0);
    }
    out.body[i] = index_of_root[root];
    ++size[static_cast<std::size_t>(index_of_root[root])];
  }
  out.count = size.size();
  for (auto s : size) out.largest = std::max(out.largest, s);
  return out;
}

}  // namespace packforge::mesh
