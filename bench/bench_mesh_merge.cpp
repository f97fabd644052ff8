// SPDX-License-Identifier: MIT
/// @file Gap policies compared: the same pack meshed with "shrink" and with "merge" (gmsh backend),
/// one table row each: necks, bodies, pairs shrunk instead, neck fraction, the largest change of a
/// material's volume fraction, tetrahedra, CPU time of mesh_pack, peak RSS, volume errors, quality.
///
/// Usage: bench_mesh_merge PACK [H=1.0] [ELEMENTS_PER_CIRCLE=16]
///   PACK: a pack file (.h5 or .txt), or "rsa:N:PHI" for the random sequential addition pack of
///   bench_mesh.cpp (radii uniform in [0.75, 1.25], seed 42, largest first), H in units of the
///   mean radius.
/// Environment: BENCH_MERGE_CSV=FILE appends one CSV row per policy; BENCH_MERGE_POLICIES=merge
/// runs only that policy. Each stage the backend reports is printed with the CPU time spent before
/// the next one; the CSV keeps the gap policy, the particle solids (merge: fuse and cut), the 3-D
/// fragment with the tags and periodic faces, the surface mesh, the volume mesh, and the rest
/// (copy-out, convex patches, slivers, quality).
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <string>
#include <vector>

#include "exporters/pack_file.hpp"
#include "mesh/mesh_pack.hpp"
#include "packer/pack_measures.hpp"
#include "packer/random.hpp"
#include "bench_rsa_pack.hpp"

