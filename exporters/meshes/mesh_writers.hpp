// SPDX-License-Identifier: MIT
/// @file Writers of tetrahedral meshes: gmsh .msh 4.1 and 2.2, VTU (ASCII), XDMF + HDF5 for
/// dolfinx, OpenFOAM polyMesh. Each writes directly from mesh::TetMesh (no converter, which would
/// lose tags) and through write_atomically.
///
/// Tags in every format: cells carry the material (physical group / "material" = material index
/// + 1, the binder is 1) and the particle (elementary entity / "particle" = particle index + 1,
/// the binder is 0 in XDMF and VTU, N + 1 in .msh where entity tags must be positive); triangles
/// carry the triangle tag of mesh::TetMesh (sides 1..7, interfaces kInterfaceTagBase + material,
/// particle/particle contacts of two materials mesh::contact_tag, e.g. 1102 "interface_AP_Al").
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/mesh_options.hpp"
#include "mesh/mesh_pack.hpp"
#include "mesh/tet_mesh.hpp"

namespace packforge::exporters {

enum class MeshFormat { openfoam, xdmf, msh41, msh22, vtu };

/// "openfoam", "xdmf", "msh41", "msh22", "vtu". @throws ScenarioError naming the value otherwise
MeshFormat parse_mesh_format(std::string_view name);

/// gmsh ASCII .msh, version 4.1 (@p version 41) or 2.2 (22), with $PhysicalNames, entities per
/// particle, and the $Periodic section (one link per periodic axis, upper face -> lower face, with
/// its affine translation). Coordinates in world units. @throws IoError when writing fails
void write_msh(const std::filesystem::path& path, const mesh::TetMesh& mesh, int version);

/// ASCII VTU of the tetrahedra with cell data "material" and "particle", world units.
/// @throws IoError when writing fails
void write_vtu(const std::filesystem::path& path, const mesh::TetMesh& mesh);

/// XDMF 3 + HDF5 readable by dolfinx 0.5 and meshio: @p path (grid "mesh": tetrahedra, geometry,
/// cell attributes "material" then "particle"; dolfinx reads cell tags with
/// read_meshtags(mesh, "mesh")), a sibling "STEM_facets.xdmf" (grid "facet_tags": triangles with
/// attribute "facet_tags"), and "STEM.h5" and "STEM_facets.h5" holding their arrays (dolfinx opens
/// the HDF5 file named like the XDMF file; the facet file also holds "facet_particle"). World units.
/// @throws IoError when writing fails
void write_xdmf(const std::filesystem::path& path, const mesh::TetMesh& mesh);

/// An OpenFOAM polyMesh in @p case_folder/constant/polyMesh: points (metres), faces, owner,
/// neighbour, boundary (a patch per side; cyclic pairs with neighbourPatch on periodic axes,
/// faces of the upper patch ordered to match the lower one), cellZones per material and the
/// faceZone "interface" (the internal faces between two materials: particle/binder and contacts
/// of merged particles; flipMap true where the owner has the lower material index). @throws IoError when writing fails
void write_openfoam(const std::filesystem::path& case_folder, const mesh::TetMesh& mesh);

/// A text record of the mesh run: unit, min_gap, volume fractions before and after the gap
/// policy per material, volumes, quality figures; under the merge policy the necks, bodies and
/// the pairs shrunk instead, and each material's fraction in necks.
/// @param options the options the mesh was made with: when given, the report opens with them
///   (every setting as used, defaults filled in), so that a mesh can be remade from its report
/// @throws IoError when writing fails
void write_mesh_report(const std::filesystem::path& path, const mesh::MeshResult& result,
                       const std::optional<mesh::MeshOptions>& options = std::nullopt);

/// Writes @p formats of @p result into @p folder as STEM.msh (msh41), STEM_v22.msh (msh22),
/// STEM.vtu, STEM.xdmf (+ STEM_facets.xdmf, STEM.h5, STEM_facets.h5), STEM_openfoam/ (openfoam), and always
/// STEM_mesh_report.txt. @return the paths written (folders for openfoam)
/// @throws ScenarioError for an unknown format; IoError when writing fails
/// @param options as write_mesh_report's
std::vector<std::filesystem::path> write_meshes(const std::filesystem::path& folder, const std::string& stem,
                                                const mesh::MeshResult& result,
                                                const std::vector<std::string>& formats,
                                                const std::optional<mesh::MeshOptions>& options = std::nullopt);

}  // namespace packforge::exporters
