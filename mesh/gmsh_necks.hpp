// SPDX-License-Identifier: MIT
/// @file Particle solids of the merge policy for the gmsh backend: a particle's sphere fused with
/// the necks it owns, less the spheres those necks end on. Internal to packforge::mesh.
#pragma once

#include <cstddef>
#include <functional>
#include <utility>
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
  /// A batch number per particle that owns necks (-1 for the others) such that no two particles
  /// joined by a neck share one: their solids can then be built by one fuse and one cut per batch
  /// (greedy colouring of the neck graph in index order).
  const std::vector<int>& batch() const { return batch_; }

 private:
  std::vector<std::vector<const Neck*>> owned_;
  std::vector<double> reach_;
  std::vector<int> batch_;
};

/// One solid to build: a particle and the centre of the copy (its meshed centre or an image).
struct SolidRequest {
  std::size_t particle = 0;
  Vec3 centre;
};

/// Adds each requested particle's solid to gmsh's OpenCASCADE model: the sphere of radius
/// decision.radii[i] at the request's centre, and for a particle that owns necks, that sphere
/// fused with a cylinder from its centre into each owned neck's other sphere, then cut by those
/// other spheres. The cut leaves on the solid the other sphere's own surface inside the neck, so
/// that the 3-D fragment shares that cap with the other particle's solid (built by the same
/// @p sphere_maker, so with the same pole axis), and no surface is tangent to another (tangent
/// OpenCASCADE booleans are fragile; a touching pair's contact point lies inside the neck).
/// The booleans run batch by batch (OwnedNecks::batch): gmsh's bookkeeping of each boolean grows
/// with the model, so one fuse and one cut per particle made the build quadratic (seen: 35 s CPU
/// for 500 spheres with 457 necks).
/// @param sphere_maker adds a sphere (centre, radius) and returns its volume tag
/// @return the solids' volume tags, in the order of @p requests
/// @throws GeometryError when OpenCASCADE does not return one solid per particle
std::vector<int> add_particle_solids(const GapDecision& decision, const OwnedNecks& necks,
                                     const std::vector<SolidRequest>& requests,
                                     const std::function<int(const Vec3&, double)>& sphere_maker);

}  // namespace packforge::mesh::detail
