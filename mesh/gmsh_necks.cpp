// SPDX-License-Identifier: MIT
/// @file The OpenCASCADE booleans of a merged particle's solid (gmsh occ fuse and cut).
#include "mesh/gmsh_necks.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>

#include "packer/errors.hpp"

namespace packforge::mesh::detail {

OwnedNecks::OwnedNecks(const GapDecision& decision)
    : owned_(decision.radii.size()), reach_(decision.radii) {
  for (const auto& neck : decision.necks) {
    owned_[neck.owner].push_back(&neck);
    // The neck's farthest point outside the other sphere: on the circle where the cylinder meets
    // it, at distance d - sqrt(r_other^2 - a^2) along the axis and a from it.
    const double r = decision.radii[neck.other], a = neck.radius;
    const double along = norm(neck.axis) - std::sqrt(r * r - a * a);
    reach_[neck.owner] = std::max(reach_[neck.owner], std::hypot(along, a));
  }
}

int add_neck_cylinder(const Neck& neck, const Vec3& centre) {
  return gmsh::model::occ::addCylinder(centre.x, centre.y, centre.z, neck.axis.x, neck.axis.y, neck.axis.z, neck.radius);
}

int fuse_and_cut(int sphere, const std::vector<int>& cylinders, const std::vector<int>& others) {
  gmsh::vectorpair tools, fused, result;
  std::vector<gmsh::vectorpair> map;
  for (int c : cylinders) tools.emplace_back(3, c);
  gmsh::model::occ::fuse({{3, sphere}}, tools, fused, map);
  gmsh::vectorpair cutters;
  for (int o : others) cutters.emplace_back(3, o);
  gmsh::model::occ::cut(fused, cutters, result, map);
  if (result.size() != 1 || result[0].first != 3) {
    throw GeometryError("gmsh backend: a merged particle with its necks is not one solid (" +
                        std::to_string(result.size()) + " pieces)");
  }
  return result[0].second;
}

}  // namespace packforge::mesh::detail
