// SPDX-License-Identifier: MIT
/// @file The OpenCASCADE booleans of merged particles' solids (gmsh occ fuse and cut, by batch).
#include "mesh/gmsh_necks.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <tuple>

#include "packer/errors.hpp"

namespace packforge::mesh::detail {

OwnedNecks::OwnedNecks(const GapDecision& decision)
    : owned_(decision.radii.size()), circles_(decision.radii.size()), reach_(decision.radii),
      batch_(decision.radii.size(), -1) {
  std::vector<std::vector<std::uint32_t>> joined(decision.radii.size());
  for (const auto& neck : decision.necks) {
    owned_[neck.owner].push_back(&neck);
    joined[neck.owner].push_back(neck.other);
    joined[neck.other].push_back(neck.owner);
    const Vec3 u = neck.axis * (1.0 / norm(neck.axis));
    circles_[neck.owner].push_back({u, std::asin(neck.radius / decision.radii[neck.owner])});
    circles_[neck.other].push_back({u * -1.0, std::asin(neck.radius / decision.radii[neck.other])});
    // The neck's farthest point outside the other sphere: on the circle where the cylinder meets
    // it, at distance d - sqrt(r_other^2 - a^2) along the axis and a from it.
    const double r = decision.radii[neck.other], a = neck.radius;
    const double along = norm(neck.axis) - std::sqrt(r * r - a * a);
    reach_[neck.owner] = std::max(reach_[neck.owner], std::hypot(along, a));
  }
  for (std::size_t i = 0; i < owned_.size(); ++i) {
    if (owned_[i].empty()) continue;
    std::set<int> taken;
    for (auto j : joined[i]) if (batch_[j] >= 0) taken.insert(batch_[j]);
    int b = 0;
    while (taken.count(b)) ++b;
    batch_[i] = b;
  }
}

namespace {

// Relative difference between a particle solid's OpenCASCADE volume and its exact value above
// which a boolean is taken to have failed: the volume integrals are good to 1e-7 or better away
// from degenerate configurations (4e-5 with a pole 1 deg from a neck circle), and a neck's
// cylinder end left whole inside the other sphere adds about 4e-3.
constexpr double kSolidVolumeTolerance = 1e-4;

// The volume each input object became, checked to be one volume per object, all distinct.
std::vector<int> one_volume_each(const std::vector<gmsh::vectorpair>& map, std::size_t objects, const char* step) {
  std::vector<int> out(objects);
  std::set<int> seen;
  for (std::size_t k = 0; k < objects; ++k) {
    if (map[k].size() != 1 || map[k][0].first != 3 || !seen.insert(map[k][0].second).second) {
      throw GeometryError(std::string("gmsh backend: the ") + step +
                          " of merged particles with their necks did not give one solid per particle");
    }
    out[k] = map[k][0].second;
  }
  return out;
}

}  // namespace

std::vector<int> add_particle_solids(const GapDecision& decision, const OwnedNecks& necks,
                                     const std::vector<SolidRequest>& requests, const Domain& domain,
                                     const std::function<int(std::size_t, const Vec3&, double)>& sphere_maker) {
  const Vec3 edges = domain.edge_lengths();
  const auto periodic = domain.periodic_axes();
  struct Batch {
    std::vector<std::size_t> members;  // request indices
    gmsh::vectorpair spheres, cylinders;
    // The spheres the necks end on, once each (two owners may end a neck on the same sphere).
    std::map<std::tuple<std::size_t, long long, long long, long long>, Vec3> others;
  };
  // gmsh checks each entity a boolean unbinds against every entity bound in the model, so each
  // boolean costs in proportion to the model's size: a batch's spheres, cylinders and cutters are
  // added only when its turn comes, and the particles without necks after every batch.
  std::vector<int> tags(requests.size(), 0);
  std::map<int, std::vector<std::size_t>> members;  // batch -> request indices
  for (std::size_t k = 0; k < requests.size(); ++k) {
    if (!necks.of(requests[k].particle).empty()) members[necks.batch()[requests[k].particle]].push_back(k);
  }
  for (const auto& [index, batch_members] : members) {
    Batch b;
    b.members = batch_members;
    for (const std::size_t k : b.members) {
      const auto& [i, centre] = requests[k];
      tags[k] = sphere_maker(i, centre, decision.radii[i]);
      b.spheres.emplace_back(3, tags[k]);
      for (const Neck* neck : necks.of(i)) {
        // The cylinder ends inside the other sphere, where it cannot meet another owner's
        // cylinder ending in that sphere (two necks' axes there are 1.5 (theta_1 + theta_2)
        // apart at least, plan_merges): e = (sqrt(r^2 - a^2) + 0.7 r) / 2 from its centre, beyond
        // the circle where it enters the sphere.
        const double r = decision.radii[neck->other], a = neck->radius, d = norm(neck->axis);
        const Vec3 stem = neck->axis * ((d - 0.5 * (std::sqrt(r * r - a * a) + 0.7 * r)) / d);
        b.cylinders.emplace_back(3, gmsh::model::occ::addCylinder(centre.x, centre.y, centre.z, stem.x, stem.y, stem.z, a));
        // The other sphere where its own copy is (gmsh_geometry: wrapped centre plus whole
        // periods), bit for bit: the cap the cut leaves must be that copy's surface, and its
        // pole axis is chosen from its centre.
        const Vec3 target = centre + neck->axis, home = domain.wrap(decision.centres[neck->other]);
        long long period[3] = {0, 0, 0};
        for (int k_axis = 0; k_axis < 3; ++k_axis) {
          if (periodic[k_axis]) period[k_axis] = std::llround((target[k_axis] - home[k_axis]) / edges[k_axis]);
        }
        const Vec3 other = home + Vec3{static_cast<int>(period[0]) * edges.x, static_cast<int>(period[1]) * edges.y,
                                       static_cast<int>(period[2]) * edges.z};
        b.others.emplace(std::make_tuple(static_cast<std::size_t>(neck->other), period[0], period[1], period[2]), other);
      }
    }
    gmsh::vectorpair fused, cut;
    std::vector<gmsh::vectorpair> map;
    gmsh::model::occ::fuse(b.spheres, b.cylinders, fused, map);
    // gmsh 4.8 leaves the fuse's map empty: each solid is the member's whose centre is nearest
    // its centre of mass (a neck moves that by a fraction of a percent of the radius).
    std::vector<gmsh::vectorpair> owner(b.members.size());
    for (const auto& [dim, tag] : fused) {
      if (dim != 3) continue;
      Vec3 g;
      gmsh::model::occ::getCenterOfMass(3, tag, g.x, g.y, g.z);
      std::size_t best = 0;
      for (std::size_t q = 1; q < b.members.size(); ++q) {
        if (norm(requests[b.members[q]].centre - g) < norm(requests[b.members[best]].centre - g)) best = q;
      }
      const auto& request = requests[b.members[best]];
      if (norm(request.centre - g) < 0.5 * decision.radii[request.particle]) owner[best].emplace_back(3, tag);
    }
    const std::vector<int> solids = one_volume_each(owner, b.members.size(), "fuse");
    gmsh::vectorpair objects, cutters;
    for (int s : solids) objects.emplace_back(3, s);
    for (const auto& [key, other] : b.others) {
      const std::size_t j = std::get<0>(key);
      cutters.emplace_back(3, sphere_maker(j, other, decision.radii[j]));
    }
    gmsh::model::occ::cut(objects, cutters, cut, map);
    const std::vector<int> result = one_volume_each(map, objects.size(), "cut");
    for (std::size_t q = 0; q < b.members.size(); ++q) {
      const std::size_t i = requests[b.members[q]].particle;
      // The solid is the sphere and its necks less the lenses where a partner overlaps it, and
      // each neck's volume (gap_merge.hpp: neck_volume) already has its lens taken off.
      double exact = 4.0 / 3.0 * std::numbers::pi * std::pow(decision.radii[i], 3);
      for (const Neck* neck : necks.of(i)) exact += neck->volume;
      double volume = 0;
      gmsh::model::occ::getMass(3, result[q], volume);
      if (std::abs(volume - exact) > kSolidVolumeTolerance * exact) {
        throw GeometryError("gmsh backend: OpenCASCADE built merged particle " + std::to_string(i) + "'s solid with volume " +
                            std::to_string(volume) + " instead of " + std::to_string(exact) +
                            " (a fuse or cut of its necks failed)");
      }
      tags[b.members[q]] = result[q];
    }
  }
  for (std::size_t k = 0; k < requests.size(); ++k) {
    const auto& [i, centre] = requests[k];
    if (necks.of(i).empty()) tags[k] = sphere_maker(i, centre, decision.radii[i]);
  }
  return tags;
}

}  // namespace packforge::mesh::detail
