// SPDX-License-Identifier: MIT
/// @file The gmsh backend: the pack's OpenCASCADE model (gmsh_geometry.hpp), boundary and interface
/// tags, periodic faces, size fields in thin gaps, the copy-out into TetMesh, and convex particle
/// surfaces.
#include "mesh/gmsh_backend.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <unordered_map>

#include "packer/errors.hpp"
#include "mesh/gap_sizing.hpp"
#include "mesh/gmsh_geometry.hpp"
#include "mesh/gmsh_necks.hpp"
#include "mesh/interface_grading.hpp"
#include "mesh/tet_flips.hpp"

namespace packforge::mesh::detail {
namespace {

// gmsh is one global state: initialize and finalize around one meshing run.
class GmshSession {
 public:
  GmshSession() {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 1);
    // One thread: the machines are shared, and results must not depend on scheduling.
    gmsh::option::setNumber("General.NumThreads", 1);
    gmsh::model::add("pack");
  }
  ~GmshSession() { gmsh::finalize(); }
  GmshSession(const GmshSession&) = delete;
  GmshSession& operator=(const GmshSession&) = delete;
};

void check_cancel(const Progress& progress) {
  if (progress.cancelled()) throw Cancelled("meshing cancelled");
}

struct BoundingBox {
  double lo[3], hi[3];
};

BoundingBox bounding_box(int dim, int tag) {
  BoundingBox b{};
  gmsh::model::getBoundingBox(dim, tag, b.lo[0], b.lo[1], b.lo[2], b.hi[0], b.hi[1], b.hi[2]);
  return b;
}

// The box of a boundary surface from its bounding curves. OpenCASCADE's box of a domain face
// with many holes can be loose by a tenth of the face (seen with the merge policy's 3-D
// fragment of 500 spheres: a face on x = 0 boxed from -1.8 to 1.8), while its curves' boxes
// are tight; a flat face is spanned by its curves.
BoundingBox boundary_box(int surface) {
  gmsh::vectorpair curves;
  gmsh::model::getBoundary({{2, surface}}, curves, false, false, false);
  if (curves.empty()) return bounding_box(2, surface);
  BoundingBox b{{1e300, 1e300, 1e300}, {-1e300, -1e300, -1e300}};
  for (const auto& [dim, curve] : curves) {
    const BoundingBox e = bounding_box(1, std::abs(curve));
    for (int a = 0; a < 3; ++a) {
      b.lo[a] = std::min(b.lo[a], e.lo[a]);
      b.hi[a] = std::max(b.hi[a], e.hi[a]);
    }
  }
  return b;
}

// The side a boundary surface lies on: flat in one axis at the domain's lower or upper bound.
std::int32_t classify_side(const BoundingBox& b, const Domain& domain, double tol) {
  const Vec3 lo = domain.lower(), up = domain.upper();
  for (int a = 0; a < 3; ++a) {
    if (b.hi[a] - b.lo[a] > tol) continue;
    if (std::abs(b.lo[a] - lo[a]) <= tol) return 1 + 2 * a;
    if (std::abs(b.hi[a] - up[a]) <= tol) return 2 + 2 * a;
  }
  verify(domain.kind() == DomainKind::cylinder, "a boundary surface of a box lies on one of its faces");
  return static_cast<std::int32_t>(Side::cylinder_wall);
}

TetMesh run(const Pack& pack, const GapDecision& decision, const MeshOptions& options, Progress& progress) {
  const Domain& domain = pack.domain;
  const double h = options.element_size;
  const Vec3 edges = domain.edge_lengths();
  const double tol = 1e-7 * std::max({edges.x, edges.y, edges.z});

  GmshSession session;
  gmsh::option::setNumber("Geometry.Tolerance", tol);
  gmsh::option::setNumber("Geometry.OCCParallel", 0);
  gmsh::option::setNumber("Mesh.MeshSizeMax", h);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", options.elements_per_circle);
  gmsh::option::setNumber("Mesh.Algorithm", 6);    // Frontal-Delaunay surfaces
  // Delaunay (reproducible) or HXT (faster, not reproducible: mesh_options.hpp); one thread each.
  gmsh::option::setNumber("Mesh.Algorithm3D", options.volume_mesher == VolumeMesher::hxt ? 10 : 1);
  gmsh::option::setNumber("Mesh.Optimize", options.optimize ? 1 : 0);
  gmsh::option::setNumber("Mesh.OptimizeNetgen", 0);  // breaks periodic 3D meshes in 4.8
  gmsh::option::setNumber("Mesh.OptimizeThreshold", 0.3);


  // The geometry: fragment for the spheres on the boundary, holes for the enclosed ones.
  const std::map<int, Piece> volume_piece = build_pack_geometry(pack, decision, 100 * tol, progress).volume_piece;
  const auto periodic = domain.periodic_axes();

  // Surfaces: a boundary surface has one adjacent volume; an interface has a particle and binder.
  gmsh::vectorpair surfaces;
  gmsh::model::getEntities(surfaces, 2);
  std::map<int, std::int32_t> surface_tag;      // gmsh surface -> triangle tag
  std::map<int, Piece> surface_piece;            // gmsh interface surface -> particle piece
  std::map<std::int32_t, std::vector<int>> side_surfaces;
  for (const auto& [dim, s] : surfaces) {
    std::vector<int> up, down;
    gmsh::model::getAdjacencies(2, s, up, down);
    std::vector<int> volumes;
    for (int v : up) if (volume_piece.count(v)) volumes.push_back(v);
    if (volumes.size() == 1) {
      const std::int32_t side = classify_side(boundary_box(s), domain, 10 * tol);
      surface_tag[s] = side;
      side_surfaces[side].push_back(s);
    } else if (volumes.size() == 2) {
      const Piece& a = volume_piece.at(volumes[0]);
      const Piece& b = volume_piece.at(volumes[1]);
      if (a.particle >= 0 && b.particle >= 0) {
        // Two particles of one merged body (gap policy "merge"): a material interface only
        // between two materials, named by the higher material's particle (tet_mesh.hpp).
        if (a.material != b.material) {
          surface_tag[s] = contact_tag(a.material, b.material);
          surface_piece[s] = a.material > b.material ? a : b;
        }
        continue;
      }
      verify((a.particle < 0) != (b.particle < 0), "an internal surface separates a particle from the binder");
      const Piece& particle = a.particle >= 0 ? a : b;
      surface_tag[s] = kInterfaceTagBase + particle.material;
      surface_piece[s] = particle;
    }
  }

  // Periodic faces: each surface on an upper face is the translate of one on the lower face.
  for (int a = 0; a < 3; ++a) {
    if (!periodic[a]) continue;
    std::vector<double> affine = {1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    affine[4 * a + 3] = edges[a];
    const auto& lower = side_surfaces[1 + 2 * a];
    // Each box once: OpenCASCADE computes a face's box on every call, and the search is
    // quadratic in the surfaces per face (a few hundred on a 5000-sphere pack).
    std::vector<BoundingBox> lower_box;
    lower_box.reserve(lower.size());
    for (int master : lower) lower_box.push_back(boundary_box(master));
    for (int slave : side_surfaces[2 + 2 * a]) {
      const BoundingBox bs = boundary_box(slave);
      int found = -1;
      for (std::size_t m = 0; m < lower.size(); ++m) {
        const int master = lower[m];
        const BoundingBox& bm = lower_box[m];
        bool same = true;
        for (int k = 0; k < 3 && same; ++k) {
          const double shift = k == a ? edges[a] : 0.0;
          same = std::abs(bm.lo[k] + shift - bs.lo[k]) <= 10 * tol && std::abs(bm.hi[k] + shift - bs.hi[k]) <= 10 * tol;
        }
        if (same) { found = master; break; }
      }
      if (found < 0) throw GeometryError("gmsh backend: a surface on the upper face of axis " + std::to_string(a) +
                                         " has no periodic partner on the lower face");
      gmsh::model::mesh::setPeriodic(2, {slave}, {found}, affine);
    }
  }

  // Thin gaps: a size callback (O(1) per query through a grid of the gap sites; thousands of gmsh Ball fields
  // under a Min field made every size query linear in the number of gaps).
  const GapSizing sizing(pack, decision, h);
  std::function<double(int, int, double, double, double)> gap_size;
  if (decision.necks.empty()) {
    gap_size = [&sizing](int, int, double x, double y, double z) { return sizing.size_at({x, y, z}); };
  } else {
    // Merged necks: gmsh's curvature rule would size each neck's wall and circles by their
    // small radius; the caps keep the rule on the spheres (gmsh_necks.hpp).
    gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
    gap_size = [&sizing, caps = NeckAwareCurvatureSizes(options.elements_per_circle, h)](int dim, int tag, double x,
                                                                                         double y, double z) {
      return std::min(sizing.size_at({x, y, z}), caps.at(dim, tag));
    };
  }
  // Graded sizes (interface_grading.hpp) on the domain's faces, and in the volumes instead of the
  // surface mesh's sizes extended inwards; the particle surfaces and curves keep theirs.
  std::optional<InterfaceGrading> grading;
  if (options.interface_grading > 0) {
    grading.emplace(pack, decision, h, options.elements_per_circle, options.interface_grading);
  }
  const bool graded = grading.has_value();
  std::set<int> domain_faces;
  if (graded) {
    for (const auto& [side, list] : side_surfaces) domain_faces.insert(list.begin(), list.end());
    for (int s : domain_faces) gmsh::model::mesh::setSizeFromBoundary(2, s, 0);
  }
  bool meshing_volumes = false;
  gmsh::model::mesh::setSizeCallback([&](int dim, int tag, double x, double y, double z) {
    const double size = gap_size(dim, tag, x, y, z);
    const bool here = graded && (meshing_volumes || (dim == 2 && domain_faces.count(tag)));
    return here ? std::min(size, grading->size_at({x, y, z})) : size;
  });
  check_cancel(progress);
  progress.update(0.15, "meshing surfaces");
  gmsh::model::mesh::generate(2);
  check_cancel(progress);
  progress.update(0.4, "meshing volumes");
  if (graded) {
    meshing_volumes = true;
    gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 0);
  }
  gmsh::model::mesh::generate(3);
  check_cancel(progress);
  progress.update(0.9, "copying the mesh out");

  // Copy out: nodes, then tetrahedra per volume, then triangles per tagged surface.
  TetMesh mesh;
  mesh.domain = domain;
  mesh.unit = pack.unit;
  mesh.materials = decision.materials;
  mesh.particle_count = pack.size();
  std::vector<std::size_t> node_tags;
  std::vector<double> coords, parametric;
  gmsh::model::mesh::getNodes(node_tags, coords, parametric, -1, -1, true, false);
  std::unordered_map<std::size_t, std::uint32_t> node_index;
  node_index.reserve(node_tags.size());
  for (std::size_t k = 0; k < node_tags.size(); ++k) {
    if (node_index.emplace(node_tags[k], static_cast<std::uint32_t>(mesh.nodes.size())).second) {
      mesh.nodes.push_back({coords[3 * k], coords[3 * k + 1], coords[3 * k + 2]});
    }
  }
  auto index_of = [&](std::size_t tag) {
    auto it = node_index.find(tag);
    verify(it != node_index.end(), "every element node was listed by getNodes");
    return it->second;
  };
  for (const auto& [volume, piece] : volume_piece) {
    std::vector<std::size_t> elements, nodes;
    gmsh::model::mesh::getElementsByType(4, elements, nodes, volume);
    for (std::size_t e = 0; e < elements.size(); ++e) {
      std::array<std::uint32_t, 4> t{index_of(nodes[4 * e]), index_of(nodes[4 * e + 1]), index_of(nodes[4 * e + 2]),
                                     index_of(nodes[4 * e + 3])};
      mesh.tets.push_back(t);
      if (tet_volume(mesh, mesh.tets.size() - 1) < 0) std::swap(mesh.tets.back()[2], mesh.tets.back()[3]);
      mesh.tet_material.push_back(piece.particle < 0 ? 0 : piece.material);
      mesh.tet_particle.push_back(piece.particle);
    }
  }
  if (mesh.tets.empty()) throw GeometryError("gmsh backend: the volume mesh is empty (gmsh failed to mesh the pack)");
  // The sphere patches facing the binder (not merged necks' cylinder walls, nor contact caps,
  // which lie on the other particle's sphere) are made convex once the mesh is out.
  std::vector<std::int32_t> triangle_patch;
  std::vector<Vec3> patch_centre;
  for (const auto& [surface, tag] : surface_tag) {
    std::vector<std::size_t> elements, nodes;
    gmsh::model::mesh::getElementsByType(2, elements, nodes, surface);
    const bool interface = is_interface_tag(tag);
    const Piece piece = interface ? surface_piece[surface] : Piece{};
    std::int32_t patch = -1;
    if (interface && !is_contact_tag(tag)) {
      std::string type;
      gmsh::model::getType(2, surface, type);
      if (type == "Sphere") {
        patch = static_cast<std::int32_t>(patch_centre.size());
        patch_centre.push_back(piece.centre);
      }
    }
    for (std::size_t e = 0; e < elements.size(); ++e) {
      std::array<std::uint32_t, 3> f{index_of(nodes[3 * e]), index_of(nodes[3 * e + 1]), index_of(nodes[3 * e + 2])};
      const Vec3 &p0 = mesh.nodes[f[0]], &p1 = mesh.nodes[f[1]], &p2 = mesh.nodes[f[2]];
      const Vec3 u = p1 - p0, v = p2 - p0;
      const Vec3 normal{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
      const Vec3 centroid = (p0 + p1 + p2) * (1.0 / 3.0);
      // Outward: out of the particle for interfaces, out of the domain for boundaries.
      Vec3 outward;
      if (interface) {
        outward = centroid - piece.centre;
      } else if (tag == static_cast<std::int32_t>(Side::cylinder_wall)) {
        outward = {centroid.x, centroid.y, 0};
      } else {
        const int axis = (tag - 1) / 2;
        outward = Vec3{};
        outward[axis] = tag % 2 == 1 ? -1.0 : 1.0;
      }
      if (dot(normal, outward) < 0) std::swap(f[1], f[2]);
      mesh.triangles.push_back(f);
      mesh.triangle_tag.push_back(tag);
      mesh.triangle_particle.push_back(interface ? piece.particle : -1);
      triangle_patch.push_back(patch);
    }
  }
  // A reflex edge of a sphere patch leaves a sliver with four surface nodes in the binder, which
  // no optimiser can move; the flips are made in the finished mesh (tet_flips.hpp says why).
  progress.update(0.93, "making the particle surfaces convex");
  const ConvexPatchReport convex = make_sphere_patches_convex(mesh, triangle_patch, patch_centre);
  progress.update(0.94, std::to_string(convex.flips) + " reflex surface edges flipped, " +
                            std::to_string(convex.reflex_after) + " left of " + std::to_string(convex.reflex_before));
  return mesh;
}

}  // namespace

TetMesh mesh_with_gmsh(const Pack& pack, const GapDecision& decision, const MeshOptions& options, Progress& progress) {
  try {
    return run(pack, decision, options, progress);
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw GeometryError(std::string("gmsh backend failed: ") + e.what());
  } catch (const std::string& e) {
    throw GeometryError("gmsh backend failed: " + e);
  } catch (...) {
    throw GeometryError("gmsh backend failed (unknown error from gmsh)");
  }
}

}  // namespace packforge::mesh::detail
