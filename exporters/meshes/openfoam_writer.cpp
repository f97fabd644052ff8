// SPDX-License-Identifier: MIT
/// @file OpenFOAM polyMesh writer (OpenFOAM user guide, section 5.1 "Mesh description"): faces
/// numbered internal first in upper-triangular order (by owner, then neighbour), then patch by
/// patch; every face oriented out of its owner.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <map>
#include <unordered_map>

#include "exporters/atomic_file.hpp"
#include "exporters/meshes/mesh_writers.hpp"
#include "packer/errors.hpp"

namespace packforge::exporters {
namespace {

using Face = std::array<std::uint32_t, 3>;

Face sorted(Face f) {
  std::sort(f.begin(), f.end());
  return f;
}

struct FaceHash {
  std::size_t operator()(const Face& f) const {
    return (static_cast<std::size_t>(f[0]) * 73856093u) ^ (static_cast<std::size_t>(f[1]) * 19349663u) ^
           (static_cast<std::size_t>(f[2]) * 83492791u);
  }
};

struct PolyFace {
  Face nodes;  // oriented out of the owner
  std::int64_t owner = -1, neighbour = -1;
};

std::string header(const char* cls, const char* object, const std::string& note = {}) {
  return fmt::format(
      "FoamFile\n{{\n    version     2.0;\n    format      ascii;\n    class       {};\n{}    location    \"constant/polyMesh\";\n"
      "    object      {};\n}}\n\n",
      cls, note.empty() ? "" : "    note        \"" + note + "\";\n", object);
}

}  // namespace

void write_openfoam(const std::filesystem::path& case_folder, const mesh::TetMesh& m) {
  // Outward faces of a positively oriented tetrahedron (0 1 2 3).
  static constexpr int local[4][3] = {{1, 2, 3}, {0, 3, 2}, {0, 1, 3}, {0, 2, 1}};
  std::unordered_map<Face, std::size_t, FaceHash> index;
  std::vector<PolyFace> faces;
  index.reserve(2 * m.tets.size() + m.triangles.size());
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    for (const auto& l : local) {
      const Face f{m.tets[t][l[0]], m.tets[t][l[1]], m.tets[t][l[2]]};
      auto [it, inserted] = index.emplace(sorted(f), faces.size());
      if (inserted) {
        faces.push_back({f, static_cast<std::int64_t>(t), -1});
      } else {
        PolyFace& pf = faces[it->second];
        verify(pf.neighbour < 0, "a face is shared by at most two tetrahedra");
        pf.neighbour = static_cast<std::int64_t>(t);  // t > owner: cells are visited in order
      }
    }
  }
  // Boundary faces by patch (triangle tag).
  std::map<std::int32_t, std::vector<std::size_t>> patch_faces;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    if (mesh::is_interface_tag(m.triangle_tag[f])) continue;
    auto it = index.find(sorted(m.triangles[f]));
    verify(it != index.end() && faces[it->second].neighbour < 0, "a boundary triangle is a face of one tetrahedron");
    patch_faces[m.triangle_tag[f]].push_back(it->second);
  }
  std::size_t boundary = 0;
  for (const auto& [tag, list] : patch_faces) boundary += list.size();
  std::vector<std::size_t> internal;
  for (std::size_t f = 0; f < faces.size(); ++f) if (faces[f].neighbour >= 0) internal.push_back(f);
  verify(internal.size() + boundary == faces.size(), "every boundary face of the tetrahedra is tagged");
  std::sort(internal.begin(), internal.end(), [&](std::size_t a, std::size_t b) {
    return std::tie(faces[a].owner, faces[a].neighbour) < std::tie(faces[b].owner, faces[b].neighbour);
  });

  // Cyclic pairs: order the upper patch like the lower one, each upper face starting at the image
  // of the lower face's first point (OpenFOAM matches coupled faces point 0 to point 0).
  const auto periodic = m.domain.periodic_axes();
  std::vector<std::unordered_map<std::uint32_t, std::uint32_t>> to_upper(3);
  for (const auto& p : m.periodic_pairs) to_upper[p.axis][p.master] = p.slave;
  for (int a = 0; a < 3; ++a) {
    if (!periodic[a]) continue;
    const std::int32_t lower = 1 + 2 * a, upper = 2 + 2 * a;
    auto& lo = patch_faces[lower];
    auto& up = patch_faces[upper];
    if (lo.size() != up.size()) throw GeometryError(fmt::format("periodic patches of axis {} have {} and {} faces", a, lo.size(), up.size()));
    std::vector<std::size_t> ordered;
    ordered.reserve(up.size());
    for (std::size_t f : lo) {
      Face image;
      for (int k = 0; k < 3; ++k) {
        auto it = to_upper[a].find(faces[f].nodes[k]);
        if (it == to_upper[a].end()) throw GeometryError(fmt::format("a node of the lower periodic face of axis {} has no partner", a));
        image[k] = it->second;
      }
      auto it = index.find(sorted(image));
      if (it == index.end()) throw GeometryError(fmt::format("a periodic face of axis {} has no image face", a));
      PolyFace& pf = faces[it->second];
      while (pf.nodes[0] != image[0]) std::rotate(pf.nodes.begin(), pf.nodes.begin() + 1, pf.nodes.end());
      ordered.push_back(it->second);
    }
    up = ordered;
  }

  // Numbering: internal faces, then patches in tag order.
  std::vector<std::size_t> order(internal);
  struct Patch { std::int32_t tag; std::size_t start, size; };
  std::vector<Patch> patches;
  for (const auto& [tag, list] : patch_faces) {
    patches.push_back({tag, order.size(), list.size()});
    order.insert(order.end(), list.begin(), list.end());
  }
  std::vector<std::size_t> number(faces.size());
  for (std::size_t k = 0; k < order.size(); ++k) number[order[k]] = k;

  const double scale = metres_per(m.unit);
  const std::string note = fmt::format("nPoints:{} nCells:{} nFaces:{} nInternalFaces:{}", m.nodes.size(), m.tets.size(),
                                       faces.size(), internal.size());
  fmt::memory_buffer points, face_list, owner, neighbour;
  auto out = [](fmt::memory_buffer& b) { return std::back_inserter(b); };
  fmt::format_to(out(points), "{}{}\n(\n", header("vectorField", "points"), m.nodes.size());
  for (const auto& p : m.nodes) fmt::format_to(out(points), "({} {} {})\n", p.x * scale, p.y * scale, p.z * scale);
  fmt::format_to(out(points), ")\n");
  fmt::format_to(out(face_list), "{}{}\n(\n", header("faceList", "faces"), faces.size());
  fmt::format_to(out(owner), "{}{}\n(\n", header("labelList", "owner", note), faces.size());
  fmt::format_to(out(neighbour), "{}{}\n(\n", header("labelList", "neighbour", note), internal.size());
  for (std::size_t f : order) {
    const auto& pf = faces[f];
    fmt::format_to(out(face_list), "3({} {} {})\n", pf.nodes[0], pf.nodes[1], pf.nodes[2]);
    fmt::format_to(out(owner), "{}\n", pf.owner);
    if (pf.neighbour >= 0) fmt::format_to(out(neighbour), "{}\n", pf.neighbour);
  }
  for (auto* b : {&face_list, &owner, &neighbour}) fmt::format_to(out(*b), ")\n");

  fmt::memory_buffer bounds;
  fmt::format_to(out(bounds), "{}{}\n(\n", header("polyBoundaryMesh", "boundary"), patches.size());
  for (const auto& p : patches) {
    const std::string name = mesh::triangle_tag_name(m, p.tag);
    const int axis = (p.tag - 1) / 2;
    if (p.tag <= 6 && periodic[axis]) {
      const bool is_lower = p.tag % 2 == 1;
      std::array<double, 3> separation{0, 0, 0};
      separation[axis] = (is_lower ? 1 : -1) * m.domain.edge_lengths()[axis] * scale;
      fmt::format_to(out(bounds),
                     "    {}\n    {{\n        type            cyclic;\n        inGroups        List<word> 1(cyclic);\n"
                     "        nFaces          {};\n        startFace       {};\n        matchTolerance  0.0001;\n"
                     "        transform       translational;\n        separationVector ({} {} {});\n"
                     "        neighbourPatch  {};\n    }}\n",
                     name, p.size, p.start, separation[0], separation[1], separation[2],
                     mesh::triangle_tag_name(m, is_lower ? p.tag + 1 : p.tag - 1));
    } else {
      fmt::format_to(out(bounds),
                     "    {}\n    {{\n        type            wall;\n        inGroups        List<word> 1(wall);\n"
                     "        nFaces          {};\n        startFace       {};\n    }}\n",
                     name, p.size, p.start);
    }
  }
  fmt::format_to(out(bounds), ")\n");

  // Zones: a cellZone per material, the faceZone "interface" (internal faces between materials).
  fmt::memory_buffer cell_zones, face_zones;
  fmt::format_to(out(cell_zones), "{}{}\n(\n", header("regIOobject", "cellZones"), m.materials.size());
  for (std::size_t k = 0; k < m.materials.size(); ++k) {
    std::vector<std::size_t> cells;
    for (std::size_t t = 0; t < m.tets.size(); ++t) if (m.tet_material[t] == static_cast<std::int32_t>(k)) cells.push_back(t);
    fmt::format_to(out(cell_zones), "{}\n{{\n    type cellZone;\ncellLabels      List<label> {}\n(\n", m.materials[k].name, cells.size());
    for (auto c : cells) fmt::format_to(out(cell_zones), "{}\n", c);
    fmt::format_to(out(cell_zones), ")\n;\n}}\n");
  }
  fmt::format_to(out(cell_zones), ")\n");
  std::vector<std::size_t> zone;
  std::vector<int> flip;
  for (std::size_t f : internal) {
    const auto& pf = faces[f];
    // Between materials: particle/binder, and AP/Al contacts of merged particles; two particles
    // of one material in one merged body have no interface. The zone's orientation is that of
    // the triangles: out of the higher material index (the particle; Al against AP).
    const std::int32_t owner_material = m.tet_material[pf.owner], neighbour_material = m.tet_material[pf.neighbour];
    if (owner_material == neighbour_material) continue;
    zone.push_back(number[f]);
    flip.push_back(owner_material < neighbour_material ? 1 : 0);
  }
  fmt::format_to(out(face_zones), "{}1\n(\ninterface\n{{\n    type faceZone;\nfaceLabels      List<label> {}\n(\n",
                 header("regIOobject", "faceZones"), zone.size());
  for (auto f : zone) fmt::format_to(out(face_zones), "{}\n", f);
  fmt::format_to(out(face_zones), ")\n;\nflipMap         List<bool> {}\n(\n", flip.size());
  for (auto f : flip) fmt::format_to(out(face_zones), "{}\n", f);
  fmt::format_to(out(face_zones), ")\n;\n}}\n)\n");

  const std::filesystem::path folder = case_folder / "constant" / "polyMesh";
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw IoError("cannot create " + folder.string() + ": " + error.message());
  write_text_atomically(folder / "points", fmt::to_string(points));
  write_text_atomically(folder / "faces", fmt::to_string(face_list));
  write_text_atomically(folder / "owner", fmt::to_string(owner));
  write_text_atomically(folder / "neighbour", fmt::to_string(neighbour));
  write_text_atomically(folder / "boundary", fmt::to_string(bounds));
  write_text_atomically(folder / "cellZones", fmt::to_string(cell_zones));
  write_text_atomically(folder / "faceZones", fmt::to_string(face_zones));
}

}  // namespace packforge::exporters
