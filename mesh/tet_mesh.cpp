// SPDX-License-Identifier: MIT
/// @file Queries and structural checks of TetMesh.
#include "mesh/tet_mesh.hpp"

#include <algorithm>
#include <set>
#include <map>

#include "packer/errors.hpp"

namespace packforge::mesh {

std::string triangle_tag_name(const TetMesh& mesh, std::int32_t tag) {
  static const char* const sides[] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max", "cylinder_wall"};
  if (tag >= 1 && tag <= 7) return sides[tag - 1];
  const auto materials = static_cast<std::int32_t>(mesh.materials.size());
  if (is_contact_tag(tag)) {
    const std::int32_t low = (tag - kContactTagBase) / kContactTagStride, high = (tag - kContactTagBase) % kContactTagStride;
    verify(low >= 1 && low < high && high < materials, "contact tag in range");
    return "interface_" + mesh.materials[low].name + "_" + mesh.materials[high].name;
  }
  const std::int32_t material = tag - kInterfaceTagBase;
  verify(material >= 1 && material < static_cast<std::int32_t>(mesh.materials.size()), "triangle tag in range");
  return "interface_" + mesh.materials[material].name;
}

std::vector<std::int32_t> triangle_tags(const TetMesh& mesh) {
  const std::set<std::int32_t> tags(mesh.triangle_tag.begin(), mesh.triangle_tag.end());
  return {tags.begin(), tags.end()};
}

double tet_volume(const TetMesh& mesh, std::size_t t) {
  const auto& v = mesh.tets[t];
  const Vec3 a = mesh.nodes[v[1]] - mesh.nodes[v[0]];
  const Vec3 b = mesh.nodes[v[2]] - mesh.nodes[v[0]];
  const Vec3 c = mesh.nodes[v[3]] - mesh.nodes[v[0]];
  return (a.x * (b.y * c.z - b.z * c.y) - a.y * (b.x * c.z - b.z * c.x) + a.z * (b.x * c.y - b.y * c.x)) / 6.0;
}

std::vector<double> material_volumes(const TetMesh& mesh) {
  std::vector<double> volumes(mesh.materials.size(), 0.0);
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) volumes[mesh.tet_material[t]] += tet_volume(mesh, t);
  return volumes;
}

double tagged_area(const TetMesh& mesh, std::int32_t tag) {
  double area = 0;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    if (mesh.triangle_tag[f] != tag) continue;
    const auto& v = mesh.triangles[f];
    const Vec3 a = mesh.nodes[v[1]] - mesh.nodes[v[0]];
    const Vec3 b = mesh.nodes[v[2]] - mesh.nodes[v[0]];
    const Vec3 n{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
    area += 0.5 * norm(n);
  }
  return area;
}

void orient_contact_triangles(TetMesh& mesh) {
  std::vector<std::size_t> contacts;
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f)
    if (is_contact_tag(mesh.triangle_tag[f])) contacts.push_back(f);
  if (contacts.empty()) return;
  // Faces of the named particles' tetrahedra, keyed by their sorted nodes, with the fourth node.
  std::set<std::int32_t> named;
  for (auto f : contacts) named.insert(mesh.triangle_particle[f]);
  auto key = [](std::array<std::uint32_t, 3> v) {
    std::sort(v.begin(), v.end());
    return v;
  };
  std::map<std::array<std::uint32_t, 3>, std::pair<std::int32_t, std::uint32_t>> opposite;
  static constexpr int faces[4][4] = {{1, 2, 3, 0}, {0, 2, 3, 1}, {0, 1, 3, 2}, {0, 1, 2, 3}};
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    if (!named.count(mesh.tet_particle[t])) continue;
    const auto& v = mesh.tets[t];
    for (const auto& l : faces) opposite[key({v[l[0]], v[l[1]], v[l[2]]})] = {mesh.tet_particle[t], v[l[3]]};
  }
  for (auto f : contacts) {
    auto& tri = mesh.triangles[f];
    const auto it = opposite.find(key(tri));
    verify(it != opposite.end() && it->second.first == mesh.triangle_particle[f],
           "a contact triangle is a face of a tetrahedron of its particle");
    const Vec3 a = mesh.nodes[tri[1]] - mesh.nodes[tri[0]], b = mesh.nodes[tri[2]] - mesh.nodes[tri[0]];
    const Vec3 n{a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
    // Out of the particle: away from its tetrahedron's fourth node.
    if (dot(n, mesh.nodes[it->second.second] - mesh.nodes[tri[0]]) > 0) std::swap(tri[1], tri[2]);
  }
}

void check_structure(const TetMesh& mesh) {
  const std::size_t n = mesh.nodes.size();
  verify(mesh.tet_material.size() == mesh.tets.size() && mesh.tet_particle.size() == mesh.tets.size(),
         "one material and one particle tag per tetrahedron");
  verify(mesh.triangle_tag.size() == mesh.triangles.size() &&
             mesh.triangle_particle.size() == mesh.triangles.size(),
         "one tag and one particle per triangle");
  verify(!mesh.materials.empty(), "the binder is material 0");
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    for (auto v : mesh.tets[t]) verify(v < n, "tetrahedron node index in range");
    verify(mesh.tet_material[t] >= 0 && mesh.tet_material[t] < static_cast<std::int32_t>(mesh.materials.size()),
           "tetrahedron material in range");
    verify((mesh.tet_particle[t] < 0) == (mesh.tet_material[t] == 0), "binder cells have no particle");
    verify(tet_volume(mesh, t) > 0, "tetrahedron positively oriented");
  }
  for (std::size_t f = 0; f < mesh.triangles.size(); ++f) {
    for (auto v : mesh.triangles[f]) verify(v < n, "triangle node index in range");
    const std::int32_t tag = mesh.triangle_tag[f];
    const auto materials = static_cast<std::int32_t>(mesh.materials.size());
    const std::int32_t low = (tag - kContactTagBase) / kContactTagStride, high = (tag - kContactTagBase) % kContactTagStride;
    verify((tag >= 1 && tag <= 7) || (tag > kInterfaceTagBase && tag < kInterfaceTagBase + materials) ||
               (is_contact_tag(tag) && low >= 1 && low < high && high < materials),
           "triangle tag is a side, an interface or a contact");
    verify(is_interface_tag(tag) == (mesh.triangle_particle[f] >= 0), "interface triangles name their particle");
  }
  for (const auto& p : mesh.periodic_pairs) {
    verify(p.slave < n && p.master < n && p.axis >= 0 && p.axis < 3, "periodic pair in range");
  }
}

}  // namespace packforge::mesh
