// SPDX-License-Identifier: MIT
/// @file Mesh accuracy benchmark, the mesh half: meshes the simple cubic array (eight cells of one
/// sphere at volume fraction 0.2, conductivity 10 in a matrix of 1, periodic 2 x 2 x 2 box) or
/// the RSA pack of bench_mesh at a given element size h and elements per circle, with the
/// defaults otherwise, and writes the XDMF mesh, the tag counts and the figures of the run into a
/// folder; bench/bench_mesh_accuracy.py solves conduction on it with dolfinx and reports k_eff
/// against the reference (bench/README.md, "Meshes").
///
/// Usage: bench_mesh_accuracy sc H_OVER_R EL_PER_CIRCLE FOLDER
///        bench_mesh_accuracy rsa SPHERES PHI H_OVER_R_MEAN EL_PER_CIRCLE FOLDER
/// Environment: BENCH_MESH_GRADING=g sets MeshOptions::interface_grading (0: the sizes before session 6);
/// BENCH_MESH_CONSERVE=0 turns MeshOptions::conserve_particle_volume off (recorded in run.txt).
/// FOLDER gets pack.xdmf (+ pack_facets.xdmf and the .h5 files), expected.txt (counts per cell
/// tag and facet tag, conductivity per material tag) and run.txt (key value lines: tets, CPU
/// seconds of mesh_pack, volume errors per material, interface-area error, min dihedral angle).
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <numbers>
#include <string>

#include "bench_rsa_pack.hpp"
#include "exporters/meshes/mesh_writers.hpp"
#include "mesh/mesh_pack.hpp"
#include "packer/pack_measures.hpp"

using namespace packforge;

namespace {

// "cells TAG COUNT", "facets TAG COUNT", "conductivity TAG VALUE": what the dolfinx reader checks
// the tags against, and the conductivity per cell tag (tags as in the XDMF: material index + 1).
void write_expected(const std::filesystem::path& path, const mesh::TetMesh& m) {
  std::map<int, std::size_t> cells, facets;
  for (auto k : m.tet_material) ++cells[k + 1];
  for (auto t : m.triangle_tag) ++facets[t];
  std::ofstream out(path);
  out << "nodes " << m.nodes.size() << "\ntets " << m.tets.size() << "\n";
  for (auto [k, n] : cells) out << "cells " << k << " " << n << "\n";
  for (auto [k, n] : facets) out << "facets " << k << " " << n << "\n";
  for (std::size_t k = 0; k < m.materials.size(); ++k)
    out << "conductivity " << k + 1 << " " << m.materials[k].properties.conductivity << "\n";
}

int usage() {
  std::fprintf(stderr,
               "usage: bench_mesh_accuracy sc H_OVER_R EL_PER_CIRCLE FOLDER\n"
               "       bench_mesh_accuracy rsa SPHERES PHI H_OVER_R_MEAN EL_PER_CIRCLE FOLDER\n");
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage();
  const std::string kind = argv[1];
  Pack pack;
  double h = 0, per_circle = 0;
  std::filesystem::path folder;
  if (kind == "sc" && argc == 5) {
    // The array of tests/unit/test_mesh_samples.cpp (ScArraySamples); h in units of the radius.
    const double fraction = 0.2, radius = std::cbrt(3 * fraction / (4 * std::numbers::pi));
    pack = make_pack(Domain::periodic_box({2, 2, 2}));
    pack.binder.properties.conductivity = 1.0;
    pack.species[0].properties.conductivity = 10.0;
    for (int c = 0; c < 8; ++c) pack.add({0.5 + (c & 1), 0.5 + (c >> 1 & 1), 0.5 + (c >> 2 & 1)}, radius, 0);
    h = std::atof(argv[2]) * radius;
    per_circle = std::atof(argv[3]);
    folder = argv[4];
  } else if (kind == "rsa" && argc == 7) {
    pack = bench::rsa_pack(std::strtoul(argv[2], nullptr, 10), std::atof(argv[3]), 42);
    h = std::atof(argv[4]);
    per_circle = std::atof(argv[5]);
    folder = argv[6];
  } else {
    return usage();
  }
  if (!(h > 0) || !(per_circle > 0)) return usage();
  NullProgress progress;
  const double cpu_before = bench::cpu_seconds();
  mesh::MeshOptions options{.element_size = h, .elements_per_circle = per_circle};
  if (const char* g = std::getenv("BENCH_MESH_GRADING")) options.interface_grading = std::atof(g);
  if (const char* c = std::getenv("BENCH_MESH_CONSERVE")) options.conserve_particle_volume = std::atoi(c) != 0;
  const mesh::MeshResult r = mesh::mesh_pack(pack, options, progress);
  const double cpu = bench::cpu_seconds() - cpu_before;
  std::filesystem::create_directories(folder);
  exporters::write_meshes(folder, "pack", r, {"xdmf"});
  write_expected(folder / "expected.txt", r.mesh);
  double exact_area = 0, area = 0;
  for (double radius : r.gaps.radii) exact_area += 4 * std::numbers::pi * radius * radius;
  for (auto tag : mesh::triangle_tags(r.mesh))
    if (mesh::is_interface_tag(tag)) area += mesh::tagged_area(r.mesh, tag);
  std::ofstream run(folder / "run.txt");
  run << "kind " << kind << "\ninterface_grading " << options.interface_grading << "\nh " << h << "\nelements_per_circle " << per_circle << "\ntets " << r.mesh.tets.size()
      << "\nnodes " << r.mesh.nodes.size() << "\ncpu_s " << cpu << "\nmin_dihedral_deg " << r.quality.min_dihedral_deg
      << "\ninterface_area_error " << area / exact_area - 1
      << "\nconserve_particle_volume " << (options.conserve_particle_volume ? 1 : 0) << "\n";
  for (std::size_t k = 0; k < r.exact_volumes.size(); ++k)
    run << "volume_error_" << k << " " << r.mesh_volumes[k] / r.exact_volumes[k] - 1 << "\n";
  std::printf("%s h %.4f, %.0f el./circle: %zu tets, %.1f s CPU, min dihedral %.2f deg -> %s\n", kind.c_str(), h,
              per_circle, r.mesh.tets.size(), cpu, r.quality.min_dihedral_deg, folder.c_str());
  return 0;
}
