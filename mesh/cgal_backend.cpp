// SPDX-License-Identifier: MIT
/// @file CGAL Mesh_3 backend: labeled implicit domain + polyline features (CGAL 5.5 manual,
/// "3D Mesh Generation", sections on Labeled_mesh_domain_3 and
/// Mesh_domain_with_polyline_features_3), copied out into TetMesh.
#include "mesh/cgal_backend.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Labeled_mesh_domain_3.h>
#include <CGAL/Mesh_complex_3_in_triangulation_3.h>
#include <CGAL/Mesh_criteria_3.h>
#include <CGAL/Mesh_domain_with_polyline_features_3.h>
#include <CGAL/Mesh_triangulation_3.h>
#include <CGAL/make_mesh_3.h>
#include <CGAL/Random.h>

#include <algorithm>
#include <cmath>
#include <list>
#include <map>
#include <numbers>
#include <vector>

#include "mesh/gap_merge.hpp"
#include "packer/errors.hpp"
#include "packer/pair_search.hpp"

namespace packforge::mesh::detail {
namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Point = K::Point_3;
using Labeled_domain = CGAL::Labeled_mesh_domain_3<K>;
using Domain3 = CGAL::Mesh_domain_with_polyline_features_3<Labeled_domain>;
using Tr = CGAL::Mesh_triangulation_3<Domain3, CGAL::Default, CGAL::Sequential_tag>::type;
using C3t3 = CGAL::Mesh_complex_3_in_triangulation_3<Tr, Domain3::Corner_index, Domain3::Curve_index>;
using Criteria = CGAL::Mesh_criteria_3<Tr>;
using Polyline = std::vector<Point>;

// The labeled function: 0 outside the domain, 1 binder, 2 + i inside particle i (meshed radius,
// and under the merge policy the necks particle i owns: gap_merge.hpp).
class PackLabels {
 public:
  PackLabels(const Pack& pack, const GapDecision& decision)
      : pack_(pack), decision_(decision), search_(pack_, 1.0, 0.0), owned_(pack.size()) {
    for (const auto& neck : decision.necks) {
      owned_[neck.owner].push_back(&neck);
      // A point of the neck outside both spheres lies within r_owner + L + a of the owner's
      // centre, L = d - sqrt(r_i^2 - a^2) - sqrt(r_j^2 - a^2) the neck's length at its wall.
      const double ri = decision.radii[neck.owner], rj = decision.radii[neck.other], a = neck.radius;
      const double wall = norm(neck.axis) - std::sqrt(ri * ri - a * a) - std::sqrt(rj * rj - a * a);
      neck_reach_ = std::max(neck_reach_, wall + a);
    }
  }
  int operator()(const Point& p) const {
    const Vec3 x{p.x(), p.y(), p.z()};
    const Domain& d = pack_.domain;
    if (d.kind() == DomainKind::cylinder) {
      if (x.z < 0 || x.z > d.cylinder_length() || std::hypot(x.x, x.y) > d.cylinder_radius()) return 0;
    } else {
      const Vec3 up = d.upper();
      for (int a = 0; a < 3; ++a) if (x[a] < 0 || x[a] > up[a]) return 0;
    }
    int label = 1;
    search_.for_each_near(x, 0.0, 0, [&](const NearPair& n) {
      const double r = decision_.radii[n.j];
      if (r > 0 && n.distance <= r) label = static_cast<int>(n.j) + 2;
    });
    if (label == 1 && neck_reach_ > 0) {
      search_.for_each_near(x, neck_reach_, 0, [&](const NearPair& n) {
        if (label != 1) return;
        for (const Neck* neck : owned_[n.j]) {
          if (in_neck_cylinder(*neck, n.displacement * -1.0)) label = static_cast<int>(n.j) + 2;
        }
      });
    }
    return label;
  }

