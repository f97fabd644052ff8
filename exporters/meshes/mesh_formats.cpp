// SPDX-License-Identifier: MIT
/// @file The mesh formats by name, the run report, and the one call that writes a scene's formats.
#include <fmt/format.h>

#include "exporters/atomic_file.hpp"
#include "exporters/meshes/mesh_writers.hpp"
#include "exporters/meshes/text_buffer.hpp"
#include "packer/errors.hpp"

namespace packforge::exporters {


MeshFormat parse_mesh_format(std::string_view name) {
  if (name == "openfoam") return MeshFormat::openfoam;
  if (name == "xdmf") return MeshFormat::xdmf;
  if (name == "msh41") return MeshFormat::msh41;
  if (name == "msh22") return MeshFormat::msh22;
  if (name == "vtu") return MeshFormat::vtu;
  throw ScenarioError("mesh format must be one of openfoam, xdmf, msh41, msh22, vtu, not \"" + std::string(name) + "\"");
}

namespace {

// The settings the mesh was made with, as the scene's [mesh] keys name them (docs/scene-format.md).
void put_settings(fmt::memory_buffer& out, const mesh::MeshOptions& o) {
  put(out, "backend = {}\nelement_size = {}\n", mesh::backend_name(o.backend), o.element_size);
  if (o.min_gap) {
    put(out, "min_gap_requested = {}\n", *o.min_gap);
  } else {
    put(out, "min_gap_requested = auto\n");  // from the element size and the volume budget
  }
  put(out, "cutoff_diameter = {}\nelements_per_circle = {}\ninterface_grading = {}\nconserve_particle_volume = {}\n"
      "volume_mesher = {}\noptimize = {}\n",
      o.cutoff_diameter, o.elements_per_circle, o.interface_grading, o.conserve_particle_volume,
      mesh::volume_mesher_name(o.volume_mesher), o.optimize);
}

}  // namespace

void write_mesh_report(const std::filesystem::path& path, const mesh::MeshResult& r,
                       const std::optional<mesh::MeshOptions>& options) {
  fmt::memory_buffer out;
  put(out, "# packforge mesh report (lengths in {})\n", unit_name(r.mesh.unit));
  if (options) put_settings(out, *options);
  put(out, "unit = {}\nnodes = {}\ntetrahedra = {}\ntriangles = {}\nperiodic_pairs = {}\n", unit_name(r.mesh.unit),
      r.mesh.nodes.size(), r.mesh.tets.size(), r.mesh.triangles.size(), r.mesh.periodic_pairs.size());
  put(out, "min_gap = {}\nparticles_shrunk = {}\nparticles_cut_off = {}\nparticles_dropped = {}\n", r.gaps.min_gap, r.gaps.shrunk,
      r.gaps.cut_off, r.gaps.dropped);
  put(out, "largest_relative_fraction_change = {}\n", r.gaps.largest_relative_change);
  // The merge policy: pairs joined by necks, the bodies they make, refused pairs (shrunk).
  put(out, "gap_policy = {}\n", mesh::gap_policy_name(r.gaps.policy));
  if (r.gaps.policy == mesh::GapPolicy::merge) {
    put(out, "merge_gap = {}\nmerged_pairs = {}\nmerged_bodies = {}\nlargest_body = {}\npairs_shrunk_instead = {}\n"
        "neck_fraction = {}\n",
        r.gaps.merge_gap, r.gaps.necks.size(), r.gaps.bodies, r.gaps.largest_body, r.gaps.unmerged, r.gaps.neck_fraction);
  }
  // Particles moved off grazing contact with periodic faces (volume unchanged); their meshed
  // centres are the ones in the mesh, not the pack's.
  put(out, "particles_nudged = {}\nlargest_nudge = {}\nparticles_near_tangency_left = {}\n", r.gaps.nudged,
      r.gaps.largest_nudge, r.gaps.stuck);
  for (std::size_t k = 0; k < r.gaps.fractions.size(); ++k) {
    const auto& f = r.gaps.fractions[k];
    put(out, "material.{}.fraction_in_pack = {}\nmaterial.{}.fraction_resolved = {}\nmaterial.{}.fraction_meshed = {}\n"
        "material.{}.relative_change = {}\n",
        f.material, f.in_pack, f.material, f.resolved, f.material, f.meshed, f.material, f.relative_change);
    if (r.gaps.policy == mesh::GapPolicy::merge) put(out, "material.{}.fraction_in_necks = {}\n", f.material, f.necks);
    if (k < r.exact_volumes.size()) {
      put(out, "material.{}.exact_volume = {}\nmaterial.{}.mesh_volume = {}\n", f.material, r.exact_volumes[k], f.material,
          r.mesh_volumes[k]);
      // The relative volume errors before and after the volume-conserving step (equal when off).
      if (k < r.mesh_volumes_before_conservation.size() && r.exact_volumes[k] > 0) {
        put(out, "material.{}.volume_error_before_conservation = {}\nmaterial.{}.volume_error = {}\n", f.material,
            r.mesh_volumes_before_conservation[k] / r.exact_volumes[k] - 1, f.material,
            r.mesh_volumes[k] / r.exact_volumes[k] - 1);
      }
    }
    const auto& p = r.mesh.materials[k].properties;
    put(out, "material.{}.density = {}\nmaterial.{}.conductivity = {}\nmaterial.{}.heat_capacity = {}\n", f.material, p.density,
        f.material, p.conductivity, f.material, p.heat_capacity);
  }
  // The volume-conserving step (mesh/volume_conserving_surfaces.hpp): particles corrected, left
  // as they are (necks, walls), held back or limited by the dihedral bound, residual errors.
  const auto& vc = r.conservation;
  put(out, "conserved_particles = {}\nconservation_left_with_necks = {}\nconservation_left_on_walls = {}\n"
      "conservation_held_back = {}\nconservation_limited = {}\nconservation_largest_error_before = {}\n"
      "conservation_largest_error_after = {}\nconservation_largest_move = {}\nconservation_min_dihedral_bound_deg = {}\n"
      "conservation_min_radius_ratio_bound = {}\n",
      vc.particles, vc.left_with_necks, vc.left_on_walls, vc.held_back, vc.limited, vc.largest_error_before,
      vc.largest_error_after, vc.largest_move, vc.min_dihedral_bound_deg, vc.min_radius_ratio_bound);
  put(out, "min_dihedral_deg = {}\nmax_dihedral_deg = {}\nmin_radius_ratio = {}\nmean_radius_ratio = {}\ninverted = {}\n",
      r.quality.min_dihedral_deg, r.quality.max_dihedral_deg, r.quality.min_radius_ratio, r.quality.mean_radius_ratio,
      r.quality.inverted);
  put(out, "radius_ratio_histogram =");
  for (auto c : r.quality.radius_ratio_histogram) put(out, " {}", c);
  put(out, "\nseconds = {}\n", r.seconds);
  write_text_atomically(path, fmt::to_string(out));
}

std::vector<std::filesystem::path> write_meshes(const std::filesystem::path& folder, const std::string& stem,
                                                const mesh::MeshResult& result, const std::vector<std::string>& formats,
                                                const std::optional<mesh::MeshOptions>& options) {
  std::vector<MeshFormat> parsed;
  for (const auto& f : formats) parsed.push_back(parse_mesh_format(f));  // all names checked before writing
  std::error_code error;
  std::filesystem::create_directories(folder, error);
  if (error) throw IoError("cannot create " + folder.string() + ": " + error.message());
  std::vector<std::filesystem::path> written;
  for (MeshFormat f : parsed) {
    switch (f) {
      case MeshFormat::msh41: written.push_back(folder / (stem + ".msh")); write_msh(written.back(), result.mesh, 41); break;
      case MeshFormat::msh22: written.push_back(folder / (stem + "_v22.msh")); write_msh(written.back(), result.mesh, 22); break;
      case MeshFormat::vtu: written.push_back(folder / (stem + ".vtu")); write_vtu(written.back(), result.mesh); break;
      case MeshFormat::xdmf: written.push_back(folder / (stem + ".xdmf")); write_xdmf(written.back(), result.mesh); break;
      case MeshFormat::openfoam:
        written.push_back(folder / (stem + "_openfoam"));
        write_openfoam(written.back(), result.mesh);
        break;
    }
  }
  written.push_back(folder / (stem + "_mesh_report.txt"));
  write_mesh_report(written.back(), result, options);
  return written;
}

}  // namespace packforge::exporters
