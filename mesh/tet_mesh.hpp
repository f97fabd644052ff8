// SPDX-License-Identifier: MIT
/// @file The tetrahedral mesh of a pack that every mesh writer reads: nodes, tetrahedra tagged by
/// material and particle, tagged boundary and interface triangles, periodic node pairs. No type
/// of a meshing library appears here.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "packer/domain.hpp"
#include "packer/length_unit.hpp"
#include "packer/species.hpp"
#include "packer/vec3.hpp"

namespace packforge::mesh {

/// Boundary sides of the domain, used as face tags 1..7 (also the physical-group numbers that the
/// writers use). A cylinder has x/y sides none; its ends are z_min and z_max.
enum class Side : std::int32_t { x_min = 1, x_max, y_min, y_max, z_min, z_max, cylinder_wall };

/// Face tags at or above this value are interfaces: tag = kInterfaceTagBase + material index of
/// the particle side for a particle/binder interface.
inline constexpr std::int32_t kInterfaceTagBase = 10;

/// Particle/particle interfaces of two materials (the merge policy joins an AP and an Al particle
/// by a neck): tag = kContactTagBase + kContactTagStride * low + high, the two material indices
/// (1 <= low < high < kContactTagStride), e.g. 1102 for materials 1 and 2. Particles of one
/// material in one merged body have no interface between them.
inline constexpr std::int32_t kContactTagBase = 1000;
inline constexpr std::int32_t kContactTagStride = 100;

/// The contact tag of materials @p a and @p b (either order, a != b, both >= 1).
inline std::int32_t contact_tag(std::int32_t a, std::int32_t b) {
  return kContactTagBase + kContactTagStride * (a < b ? a : b) + (a < b ? b : a);
}

/// One material region of the mesh. Index 0 is always the binder; the binder's properties are the
/// homogenized blend when particles below the cutoff were left out.
struct MeshMaterial {
  std::string name;  ///< material name ("HTPB", "AP", "Al"): one cellZone/physical group each
  MaterialProperties properties;  ///< SI units
  friend bool operator==(const MeshMaterial&, const MeshMaterial&) = default;
};

/// A node on a periodic face and its partner on the opposite face: x(slave) = x(master) + L e_axis.
struct PeriodicPair {
  std::uint32_t slave, master;
  std::int32_t axis;  ///< 0, 1, 2
  friend bool operator==(const PeriodicPair&, const PeriodicPair&) = default;
};

/// A conformal tetrahedral mesh in world units (the unit in @c unit).
///
/// Tetrahedra are positively oriented (det[b-a, c-a, d-a] > 0). Triangles are the boundary
/// triangles (tag = Side), the particle/binder interface triangles (kInterfaceTagBase + material)
/// and the particle/particle contact triangles between materials (contact_tag). Interface and
/// contact triangles are oriented with their normal pointing out of the particle that
/// triangle_particle names, the one of the higher material index (so out of the particle into the
/// binder, out of Al into AP); boundary triangles with their normal pointing out of the domain.
struct TetMesh {
  Domain domain = Domain::periodic_box({1, 1, 1});
  LengthUnit unit = LengthUnit::um;
  std::vector<MeshMaterial> materials;  ///< [0] binder, then particle materials

  std::vector<Vec3> nodes;
  std::vector<std::array<std::uint32_t, 4>> tets;
  std::vector<std::int32_t> tet_material;  ///< index into materials
  std::vector<std::int32_t> tet_particle;  ///< particle index in the pack, -1 for binder

  std::vector<std::array<std::uint32_t, 3>> triangles;
  std::vector<std::int32_t> triangle_tag;  ///< a Side, kInterfaceTagBase + material, or a contact tag
  /// The particle an interface or contact triangle's normal points out of, else -1.
  std::vector<std::int32_t> triangle_particle;

  std::vector<PeriodicPair> periodic_pairs;

  std::size_t particle_count = 0;  ///< particles in the source pack (for tag numbering)
};

/// Whether a triangle tag is an interface tag (particle/binder or contact).
inline bool is_interface_tag(std::int32_t tag) { return tag >= kInterfaceTagBase; }
/// Whether a triangle tag is a particle/particle contact tag.
inline bool is_contact_tag(std::int32_t tag) { return tag >= kContactTagBase; }

/// "x_min", ..., "cylinder_wall" for sides, "interface_AP" for interfaces, "interface_AP_Al" for
/// the contact of materials AP and Al (lower index first).
/// @throws InternalError for a tag that is neither
std::string triangle_tag_name(const TetMesh& mesh, std::int32_t tag);

/// The triangle tags present in the mesh, sorted.
std::vector<std::int32_t> triangle_tags(const TetMesh& mesh);

/// Signed volume of tetrahedron @p t, in world units cubed.
double tet_volume(const TetMesh& mesh, std::size_t t);

/// Mesh volume per material (indexed like materials), world units cubed.
std::vector<double> material_volumes(const TetMesh& mesh);

/// Total area of the triangles with tag @p tag, world units squared.
double tagged_area(const TetMesh& mesh, std::int32_t tag);

/// Orients every contact triangle out of the particle that triangle_particle names, by the
/// tetrahedron of that particle on it (backends know the side, not always the direction).
/// @throws InternalError when a contact triangle is no face of a tetrahedron of its particle
void orient_contact_triangles(TetMesh& mesh);

/// Checks the structural invariants: array sizes agree, indices in range, tags valid, every
/// tetrahedron positively oriented. @throws InternalError naming the first violation
void check_structure(const TetMesh& mesh);

}  // namespace packforge::mesh
