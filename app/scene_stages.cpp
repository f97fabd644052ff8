// SPDX-License-Identifier: MIT
/// @file Stage sections: each present section asks for its stage; absent sections are not run.
#include "app/scene_stages.hpp"

#include <fmt/format.h>

namespace packforge::app {
namespace {

StatsSection read_stats(TableReader t) {
  StatsSection s;
  if (auto x = t.numbers("contact_x")) {
    if (x->empty()) t.fail("contact_x", "needs at least one X");
    for (double v : *x) {
      if (!(v >= 1)) t.fail("contact_x", fmt::format("each X must be at least 1 (contact at X = 1), got {}", v));
    }
    s.contact_x = *x;
  }
  s.rdf_bin_width = t.positive("rdf_bin_width", t.number("rdf_bin_width", s.rdf_bin_width));
  s.rdf_max = t.positive("rdf_max", t.number("rdf_max", s.rdf_max));
  if (s.rdf_max <= s.rdf_bin_width) t.fail("rdf_max", "must exceed rdf_bin_width");
  if (auto bins = t.count("profile_bins")) {
    if (*bins == 0) t.fail("profile_bins", "must be at least 1 (leave it out for automatic bins)");
    s.profile_bins = *bins;
  }
  s.plots = t.flag("plots").value_or(s.plots);
  t.finish();
  return s;
}

VoxelSection read_voxels(TableReader t) {
  VoxelSection v;
  v.voxel_size = t.positive("voxel_size", t.required_number("voxel_size"));
  if (auto f = t.texts("fields", {"volume_fraction", "level_set", "label", "conductivity", "density", "heat_capacity",
                                  "fine_fraction"})) {
    if (f->empty()) t.fail("fields", "needs at least one field");
    v.fields = *f;
  }
  if (auto c = t.number("cutoff_diameter")) v.cutoff_diameter = t.positive("cutoff_diameter", *c);
  v.conductivity_rule = t.choice("conductivity_rule", {"maxwell_garnett", "bruggeman"}).value_or(v.conductivity_rule);
  if (auto f = t.texts("formats", {"vdb", "xdmf", "raw"})) {
    if (f->empty()) t.fail("formats", "needs at least one format");
    v.formats = *f;
  }
  v.effective_conductivity = t.flag("effective_conductivity").value_or(false);
  t.finish();
  return v;
}

MeshSection read_mesh(TableReader t) {
  MeshSection m;
  m.backend = t.choice("backend", {"gmsh", "cgal"}).value_or(m.backend);
  m.element_size = t.positive("element_size", t.required_number("element_size"));
  if (auto g = t.number("min_gap")) m.min_gap = t.positive("min_gap", *g);
  m.gap_policy = t.choice("gap_policy", {"shrink", "merge"}).value_or(m.gap_policy);
  if (auto c = t.number("cutoff_diameter")) m.cutoff_diameter = t.positive("cutoff_diameter", *c);
  if (auto n = t.number("elements_per_circle")) {
    // Fewer than 6 edges make a sphere a coarse polyhedron (a hexagon's area is 17 % short of
    // the circle's) that no mesh quality measure would flag.
    if (!(*n >= 6 && *n <= 128)) t.fail("elements_per_circle", fmt::format("must be between 6 and 128, got {}", *n));
    m.elements_per_circle = *n;
  }
  if (auto g = t.number("interface_grading")) {
    if (!(*g >= 0 && *g <= 10)) t.fail("interface_grading", fmt::format("must be between 0 and 10, got {}", *g));
    m.interface_grading = *g;
  }
  m.conserve_particle_volume = t.flag("conserve_particle_volume");
  if (auto f = t.texts("formats", {"openfoam", "xdmf", "msh41", "msh22", "vtu"})) {
    if (f->empty()) t.fail("formats", "needs at least one format");
    m.formats = *f;
  }
  t.finish();
  return m;
}

AgglomerationSection read_agglomeration(TableReader t) {
  AgglomerationSection a;
  if (auto g = t.number("gap")) {
    if (!(*g >= 0)) t.fail("gap", fmt::format("must not be negative, got {}", *g));
    a.gap = *g;
  }
  if (auto m = t.number("target_mean")) a.target_mean = t.positive("target_mean", *m);
  if (a.gap.has_value() == a.target_mean.has_value()) {
    t.fail(a.gap ? "target_mean" : "gap", "give exactly one of gap (the link distance) or target_mean (to calibrate it)");
  }
  a.mean = t.choice("mean", {"D43", "D50", "D10", "number"}).value_or(a.mean);
  a.shielding = t.flag("shielding").value_or(false);
  if (auto w = t.number("shielding_width")) {
    if (!(*w >= 0)) t.fail("shielding_width", fmt::format("must not be negative, got {}", *w));
    if (!a.shielding) t.fail("shielding_width", "applies only with shielding = true");
    a.shielding_width = *w;
  }
  if (auto c = t.number("cutoff_diameter")) a.cutoff_diameter = t.positive("cutoff_diameter", *c);
  a.plots = t.flag("plots").value_or(a.plots);
  t.finish();
  return a;
}

}  // namespace

void read_stage_sections(TableReader& top, Scene& scene) {
  if (auto t = top.table("stats")) scene.stats = read_stats(std::move(*t));
  if (auto t = top.table("voxels")) scene.voxels = read_voxels(std::move(*t));
  if (auto t = top.table("mesh")) scene.mesh = read_mesh(std::move(*t));
  if (auto t = top.table("agglomeration")) scene.agglomeration = read_agglomeration(std::move(*t));
}

}  // namespace packforge::app
