// SPDX-License-Identifier: MIT
/// @file The shrink and merge policies, the cutoff and the blended binder.
#include "mesh/gap_policy.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "mesh/periodic_nudge.hpp"

#include "packer/errors.hpp"
#include "packer/pack_measures.hpp"
#include "packer/pair_search.hpp"

namespace packforge::mesh {
namespace {

struct Candidate {
  std::uint32_t i, j;
  double distance;
};

// Radii after the shrink policy at gap g, for the resolved particles (radius 0 = not meshed).
std::vector<double> shrink(const Pack& pack, const std::vector<double>& resolved_radii,
                           const std::vector<Candidate>& pairs, double g) {
  std::vector<double> r = resolved_radii;
  const Domain& domain = pack.domain;
  const auto periodic = domain.periodic_axes();
  const Vec3 lo = domain.lower(), up = domain.upper();
  // Pair constraints: each pair's deficit is shared in proportion to the radii, so that a fine
  // particle next to a coarse one loses little absolute radius. One pass suffices because radii
  // only decrease: r_i' + r_j' <= r_i - s_i + r_j - s_j = d - g.
  std::vector<double> cut(r.size(), 0.0);
  for (const auto& p : pairs) {
    if (r[p.i] <= 0 || r[p.j] <= 0) continue;
    const double deficit = r[p.i] + r[p.j] + g - p.distance;
    if (deficit <= 0) continue;
    const double sum = r[p.i] + r[p.j];
    cut[p.i] = std::max(cut[p.i], deficit * r[p.i] / sum);
    cut[p.j] = std::max(cut[p.j], deficit * r[p.j] / sum);
  }
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r[i] <= 0) continue;
    r[i] -= cut[i];
    const double clearance = domain.wall_clearance(pack.centres[i]);
    if (std::isfinite(clearance)) r[i] = std::min(r[i], clearance - g);
  }
  // Near-tangency with periodic faces, edges and corners: shrinking to clear one feature may bring
  // the surface near another, so repeat until nothing changes (a few passes at most).
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r[i] <= 0) continue;
    const Vec3 c = domain.wrap(pack.centres[i]);
    for (int pass = 0; pass < 8; ++pass) {
      bool changed = false;
      for (int mask = 1; mask < 8; ++mask) {
        // Feature = the face/edge/corner spanned by the axes in mask, at either end of each.
        bool usable = true;
        for (int a = 0; a < 3; ++a) usable = usable && (!(mask >> a & 1) || periodic[a]);
        if (!usable) continue;
        for (int ends = 0; ends < 8; ++ends) {
          double d2 = 0;
          for (int a = 0; a < 3; ++a) {
            if (!(mask >> a & 1)) continue;
            const double d = (ends >> a & 1) ? up[a] - c[a] : c[a] - lo[a];
            d2 += d * d;
          }
          const double d = std::sqrt(d2);
          if (std::abs(d - r[i]) < 0.5 * g) {
            r[i] = d - 0.5 * g;
            changed = true;
          }
        }
      }
      if (!changed || r[i] <= 0) break;
    }
    if (r[i] <= 0) r[i] = 0;
  }
  return r;
}

}  // namespace

MaterialProperties blend_properties(const MaterialProperties& binder, const std::vector<MaterialProperties>& inclusions,
                                    const std::vector<double>& fractions) {
  double f_total = 0, density = 0, heat = 0, s = 0;
  for (std::size_t k = 0; k < inclusions.size(); ++k) {
    const double f = fractions[k];
    f_total += f;
    density += f * inclusions[k].density;
    heat += f * inclusions[k].density * inclusions[k].heat_capacity;
    s += f * (inclusions[k].conductivity - binder.conductivity) / (inclusions[k].conductivity + 2 * binder.conductivity);
  }
  MaterialProperties mixed;
  mixed.density = density + (1 - f_total) * binder.density;
  mixed.heat_capacity = (heat + (1 - f_total) * binder.density * binder.heat_capacity) / mixed.density;
  mixed.conductivity = binder.conductivity * (1 + 2 * s) / (1 - s);
  return mixed;
}