using namespace packforge;
using packforge::bench::cpu_seconds;
using packforge::bench::rsa_pack;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: bench_mesh_merge PACK|rsa:N:PHI [H] [ELEMENTS_PER_CIRCLE]\n");
    return 2;
  }
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const std::string source = argv[1];
  Pack pack;
  if (source.rfind("rsa:", 0) == 0) {
    const auto colon = source.find(':', 4);
    pack = rsa_pack(std::strtoul(source.substr(4, colon - 4).c_str(), nullptr, 10), std::atof(source.c_str() + colon + 1), 42);
  } else {
    pack = exporters::read_pack(source);
  }
  double r_mean = 0;
  for (double r : pack.radii) r_mean += r / static_cast<double>(pack.size());
  const double h = (argc > 2 ? std::atof(argv[2]) : 1.0) * r_mean;
  const double circle = argc > 3 ? std::atof(argv[3]) : 16.0;
  double load[1] = {0};
  getloadavg(load, 1);
  std::printf("# %s: %zu spheres, phi %.4f, r_mean %.4g, h %.4g, %.0f el./circle, load %.1f\n", source.c_str(), pack.size(),
              packing_fraction(pack), r_mean, h, circle, load[0]);
  std::printf("| policy | min gap | necks | bodies | largest body | shrunk | shrunk instead | neck f | max dphi/phi | tets | CPU (s) | peak RSS (MB) | particle vol. err | binder vol. err | min dihedral (deg) | inverted |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  const char* only = std::getenv("BENCH_MERGE_POLICIES");
  for (const mesh::GapPolicy policy : {mesh::GapPolicy::shrink, mesh::GapPolicy::merge}) {
    const bool merge = policy == mesh::GapPolicy::merge;
    if (only && std::string(only) != (merge ? "merge" : "shrink")) continue;
    // CPU time at each fraction the backend reports (gmsh_geometry: 0.05 after the particle
    // solids; gmsh_backend: 0.15 surfaces, 0.4 volumes, 0.9 copy-out).
    struct Timed final : Progress {
      std::map<double, double> cpu_at;
      void update(double fraction, std::string_view status) override {
        cpu_at[fraction] = cpu_seconds();
        std::printf("#   cpu %.1f s: %.*s\n", cpu_at[fraction], static_cast<int>(status.size()), status.data());
      }
      double at(double fraction, double otherwise) const {
        const auto it = cpu_at.find(fraction);
        return it == cpu_at.end() ? otherwise : it->second;
      }
    } progress;
    const mesh::MeshOptions options{.element_size = h, .gap_policy = policy, .elements_per_circle = circle};
    const double before = cpu_seconds();
    const mesh::GapDecision gaps = mesh::apply_gap_policy(pack, options);
    const double gap_cpu = cpu_seconds() - before;
    const double start = cpu_seconds();
    const mesh::MeshResult r = mesh::mesh_pack(pack, options, progress);
    const double end = cpu_seconds();
    const double cpu = end - start;
    // Stages: [start, 0.05] gap policy and solids, [0.05, 0.15] fragment, tags and periodic faces
    // (the shrink path's surface-built model is all in the first), [0.15, 0.4] surfaces,
    // [0.4, 0.9] volumes, [0.9, end] the rest.
    const double t05 = progress.at(0.05, start), t15 = progress.at(0.15, t05), t40 = progress.at(0.4, t15),
                 t90 = progress.at(0.9, t40);
    const double stage[5] = {t05 - start - gap_cpu, t15 - t05, t40 - t15, t90 - t40, end - t90};
    std::printf("# CPU by stage (s): gap policy %.1f, solids %.1f, fragment + tags + periodic %.1f, surfaces %.1f, volumes %.1f, "
                "copy-out + convex patches + slivers + quality %.1f (necks in the decision: %zu)\n",
                gap_cpu, stage[0], stage[1], stage[2], stage[3], stage[4], gaps.necks.size());
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
    double exact = 0, meshed = 0;
    for (std::size_t k = 1; k < r.exact_volumes.size(); ++k) {
      exact += r.exact_volumes[k];
      meshed += r.mesh_volumes[k];
    }
    const double binder_err = r.mesh_volumes[0] / r.exact_volumes[0] - 1;
    getloadavg(load, 1);
    std::printf("| %s | %.4g | %zu | %zu | %zu | %zu | %zu | %.3f | %.4f | %zu | %.1f | %.0f | %+.4f | %+.4f | %.2f | %zu |\n",
                merge ? "merge" : "shrink", r.gaps.min_gap, r.gaps.necks.size(), r.gaps.bodies, r.gaps.largest_body,
                r.gaps.shrunk, r.gaps.unmerged, r.gaps.neck_fraction, r.gaps.largest_relative_change, r.mesh.tets.size(), cpu,
                peak_mb, meshed / exact - 1, binder_err, r.quality.min_dihedral_deg, r.quality.inverted);
    if (const char* csv = std::getenv("BENCH_MERGE_CSV")) {
      const bool fresh = !std::ifstream(csv).good();
      std::ofstream f(csv, std::ios::app);
      if (fresh) {
        f << "pack,spheres,phi,h,elements_per_circle,policy,min_gap,necks,bodies,largest_body,shrunk,shrunk_instead,"
             "neck_fraction,max_relative_change,tets,cpu_s,peak_rss_mb,particle_volume_error,binder_volume_error,"
             "min_dihedral_deg,inverted,load,cpu_gap_policy_s,cpu_solids_s,cpu_fragment_s,cpu_surfaces_s,cpu_volumes_s,"
             "cpu_rest_s\n";
      }
      f << source << ',' << pack.size() << ',' << packing_fraction(pack) << ',' << h << ',' << circle << ','
        << (merge ? "merge" : "shrink") << ',' << r.gaps.min_gap << ',' << r.gaps.necks.size() << ',' << r.gaps.bodies << ','
        << r.gaps.largest_body << ',' << r.gaps.shrunk << ',' << r.gaps.unmerged << ',' << r.gaps.neck_fraction << ','
        << r.gaps.largest_relative_change << ',' << r.mesh.tets.size() << ',' << cpu << ',' << peak_mb << ','
        << meshed / exact - 1 << ',' << binder_err << ',' << r.quality.min_dihedral_deg << ',' << r.quality.inverted << ','
        << load[0] << ',' << gap_cpu << ',' << stage[0] << ',' << stage[1] << ',' << stage[2] << ',' << stage[3] << ','
        << stage[4] << '\n';
    }
  }
  return 0;
}
