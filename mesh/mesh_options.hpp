// SPDX-License-Identifier: MIT
/// @file Options of the mesh stage; they map one to one onto the scene's [mesh] section
/// (app/scene.hpp MeshSection).
#pragma once

#include <optional>
#include <string>
#include <string_view>

namespace packforge::mesh {

enum class MeshBackend { gmsh, cgal };
enum class GapPolicy { shrink, merge };
enum class VolumeMesher { delaunay, hxt };

/// How to mesh a pack. Lengths are in the pack's world unit.
struct MeshOptions {
  MeshBackend backend = MeshBackend::gmsh;
  /// Global (largest) element edge length, world units; must be > 0.
  double element_size = 0;
  /// Smallest surface-to-surface gap between particles, and between a particle and a rigid wall
  /// or a periodic face, after the gap policy, world units. Default (empty): the largest gap up to
  /// default_gap_fraction * element_size that keeps every material's volume fraction within
  /// max_fraction_change of its value.
  std::optional<double> min_gap = std::nullopt;
  GapPolicy gap_policy = GapPolicy::shrink;
  /// Particles with a smaller diameter are not meshed, world units; the binder carries the
  /// homogenized properties of binder and unresolved particles. 0: every particle is meshed.
  double cutoff_diameter = 0;

  /// Default min_gap as a fraction of element_size (see min_gap).
  double default_gap_fraction = 0.1;
  /// Largest relative change |phi' - phi| / phi of a material's volume fraction that the default
  /// min_gap allows (an explicit min_gap is applied as given, and its change reported).
  double max_fraction_change = 0.01;
  /// Merge policy: neck radius as a fraction of the smaller radius of the joined pair, in
  /// (0, 0.6] (gap_merge.hpp). The default budget may lower it (gap_policy.hpp).
  double neck_fraction = 0.3;
  /// Elements per 2 pi of a particle's curvature (size = 2 pi r / n, bounded by element_size).
  /// 12 since the volume-conserving step (conserve_particle_volume): the 500-sphere pack at phi
  /// 0.4 then meshes in about 0.66 of the time of 16 (CPU medians 22.9 against 34.9 s at load 2,
  /// interleaved) with exact particle volumes, +0.9 % interface area and a 9.40 deg smallest
  /// dihedral angle, where 16 without the step left volumes 4.6 % short (bench/README.md,
  /// "Session 7").
  double elements_per_circle = 12;
  /// Growth of the element size per unit distance from the nearest particle surface, in the
  /// binder, inside the particles and on the domain's faces (interface_grading.hpp; the gmsh
  /// backend, up to element_size). 0: sizes extended from the surface mesh into the volumes
  /// instead (gmsh's default), which fills both at about the surface size. At 0.3 the 500-sphere
  /// pack at 16 el./circle has 558 k tetrahedra instead of 686 k, the same surfaces and minimum
  /// angle, and meshes about 13 % faster (bench/README.md, "Session 6").
  double interface_grading = 0.3;
  /// The gmsh backend's 3-D mesher (the CGAL backend ignores it): Delaunay (Mesh.Algorithm3D 1),
  /// or HXT (10), about twice as fast on packs (500 spheres at 16 el./circle: 19.7-22.0 s against
  /// 43.7 s CPU; bench/README.md) but not reproducible: gmsh 4.8's HXT depends on heap addresses,
  /// so the same pack gives a different mesh from run to run, and its smallest angle after the
  /// sliver removal varied (4.1 and 9.7 deg in two runs of that pack, 10.8 with Delaunay).
  VolumeMesher volume_mesher = VolumeMesher::delaunay;
  /// Move each particle's interface nodes outward after meshing until its meshed volume equals
  /// its sphere's (volume_conserving_surfaces.hpp): surface nodes on the sphere make an inscribed
  /// polyhedron, 7.1 % short of the volume at 12 elements per circle and 4.6 % at 16. The mesh's
  /// smallest dihedral angle is kept.
  bool conserve_particle_volume = true;
  /// Run the backend's optimiser (gmsh: Mesh.Optimize; CGAL: perturb and exude), then the sliver
  /// removal on the finished mesh (tet_flips.hpp).
  bool optimize = true;
};

/// "gmsh" or "cgal". @throws ScenarioError naming the value otherwise
MeshBackend parse_backend(std::string_view name);
/// "shrink" or "merge". @throws ScenarioError naming the value otherwise
GapPolicy parse_gap_policy(std::string_view name);

/// "delaunay" or "hxt". @throws ScenarioError naming the value otherwise
VolumeMesher parse_volume_mesher(std::string_view name);

// The names the parsers above read, for reports: name(parse(x)) == x.
/// The scene's name of @p backend ("gmsh" or "cgal").
const char* backend_name(MeshBackend backend);
/// The scene's name of @p policy ("shrink" or "merge").
const char* gap_policy_name(GapPolicy policy);
/// The scene's name of @p mesher ("delaunay" or "hxt").
const char* volume_mesher_name(VolumeMesher mesher);

/// Checks option values. @throws ScenarioError naming the option and its value
void check_options(const MeshOptions& options);

}  // namespace packforge::mesh
