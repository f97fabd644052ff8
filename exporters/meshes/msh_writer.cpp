// SPDX-License-Identifier: MIT
/// @file gmsh .msh writers, versions 4.1 and 2.2 (ASCII; gmsh reference manual, section "MSH file
/// format"), including the $Periodic section.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <fstream>
#include <limits>
#include <map>

#include "exporters/atomic_file.hpp"
#include "exporters/meshes/mesh_writers.hpp"
#include "packer/errors.hpp"

namespace packforge::exporters {
namespace {

using mesh::TetMesh;

// Elementary entity tags (positive, as .msh needs): particle i -> i + 1, binder -> N + 1;
// surfaces: interface of particle i with the binder -> i + 1, side s -> N + s, contact surfaces
// (merge policy) of particle i with particles of other materials -> N + 8 + i (an entity has one
// physical group, so a particle's binder interface and its contacts are two entities).
int volume_entity(const TetMesh& m, std::size_t t) {
  return m.tet_particle[t] >= 0 ? m.tet_particle[t] + 1 : static_cast<int>(m.particle_count) + 1;
}
int surface_entity(const TetMesh& m, std::size_t f) {
  const int n = static_cast<int>(m.particle_count);
  if (mesh::is_contact_tag(m.triangle_tag[f])) return n + 8 + m.triangle_particle[f];
  return m.triangle_particle[f] >= 0 ? m.triangle_particle[f] + 1 : n + m.triangle_tag[f];
}

struct Entity {
  int physical = 0;
  std::array<double, 6> box{std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                            std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
                            std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
  std::vector<std::size_t> elements;
  void grow(const Vec3& p) {
    for (int a = 0; a < 3; ++a) {
      box[a] = std::min(box[a], p[a]);
      box[3 + a] = std::max(box[3 + a], p[a]);
    }
  }
};

void physical_names(fmt::memory_buffer& out, const TetMesh& m) {
  const auto tags = mesh::triangle_tags(m);
  fmt::format_to(std::back_inserter(out), "$PhysicalNames\n{}\n", m.materials.size() + tags.size());
  for (std::size_t k = 0; k < m.materials.size(); ++k)
    fmt::format_to(std::back_inserter(out), "3 {} \"{}\"\n", k + 1, m.materials[k].name);
  for (auto tag : tags) fmt::format_to(std::back_inserter(out), "2 {} \"{}\"\n", tag, mesh::triangle_tag_name(m, tag));
  fmt::format_to(std::back_inserter(out), "$EndPhysicalNames\n");
}

// Periodic links: per periodic axis, the upper-face entity is the slave of the lower-face one.
void periodic_section(fmt::memory_buffer& out, const TetMesh& m, bool v41) {
  std::map<int, std::vector<const mesh::PeriodicPair*>> by_axis;
  for (const auto& p : m.periodic_pairs) by_axis[p.axis].push_back(&p);
  if (by_axis.empty()) return;
  const int n = static_cast<int>(m.particle_count);
  fmt::format_to(std::back_inserter(out), "$Periodic\n{}\n", by_axis.size());
  for (const auto& [axis, pairs] : by_axis) {
    std::array<double, 16> affine{1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1};
    affine[4 * axis + 3] = m.domain.edge_lengths()[axis];
    fmt::format_to(std::back_inserter(out), "2 {} {}\n", n + 2 + 2 * axis, n + 1 + 2 * axis);
    fmt::format_to(std::back_inserter(out), "{}", v41 ? "16" : "Affine");
    for (double a : affine) fmt::format_to(std::back_inserter(out), " {}", a);
    fmt::format_to(std::back_inserter(out), "\n{}\n", pairs.size());
    for (const auto* p : pairs) fmt::format_to(std::back_inserter(out), "{} {}\n", p->slave + 1, p->master + 1);
  }
  fmt::format_to(std::back_inserter(out), "$EndPeriodic\n");
}

std::string msh22(const TetMesh& m) {
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n");
  physical_names(out, m);
  fmt::format_to(std::back_inserter(out), "$Nodes\n{}\n", m.nodes.size());
  for (std::size_t i = 0; i < m.nodes.size(); ++i)
    fmt::format_to(std::back_inserter(out), "{} {} {} {}\n", i + 1, m.nodes[i].x, m.nodes[i].y, m.nodes[i].z);
  fmt::format_to(std::back_inserter(out), "$EndNodes\n$Elements\n{}\n", m.triangles.size() + m.tets.size());
  std::size_t id = 1;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    const auto& v = m.triangles[f];
    fmt::format_to(std::back_inserter(out), "{} 2 2 {} {} {} {} {}\n", id++, m.triangle_tag[f], surface_entity(m, f), v[0] + 1,
                   v[1] + 1, v[2] + 1);
  }
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    const auto& v = m.tets[t];
    fmt::format_to(std::back_inserter(out), "{} 4 2 {} {} {} {} {} {}\n", id++, m.tet_material[t] + 1, volume_entity(m, t),
                   v[0] + 1, v[1] + 1, v[2] + 1, v[3] + 1);
  }
  fmt::format_to(std::back_inserter(out), "$EndElements\n");
  periodic_section(out, m, false);
  return fmt::to_string(out);
}

std::string msh41(const TetMesh& m) {
  std::map<int, Entity> surfaces, volumes;
  for (std::size_t f = 0; f < m.triangles.size(); ++f) {
    Entity& e = surfaces[surface_entity(m, f)];
    e.physical = m.triangle_tag[f];
    e.elements.push_back(f);
    for (auto v : m.triangles[f]) e.grow(m.nodes[v]);
  }
  for (std::size_t t = 0; t < m.tets.size(); ++t) {
    Entity& e = volumes[volume_entity(m, t)];
    e.physical = m.tet_material[t] + 1;
    e.elements.push_back(t);
    for (auto v : m.tets[t]) e.grow(m.nodes[v]);
  }
  // Periodic links name the side entities: make sure both exist even if one is empty of
  // triangles in its own right (it never is for a conformal periodic mesh, but stay safe).
  fmt::memory_buffer out;
  fmt::format_to(std::back_inserter(out), "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n");
  physical_names(out, m);
  fmt::format_to(std::back_inserter(out), "$Entities\n0 0 {} {}\n", surfaces.size(), volumes.size());
  for (const auto& [tag, e] : surfaces)
    fmt::format_to(std::back_inserter(out), "{} {} {} {} {} {} {} 1 {} 0\n", tag, e.box[0], e.box[1], e.box[2], e.box[3], e.box[4],
                   e.box[5], e.physical);
  for (const auto& [tag, e] : volumes)
    fmt::format_to(std::back_inserter(out), "{} {} {} {} {} {} {} 1 {} 0\n", tag, e.box[0], e.box[1], e.box[2], e.box[3], e.box[4],
                   e.box[5], e.physical);
  fmt::format_to(std::back_inserter(out), "$EndEntities\n");
  // All nodes in one block on the binder volume: readers need no more, and node tags stay 1..N.
  const std::size_t n = m.nodes.size();
  fmt::format_to(std::back_inserter(out), "$Nodes\n1 {} 1 {}\n3 {} 0 {}\n", n, n, m.particle_count + 1, n);
  for (std::size_t i = 0; i < n; ++i) fmt::format_to(std::back_inserter(out), "{}\n", i + 1);
  for (const auto& p : m.nodes) fmt::format_to(std::back_inserter(out), "{} {} {}\n", p.x, p.y, p.z);
  fmt::format_to(std::back_inserter(out), "$EndNodes\n");
  const std::size_t total = m.triangles.size() + m.tets.size();
  fmt::format_to(std::back_inserter(out), "$Elements\n{} {} 1 {}\n", surfaces.size() + volumes.size(), total, total);
  std::size_t id = 1;
  for (const auto& [tag, e] : surfaces) {
    fmt::format_to(std::back_inserter(out), "2 {} 2 {}\n", tag, e.elements.size());
    for (auto f : e.elements) {
      const auto& v = m.triangles[f];
      fmt::format_to(std::back_inserter(out), "{} {} {} {}\n", id++, v[0] + 1, v[1] + 1, v[2] + 1);
    }
  }
  for (const auto& [tag, e] : volumes) {
    fmt::format_to(std::back_inserter(out), "3 {} 4 {}\n", tag, e.elements.size());
    for (auto t : e.elements) {
      const auto& v = m.tets[t];
      fmt::format_to(std::back_inserter(out), "{} {} {} {} {}\n", id++, v[0] + 1, v[1] + 1, v[2] + 1, v[3] + 1);
    }
  }
  fmt::format_to(std::back_inserter(out), "$EndElements\n");
  periodic_section(out, m, true);
  return fmt::to_string(out);
}

}  // namespace

void write_msh(const std::filesystem::path& path, const mesh::TetMesh& mesh, int version) {
  if (version != 41 && version != 22) throw ScenarioError("msh version must be 41 or 22, not " + std::to_string(version));
  write_text_atomically(path, version == 41 ? msh41(mesh) : msh22(mesh));
}

}  // namespace packforge::exporters
