// SPDX-License-Identifier: MIT
/// @file Particle solids of the merge policy for the gmsh backend: a particle's sphere fused with
/// the necks it owns, less the spheres those necks end on. Internal to packforge::mesh.
#pragma once

#include <cstddef>
#include <vector>

#include "mesh/gap_policy.hpp"
#include "packer/domain.hpp"

namespace packforge::mesh::detail {

/// The necks each particle owns (GapDecision::necks), and how far its body reaches.
class OwnedNecks {
 public:
  explicit OwnedNecks(const GapDecision& decision);
  /// The necks particle @p i owns (empty under shrink).
  const std::vector<const Neck*>& of(std::size_t i) const { return owned_[i]; }
  /// The radius about particle @p i's centre of a ball holding its sphere and its necks' parts
  /// outside the spheres they end on, world units (its radius without necks).
  double reach(std::size_t i) const { return reach_[i]; }

 private:
  std::vector<std::vector<const Neck*>> owned_;
  std::vector<double> reach_;
};

/// Adds particle @p i's solid to gmsh's OpenCASCADE model with its centre at @p centre (its meshed
/// centre or a periodic image of it): the sphere of radius decision.radii[i], fused with a
/// cylinder from the centre to each owned neck's other centre, then cut by those other spheres.
/// The cut leaves on the solid the other sphere's own surface inside the neck, so that the 3-D
/// fragment shares that cap with the other particle's solid (built the same way, with the same
/// pole axis), and no surface is tangent to another (tangent OpenCASCADE booleans are fragile).
/// @param sphere_maker adds a sphere (centre, radius) and returns its volume tag; the builder's
///   own, so that a neck's cut sphere is oriented exactly like the other particle's solid
/// @return the solid's volume tag
/// @throws GeometryError when OpenCASCADE does not return one solid
template <class SphereMaker>
int add_particle_solid(const GapDecision& decision, const OwnedNecks& necks, std::size_t i, const Vec3& centre,
                       SphereMaker&& sphere_maker);

/// The boolean step of add_particle_solid on tags already in the model: fuses @p sphere with
/// @p cylinders and cuts the result by @p others. @return the solid's volume tag
int fuse_and_cut(int sphere, const std::vector<int>& cylinders, const std::vector<int>& others);

/// Adds the cylinder of @p neck with its base at @p centre (the owner's centre or image).
int add_neck_cylinder(const Neck& neck, const Vec3& centre);

template <class SphereMaker>
int add_particle_solid(const GapDecision& decision, const OwnedNecks& necks, std::size_t i, const Vec3& centre,
                       SphereMaker&& sphere_maker) {
  const int sphere = sphere_maker(centre, decision.radii[i]);
  std::vector<int> cylinders, others;
  for (const Neck* neck : necks.of(i)) {
    cylinders.push_back(add_neck_cylinder(*neck, centre));
    others.push_back(sphere_maker(centre + neck->axis, decision.radii[neck->other]));
  }
  if (cylinders.empty()) return sphere;
  return fuse_and_cut(sphere, cylinders, others);
}

}  // namespace packforge::mesh::detail
