// SPDX-License-Identifier: MIT
/// @file The mesh stage's entry: validation, gap policy, backend, periodic pairs, quality.
#include "mesh/mesh_pack.hpp"

#include <algorithm>
#include <chrono>

#include "mesh/cgal_backend.hpp"
#include "mesh/gmsh_backend.hpp"
#include "mesh/periodic_pairs.hpp"
#include "packer/errors.hpp"
#include "packer/pack_measures.hpp"

namespace packforge::mesh {

std::vector<double> exact_material_volumes(const Pack& pack, const GapDecision& decision) {
  std::vector<double> volumes(decision.materials.size(), 0.0);
  double particles = 0;
  for (std::size_t i = 0; i < pack.size(); ++i) {
    const double v = sphere_volume(decision.radii[i]);
    volumes[decision.material[i]] += v;
    particles += v;
  }
  for (const auto& neck : decision.necks) {  // the merge policy's necks, in their owners' materials
    volumes[decision.material[neck.owner]] += neck.volume;
    particles += neck.volume;
  }
  volumes[0] = pack.domain.volume() - particles;
  return volumes;
}

MeshResult mesh_pack(const Pack& pack, const MeshOptions& options, Progress& progress) {
  check_options(options);
  check_well_formed(pack, "pack to mesh");
  progress.start("meshing");
  MeshResult result;
  try {
    result.gaps = apply_gap_policy(pack, options);
    // The backends mesh the spheres where the gap policy put them.
    Pack meshed = pack;
    meshed.centres = result.gaps.centres;
    const auto start = std::chrono::steady_clock::now();
    result.mesh = options.backend == MeshBackend::cgal ? detail::mesh_with_cgal(meshed, result.gaps, options, progress)
                                                       : detail::mesh_with_gmsh(meshed, result.gaps, options, progress);
    // The slivers a backend's optimiser leaves have all four nodes on surfaces (thin caps and
    // layers between a face and a sphere); flips and new interior nodes mend them.
    if (options.optimize) {
      progress.update(0.95, "removing slivers");
      result.flips = improve_by_flips(result.mesh);
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    const Vec3 e = pack.domain.edge_lengths();
    orient_contact_triangles(result.mesh);
    result.mesh.periodic_pairs = match_periodic_nodes(result.mesh, 1e-6 * std::max({e.x, e.y, e.z}));
    result.mesh_volumes_before_conservation = material_volumes(result.mesh);
    if (options.conserve_particle_volume) {
      // After the pairs are matched: the step moves each pair's nodes together. Particles in a
      // merged body share nodes with their partners and are left as they are.
      progress.update(0.97, "conserving particle volumes");
      std::vector<bool> merged(pack.size(), false);
      for (std::size_t i = 0; i < result.gaps.body.size(); ++i) merged[i] = result.gaps.body[i] >= 0;
      result.conservation = conserve_particle_volumes(result.mesh, result.gaps.centres, result.gaps.radii, merged);
    }
    check_structure(result.mesh);
    result.quality = measure_quality(result.mesh);
    result.exact_volumes = exact_material_volumes(pack, result.gaps);
    result.mesh_volumes = material_volumes(result.mesh);
  } catch (...) {
    progress.finish();
    throw;
  }
  progress.finish();
  return result;
}

}  // namespace packforge::mesh
