// SPDX-License-Identifier: MIT
/// @file Particle solids of the merge policy for the gmsh backend: a particle's sphere fused with
/// the necks it owns, less the spheres those necks end on. Internal to packforge::mesh.
#pragma once

#include <algorithm>
#include <cstddef>
#include <functional>
#include <unordered_map>
#include <utility>
#include <vector>

#include "mesh/gap_policy.hpp"
#include "packer/domain.hpp"

namespace packforge::mesh::detail {

/// A circle on a particle's sphere where a neck's cylinder meets it: the cylinder's axis
/// direction seen from the sphere's centre, and the circle's angular radius asin(a / r).
struct NeckCircle {
  Vec3 direction;         ///< unit vector from the sphere's centre along the neck's axis
  double angular_radius;  ///< radians
};

/// The necks each particle owns (GapDecision::necks), and how far its body reaches.
class OwnedNecks {
 public:
  explicit OwnedNecks(const GapDecision& decision);
  /// The necks particle @p i owns (empty under shrink).
  const std::vector<const Neck*>& of(std::size_t i) const { return owned_[i]; }
  /// The neck circles on particle @p i's sphere, of the necks it owns and of those ending on it
  /// (empty under shrink).
  const std::vector<NeckCircle>& circles(std::size_t i) const { return circles_[i]; }
  /// The radius about particle @p i's centre of a ball holding its sphere and its necks' parts
  /// outside the spheres they end on, world units (its radius without necks).
  double reach(std::size_t i) const { return reach_[i]; }
  /// A batch number per particle that owns necks (-1 for the others) such that no two particles
  /// joined by a neck share one: their solids can then be built by one fuse and one cut per batch
  /// (greedy colouring of the neck graph in index order).
  const std::vector<int>& batch() const { return batch_; }

 private:
  std::vector<std::vector<const Neck*>> owned_;
  std::vector<std::vector<NeckCircle>> circles_;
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
/// The booleans run batch by batch (OwnedNecks::batch), each batch in chunks of a few particles
/// in a scratch gmsh model whose solids are then imported as BREP: gmsh's bookkeeping of each
/// boolean grows with the model it runs in, so one fuse and one cut per particle in the pack's
/// model made the build quadratic (seen: 35 s CPU for 500 spheres with 457 necks; a jammed
/// 1 000-sphere pack was still in them after 14 minutes). Each neck's cylinder is turned about
/// its axis so that its seam meets the neck circles far from the spheres' seams (a seam of each
/// close together on a circle split it into a curve too short to mesh well).
/// Each solid's volume is checked against its exact value (sphere and owned necks): an
/// OpenCASCADE boolean can fail without an error and leave a solid unchanged (seen: a cut that
/// left a neck's cylinder end whole, the other sphere's pole lying on the neck circle).
/// @param domain the pack's domain: a cutter is placed at the other particle's wrapped centre
///   plus whole periods, bit-identical to the copy of that particle built from its request
/// @param sphere_maker adds particle i's sphere (particle, centre, radius) and returns its volume
///   tag; it must give every copy of one particle the same parametrization (pole axis)
/// @return the solids' volume tags, in the order of @p requests
/// @throws GeometryError when OpenCASCADE does not return one solid per particle, or a solid
///   whose volume is off its exact value
std::vector<int> add_particle_solids(const GapDecision& decision, const OwnedNecks& necks,
                                     const std::vector<SolidRequest>& requests, const Domain& domain,
                                     const std::function<int(std::size_t, const Vec3&, double)>& sphere_maker);

/// Mesh size caps per entity of the synchronized model for a merged pack, in place of gmsh's
/// curvature rule (Mesh.MeshSizeFromCurvature: size 2 pi / (kappa N) on every curved entity).
/// That rule gives each neck's circles and wall 2 pi a / N with a ~ 0.3 r, three times finer than
/// the spheres and finer than the gap size there (GapSizing: about 2 (g + a^2 / (2 r_red))), and
/// the binder groove round every neck was meshed at that size (RSA 80 spheres, 61 necks:
/// 194 k tetrahedra; with the wall alone left uncapped 192 k, with the circles coarsened as
/// below 122 k). Here every curved surface but a neck's wall (a cylinder: no cap) keeps
/// 2 pi R / N, every curved curve but the neck circles (the curves of a cylinder face) too, and a
/// neck circle gets 2 pi a / n_neck with n_neck = max(8, 2 N / 3) (neck_circle_segments): the
/// inscribed polygon's area error, (2 pi / n)^2 / 6 to leading order, is 2.25 times a great
/// circle's at N (10 % of a contact cap at N = 12, 2.6 % at N = 24). The gap size still applies
/// everywhere. A point takes the least cap of its curves; volumes, planes and lines have none.
class NeckAwareCurvatureSizes {
 public:
  /// Segments shown to a neck's circle at @p elements_per_circle: max(8, 2 N / 3).
  static double neck_circle_segments(double elements_per_circle) {
    return std::max(8.0, 2.0 * elements_per_circle / 3.0);
  }

  /// Reads every curve, surface and point of gmsh's current (synchronized) model.
  /// @param elements_per_circle N of the curvature rule
  /// @param element_size h, the largest size, world units
  NeckAwareCurvatureSizes(double elements_per_circle, double element_size);
  /// The cap on the size at entity (@p dim, @p tag), world units (element_size where none).
  double at(int dim, int tag) const;

 private:
  std::unordered_map<long long, double> caps_;  // key dim * 2^32 + tag
  double element_size_;
};

}  // namespace packforge::mesh::detail
