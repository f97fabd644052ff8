// SPDX-License-Identifier: MIT
/// @file The OpenCASCADE booleans of merged particles' solids (gmsh occ fuse and cut, by batch).
#include "mesh/gmsh_necks.hpp"

#include <gmsh.h>

#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <filesystem>
#include <map>
#include <numbers>
#include <set>
#include <string>
#include <tuple>

#include "packer/errors.hpp"

namespace packforge::mesh::detail {

OwnedNecks::OwnedNecks(const GapDecision& decision)
    : owned_(decision.radii.size()), circles_(decision.radii.size()), reach_(decision.radii),
      batch_(decision.radii.size(), -1) {
  std::vector<std::vector<std::uint32_t>> joined(decision.radii.size());
  for (const auto& neck : decision.necks) {
    owned_[neck.owner].push_back(&neck);
    joined[neck.owner].push_back(neck.other);
    joined[neck.other].push_back(neck.owner);
    const Vec3 u = neck.axis * (1.0 / norm(neck.axis));
    circles_[neck.owner].push_back({u, std::asin(neck.radius / decision.radii[neck.owner])});
    circles_[neck.other].push_back({u * -1.0, std::asin(neck.radius / decision.radii[neck.other])});
    // The neck's farthest point outside the other sphere: on the circle where the cylinder meets
    // it, at distance d - sqrt(r_other^2 - a^2) along the axis and a from it.
    const double r = decision.radii[neck.other], a = neck.radius;
    const double along = norm(neck.axis) - std::sqrt(r * r - a * a);
    reach_[neck.owner] = std::max(reach_[neck.owner], std::hypot(along, a));
  }
  for (std::size_t i = 0; i < owned_.size(); ++i) {
    if (owned_[i].empty()) continue;
    std::set<int> taken;
    for (auto j : joined[i]) if (batch_[j] >= 0) taken.insert(batch_[j]);
    int b = 0;
    while (taken.count(b)) ++b;
    batch_[i] = b;
  }
}

namespace {

// Relative difference between a particle solid's OpenCASCADE volume and its exact value above
// which a boolean is taken to have failed: the volume integrals are good to 1e-7 or better away
// from degenerate configurations (4e-5 with a pole 1 deg from a neck circle), and a neck's
// cylinder end left whole inside the other sphere adds about 4e-3.
constexpr double kSolidVolumeTolerance = 1e-4;

// The volume each input object became, checked to be one volume per object, all distinct.
std::vector<int> one_volume_each(const std::vector<gmsh::vectorpair>& map, std::size_t objects, const char* step) {
  std::vector<int> out(objects);
  std::set<int> seen;
  for (std::size_t k = 0; k < objects; ++k) {
    if (map[k].size() != 1 || map[k][0].first != 3 || !seen.insert(map[k][0].second).second) {
      throw GeometryError(std::string("gmsh backend: the ") + step +
                          " of merged particles with their necks did not give one solid per particle");
    }
    out[k] = map[k][0].second;
  }
  return out;
}


// Owners per scratch model: the bookkeeping of a boolean grows with the model (so a chunk's
// cost with its square), while each chunk adds a model, a BREP file and its import.
constexpr std::size_t kChunkParticles = 16;

// The volumes of @p solids sorted to the chunk members: each to the member whose centre is
// nearest its centre of mass, if within half that member's radius.
std::vector<gmsh::vectorpair> by_centre(const gmsh::vectorpair& solids, const std::vector<SolidRequest>& requests,
                                        const std::vector<std::size_t>& chunk, const GapDecision& decision) {
  std::vector<gmsh::vectorpair> owner(chunk.size());
  for (const auto& [dim, tag] : solids) {
    if (dim != 3) continue;
    Vec3 g;
    gmsh::model::occ::getCenterOfMass(3, tag, g.x, g.y, g.z);
    std::size_t best = 0;
    for (std::size_t q = 1; q < chunk.size(); ++q) {
      if (norm(requests[chunk[q]].centre - g) < norm(requests[chunk[best]].centre - g)) best = q;
    }
    const auto& request = requests[chunk[best]];
    if (norm(request.centre - g) < 0.5 * decision.radii[request.particle]) owner[best].emplace_back(3, tag);
  }
  return owner;
}

// A gmsh model for a few booleans beside the current one (the pack's), made current while it
// lives; move_to_parent() writes its solids as BREP and imports them into the pack's model.
class ScratchModel {
 public:
  ScratchModel() {
    gmsh::model::getCurrent(parent_);
    static std::atomic<unsigned> counter{0};
    const unsigned n = counter++;
    name_ = "packforge-necks-" + std::to_string(n);
    file_ = (std::filesystem::temp_directory_path() /
             ("packforge-necks-" + std::to_string(::getpid()) + "-" + std::to_string(n) + ".brep"))
                .string();
    gmsh::model::add(name_);
    // A new model has no OpenCASCADE part until an occ call creates it, and getMaxTag does not.
    gmsh::model::occ::synchronize();
  }
  ~ScratchModel() {
    // On an error inside the chunk: the pack's model is made current again, and gmsh's own
    // error (if removing fails too) must not escape a destructor.
    try {
      if (!moved_) close();
    } catch (...) {
    }
    std::error_code ignored;
    std::filesystem::remove(file_, ignored);
  }
  ScratchModel(const ScratchModel&) = delete;
  ScratchModel& operator=(const ScratchModel&) = delete;

