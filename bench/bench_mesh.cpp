// SPDX-License-Identifier: MIT
/// @file Mesh stage benchmark: run time against error for several element sizes on random packs
/// (random sequential addition, largest first) in a periodic box. Prints one table row per size:
/// spheres, phi, h, tets, wall and CPU seconds, peak RSS, volume error per material, interface-area
/// error, min dihedral angle.
///
/// Usage: bench_mesh [SPHERES=500] [PHI=0.4] [H/R_MEAN list, default "1.0 0.7 0.5"]
/// Environment: BENCH_MESH_CIRCLE=n sets MeshOptions::elements_per_circle (default MeshOptions's, 12);
/// BENCH_MESH_GAP=g sets an explicit min_gap (world units); BENCH_MESH_HXT=1 the HXT volume mesher
/// (MeshOptions::volume_mesher); BENCH_MESH_GRADING=g sets MeshOptions::interface_grading (0: sizes
/// extended from the surfaces, the behaviour before session 6); BENCH_MESH_WORST=1 lists the worst elements (where they are:
/// nearest sphere surfaces and faces) and the reflex surface edges;
/// BENCH_MESH_CONSERVE=0 turns MeshOptions::conserve_particle_volume off;
/// BENCH_MESH_CSV=FILE appends one CSV row per size (CPU time of mesh_pack, peak RSS, load average;
/// a new file gets the header with the volume-conserving step's columns at the end).
#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <numbers>
#include <string>
#include <vector>

#include "mesh/mesh_pack.hpp"
#include "mesh/periodic_nudge.hpp"
#include "packer/pack_measures.hpp"
#include "packer/random.hpp"
#include "bench_rsa_pack.hpp"

using namespace packforge;
using packforge::bench::cpu_seconds;
using packforge::bench::rsa_pack;

