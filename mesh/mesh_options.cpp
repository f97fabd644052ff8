// SPDX-License-Identifier: MIT
/// @file Parsing and validation of MeshOptions.
#include "mesh/mesh_options.hpp"

#include <cmath>

#include "packer/errors.hpp"

namespace packforge::mesh {

MeshBackend parse_backend(std::string_view name) {
  if (name == "gmsh") return MeshBackend::gmsh;
  if (name == "cgal") return MeshBackend::cgal;
  throw ScenarioError("mesh backend must be \"gmsh\" or \"cgal\", not \"" + std::string(name) + "\"");
}

GapPolicy parse_gap_policy(std::string_view name) {
  if (name == "shrink") return GapPolicy::shrink;
  if (name == "merge") return GapPolicy::merge;
  throw ScenarioError("mesh gap_policy must be \"shrink\" or \"merge\", not \"" + std::string(name) + "\"");
}

VolumeMesher parse_volume_mesher(std::string_view name) {
  if (name == "delaunay") return VolumeMesher::delaunay;
  if (name == "hxt") return VolumeMesher::hxt;
  throw ScenarioError("mesh volume_mesher must be \"delaunay\" or \"hxt\", not \"" + std::string(name) + "\"");
}

const char* backend_name(MeshBackend backend) { return backend == MeshBackend::cgal ? "cgal" : "gmsh"; }

const char* gap_policy_name(GapPolicy policy) { return policy == GapPolicy::merge ? "merge" : "shrink"; }

const char* volume_mesher_name(VolumeMesher mesher) { return mesher == VolumeMesher::hxt ? "hxt" : "delaunay"; }

void check_options(const MeshOptions& options) {
  auto positive = [](double v) { return std::isfinite(v) && v > 0; };
  if (!positive(options.element_size)) {
    throw ScenarioError("mesh element_size must be > 0, not " + std::to_string(options.element_size));
  }
  if (options.min_gap && !(std::isfinite(*options.min_gap) && *options.min_gap >= 0)) {
    throw ScenarioError("mesh min_gap must be >= 0, not " + std::to_string(*options.min_gap));
  }
  if (!(std::isfinite(options.cutoff_diameter) && options.cutoff_diameter >= 0)) {
    throw ScenarioError("mesh cutoff_diameter must be >= 0, not " + std::to_string(options.cutoff_diameter));
  }
  if (!positive(options.default_gap_fraction) || !positive(options.max_fraction_change) ||
      !positive(options.elements_per_circle)) {
    throw ScenarioError("mesh default_gap_fraction, max_fraction_change and elements_per_circle must be > 0");
  }
  if (!(std::isfinite(options.interface_grading) && options.interface_grading >= 0)) {
    throw ScenarioError("mesh interface_grading must be >= 0, not " + std::to_string(options.interface_grading));
  }
  if (!(std::isfinite(options.neck_fraction) && options.neck_fraction > 0 && options.neck_fraction <= 0.6)) {
    throw ScenarioError("mesh neck_fraction must be in (0, 0.6], not " + std::to_string(options.neck_fraction));
  }
}

}  // namespace packforge::mesh