  /// The scratch model's solids, imported into the parent model (their tags there).
  gmsh::vectorpair move_to_parent() {
    gmsh::model::occ::synchronize();  // gmsh::write exports the synchronized model
    gmsh::write(file_);
    // gmsh only logs a file it could not write; the import would then fail with an error that
    // names neither the file nor the cause.
    std::error_code missing;
    if (std::filesystem::file_size(file_, missing) == 0 || missing) {
      throw IoError("gmsh backend: could not write the merge policy's scratch BREP file " + file_ +
                    " (particle solids pass through the temporary folder: set TMPDIR to a writable folder)");
    }
    close();
    moved_ = true;
    gmsh::vectorpair imported;
    gmsh::model::occ::importShapes(file_, imported, true, "brep");
    return imported;
  }

 private:
  void close() {
    gmsh::model::setCurrent(name_);
    gmsh::model::remove();
    gmsh::model::setCurrent(parent_);
  }
  std::string parent_, name_, file_;
  bool moved_ = false;
};

// Where an OpenCASCADE sphere's seam lies: the half great circle from pole to pole (the curve
// of its one face that is not degenerate) in the half-plane of its centre, its pole axis and the
// meridian direction, all unit vectors.
struct SphereSeam {
  Vec3 centre;
  double radius = 0;
  Vec3 pole;      ///< unit, along the pole axis
  Vec3 meridian;  ///< unit, perpendicular to pole: the seam's half-plane
  bool known = false;
};

// Adds a sphere by @p sphere_maker to the current model and reads its seam back (the poles are
// the two new points, the seam the longest new curve, its centre of mass 2 r / pi from the
// centre along the meridian direction).
int add_sphere_reading_seam(const std::function<int(std::size_t, const Vec3&, double)>& sphere_maker, std::size_t i,
                            const Vec3& centre, double radius, SphereSeam& seam) {
  const int points_before = gmsh::model::occ::getMaxTag(0), curves_before = gmsh::model::occ::getMaxTag(1);
  const int tag = sphere_maker(i, centre, radius);
  seam = SphereSeam{centre, radius, {}, {}, false};
  const int points_after = gmsh::model::occ::getMaxTag(0), curves_after = gmsh::model::occ::getMaxTag(1);
  if (points_after - points_before != 2) return tag;
  Vec3 poles[2];
  for (int k = 0; k < 2; ++k) {
    double x1, y1, z1;
    gmsh::model::occ::getBoundingBox(0, points_before + 1 + k, poles[k].x, poles[k].y, poles[k].z, x1, y1, z1);
  }
  double longest = 0;
  Vec3 middle;
  for (int c = curves_before + 1; c <= curves_after; ++c) {
    double length = 0;
    gmsh::model::occ::getMass(1, c, length);
    if (length > longest) {
      longest = length;
      gmsh::model::occ::getCenterOfMass(1, c, middle.x, middle.y, middle.z);
    }
  }
  const Vec3 axis = poles[1] - poles[0];
  if (norm(axis) < radius) return tag;
  seam.pole = axis * (1.0 / norm(axis));
  const Vec3 out = middle - centre;
  const Vec3 across = out - seam.pole * dot(out, seam.pole);
  if (norm(across) < 0.1 * radius) return tag;
  seam.meridian = across * (1.0 / norm(across));
  seam.known = true;
  return tag;
}

// The distance along the sphere from @p x (a point on it) to its seam, world units (arc length):
// to the half great circle where x lies in the seam's half, else to the nearer pole.
double distance_to_seam(const SphereSeam& seam, const Vec3& x) {
  if (!seam.known) return 1e300;
  const Vec3 w = (x - seam.centre) * (1.0 / norm(x - seam.centre));
  const Vec3 normal{seam.pole.y * seam.meridian.z - seam.pole.z * seam.meridian.y,
                    seam.pole.z * seam.meridian.x - seam.pole.x * seam.meridian.z,
                    seam.pole.x * seam.meridian.y - seam.pole.y * seam.meridian.x};
  const double angle = dot(w, seam.meridian) >= 0 ? std::asin(std::min(1.0, std::abs(dot(w, normal))))
                                                 : std::acos(std::min(1.0, std::abs(dot(w, seam.pole))));
  return seam.radius * angle;
}

// Adds a neck's cylinder (axis from @p base along @p stem, radius @p a) turned about its axis so
// that its seam line meets the neck's two circles far from the seams of the spheres there.
// OpenCASCADE splits each circle where it meets either seam; the cylinder's seam direction is
// set by the axis alone (gp_Ax2), and a sphere's seam, with its pole on a coordinate axis or
// diagonal, lies in a coordinate plane: with the axis near that plane both seams met the circle
// at nearly one point (seen on the jammed 250-sphere pack: 0.0016 apart on a circle of radius
// 7.1, a curve that short left 0.63 deg tetrahedra). The turn is the best of 72 equal steps.
int add_neck_cylinder(const Vec3& base, const Vec3& stem, double a, double t_owner, double t_other,
                      const SphereSeam& owner, const SphereSeam& other) {
  const int curves_before = gmsh::model::occ::getMaxTag(1);
  const int tag = gmsh::model::occ::addCylinder(base.x, base.y, base.z, stem.x, stem.y, stem.z, a);
  const Vec3 u = stem * (1.0 / norm(stem));
  // The seam line is the new curve off the axis (the two circles are centred on it).
  Vec3 seam_direction;
  double farthest = 0;
  for (int c = curves_before + 1; c <= gmsh::model::occ::getMaxTag(1); ++c) {
    Vec3 g;
    gmsh::model::occ::getCenterOfMass(1, c, g.x, g.y, g.z);
    const Vec3 off = (g - base) - u * dot(g - base, u);
    if (norm(off) > farthest) {
      farthest = norm(off);
      seam_direction = off;
    }
  }
  if (farthest < 0.5 * a) return tag;
  const Vec3 s0 = seam_direction * (1.0 / farthest);
  const Vec3 s1{u.y * s0.z - u.z * s0.y, u.z * s0.x - u.x * s0.z, u.x * s0.y - u.y * s0.x};
  constexpr int kSteps = 72;
  int best = 0;
  double best_score = -1;
  for (int k = 0; k < kSteps; ++k) {
    const double phi = 2 * std::numbers::pi * k / kSteps;
    const Vec3 s = s0 * std::cos(phi) + s1 * std::sin(phi);
    const double score = std::min(distance_to_seam(owner, base + u * t_owner + s * a),
                                  distance_to_seam(other, base + u * t_other + s * a));
    if (score > best_score + 1e-12 * a) {
      best_score = score;
      best = k;
    }
  }
  if (best != 0) {
    gmsh::model::occ::rotate({{3, tag}}, base.x, base.y, base.z, u.x, u.y, u.z, 2 * std::numbers::pi * best / kSteps);
  }
  return tag;
}
}  // namespace

std::vector<int> add_particle_solids(const GapDecision& decision, const OwnedNecks& necks,
                                     const std::vector<SolidRequest>& requests, const Domain& domain,
                                     const std::function<int(std::size_t, const Vec3&, double)>& sphere_maker) {
  const Vec3 edges = domain.edge_lengths();
  const auto periodic = domain.periodic_axes();
  // gmsh checks each entity a boolean unbinds against every entity bound in its model (each
  // curve against every bound face's curves, each face against every bound solid's faces), so a
  // boolean costs in proportion to the model it runs in: on a jammed pack (3 240 necks, one body
  // of 999 particles) the fuses and cuts in the pack's model ran for more than 14 minutes, about
  // 90 % of it in that bookkeeping. So the solids are built chunk by chunk in a scratch model of
  // a few particles and moved into the pack's model as BREP (written with 17 significant digits:
  // every double comes back bit for bit, so a cap left by a cutter is still the surface of the
  // other particle's own copy).
  // The other sphere of a neck where its own copy is (gmsh_geometry: wrapped centre plus whole
  // periods), bit for bit: the cap the cut leaves must be that copy's surface, and its pole axis
  // is chosen from its centre. Keyed by particle and periods.
  using CopyKey = std::tuple<std::size_t, long long, long long, long long>;
  auto partner_copy = [&](const Vec3& owner_centre, const Neck& neck) {
    const Vec3 target = owner_centre + neck.axis, home = domain.wrap(decision.centres[neck.other]);
    long long period[3] = {0, 0, 0};
    for (int k = 0; k < 3; ++k) {
      if (periodic[k]) period[k] = std::llround((target[k] - home[k]) / edges[k]);
    }
    const Vec3 copy = home + Vec3{static_cast<int>(period[0]) * edges.x, static_cast<int>(period[1]) * edges.y,
                                  static_cast<int>(period[2]) * edges.z};
    return std::make_pair(CopyKey{neck.other, period[0], period[1], period[2]}, copy);
  };
  std::vector<int> tags(requests.size(), 0);
  std::map<int, std::vector<std::size_t>> members;  // batch -> request indices
  for (std::size_t k = 0; k < requests.size(); ++k) {
    if (!necks.of(requests[k].particle).empty()) members[necks.batch()[requests[k].particle]].push_back(k);
  }
  for (const auto& [index, batch_members] : members) {
    for (std::size_t first = 0; first < batch_members.size(); first += kChunkParticles) {
      const std::vector<std::size_t> chunk(batch_members.begin() + static_cast<std::ptrdiff_t>(first),
                                           batch_members.begin() + static_cast<std::ptrdiff_t>(
                                                                       std::min(first + kChunkParticles, batch_members.size())));
      ScratchModel scratch;
      gmsh::vectorpair spheres, cylinders, cutters;
      // Each sphere and cutter first, with its seam: a cylinder is turned to keep clear of the
      // seams of the two spheres it meets.
      std::vector<SphereSeam> seam(chunk.size());
      for (std::size_t q = 0; q < chunk.size(); ++q) {
        const auto& [i, centre] = requests[chunk[q]];
        spheres.emplace_back(3, add_sphere_reading_seam(sphere_maker, i, centre, decision.radii[i], seam[q]));
      }
      // The spheres the necks end on, once each (two owners may end a neck on the same sphere).
      std::map<CopyKey, SphereSeam> others;
      for (std::size_t q = 0; q < chunk.size(); ++q) {
        const auto& [i, centre] = requests[chunk[q]];
        for (const Neck* neck : necks.of(i)) {
          const auto [key, other] = partner_copy(centre, *neck);
          if (others.count(key)) continue;
          const std::size_t j = neck->other;
          cutters.emplace_back(3, add_sphere_reading_seam(sphere_maker, j, other, decision.radii[j], others[key]));
        }
        for (const Neck* neck : necks.of(i)) {
          // The cylinder ends inside the other sphere, where it cannot meet another owner's
          // cylinder ending in that sphere (two necks' axes there are 1.5 (theta_1 + theta_2)
          // apart at least, plan_merges): e = (sqrt(r^2 - a^2) + 0.7 r) / 2 from its centre, beyond
          // the circle where it enters the sphere.
          const double r = decision.radii[neck->other], a = neck->radius, d = norm(neck->axis);
          const Vec3 stem = neck->axis * ((d - 0.5 * (std::sqrt(r * r - a * a) + 0.7 * r)) / d);
          const SphereSeam& other_seam = others.at(partner_copy(centre, *neck).first);
          const double ri = decision.radii[i];
          cylinders.emplace_back(3, add_neck_cylinder(centre, stem, a, std::sqrt(ri * ri - a * a),
                                                      d - std::sqrt(r * r - a * a), seam[q], other_seam));
        }
      }
      gmsh::vectorpair fused, cut;
      std::vector<gmsh::vectorpair> map;
      gmsh::model::occ::fuse(spheres, cylinders, fused, map);
      // gmsh 4.8 leaves the fuse's map empty: each solid is the member's whose centre is nearest
      // its centre of mass (a neck moves that by a fraction of a percent of the radius).
      const std::vector<int> solids = one_volume_each(by_centre(fused, requests, chunk, decision), chunk.size(), "fuse");
      gmsh::vectorpair objects;
      for (int s : solids) objects.emplace_back(3, s);
      gmsh::model::occ::cut(objects, cutters, cut, map);
      const std::vector<int> result = one_volume_each(map, objects.size(), "cut");
      for (std::size_t q = 0; q < chunk.size(); ++q) {
        const std::size_t i = requests[chunk[q]].particle;
        // The solid is the sphere and its necks less the lenses where a partner overlaps it, and
        // each neck's volume (gap_merge.hpp: neck_volume) already has its lens taken off.
        double exact = 4.0 / 3.0 * std::numbers::pi * std::pow(decision.radii[i], 3);
        for (const Neck* neck : necks.of(i)) exact += neck->volume;
        double volume = 0;
        gmsh::model::occ::getMass(3, result[q], volume);
        if (std::abs(volume - exact) > kSolidVolumeTolerance * exact) {
          throw GeometryError("gmsh backend: OpenCASCADE built merged particle " + std::to_string(i) +
                              "'s solid with volume " + std::to_string(volume) + " instead of " + std::to_string(exact) +
                              " (a fuse or cut of its necks failed)");
        }
      }
      // The cut's results are the scratch model's only solids; in the pack's model each is the
      // chunk member's whose centre is nearest its centre of mass.
      const gmsh::vectorpair moved = scratch.move_to_parent();
      const std::vector<int> placed = one_volume_each(by_centre(moved, requests, chunk, decision), chunk.size(), "import");
      for (std::size_t q = 0; q < chunk.size(); ++q) tags[chunk[q]] = placed[q];
    }
  }
  for (std::size_t k = 0; k < requests.size(); ++k) {
    const auto& [i, centre] = requests[k];
    if (necks.of(i).empty()) tags[k] = sphere_maker(i, centre, decision.radii[i]);
  }
  return tags;
}

namespace {

long long entity_key(int dim, int tag) { return static_cast<long long>(dim) * (1LL << 32) + tag; }

// The largest curvature of a curve or surface at the middle of its parameter range, 1 / world
// units (0 where flat or straight).
double curvature_at_middle(int dim, int tag) {
  std::vector<double> low, high;
  gmsh::model::getParametrizationBounds(dim, tag, low, high);
  std::vector<double> middle(low.size());
  for (std::size_t k = 0; k < low.size(); ++k) middle[k] = 0.5 * (low[k] + high[k]);
  if (dim == 1) {
    std::vector<double> kappa;
    gmsh::model::getCurvature(1, tag, middle, kappa);
    return kappa.empty() ? 0.0 : std::abs(kappa[0]);
  }
  std::vector<double> kmax, kmin, dmax, dmin;
  gmsh::model::getPrincipalCurvatures(tag, middle, kmax, kmin, dmax, dmin);
  return kmax.empty() ? 0.0 : std::max(std::abs(kmax[0]), kmin.empty() ? 0.0 : std::abs(kmin[0]));
}

}  // namespace

NeckAwareCurvatureSizes::NeckAwareCurvatureSizes(double elements_per_circle, double element_size)
    : element_size_(element_size) {
  auto cap_from = [&](double kappa, double segments) {
    return kappa > 0 ? std::min(element_size, 2 * std::numbers::pi / (kappa * segments)) : element_size;
  };
  gmsh::vectorpair surfaces, curves, points;
  gmsh::model::getEntities(surfaces, 2);
  gmsh::model::getEntities(curves, 1);
  gmsh::model::getEntities(points, 0);
  for (const auto& [dim, tag] : surfaces) {
    std::string type;
    gmsh::model::getType(2, tag, type);
    if (type == "Plane" || type == "Cylinder") continue;
    caps_[entity_key(2, tag)] = cap_from(curvature_at_middle(2, tag), elements_per_circle);
  }
  for (const auto& [dim, tag] : curves) {
    std::string type;
    gmsh::model::getType(1, tag, type);
    if (type == "Line") continue;
    std::vector<int> up, down;
    gmsh::model::getAdjacencies(1, tag, up, down);
    bool on_neck = false;
    for (int s : up) {
      std::string surface_type;
      gmsh::model::getType(2, s, surface_type);
      on_neck = on_neck || surface_type == "Cylinder";
    }
    caps_[entity_key(1, tag)] =
        cap_from(curvature_at_middle(1, tag), on_neck ? neck_circle_segments(elements_per_circle) : elements_per_circle);
  }
  for (const auto& [dim, tag] : points) {
    std::vector<int> up, down;
    gmsh::model::getAdjacencies(0, tag, up, down);
    double cap = element_size;
    for (int c : up) cap = std::min(cap, at(1, c));
    caps_[entity_key(0, tag)] = cap;
  }
}

double NeckAwareCurvatureSizes::at(int dim, int tag) const {
  const auto it = caps_.find(entity_key(dim, tag));
  return it == caps_.end() ? element_size_ : it->second;
}

}  // namespace packforge::mesh::detail
