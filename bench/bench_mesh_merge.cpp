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
/// runs only that policy.
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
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
    NullProgress progress;
    const mesh::MeshOptions options{.element_size = h, .gap_policy = policy, .elements_per_circle = circle};
    const double before = cpu_seconds();
    const mesh::MeshResult r = mesh::mesh_pack(pack, options, progress);
    const double cpu = cpu_seconds() - before;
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
             "min_dihedral_deg,inverted,load\n";
      }
      f << source << ',' << pack.size() << ',' << packing_fraction(pack) << ',' << h << ',' << circle << ','
        << (merge ? "merge" : "shrink") << ',' << r.gaps.min_gap << ',' << r.gaps.necks.size() << ',' << r.gaps.bodies << ','
        << r.gaps.largest_body << ',' << r.gaps.shrunk << ',' << r.gaps.unmerged << ',' << r.gaps.neck_fraction << ','
        << r.gaps.largest_relative_change << ',' << r.mesh.tets.size() << ',' << cpu << ',' << peak_mb << ','
        << meshed / exact - 1 << ',' << binder_err << ',' << r.quality.min_dihedral_deg << ',' << r.quality.inverted << ','
        << load[0] << '\n';
    }
  }
  return 0;
}
