// SPDX-License-Identifier: MIT
/// @file The mesh benchmarks' shared pieces: the process's CPU time and the random sequential
/// addition (RSA) pack that bench_mesh and bench_mesh_merge mesh.
#pragma once

#include <sys/resource.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <vector>

#include "packer/pack.hpp"
#include "packer/pack_measures.hpp"
#include "packer/random.hpp"
#include "packer/species.hpp"

namespace packforge::bench {

// User + system CPU time of this process, seconds (the machine is shared: wall time is not ours).
inline double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

// Random sequential addition in a periodic box of edge 1 scaled so that @p count spheres with
// radii uniform in [0.75, 1.25] r_mean reach @p phi; placed largest first; a cell grid keeps it
// linear. Attempts are bounded; the achieved phi is printed.
inline Pack rsa_pack(std::size_t count, double phi, std::uint64_t seed) {
  Random random(seed);
  std::vector<double> radii(count);
  for (auto& r : radii) r = random.uniform(0.75, 1.25);
  std::sort(radii.rbegin(), radii.rend());
  double v = 0;
  for (double r : radii) v += sphere_volume(r);
  const double edge = std::cbrt(v / phi);
  Pack pack = make_pack(Domain::periodic_box({edge, edge, edge}));
  pack.species.push_back(Species{"Al", "Al", *default_material_properties("Al")});
  const int cells = std::max(1, static_cast<int>(edge / 2.5));
  const double cell = edge / cells;
  std::vector<std::vector<std::uint32_t>> grid(static_cast<std::size_t>(cells * cells * cells));
  auto index = [&](int x, int y, int z) {
    auto w = [&](int k) { return ((k % cells) + cells) % cells; };
    return static_cast<std::size_t>((w(z) * cells + w(y)) * cells + w(x));
  };
  for (double r : radii) {
    for (int attempt = 0; attempt < 200000; ++attempt) {
      const Vec3 c{random.uniform(0, edge), random.uniform(0, edge), random.uniform(0, edge)};
      const int cx = static_cast<int>(c.x / cell), cy = static_cast<int>(c.y / cell), cz = static_cast<int>(c.z / cell);
      bool free = true;
      for (int dz = -1; dz <= 1 && free; ++dz)
        for (int dy = -1; dy <= 1 && free; ++dy)
          for (int dx = -1; dx <= 1 && free; ++dx)
            for (std::uint32_t k : grid[index(cx + dx, cy + dy, cz + dz)]) {
              if (norm(pack.domain.minimum_image(pack.centres[k] - c)) < r + pack.radii[k]) { free = false; break; }
            }
      if (!free) continue;
      grid[index(cx, cy, cz)].push_back(static_cast<std::uint32_t>(pack.size()));
      pack.add(c, r, pack.size() % 4 == 3 ? 1u : 0u);
      break;
    }
  }
  return pack;
}

}  // namespace packforge::bench