 private:
  const Pack& pack_;
  const GapDecision& decision_;
  PairSearch search_;
  std::vector<std::vector<const Neck*>> owned_;
  double neck_reach_ = 0;
};

// Under the merge policy, the two circles where each neck's cylinder meets its spheres: the
// surface has a crease there (and the other sphere's circle is where three labels meet), which
// Mesh_3 follows only as protected polyline features. Closed, sampled like the cylinder ends.
void add_neck_features(std::list<Polyline>& features, const Pack& pack, const GapDecision& decision, double edge) {
  for (const auto& neck : decision.necks) {
    const Vec3 c = pack.centres[neck.owner];
    const double d = norm(neck.axis), a = neck.radius;
    const Vec3 u = neck.axis * (1.0 / d);
    // An orthonormal pair across the axis.
    const Vec3 helper = std::abs(u.x) < 0.9 ? Vec3{1, 0, 0} : Vec3{0, 1, 0};
    Vec3 e1{u.y * helper.z - u.z * helper.y, u.z * helper.x - u.x * helper.z, u.x * helper.y - u.y * helper.x};
    e1 = e1 * (1.0 / norm(e1));
    const Vec3 e2{u.y * e1.z - u.z * e1.y, u.z * e1.x - u.x * e1.z, u.x * e1.y - u.y * e1.x};
    const double ri = decision.radii[neck.owner], rj = decision.radii[neck.other];
    const int n = std::max(32, static_cast<int>(std::ceil(2 * std::numbers::pi * a / (0.25 * edge))));
    for (double along : {std::sqrt(ri * ri - a * a), d - std::sqrt(rj * rj - a * a)}) {
      Polyline circle;
      for (int k = 0; k < n; ++k) {
        const double t = 2 * std::numbers::pi * k / n;
        const Vec3 p = c + u * along + e1 * (a * std::cos(t)) + e2 * (a * std::sin(t));
        circle.emplace_back(p.x, p.y, p.z);
      }
      circle.push_back(circle.front());
      features.push_back(circle);
    }
  }
}

std::list<Polyline> domain_features(const Domain& domain, double edge) {
  std::list<Polyline> features;
  if (domain.kind() == DomainKind::cylinder) {
    // End circles, closed (first point == last point, the same object), sampled finely: Mesh_3
    // protects them with balls of the edge size.
    const double r = domain.cylinder_radius();
    const int n = std::max(32, static_cast<int>(std::ceil(2 * std::numbers::pi * r / (0.25 * edge))));
    for (double z : {0.0, domain.cylinder_length()}) {
      Polyline circle;
      for (int k = 0; k < n; ++k) {
        const double t = 2 * std::numbers::pi * k / n;
        circle.emplace_back(r * std::cos(t), r * std::sin(t), z);
      }
      circle.push_back(circle.front());
      features.push_back(circle);
    }
    return features;
  }
  // Twelve box edges meeting at eight corners built once, so endpoints are bit-identical.
  const Vec3 e = domain.edge_lengths();
  Point corner[8];
  for (int c = 0; c < 8; ++c) corner[c] = Point(c & 1 ? e.x : 0.0, c & 2 ? e.y : 0.0, c & 4 ? e.z : 0.0);
  for (int c = 0; c < 8; ++c)
    for (int bit : {1, 2, 4})
      if (!(c & bit)) features.push_back({corner[c], corner[c | bit]});
  return features;
}

std::int32_t side_of(const Domain& domain, const Vec3& centroid, double tol) {
  if (domain.kind() == DomainKind::cylinder) {
    if (std::abs(centroid.z) < tol) return static_cast<std::int32_t>(Side::z_min);
    if (std::abs(centroid.z - domain.cylinder_length()) < tol) return static_cast<std::int32_t>(Side::z_max);
    return static_cast<std::int32_t>(Side::cylinder_wall);
  }
  const Vec3 up = domain.upper();
  std::int32_t best = 1;
  double best_d = 1e300;
  for (int a = 0; a < 3; ++a) {
    if (std::abs(centroid[a]) < best_d) { best_d = std::abs(centroid[a]); best = 1 + 2 * a; }
    if (std::abs(centroid[a] - up[a]) < best_d) { best_d = std::abs(centroid[a] - up[a]); best = 2 + 2 * a; }
  }
  return best;
}

}  // namespace

