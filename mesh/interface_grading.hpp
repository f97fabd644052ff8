// SPDX-License-Identifier: MIT
/// @file A mesh size function graded away from the particle surfaces: the surface element size
/// on each sphere, growing linearly with the distance from it up to the global size.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "mesh/gap_policy.hpp"
#include "mesh/site_grid.hpp"
#include "packer/pack.hpp"

namespace packforge::mesh {

/// Target element size at a point, graded from the nearest particle surface, world units.
///
/// size(x) = min(h, min_i [s_i + grading * |(|x - c_i| - r_i)|]) with s_i = min(h, 2 pi r_i / n),
/// the curvature size gmsh gives sphere i (n elements per circle). Inside a particle and in the
/// binder the size grows by @p grading per unit distance from the surface, so the bulk of both is
/// meshed coarser than the interface; without it gmsh extends the surface mesh's edge lengths
/// into the volumes (Mesh.MeshSizeExtendFromBoundary) and fills the binder and the particles'
/// interiors at about the surface size. The function is 1-Lipschitz times @p grading, so the
/// mesh grades smoothly. Evaluated exactly in O(1) through a grid of sphere centres whose cells
/// are wide enough that a sphere outside the 27 cells around a point cannot bring the size below h.
class InterfaceGrading {
 public:
  /// @param pack the pack (domain), @param decision its meshed radii (0: not meshed) and centres,
  /// @param element_size the global size h, @param elements_per_circle n,
  /// @param grading size growth per unit distance (dimensionless, > 0)
  InterfaceGrading(const Pack& pack, const GapDecision& decision, double element_size, double elements_per_circle,
                   double grading);

  /// The graded size at @p x (world units); h where no sphere is near.
  double size_at(const Vec3& x) const;

 private:
  struct Sphere {
    Vec3 centre;
    double radius, surface_size;
  };

  const Domain& domain_;
  double h_, grading_;
  SiteGrid grid_;
  std::vector<Sphere> spheres_;  // in grid_.order()
};

}  // namespace packforge::mesh