GapDecision apply_gap_policy(const Pack& pack, const MeshOptions& options) {
  check_options(options);
  GapDecision out;
  const std::size_t n = pack.size();
  const double volume = pack.domain.volume();

  // Materials: the binder, then particle materials in order of first appearance in the species.
  out.materials.push_back({pack.binder.material, pack.binder.properties});
  std::map<std::string, std::int32_t> index;
  std::vector<std::int32_t> species_material(pack.species.size());
  for (std::size_t s = 0; s < pack.species.size(); ++s) {
    const auto& sp = pack.species[s];
    auto [it, inserted] = index.emplace(sp.material, static_cast<std::int32_t>(out.materials.size()));
    if (inserted) out.materials.push_back({sp.material, sp.properties});
    species_material[s] = it->second;
  }
  const std::size_t m = out.materials.size();
  out.material.resize(n);
  std::vector<double> resolved(n, 0.0);
  std::vector<double> v_pack(m, 0), v_resolved(m, 0), v_cut(m, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t k = species_material[pack.species_index[i]];
    out.material[i] = k;
    const double v = sphere_volume(pack.radii[i]);
    v_pack[k] += v;
    if (2 * pack.radii[i] >= options.cutoff_diameter) {
      resolved[i] = pack.radii[i];
      v_resolved[k] += v;
    } else {
      v_cut[k] += v;
      ++out.cut_off;
    }
  }

  const double g_cap = options.min_gap.value_or(options.default_gap_fraction * options.element_size);
  const bool merging = options.gap_policy == GapPolicy::merge;
  // Nudge first (no volume change), then shrink (or merge) what is still too near, at the moved
  // centres.
  std::vector<double> surface_size(n);
  for (std::size_t i = 0; i < n; ++i) {
    surface_size[i] = std::min(options.element_size, 2 * std::numbers::pi * resolved[i] / options.elements_per_circle);
  }
  Pack moved = pack;
  std::vector<Candidate> pairs;
  auto nudge_from = [&](const std::vector<double>& band_radii, double pair_gap) {
    // Neighbour tests with the unshrunk radii: a move never brings a pair closer than pair_gap
    // (nor deepens a pair already closer), so at a gap g <= pair_gap it never makes the shrink cut
    // deeper.
    const NudgeResult nudge = nudge_off_periodic_features(moved, resolved, band_radii, surface_size, pair_gap);
    out.nudged += nudge.moved;
    out.largest_nudge = std::max(out.largest_nudge, nudge.largest_move);
    out.stuck = nudge.stuck;
    moved.centres = nudge.centres;
    pairs.clear();
    if (n > 1) {
      PairSearch search(moved, 1.0, std::max(g_cap, 0.0));
      search.for_each_pair([&](const NearPair& p) { pairs.push_back({p.i, p.j, p.distance}); });
    }
  };
  nudge_from(resolved, g_cap);

  // Under merge, the pairs closer than g_cap get necks and only the refused ones are shrunk, to g.
  struct Outcome {
    std::vector<double> radii;
    std::vector<MergeCandidate> joined;
    std::vector<Neck> necks;
    std::size_t unmerged = 0;
  };
  auto apply = [&](double g, double fraction) {
    Outcome o;
    if (!merging) {
      o.radii = shrink(moved, resolved, pairs, g);
      return o;
    }
    std::vector<MergeCandidate> candidates;
    candidates.reserve(pairs.size());
    for (const auto& p : pairs) candidates.push_back({p.i, p.j, p.distance});
    MergePlan plan = plan_merges(moved, resolved, candidates, g_cap, fraction);
    std::vector<Candidate> to_shrink;
    for (const auto& p : plan.unmerged) to_shrink.push_back({p.i, p.j, p.distance});
    o.radii = shrink(moved, resolved, to_shrink, g);
    o.unmerged = plan.unmerged.size();
    o.necks = build_necks(moved, o.radii, plan.joined, fraction);
    o.joined = std::move(plan.joined);
    return o;
  };
  auto largest_change = [&](const Outcome& o) {
    std::vector<double> v(m, 0.0);
    for (std::size_t i = 0; i < n; ++i) v[out.material[i]] += sphere_volume(o.radii[i]);
    for (const auto& neck : o.necks) v[out.material[neck.owner]] += neck.volume;
    double worst = 0;
    for (std::size_t k = 1; k < m; ++k) {
      if (v_resolved[k] > 0) worst = std::max(worst, std::abs(v[k] - v_resolved[k]) / v_resolved[k]);
    }
    return worst;
  };

  double g = g_cap;
  double fraction = options.neck_fraction;
  Outcome o = apply(g, fraction);
  if (!options.min_gap && largest_change(o) > options.max_fraction_change) {
    if (!merging) {
      // The change grows with g: bisect for the largest g within the allowed change.
      double good = 0, bad = g_cap;
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (good + bad);
        (largest_change(apply(mid, fraction)) <= options.max_fraction_change ? good : bad) = mid;
      }
      g = good;
    } else {
      // The necks' volume grows like f^4, the refused pairs' shrink like g. The necks first: if
      // they alone (g = 0) exceed the change allowed, bisect for the largest fraction within it,
      // down to the thinnest neck that still meshes well. Then, as under shrink, the largest g.
      const double floor = std::min(kSmallestNeckFraction, options.neck_fraction);
      auto within = [&](double gap, double f) { return largest_change(apply(gap, f)) <= options.max_fraction_change; };
      if (!within(0.0, fraction)) {
        if (!within(0.0, floor)) {
          fraction = floor;
        } else {
          double good = floor, bad = options.neck_fraction;
          for (int it = 0; it < 30; ++it) {
            const double mid = 0.5 * (good + bad);
            (within(0.0, mid) ? good : bad) = mid;
          }
          fraction = good;
        }
      }
      double good = 0, bad = g_cap;
      for (int it = 0; it < 40; ++it) {
        const double mid = 0.5 * (good + bad);
        (within(mid, fraction) ? good : bad) = mid;
      }
      g = good;
    }
    o = apply(g, fraction);
  }
  // The shrink may have taken a crossing sphere back into a band: nudge again at the meshed radii.
  // The gap is known now, and a move may close a pair's gap down to it (not below), which frees
  // spheres that the first pass, bound to the largest gap, left stuck. Under merge the pairs below
  // g_cap are joined, so there a move keeps g_cap (it would otherwise add necks the budget did not
  // see). A sphere the shrink then takes back into a band is nudged again (a few rounds).
  for (int round = 0; round < 3; ++round) {
    const std::size_t moved_before = out.nudged;
    nudge_from(o.radii, merging ? g_cap : g);
    o = apply(g, fraction);
    if (out.nudged == moved_before) break;
  }
  const std::vector<double>& r = o.radii;
  out.min_gap = g;
  out.merge_gap = merging ? g_cap : 0.0;
  out.radii = r;
  out.centres = moved.centres;
  out.policy = options.gap_policy;
  if (merging) {
    out.necks = std::move(o.necks);
    out.unmerged = o.unmerged;
    out.neck_fraction = fraction;
    MergedBodies bodies = merged_bodies(n, out.necks);
    out.body = std::move(bodies.body);
    out.bodies = bodies.count;
    out.largest_body = bodies.largest;
  }

  std::vector<double> v_meshed(m, 0.0), v_necks(m, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    v_meshed[out.material[i]] += sphere_volume(r[i]);
    if (resolved[i] > 0 && r[i] < resolved[i]) ++out.shrunk;
    if (resolved[i] > 0 && r[i] <= 0) ++out.dropped;
  }
  for (const auto& neck : out.necks) {
    v_meshed[out.material[neck.owner]] += neck.volume;
    v_necks[out.material[neck.owner]] += neck.volume;
  }
  double particles_meshed = 0, particles_pack = 0, particles_resolved = 0, cut_total = 0;
  out.fractions.resize(m);
  for (std::size_t k = 1; k < m; ++k) {
    auto& f = out.fractions[k];
    f.material = out.materials[k].name;
    f.in_pack = v_pack[k] / volume;
    f.resolved = v_resolved[k] / volume;
    f.meshed = v_meshed[k] / volume;
    f.necks = v_necks[k] / volume;
    f.relative_change = f.resolved > 0 ? (f.meshed - f.resolved) / f.resolved : 0.0;
    out.largest_relative_change = std::max(out.largest_relative_change, std::abs(f.relative_change));
    particles_meshed += v_meshed[k];
    particles_pack += v_pack[k];
    particles_resolved += v_resolved[k];
    cut_total += v_cut[k];
  }
  out.fractions[0] = {out.materials[0].name, 1 - particles_pack / volume, 1 - particles_resolved / volume,
                      1 - particles_meshed / volume, 0.0};
  if (cut_total > 0) {
    // Unresolved particles live in the binder region; the binder region grows by what the
    // shrink removed, so fractions are taken within the meshed binder volume.
    const double binder_region = volume - particles_meshed;
    std::vector<MaterialProperties> inclusions;
    std::vector<double> fractions;
    for (std::size_t k = 1; k < m; ++k) {
      if (v_cut[k] <= 0) continue;
      inclusions.push_back(out.materials[k].properties);
      fractions.push_back(v_cut[k] / binder_region);
    }
    out.materials[0].properties = blend_properties(pack.binder.properties, inclusions, fractions);
  }
  return out;
}

}  // namespace packforge::mesh