TetMesh mesh_with_cgal(const Pack& pack, const GapDecision& decision, const MeshOptions& options, Progress& progress) {
  const Domain& domain = pack.domain;
  if (domain.kind() == DomainKind::periodic_box ||
      (domain.kind() == DomainKind::cylinder && domain.cylinder_ends() == CylinderEnds::periodic)) {
    throw ScenarioError("mesh backend \"cgal\" meshes rigid boxes and cylinders with rigid ends; use \"gmsh\" for " +
                        domain.describe());
  }
  if (progress.cancelled()) throw Cancelled("meshing cancelled");
  const double h = options.element_size;
  double r_min = 1e300;
  for (double r : decision.radii) if (r > 0) r_min = std::min(r_min, r);
  for (const auto& neck : decision.necks) r_min = std::min(r_min, neck.radius);  // a neck's curvature
  if (r_min == 1e300) r_min = h;
  // Curvature rule: a chord of 2 pi r / n on the smallest sphere has sagitta a^2 / (8 r).
  const double chord = std::min(h, 2 * std::numbers::pi * r_min / options.elements_per_circle);
  const double facet_distance = chord * chord / (8 * r_min);

  const Vec3 lo = domain.lower(), up = domain.upper();
  const Vec3 pad = (up - lo) * 0.05;
  const K::Iso_cuboid_3 box(lo.x - pad.x, lo.y - pad.y, lo.z - pad.z, up.x + pad.x, up.y + pad.y, up.z + pad.z);
  TetMesh mesh;
  try {
    const PackLabels labels(pack, decision);
    Domain3 cgal_domain(labels, box, CGAL::parameters::relative_error_bound = 1e-7);
    auto features = domain_features(domain, chord);
    add_neck_features(features, pack, decision, chord);
    cgal_domain.add_features(features.begin(), features.end());
    namespace np = CGAL::parameters;
    // A circumradius-to-shortest-edge bound of 2 (the smallest for which Delaunay refinement is
    // proved to end, Shewchuk 1998) rather than 3: with perturb and exude the smallest dihedral
    // angle of the test packs went from 4.4 to 6.3-7.1 deg at the same run time. ODT smoothing
    // reached 8.9-9.4 deg but moved vertices off the box faces (total volume off by 4e-4).
    const Criteria criteria(np::edge_size = chord, np::facet_angle = 25, np::facet_size = h,
                            np::facet_distance = facet_distance, np::cell_radius_edge_ratio = 2, np::cell_size = h);
    progress.update(0.1, "CGAL Mesh_3");
    // Mesh_3 draws from CGAL's default generator (initial points, perturbation): reseed it so that
    // the same pack gives the same mesh on every call, not only in a fresh process.
    CGAL::get_default_random() = CGAL::Random(0);
    const C3t3 c3t3 = options.optimize
                          ? CGAL::make_mesh_3<C3t3>(cgal_domain, criteria, CGAL::parameters::perturb(), CGAL::parameters::exude())
                          : CGAL::make_mesh_3<C3t3>(cgal_domain, criteria, CGAL::parameters::no_perturb(),
                                                   CGAL::parameters::no_exude());
    progress.update(0.9, "copying the mesh out");

    mesh.domain = domain;
    mesh.unit = pack.unit;
    mesh.materials = decision.materials;
    mesh.particle_count = pack.size();
    std::map<Tr::Vertex_handle, std::uint32_t> index;
    auto node = [&](Tr::Vertex_handle v) {
      auto [it, inserted] = index.emplace(v, static_cast<std::uint32_t>(mesh.nodes.size()));
      if (inserted) {
        const auto& p = v->point();
        mesh.nodes.push_back({CGAL::to_double(p.x()), CGAL::to_double(p.y()), CGAL::to_double(p.z())});
      }
      return it->second;
    };
    auto material_of = [&](int label) { return label >= 2 ? decision.material[static_cast<std::size_t>(label - 2)] : 0; };
    for (auto c = c3t3.cells_in_complex_begin(); c != c3t3.cells_in_complex_end(); ++c) {
      const int label = c3t3.subdomain_index(c);
      mesh.tets.push_back({node(c->vertex(0)), node(c->vertex(1)), node(c->vertex(2)), node(c->vertex(3))});
      if (tet_volume(mesh, mesh.tets.size() - 1) < 0) std::swap(mesh.tets.back()[2], mesh.tets.back()[3]);
      mesh.tet_material.push_back(material_of(label));
      mesh.tet_particle.push_back(label >= 2 ? label - 2 : -1);
    }
    const double tol = 1e-6 * std::max({up.x - lo.x, up.y - lo.y, up.z - lo.z});
    for (auto f = c3t3.facets_in_complex_begin(); f != c3t3.facets_in_complex_end(); ++f) {
      const auto cell = f->first;
      const int i = f->second;
      const auto mirror = cell->neighbor(i);
      const int a = c3t3.is_in_complex(cell) ? c3t3.subdomain_index(cell) : 0;
      const int b = c3t3.is_in_complex(mirror) ? c3t3.subdomain_index(mirror) : 0;
      if (a == b) continue;
      std::array<std::uint32_t, 3> t{node(cell->vertex((i + 1) & 3)), node(cell->vertex((i + 2) & 3)),
                                     node(cell->vertex((i + 3) & 3))};
      const Vec3 &p0 = mesh.nodes[t[0]], &p1 = mesh.nodes[t[1]], &p2 = mesh.nodes[t[2]];
      const Vec3 u = p1 - p0, v = p2 - p0;
      const Vec3 normal{u.y * v.z - u.z * v.y, u.z * v.x - u.x * v.z, u.x * v.y - u.y * v.x};
      const Vec3 centroid = (p0 + p1 + p2) * (1.0 / 3.0);
      Vec3 outward;
      std::int32_t tag, particle = -1;
      if (a >= 2 && b >= 2) {
        // Two particles of one merged body: an interface only between two materials, named by
        // the higher material's particle (oriented afterwards by orient_contact_triangles).
        if (material_of(a) == material_of(b)) continue;
        const int named = material_of(a) > material_of(b) ? a : b;
        particle = named - 2;
        tag = contact_tag(material_of(a), material_of(b));
        outward = normal;
      } else if (a == 0 || b == 0) {
        tag = side_of(domain, centroid, tol);
        if (tag == static_cast<std::int32_t>(Side::cylinder_wall)) {
          outward = {centroid.x, centroid.y, 0};
        } else {
          outward = Vec3{};
          outward[(tag - 1) / 2] = tag % 2 == 1 ? -1.0 : 1.0;
        }
      } else {
        const int inside = std::max(a, b);
        verify(std::min(a, b) == 1, "an interface separates a particle from the binder");
        particle = inside - 2;
        tag = kInterfaceTagBase + material_of(inside);
        outward = centroid - pack.centres[static_cast<std::size_t>(particle)];
      }
      if (dot(normal, outward) < 0) std::swap(t[1], t[2]);
      mesh.triangles.push_back(t);
      mesh.triangle_tag.push_back(tag);
      mesh.triangle_particle.push_back(particle);
    }
  } catch (const Error&) {
    throw;
  } catch (const std::exception& e) {
    throw GeometryError(std::string("CGAL backend failed: ") + e.what());
  }
  if (mesh.tets.empty()) throw GeometryError("CGAL backend: the volume mesh is empty");
  return mesh;
}

}  // namespace packforge::mesh::detail