int main(int argc, char** argv) {
  const std::size_t count = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 500;
  std::setvbuf(stdout, nullptr, _IOLBF, 0);
  const double phi = argc > 2 ? std::atof(argv[2]) : 0.4;
  std::vector<double> sizes;
  for (int k = 3; k < argc; ++k) sizes.push_back(std::atof(argv[k]));
  if (sizes.empty()) sizes = {1.0, 0.7, 0.5};
  const Pack pack = rsa_pack(count, phi, 42);
  std::printf("# %zu spheres placed, phi %.4f, box edge %.3f (r_mean 1)\n", pack.size(), packing_fraction(pack),
              pack.domain.edge_lengths().x);
  std::printf("| spheres | phi | h/r_mean | el./circle | min gap | max dphi/phi | nudged | tets | wall (s) | CPU (s) | peak RSS (MB) | AP vol. err | Al vol. err | binder vol. err | interface area err | min dihedral (deg) | min radius ratio |\n");
  std::printf("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n");
  for (double h : sizes) {
    // Prints each stage as the backend reports it and keeps the CPU time at each fraction.
    struct Timed final : Progress {
      std::map<double, double> cpu_at;  // progress fraction -> CPU seconds
      void update(double fraction, std::string_view status) override {
        const double now = cpu_seconds();
        cpu_at[fraction] = now;
        std::printf("#   cpu %.1f s: %.*s\n", now, static_cast<int>(status.size()), status.data());
      }
      // CPU seconds between two reported fractions (0 when either was not reported).
      double between(double from, double to) const {
        const auto a = cpu_at.find(from), b = cpu_at.find(to);
        return a == cpu_at.end() || b == cpu_at.end() ? 0.0 : b->second - a->second;
      }
    } progress;
    mesh::MeshOptions options{.element_size = h};
    if (const char* n = std::getenv("BENCH_MESH_CIRCLE")) options.elements_per_circle = std::atof(n);
    if (const char* g = std::getenv("BENCH_MESH_GAP")) options.min_gap = std::atof(g);
    if (std::getenv("BENCH_MESH_HXT")) options.volume_mesher = mesh::VolumeMesher::hxt;
    if (const char* g = std::getenv("BENCH_MESH_GRADING")) options.interface_grading = std::atof(g);
    if (const char* c = std::getenv("BENCH_MESH_CONSERVE")) options.conserve_particle_volume = std::atoi(c) != 0;
    if (std::getenv("BENCH_MESH_GAPS_ONLY")) {
      // The gap policy alone: how many spheres it moved, and which are still near tangency.
      const double gaps_cpu = cpu_seconds();
      const mesh::GapDecision d = mesh::apply_gap_policy(pack, options);
      std::printf("# gap policy in %.2f s CPU: min gap %.4f, max dphi/phi %.4f, %zu nudged (largest %.3f), %zu stuck, %zu shrunk\n",
                  cpu_seconds() - gaps_cpu, d.min_gap, d.largest_relative_change, d.nudged, d.largest_nudge, d.stuck, d.shrunk);
      std::size_t in_band = 0;
      for (std::size_t i = 0; i < pack.size(); ++i) {
        if (d.radii[i] <= 0) continue;
        const double s = std::min(h, 2 * std::numbers::pi * d.radii[i] / options.elements_per_circle);
        bool bad = false;
        mesh::for_each_periodic_feature(pack.domain, d.centres[i], [&](double dist) {
          bad = bad || mesh::in_tangency_band(dist, d.radii[i], s, mesh::TangencyBand{});
        });
        in_band += bad;
      }
      std::printf("# spheres left in a tangency band: %zu\n", in_band);
      continue;
    }
    const double cpu_before = cpu_seconds();
    const mesh::MeshResult r = mesh::mesh_pack(pack, options, progress);
    const double cpu = cpu_seconds() - cpu_before;
    progress.cpu_at[1.0] = cpu_seconds();
    progress.cpu_at[0.0] = cpu_before;
    // Stages, by the fractions the gmsh backend and mesh_pack report (mesh/gmsh_backend.cpp).
    // The convex patches come after the copy-out (they are flipped in the tetrahedral mesh).
    const double stage_geometry = progress.between(0.0, 0.15), stage_surface = progress.between(0.15, 0.4),
                 stage_volume = progress.between(0.4, 0.9), stage_copy = progress.between(0.9, 0.93),
                 stage_convex = progress.between(0.93, 0.95);
    // The volume-conserving step reports 0.97 when it runs (mesh_pack.cpp); quality and volumes follow it.
    const bool conserved = progress.cpu_at.count(0.97) > 0;
    const double stage_slivers = progress.between(0.95, conserved ? 0.97 : 1.0),
                 stage_conserve = conserved ? progress.between(0.97, 1.0) : 0.0;
    const mesh::FlipReport& slivers = r.flips;
    std::printf("# CPU by stage (s): gap policy + geometry + periodic %.1f, surfaces %.1f, convex patches %.1f, volumes %.1f, "
                "copy-out %.1f, slivers %.1f, volume conservation + quality %.1f\n",
                stage_geometry, stage_surface, stage_convex, stage_volume, stage_copy, stage_slivers, stage_conserve);
    std::printf("# slivers: %zu below 12 deg, %zu edge removals, %zu 2-3 flips, %zu nodes inserted, %zu left; min dihedral %.3f -> "
                "%.3f deg\n",
                slivers.candidates, slivers.edge_removals, slivers.face_flips, slivers.nodes_inserted, slivers.remaining,
                slivers.min_dihedral_before_deg, slivers.min_dihedral_after_deg);
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    const double peak_mb = static_cast<double>(usage.ru_maxrss) / 1024.0;
    double exact_area = 0, area = 0;
    for (double radius : r.gaps.radii) exact_area += 4 * std::numbers::pi * radius * radius;
    for (auto tag : mesh::triangle_tags(r.mesh)) if (mesh::is_interface_tag(tag)) area += mesh::tagged_area(r.mesh, tag);
    auto err = [&](std::size_t k) { return k < r.exact_volumes.size() ? r.mesh_volumes[k] / r.exact_volumes[k] - 1 : 0.0; };
    auto err_before = [&](std::size_t k) {
      return k < r.exact_volumes.size() ? r.mesh_volumes_before_conservation[k] / r.exact_volumes[k] - 1 : 0.0;
    };
    const mesh::VolumeConservationReport& vc = r.conservation;
    std::printf("# volume conservation: %zu particles, %zu held back, %zu limited (largest error %.2e), %zu left with necks, "
                "%zu on walls, %zu nodes moved (largest %.4f), bound %.2f deg; AP %+.4f -> %+.2e, Al %+.4f -> %+.2e\n",
                vc.particles, vc.held_back, vc.limited, vc.largest_limited_error, vc.left_with_necks, vc.left_on_walls,
                vc.moved_nodes, vc.largest_move, vc.min_dihedral_bound_deg, err_before(1), err(1), err_before(2), err(2));
    std::printf("| %zu | %.3f | %.2f | %.0f | %.4f | %.4f | %zu | %zu | %.1f | %.1f | %.0f | %+.4f | %+.4f | %+.4f | %+.4f | %.2f | %.3f |\n",
                pack.size(), packing_fraction(pack), h, options.elements_per_circle, r.gaps.min_gap,
                r.gaps.largest_relative_change, r.gaps.nudged, r.mesh.tets.size(), r.seconds, cpu, peak_mb, err(1), err(2),
                err(0), area / exact_area - 1, r.quality.min_dihedral_deg, r.quality.min_radius_ratio);
    std::printf("# gap policy: %zu nudged (largest %.3f), %zu stuck, %zu shrunk, %zu dropped\n", r.gaps.nudged,
                r.gaps.largest_nudge, r.gaps.stuck, r.gaps.shrunk, r.gaps.dropped);
    if (const char* csv = std::getenv("BENCH_MESH_CSV")) {
      std::FILE* f = std::fopen(csv, "a");
      if (f) {
        if (std::ftell(f) == 0) {
          std::fprintf(f, "spheres,phi,h_over_rmean,elements_per_circle,min_gap,max_fraction_change,nudged,tets,wall_s,cpu_s,"
                          "peak_rss_mb,ap_volume_error,al_volume_error,binder_volume_error,interface_area_error,"
                          "min_dihedral_deg,min_radius_ratio,inverted,load_average_1min,min_dihedral_backend_deg,edge_removals,"
                          "face_flips,nodes_inserted,stuck,cpu_geometry_s,cpu_surface_s,cpu_convex_s,cpu_volume_s,"
                          "cpu_copy_s,cpu_slivers_s,interface_grading,conserve_particle_volume,ap_volume_error_before,"
                          "al_volume_error_before,conserved_particles,held_back,limited,largest_error_after,cpu_conserve_s\n");
        }
        double load[1] = {0};
        getloadavg(load, 1);
        std::fprintf(f, "%zu,%.4f,%.3f,%.1f,%.5f,%.5f,%zu,%zu,%.2f,%.2f,%.0f,%.5f,%.5f,%.5f,%.5f,%.3f,%.4f,%zu,%.1f,%.3f,%zu,%zu,%zu,%zu,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%.2f,%d,%.5f,%.5f,%zu,%zu,%zu,%.2e,%.2f\n", pack.size(),
                     packing_fraction(pack), h, options.elements_per_circle, r.gaps.min_gap, r.gaps.largest_relative_change,
                     r.gaps.nudged, r.mesh.tets.size(), r.seconds, cpu, peak_mb, err(1), err(2), err(0), area / exact_area - 1,
                     r.quality.min_dihedral_deg, r.quality.min_radius_ratio, r.quality.inverted, load[0],
                     slivers.min_dihedral_before_deg, slivers.edge_removals, slivers.face_flips, slivers.nodes_inserted,
                     r.gaps.stuck, stage_geometry,
                     stage_surface, stage_convex, stage_volume, stage_copy, stage_slivers, options.interface_grading,
                     options.conserve_particle_volume ? 1 : 0, err_before(1), err_before(2), vc.particles, vc.held_back,
                     vc.limited, vc.largest_error_after, stage_conserve);
        std::fclose(f);
      }
    }
    if (std::getenv("BENCH_MESH_WORST")) {
      // Reflex edges of the particle surfaces (the surface mesh is not convex there).
      std::map<std::pair<std::uint32_t, std::uint32_t>, std::vector<std::size_t>> edge_tris;
      for (std::size_t t = 0; t < r.mesh.triangles.size(); ++t) {
        if (!mesh::is_interface_tag(r.mesh.triangle_tag[t])) continue;
        const auto& f = r.mesh.triangles[t];
        for (int e = 0; e < 3; ++e) edge_tris[std::minmax(f[e], f[(e + 1) % 3])].push_back(t);
      }
      std::size_t reflex = 0, edges_total = 0;
      for (const auto& [edge, tris] : edge_tris) {
        if (tris.size() != 2) continue;
        ++edges_total;
        const auto& f = r.mesh.triangles[tris[0]];
        const auto& g = r.mesh.triangles[tris[1]];
        std::uint32_t d = 0;
        for (auto x : g) if (x != edge.first && x != edge.second) d = x;
        const Vec3 a = r.mesh.nodes[f[0]], u = r.mesh.nodes[f[1]] - a, w = r.mesh.nodes[f[2]] - a;
        const Vec3 n{u.y * w.z - u.z * w.y, u.z * w.x - u.x * w.z, u.x * w.y - u.y * w.x};
        if (dot(n, r.mesh.nodes[d] - a) > 1e-14) ++reflex;
      }
      std::printf("# reflex interface edges: %zu of %zu\n", reflex, edges_total);
      // Where the worst elements are: labels and distance of the centroid to the nearest sphere surface.
      std::vector<std::pair<double, std::size_t>> worst;
      for (std::size_t t = 0; t < r.mesh.tets.size(); ++t) {
        const auto& v = r.mesh.tets[t];
        double m = 180;
        for (double a : mesh::dihedral_angles(r.mesh.nodes[v[0]], r.mesh.nodes[v[1]], r.mesh.nodes[v[2]], r.mesh.nodes[v[3]]))
          m = std::min(m, a * 180 / std::numbers::pi);
        worst.push_back({m, t});
      }
      std::sort(worst.begin(), worst.end());
      const Vec3 lo = pack.domain.lower(), up = pack.domain.upper();
      // The sphere (particle index, signed surface distance) nearest to a point, minimum image.
      auto nearest_sphere = [&](const Vec3& x) {
        std::pair<double, int> best{1e300, -1};
        for (std::size_t q = 0; q < pack.size(); ++q) {
          if (r.gaps.radii[q] <= 0) continue;
          const double s = norm(pack.domain.minimum_image(x - r.gaps.centres[q])) - r.gaps.radii[q];
          if (std::abs(s) < std::abs(best.first)) best = {s, static_cast<int>(q)};
        }
        return best;
      };
      // The box faces a point lies on ("x-y+" ...).
      auto faces_of = [&](const Vec3& x) {
        std::string on;
        const double tol = 1e-9 * pack.domain.edge_lengths().x;
        for (int a = 0; a < 3; ++a) {
          if (std::abs(x[a] - lo[a]) < tol) on += std::string(1, "xyz"[a]) + "-";
          if (std::abs(x[a] - up[a]) < tol) on += std::string(1, "xyz"[a]) + "+";
        }
        return on.empty() ? std::string("interior") : on;
      };
      // Every face plane, edge line and corner a sphere crosses or nearly misses: the cap
      // thickness r - d there, in units of the sphere's surface element size, and the angle.
      auto describe_caps = [&](int q) {
        const Vec3 c = pack.domain.wrap(r.gaps.centres[q]);
        const double rq = r.gaps.radii[q];
        const double s = std::min(h, 2 * std::numbers::pi * rq / options.elements_per_circle);
        std::printf("#     sphere %d: centre (%.4f %.4f %.4f) r %.4f (pack r %.4f), surface size %.3f\n", q, c.x, c.y, c.z, rq,
                    pack.radii[q], s);
        for (int mask = 1; mask < 8; ++mask)
          for (int ends = 0; ends < 8; ++ends) {
            if (ends & ~mask) continue;
            double d2 = 0;
            std::string name;
            for (int a = 0; a < 3; ++a) {
              if (!(mask >> a & 1)) continue;
              const double d = (ends >> a & 1) ? up[a] - c[a] : c[a] - lo[a];
              d2 += d * d;
              name += std::string(1, "xyz"[a]) + ((ends >> a & 1) ? "+" : "-");
            }
            const double d = std::sqrt(d2);
            if (d > rq + s) continue;
            const char* kind = mask == 1 || mask == 2 || mask == 4 ? "face" : mask == 7 ? "corner" : "edge";
            if (d < rq) {
              std::printf("#       crosses %s %s: cap %.4f (%.2f s), angle %.1f deg\n", kind, name.c_str(), rq - d, (rq - d) / s,
                          std::acos(d / rq) * 180 / std::numbers::pi);
            } else {
              std::printf("#       misses %s %s by %.4f (%.2f s)\n", kind, name.c_str(), d - rq, (d - rq) / s);
            }
          }
      };
      for (std::size_t k = 0; k < std::min<std::size_t>(8, worst.size()); ++k) {
        const auto& v = r.mesh.tets[worst[k].second];
        const Vec3 c = (r.mesh.nodes[v[0]] + r.mesh.nodes[v[1]] + r.mesh.nodes[v[2]] + r.mesh.nodes[v[3]]) * 0.25;
        double longest = 0, shortest = 1e300;
        for (int a = 0; a < 4; ++a)
          for (int b = a + 1; b < 4; ++b) {
            const double l = norm(r.mesh.nodes[v[a]] - r.mesh.nodes[v[b]]);
            longest = std::max(longest, l);
            shortest = std::min(shortest, l);
          }
        std::printf("#   %.3f deg, particle %d, centroid (%.3f %.3f %.3f), edges %.3f..%.3f\n", worst[k].first,
                    r.mesh.tet_particle[worst[k].second], c.x, c.y, c.z, shortest, longest);
        std::vector<int> spheres;
        for (int k4 = 0; k4 < 4; ++k4) {
          const Vec3 x = r.mesh.nodes[v[k4]];
          const auto [sd, q] = nearest_sphere(x);
          std::printf("#       node (%.4f %.4f %.4f) %s, sphere %d at %+.2e\n", x.x, x.y, x.z, faces_of(x).c_str(), q, sd);
          if (q >= 0 && std::abs(sd) < 1e-6 && std::find(spheres.begin(), spheres.end(), q) == spheres.end()) spheres.push_back(q);
        }
        const int i = r.mesh.tet_particle[worst[k].second];
        if (i >= 0 && std::find(spheres.begin(), spheres.end(), i) == spheres.end()) spheres.push_back(i);
        if (spheres.empty()) spheres.push_back(nearest_sphere(c).second);
        for (int q : spheres) describe_caps(q);
      }
    }
    std::fflush(stdout);
  }
  return 0;
}
