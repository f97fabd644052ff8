// SPDX-License-Identifier: MIT
/// @file `packforge check`: what a scene asks for, without running it.
#include <fmt/format.h>

#include "app/commands.hpp"
#include "app/scene.hpp"
#include "app/stages.hpp"
#include "packer/pack_measures.hpp"

namespace packforge::app {

int command_check(const std::filesystem::path& scene_file) {
  const Scene scene = load_scene(scene_file);
  const PackOptions options = pack_options(scene);
  const std::string unit = unit_name(scene.unit);
  fmt::print("scene       {} ({})\n", scene.name, scene.file.string());
  fmt::print("domain      {} ({}), volume {:.6g} {}^3\n", scene.domain.describe(), unit, scene.domain.volume(), unit);
  for (std::size_t k = 0; k < scene.population.species.size(); ++k) {
    std::vector<double> d;
    for (std::size_t i = 0; i < scene.population.diameters.size(); ++i) {
      if (scene.population.species_index[i] == k) d.push_back(scene.population.diameters[i]);
    }
    const SizeMoments m = size_moments(d);
    fmt::print("species {}   '{}' ({}): {} particles, d {:.4g}..{:.4g} {}, D43 {:.4g}\n", k,
               scene.population.species[k].name, scene.population.species[k].material, m.count, m.d_min, m.d_max,
               unit, m.d43);
  }
  fmt::print("particles   {}, nominal packing fraction {:.6f}\n", scene.population.diameters.size(),
             scene.population.nominal_fraction);
  fmt::print("packing     {}-algorithm, epsilon {:g} over {} pass{}, {}, seed {}\n",
             scene.packing.algorithm == GrowthAlgorithm::T ? "T" : "a", scene.packing.jamming_epsilon,
             scene.packing.jamming_passes, scene.packing.jamming_passes == 1 ? "" : "es",
             options.target_fraction ? fmt::format("stop at fraction {:.6f}", *options.target_fraction)
                                     : std::string("until jammed"),
             scene.packing.seed);
  std::string stages;
  for (Stage s : requested_stages(scene)) {
    stages += fmt::format("{}{}{}", stages.empty() ? "" : ", ", stage_name(s), stage_available(s) ? "" : " (not in this build)");
  }
  fmt::print("stages      {}\n", stages);
  if (scene.mesh) {
    const MeshSection& m = *scene.mesh;
    fmt::print("mesh        {}, element size {:g} {}, gap policy {} (min gap {}), cutoff {}, formats {}\n", m.backend,
               m.element_size, unit, m.gap_policy,
               m.min_gap ? fmt::format("{:g} {}", *m.min_gap, unit) : std::string("from the element size"),
               m.cutoff_diameter ? fmt::format("{:g} {}", *m.cutoff_diameter, unit) : std::string("none"),
               fmt::join(m.formats, ", "));
  }
  fmt::print("output      {}\n", scene.output_folder.string());
  return 0;
}

}  // namespace packforge::app
