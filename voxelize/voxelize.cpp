// SPDX-License-Identifier: MIT
/// @file The voxelize stage: material table, periodic images, parallel exact rasterization, the
/// homogenized binder, the property fields, and material fractions read from the resolved ones.
#include "voxelize/voxelize.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

#include <fmt/format.h>
#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "packer/compensated_sum.hpp"
#include "packer/errors.hpp"
#include "packer/pack_measures.hpp"
#include "voxelize/level_set.hpp"
#include "voxelize/mixing_rules.hpp"
#include "voxelize/sphere_box_volume.hpp"
#include "voxelize/sphere_rasterizer.hpp"

namespace packforge::voxelize {
namespace {

constexpr int layers_per_slab = 32;

// Material table: binder first, then particle materials in order of first appearance.
std::vector<VoxelMaterial> material_table(const Pack& pack, std::vector<std::uint32_t>& of_species) {
  std::vector<VoxelMaterial> table;
  table.push_back({pack.binder.material, pack.binder.properties});
  std::vector<std::string> first_species{pack.binder.name};
  of_species.clear();
  for (const auto& s : pack.species) {
    std::size_t m = 0;
    while (m < table.size() && table[m].name != s.material) ++m;
    if (m == table.size()) {
      table.push_back({s.material, s.properties});
      first_species.push_back(s.name);
    } else if (!(table[m].properties == s.properties)) {
      throw ScenarioError(fmt::format(
          "voxels: species '{}' and '{}' are both material '{}' but have different properties; "
          "give them different material names",
          first_species[m], s.name, s.material));
    }
    of_species.push_back(static_cast<std::uint32_t>(m));
  }
  return table;
}

void check_options(const VoxelOptions& options) {
  if (options.fields.empty()) throw ScenarioError("voxels: fields is empty; ask for at least one field");
  if (options.cutoff_diameter && (!(*options.cutoff_diameter >= 0) || !std::isfinite(*options.cutoff_diameter))) {
    throw ScenarioError(fmt::format("voxels: cutoff_diameter must be >= 0 and finite, got {}", *options.cutoff_diameter));
  }
  if (options.wants(Field::level_set) && !(options.level_set_half_width >= 1)) {
    throw ScenarioError(fmt::format("voxels: level-set half width must be >= 1 voxel, got {}", options.level_set_half_width));
  }
}

void check_cancel(Progress& progress) {
  if (progress.cancelled()) throw Cancelled("voxelize: cancelled");
}

// The resolved particles' images, bucketed by slab of z layers. Each slab is written by one task
// only, so no two tasks touch the same voxel, and each voxel sums its images in image order
// whatever the slab size or thread count: the same pack gives the same bytes.
void rasterize(const Pack& pack, const std::vector<std::uint32_t>& resolved,
               const std::vector<std::uint32_t>& material_of_species, const VoxelGrid& grid,
               std::vector<FloatField>& fraction, Progress& progress, double share_before, double share) {
  struct Image {
    Vec3 centre;
    double radius;
    std::uint32_t material;
  };
  std::vector<Image> images;
  for (std::uint32_t p : resolved) {
    const std::uint32_t m = material_of_species[pack.species_index[p]];
    pack.domain.for_each_periodic_image(pack.centres[p], pack.radii[p],
                                        [&](const Vec3& c) { images.push_back({c, pack.radii[p], m}); });
  }
  // Slabs of 32 layers: thick enough that a sphere of ~20 voxels meets one or two (its
  // closed-form tables are rebuilt per slab), thin enough for 16 tasks at 512^3.
  const int n_slabs = (grid.counts[2] + layers_per_slab - 1) / layers_per_slab;
  std::vector<std::vector<std::uint32_t>> slab_images(static_cast<std::size_t>(n_slabs));
  const double h = grid.voxel_size;
  for (std::size_t n = 0; n < images.size(); ++n) {
    const auto& im = images[n];
    // Clamped as doubles before the cast: a layer index outside int's range is never formed.
    const double top = grid.counts[2] - 1;
    const int k0 = static_cast<int>(std::clamp(std::floor((im.centre.z - im.radius - grid.origin.z) / h), 0.0, top + 1));
    const int k1 = static_cast<int>(std::clamp(std::floor((im.centre.z + im.radius - grid.origin.z) / h), -1.0, top));
    for (int s = k0 / layers_per_slab; s <= k1 / layers_per_slab && s < n_slabs; ++s) {
      slab_images[static_cast<std::size_t>(s)].push_back(static_cast<std::uint32_t>(n));
    }
  }
  const int batch = 8;
  for (int first = 0; first < n_slabs; first += batch) {
    check_cancel(progress);
    const int last = std::min(n_slabs, first + batch);
    tbb::parallel_for(tbb::blocked_range<int>(first, last, 1), [&](const tbb::blocked_range<int>& range) {
      for (int s = range.begin(); s != range.end(); ++s) {
        const int kb = s * layers_per_slab, ke = std::min(grid.counts[2], kb + layers_per_slab);
        for (std::uint32_t n : slab_images[static_cast<std::size_t>(s)]) {
          const auto& im = images[n];
          add_sphere_fraction(grid, im.centre, im.radius, kb, ke, fraction[im.material].data());
        }
      }
    });
    progress.update(share_before + share * last / n_slabs, fmt::format("{} of {} slabs", last, n_slabs));
  }
}

// The particle materials with a resolved field, in table order, with what the per-voxel pass
// reads of them.
struct ResolvedMaterial {
  std::size_t m;
  const float* fraction;
  double conductivity, density, heat;  // heat: density x heat capacity
};

// Sum over voxels of the blend's share b = max(0, coverage - sum of resolved fractions), in
// voxels (compensated per layer, layers added in order).
double blend_voxels(const VoxelGrid& grid, const DomainCoverage& coverage, const std::vector<ResolvedMaterial>& resolved) {
  std::vector<double> layer_sum(static_cast<std::size_t>(grid.counts[2]));
  tbb::parallel_for(0, grid.counts[2], [&](int k) {
    CompensatedSum sum;
    for (int j = 0; j < grid.counts[1]; ++j) {
      const std::size_t row = grid.index(0, j, k);
      for (int i = 0; i < grid.counts[0]; ++i) {
        double b = coverage(i, j, k);
        for (const auto& r : resolved) b -= r.fraction[row + static_cast<std::size_t>(i)];
        sum.add(std::max(0.0, b));
      }
    }
    layer_sum[static_cast<std::size_t>(k)] = sum.value();
  });
  CompensatedSum total;
  for (double s : layer_sum) total.add(s);
  return total.value();
}

std::vector<ResolvedMaterial> resolved_materials(const std::vector<VoxelMaterial>& materials,
                                                 const std::vector<FloatField>& fraction) {
  std::vector<ResolvedMaterial> out;
  for (std::size_t m = 1; m < materials.size(); ++m) {
    if (fraction[m].empty()) continue;
    const auto& p = materials[m].properties;
    out.push_back({m, fraction[m].data(), p.conductivity, p.density, p.density * p.heat_capacity});
  }
  return out;
}

}  // namespace

bool VoxelResult::has_volume_fraction() const {
  return std::find(fields.begin(), fields.end(), Field::volume_fraction) != fields.end();
}

void VoxelResult::volume_fraction_layers(std::size_t m, int k_begin, int k_end, float* out) const {
  if (!has_volume_fraction() || m >= materials.size()) return;
  const auto resolved = resolved_materials(materials, resolved_fraction);
  const double share = m < binder.composition.size() ? binder.composition[m] : 0.0;
  const float* own = m < resolved_fraction.size() && !resolved_fraction[m].empty() ? resolved_fraction[m].data() : nullptr;
  const std::size_t first = grid.index(0, 0, k_begin);
  for (int k = k_begin; k < k_end; ++k)
    for (int j = 0; j < grid.counts[1]; ++j) {
      const std::size_t row = grid.index(0, j, k);
      for (int i = 0; i < grid.counts[0]; ++i) {
        const std::size_t v = row + static_cast<std::size_t>(i);
        double f = own ? own[v] : 0.0;
        if (share > 0) {
          double b = coverage(i, j, k);
          for (const auto& r : resolved) b -= r.fraction[v];
          f += share * std::max(0.0, b);
        }
        out[v - first] = static_cast<float>(f);
      }
    }
}

std::vector<float> VoxelResult::volume_fraction(std::size_t m) const {
  if (!has_volume_fraction()) return {};
  std::vector<float> out(grid.size());
  volume_fraction_layers(m, 0, grid.counts[2], out.data());
  return out;
}

VoxelResult voxelize(const Pack& pack, const VoxelOptions& options, Progress& progress) {
  check_options(options);
  check_well_formed(pack);
  VoxelResult out;
  out.grid = make_voxel_grid(pack.domain, options.voxel_size);
  out.unit = pack.unit;
  out.domain = pack.domain.describe();
  out.provenance = pack.provenance;
  out.fields = options.fields;
  out.level_set_half_width = options.level_set_half_width;
  out.binder.cutoff_diameter = options.cutoff_diameter;
  out.binder.rule = options.conductivity_rule;
  std::vector<std::uint32_t> material_of_species;
  out.materials = material_table(pack, material_of_species);
  const std::size_t n_materials = out.materials.size();
  const VoxelGrid& grid = out.grid;
  const std::size_t n_voxels = grid.size();
  progress.start("voxelizing");

  // Resolved and fine particles.
  std::vector<std::uint32_t> resolved;
  std::vector<CompensatedSum> resolved_volume(n_materials), fine_volume(n_materials);
  for (std::size_t p = 0; p < pack.size(); ++p) {
    const std::uint32_t m = material_of_species[pack.species_index[p]];
    const double r = pack.radii[p];
    const bool fine = options.cutoff_diameter && 2 * r < *options.cutoff_diameter;
    (fine ? fine_volume : resolved_volume)[m].add(sphere_volume(r));
    (fine ? out.materials[m].fine_count : out.materials[m].resolved_count) += 1;
    if (!fine) resolved.push_back(static_cast<std::uint32_t>(p));
  }
  bool any_fine = false;
  for (std::size_t m = 0; m < n_materials; ++m) {
    out.materials[m].resolved_volume = resolved_volume[m].value();
    out.materials[m].fine_volume = fine_volume[m].value();
    any_fine = any_fine || out.materials[m].fine_count > 0;
  }

  const bool want_vf = options.wants(Field::volume_fraction), want_label = options.wants(Field::label);
  const bool want_k = options.wants(Field::conductivity), want_rho = options.wants(Field::density);
  const bool want_c = options.wants(Field::heat_capacity), want_fine = options.wants(Field::fine_fraction);
  const bool need_fractions = want_vf || want_label || want_k || want_rho || want_c || want_fine;
  // Progress: the rasterization is most of the work when fractions are wanted.
  const double level_set_share = options.wants(Field::level_set) ? (need_fractions ? 0.3 : 0.9) : 0.0;
  const double raster_share = need_fractions ? 0.6 : 0.0;

  // The level set first: OpenVDB's per-thread grids peak while it rasterizes, and at that
  // moment none of the dense arrays exists yet.
  if (options.wants(Field::level_set)) {
    check_cancel(progress);
    progress.update(0, "level set");
    out.level_set = make_level_set(pack, resolved, grid, options.level_set_half_width, out.level_set_skipped);
  }

  out.coverage = DomainCoverage(pack.domain, grid);
  std::vector<FloatField> fraction(n_materials);
  if (need_fractions) {
    for (std::uint32_t p : resolved) {
      auto& f = fraction[material_of_species[pack.species_index[p]]];
      if (f.empty()) f.assign(n_voxels, 0.0f);
    }
    rasterize(pack, resolved, material_of_species, grid, fraction, progress, level_set_share, raster_share);
  }
  const auto resolved_fields = resolved_materials(out.materials, fraction);

  // The blend: the fine particles' volume spread uniformly over what the resolved particles leave
  // of the domain (seed ref. [6]: fine AP and binder form one homogeneous matrix). Its volume is
  // the voxel sum when there are fields (so that the fields conserve it exactly), else exact.
  std::vector<double> composition(n_materials, 0.0);
  double blend_volume_total = 0;
  if (need_fractions && any_fine) {
    blend_volume_total = blend_voxels(grid, out.coverage, resolved_fields) * grid.voxel_volume();
  } else {
    CompensatedSum resolved_total;
    for (std::size_t m = 1; m < n_materials; ++m) resolved_total.add(out.materials[m].resolved_volume);
    blend_volume_total = pack.domain.volume() - resolved_total.value();
  }
  double fine_total = 0;
  for (std::size_t m = 1; m < n_materials; ++m) {
    composition[m] = blend_volume_total > 0 ? out.materials[m].fine_volume / blend_volume_total : 0.0;
    fine_total += composition[m];
  }
  if (fine_total >= 1) {
    throw GeometryError(fmt::format(
        "voxels: the fine particles (diameter < {}) fill {:.4g} of the binder; nothing is left to blend them in",
        options.cutoff_diameter.value_or(0), fine_total));
  }
  composition[0] = 1 - fine_total;
  out.binder.composition = composition;
  {
    std::vector<Phase> inclusions, phases{{composition[0], out.materials[0].properties.conductivity}};
    double rho = composition[0] * out.materials[0].properties.density;
    double rho_c = rho * out.materials[0].properties.heat_capacity;
    for (std::size_t m = 1; m < n_materials; ++m) {
      if (composition[m] <= 0) continue;
      const auto& p = out.materials[m].properties;
      inclusions.push_back({composition[m], p.conductivity});
      phases.push_back({composition[m], p.conductivity});
      rho += composition[m] * p.density;
      rho_c += composition[m] * p.density * p.heat_capacity;
    }
    out.binder.properties.density = rho;
    out.binder.properties.heat_capacity = rho_c / rho;
    out.binder.properties.conductivity =
        options.conductivity_rule == ConductivityRule::maxwell_garnett
            ? maxwell_garnett(out.materials[0].properties.conductivity, inclusions)
            : bruggeman(phases);
  }

  if (need_fractions) {
    if (want_label) out.label.assign(n_voxels, 0);
    if (want_k) out.conductivity.assign(n_voxels, 0.0f);
    if (want_rho) out.density.assign(n_voxels, 0.0f);
    if (want_c) out.heat_capacity.assign(n_voxels, 0.0f);
    if (want_fine) out.fine_fraction.assign(n_voxels, 0.0f);
    const auto& blend = out.binder.properties;
    const double blend_heat = blend.density * blend.heat_capacity;
    const std::size_t n_resolved = resolved_fields.size();
    // Per layer: the blend's voxels, then each resolved material's (compensated sums).
    std::vector<std::vector<double>> layer_volume(static_cast<std::size_t>(grid.counts[2]), std::vector<double>(1 + n_resolved));
    const double blend_resistivity = 1 / blend.conductivity;
    std::vector<double> resistivity(n_resolved);
    for (std::size_t r = 0; r < n_resolved; ++r) resistivity[r] = 1 / resolved_fields[r].conductivity;
    tbb::parallel_for(0, grid.counts[2], [&](int k) {
      // Compensated sums of per-row partial sums (a row of n_x values below 1 loses nothing
      // measurable in plain double).
      std::vector<CompensatedSum> sums(1 + n_resolved);
      std::vector<double> row_sum(1 + n_resolved);
      for (int j = 0; j < grid.counts[1]; ++j) {
        const std::size_t row = grid.index(0, j, k);
        std::fill(row_sum.begin(), row_sum.end(), 0.0);
        for (int i = 0; i < grid.counts[0]; ++i) {
          const std::size_t v = row + static_cast<std::size_t>(i);
          const double inside = out.coverage(i, j, k);
          double b = inside;
          double k_sum = 0, resistance = 0, mass = 0, heat = 0, best_fraction = 0;
          std::size_t best = 0;
          for (std::size_t r = 0; r < n_resolved; ++r) {
            const auto& rm = resolved_fields[r];
            const double f = rm.fraction[v];
            if (f == 0) continue;
            b -= f;
            row_sum[1 + r] += f;
            k_sum += f * rm.conductivity;
            resistance += f * resistivity[r];
            mass += f * rm.density;
            heat += f * rm.heat;
            if (f > best_fraction) best = rm.m, best_fraction = f;
          }
          b = std::max(0.0, b);
          row_sum[0] += b;
          k_sum += b * blend.conductivity;
          resistance += b * blend_resistivity;
          mass += b * blend.density;
          heat += b * blend_heat;
          // The blend is one phase (label 0) against each resolved material.
          if (want_label) out.label[v] = inside < 0.5 ? outside_label : static_cast<std::uint8_t>(best_fraction > b ? best : 0);
          if (want_k) {
            // A voxel cut by a (locally flat) interface is a laminate: arithmetic mean along the
            // interface, harmonic across it. Its isotropic average (2 A + H) / 3 is the scalar
            // kept; uncut voxels get their own conductivity exactly. Over the part inside the domain.
            const double arithmetic = inside > 0 ? k_sum / inside : 0.0;
            const double harmonic = resistance > 0 ? inside / resistance : 0.0;
            out.conductivity[v] = static_cast<float>(inside * (2 * arithmetic + harmonic) / 3);
          }
          if (want_rho) out.density[v] = static_cast<float>(mass);
          if (want_c) out.heat_capacity[v] = mass > 0 ? static_cast<float>(heat / mass) : 0.0f;
          if (want_fine) out.fine_fraction[v] = static_cast<float>((1 - composition[0]) * b);
        }
        for (std::size_t s = 0; s <= n_resolved; ++s) sums[s].add(row_sum[s]);
      }
      for (std::size_t s = 0; s <= n_resolved; ++s) layer_volume[static_cast<std::size_t>(k)][s] = sums[s].value();
    });
    // Conservation: every material's field volume against its exact particle volume, and the sum
    // of all fractions against the domain volume.
    std::vector<double> voxels(1 + n_resolved);
    for (std::size_t s = 0; s <= n_resolved; ++s) {
      CompensatedSum sum;
      for (const auto& layer : layer_volume) sum.add(layer[s]);
      voxels[s] = sum.value();
    }
    CompensatedSum all;
    for (std::size_t m = 0; m < n_materials; ++m) {
      double resolved_voxels = 0;
      for (std::size_t r = 0; r < n_resolved; ++r)
        if (resolved_fields[r].m == m) resolved_voxels = voxels[1 + r];
      auto& mat = out.materials[m];
      mat.field_volume = (resolved_voxels + composition[m] * voxels[0]) * grid.voxel_volume();
      all.add(mat.field_volume);
      const double expected = m == 0 ? composition[0] * blend_volume_total : mat.resolved_volume + mat.fine_volume;
      if (expected > 0) {
        out.volume_conservation_error = std::max(out.volume_conservation_error, std::abs(mat.field_volume - expected) / expected);
      }
    }
    out.volume_conservation_error = std::max(
        out.volume_conservation_error, std::abs(all.value() - pack.domain.volume()) / pack.domain.volume());
  }
  if (want_vf) out.resolved_fraction = std::move(fraction);
  progress.update(1.0, "done");
  progress.finish();
  return out;
}

}  // namespace packforge::voxelize
