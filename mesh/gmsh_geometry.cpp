// SPDX-License-Identifier: MIT
/// @file The pack's OpenCASCADE model: the fragment of the domain with the spheres that reach its
/// boundary, and the binder rebuilt with the enclosed spheres as holes.
#include "mesh/gmsh_geometry.hpp"

#include <gmsh.h>

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "mesh/gmsh_necks.hpp"
#include "packer/errors.hpp"

namespace packforge::mesh::detail {
namespace {

void check_cancel(const Progress& progress) {
  if (progress.cancelled()) throw Cancelled("meshing cancelled");
}

void add_domain_solid(const Domain& domain) {
  const Vec3 e = domain.edge_lengths();
  if (domain.kind() == DomainKind::cylinder) {
    gmsh::model::occ::addCylinder(0, 0, 0, 0, 0, domain.cylinder_length(), domain.cylinder_radius(), 1);
  } else {
    gmsh::model::occ::addBox(0, 0, 0, e.x, e.y, e.z, 1);
  }
}

// Does a sphere reach into the domain (the box or cylinder)?
bool reaches_domain(const Domain& domain, const Vec3& c, double r) {
  const Vec3 lo = domain.lower(), up = domain.upper();
  if (domain.kind() == DomainKind::cylinder) {
    const double dz = std::max({lo.z - c.z, 0.0, c.z - up.z});
    const double dr = std::max(0.0, std::hypot(c.x, c.y) - domain.cylinder_radius());
    return dz * dz + dr * dr < r * r;
  }
  double d2 = 0;
  for (int a = 0; a < 3; ++a) {
    const double d = std::max({lo[a] - c[a], 0.0, c[a] - up[a]});
    d2 += d * d;
  }
  return d2 < r * r;
}

// Is a sphere inside the domain with more than @p margin between its surface and the boundary
// (every face of a box, periodic or rigid; the wall and ends of a cylinder)?
bool clear_of_boundary(const Domain& domain, const Vec3& c, double r, double margin) {
  const Vec3 lo = domain.lower(), up = domain.upper();
  const double need = r + margin;
  if (domain.kind() == DomainKind::cylinder) {
    return c.z - lo.z > need && up.z - c.z > need && domain.cylinder_radius() - std::hypot(c.x, c.y) > need;
  }
  for (int a = 0; a < 3; ++a) {
    if (c[a] - lo[a] <= need || up[a] - c[a] <= need) return false;
  }
  return true;
}

// An OpenCASCADE sphere has two pole vertices (on its axis, +z by default) and a seam between
// them. A pole just off a periodic face puts a vertex next to the face's intersection circle and
// leaves slivers (seen: centre 0.006 from the face, min dihedral 0.9 deg); a pole on a neck's
// circle (merge policy) makes OpenCASCADE's sphere-cylinder intersection fail without an error
// (seen on the 500-sphere pack: the other sphere's pole 0.1 deg off the circle, the cut left the
// cylinder's end whole and the 3-D fragment then lost that sphere's cap). So each sphere's axis is
// turned to the direction, among axes and diagonals, whose poles lie farthest from every face
// plane it could come near and from every neck circle on it (arc length); a sphere with neck
// circles also tries the other primitive directions of [-2, 2]^3, since a few necks can come
// near all thirteen.
Vec3 pole_axis(const Domain& domain, const Vec3& c, double r, const std::vector<NeckCircle>& circles) {
  static const std::vector<Vec3> candidates = [] {
    std::vector<Vec3> v{{0, 0, 1}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}, {1, -1, 0}, {1, 0, 1}, {1, 0, -1},
                        {0, 1, 1}, {0, 1, -1}, {1, 1, 1}, {1, 1, -1}, {1, -1, 1}, {-1, 1, 1}};
    const std::size_t first = v.size();
    for (int x = -2; x <= 2; ++x)
      for (int y = -2; y <= 2; ++y)
        for (int z = -2; z <= 2; ++z) {
          // One of u and -u (z > 0, or z = 0 and y > 0, or z = y = 0 and x > 0), gcd 1.
          if (!(z > 0 || (z == 0 && (y > 0 || (y == 0 && x > 0))))) continue;
          if (std::gcd(std::gcd(std::abs(x), std::abs(y)), std::abs(z)) != 1) continue;
          const Vec3 u{double(x), double(y), double(z)};
          bool known = false;
          for (std::size_t k = 0; k < first && !known; ++k) {
            known = std::abs(dot(v[k], u)) > (1 - 1e-12) * norm(v[k]) * norm(u);
          }
          if (!known) v.push_back(u);
        }
    return v;
  }();
  const std::size_t tried = circles.empty() ? 13 : candidates.size();
  const Vec3 lo = domain.lower(), up = domain.upper();
  Vec3 best{0, 0, 1};
  double best_score = -1;
  for (std::size_t k = 0; k < tried; ++k) {
    const Vec3 u = candidates[k] * (1.0 / norm(candidates[k]));
    double score = 1e300;
    for (int sign : {-1, 1}) {
      const Vec3 pole = c + u * (sign * r);
      for (int a = 0; a < 3; ++a) score = std::min({score, std::abs(pole[a] - lo[a]), std::abs(pole[a] - up[a])});
      for (const auto& circle : circles) {
        const double angle = std::acos(std::clamp(sign * dot(u, circle.direction), -1.0, 1.0));
        score = std::min(score, r * std::abs(angle - circle.angular_radius));
      }
    }
    if (score > best_score + 1e-12) {
      best_score = score;
      best = u;
    }
  }
  return best;
}

int add_sphere(const Domain& domain, const Vec3& c, double r, const std::vector<NeckCircle>& circles = {}) {
  const int tag = gmsh::model::occ::addSphere(c.x, c.y, c.z, r);
  const Vec3 u = pole_axis(domain, c, r, circles);
  if (u.z < 1) {
    // Rotate +z onto u about z x u.
    const Vec3 axis{-u.y, u.x, 0};
    gmsh::model::occ::rotate({{3, tag}}, c.x, c.y, c.z, axis.x, axis.y, axis.z, std::acos(std::clamp(u.z, -1.0, 1.0)));
  }
  return tag;
}

// Fragments the labelled objects with the labelled tools (3-D). Returns the label of every
// resulting volume inside an object: a piece also listed under a tool is that tool's (classified
// through the fragment map, not by centre of mass); the others keep their object's label. Tool
// pieces outside every object are deleted.
std::map<int, Piece> fragment_labelled(const gmsh::vectorpair& objects, const std::vector<Piece>& object_piece,
                                       const gmsh::vectorpair& tools, const std::vector<Piece>& tool_piece) {
  gmsh::vectorpair pieces;
  std::vector<gmsh::vectorpair> map;
  gmsh::model::occ::fragment(objects, tools, pieces, map);
  std::map<int, Piece> label;
  for (std::size_t k = 0; k < objects.size(); ++k) {
    for (const auto& [dim, tag] : map[k]) label[tag] = object_piece[k];
  }
  gmsh::vectorpair outside;
  for (std::size_t k = 0; k < tools.size(); ++k) {
    for (const auto& [dim, tag] : map[objects.size() + k]) {
      auto it = label.find(tag);
      if (it != label.end()) {
        it->second = tool_piece[k];
      } else {
        outside.emplace_back(dim, tag);
      }
    }
  }
  std::sort(outside.begin(), outside.end());
  outside.erase(std::unique(outside.begin(), outside.end()), outside.end());
  if (!outside.empty()) gmsh::model::occ::remove(outside, true);
  return label;
}

// A sphere (or periodic image) that cuts the domain's boundary, and its pieces after the cut.
struct Cutting {
  int surface = 0;  // the sphere's one OpenCASCADE face
  Piece piece;      // particle, material and centre of this image
  double radius = 0;
  std::vector<int> inside;  // pieces of the sphere's surface inside the domain
  std::vector<int> discs;   // pieces of domain faces inside the sphere
};

// Whether the point @p x of a surface of the synchronized model lies on its trimmed part.
bool on_surface_piece(int tag, const Vec3& x) {
  // gmsh's inverse mapping searches the piece's own parameter range and may not converge for a
  // point off the piece: that answers no.
  std::vector<double> uv;
  try {
    gmsh::model::getParametrization(2, tag, {x.x, x.y, x.z}, uv);
  } catch (const std::exception&) {
    return false;
  }
  return gmsh::model::isInside(2, tag, uv) > 0;
}

// Sorts the pieces of the 2-D fragment of the domain faces with the cutting spheres' surfaces
// (synchronized model): each sphere's piece inside the domain and the domain-face discs inside
// it (its cap's shell), the domain-face pieces outside every sphere (the binder's), and the
// sphere pieces outside the domain (for the caller to delete). Bounding boxes of OpenCASCADE
// faces are loose and a piece's centre of mass need not lie on it, so each piece is asked
// whether a probe point lies on it. Returns false where the sort is not sure: a sphere whose
// probe lies on none of its pieces or on no disc, a domain face with no piece outside every
// sphere.
bool sort_surface_pieces(const Domain& domain, std::size_t domain_faces, const std::vector<gmsh::vectorpair>& map,
                         std::vector<Cutting>& cutting, std::vector<int>& remainder, gmsh::vectorpair& outside) {
  const Vec3 lo = domain.lower(), up = domain.upper();
  const double depth = 1e-6 * norm(up - lo);
  auto strictly_inside = [&](const Vec3& x) {
    if (domain.kind() == DomainKind::cylinder && std::hypot(x.x, x.y) > domain.cylinder_radius() - depth) return false;
    for (int a = 0; a < 3; ++a) {
      if (x[a] < lo[a] + depth || x[a] > up[a] - depth) return false;
    }
    return true;
  };
  // A piece of a sphere's surface lies inside the domain or outside it. Its centre of mass,
  // pushed out radially onto the sphere, is a point of the piece when the piece is convex, as
  // the pieces inside the (convex) domain are; the pieces outside may be L-shaped round an edge,
  // and a probe that misses its piece answers "outside", which is right for them.
  for (std::size_t k = 0; k < cutting.size(); ++k) {
    Cutting& c = cutting[k];
    for (const auto& [dim, tag] : map[domain_faces + k]) {
      Vec3 g;
      gmsh::model::occ::getCenterOfMass(2, tag, g.x, g.y, g.z);
      const Vec3 probe = c.piece.centre + (g - c.piece.centre) * (c.radius / norm(g - c.piece.centre));
      if (strictly_inside(probe) && on_surface_piece(tag, probe)) {
        c.inside.push_back(tag);
      } else {
        outside.emplace_back(dim, tag);
      }
    }
  }
  // A disc (a domain face cut by one sphere: convex) holds its centre of mass, which lies in
  // that sphere; a piece outside every sphere either has its centre of mass in no sphere or
  // does not hold it (it fell in a hole).
  bool sure = true;
  for (std::size_t f = 0; f < domain_faces; ++f) {
    std::size_t rest = 0;
    for (const auto& [dim, tag] : map[f]) {
      Vec3 centre;
      gmsh::model::occ::getCenterOfMass(2, tag, centre.x, centre.y, centre.z);
      Cutting* owner = nullptr;
      for (auto& c : cutting) {
        if (norm(centre - c.piece.centre) < c.radius) {
          owner = &c;
          break;
        }
      }
      if (owner && on_surface_piece(tag, centre)) {
        owner->discs.push_back(tag);
      } else {
        remainder.push_back(tag);
        ++rest;
      }
    }
    sure = sure && rest > 0;
  }
  for (const auto& c : cutting) sure = sure && !c.inside.empty() && !c.discs.empty();
  return sure;
}

}  // namespace

PackGeometry build_pack_geometry(const Pack& pack, const GapDecision& decision, double margin, Progress& progress) {
  const Domain& domain = pack.domain;
  const Vec3 edges = domain.edge_lengths();
  const auto periodic = domain.periodic_axes();
  // The surface path needs every sphere separated from every other (min_gap is the least
  // surface gap of any pair); otherwise every sphere goes through the 3-D fragment. So do the
  // merge policy's bodies: each particle's solid (sphere, owned necks) shares faces with others.
  const bool separated = decision.min_gap > margin && decision.necks.empty();
  const OwnedNecks necks(decision);
  auto sphere_maker = [&domain, &necks](std::size_t i, const Vec3& c, double r) {
    return add_sphere(domain, c, r, necks.circles(i));
  };

  add_domain_solid(domain);
  gmsh::vectorpair domain_faces;
  if (separated) {
    gmsh::model::occ::remove({{3, 1}}, false);
    gmsh::model::occ::getEntities(domain_faces, 2);
  }
  std::vector<Cutting> cutting;
  gmsh::vectorpair solids;  // the 3-D path's tools
  std::vector<Piece> solid_piece;
  std::vector<SolidRequest> requests;  // what solid_piece describes, built after the loop
  // Enclosed spheres are added only after the cut: gmsh checks every face it unbinds against
  // every bound volume (and every curve against every bound face), so each sphere present
  // during the fragment and the clean-up would cost there once per cut piece.
  std::vector<std::pair<double, Piece>> enclosed;  // radius, particle
  for (std::size_t i = 0; i < pack.size(); ++i) {
    const double r = decision.radii[i];
    if (r <= 0) continue;
    const Vec3 c = domain.wrap(pack.centres[i]);
    const Piece piece{decision.material[i], static_cast<std::int32_t>(i), c};
    if (separated && clear_of_boundary(domain, c, r, margin)) {
      enclosed.emplace_back(r, piece);
      continue;
    }
    int range[3];
    for (int a = 0; a < 3; ++a) range[a] = periodic[a] ? 1 : 0;
    for (int sx = -range[0]; sx <= range[0]; ++sx)
      for (int sy = -range[1]; sy <= range[1]; ++sy)
        for (int sz = -range[2]; sz <= range[2]; ++sz) {
          const Vec3 image = c + Vec3{sx * edges.x, sy * edges.y, sz * edges.z};
          if (!reaches_domain(domain, image, necks.reach(i))) continue;
          const Piece image_piece{piece.material, piece.particle, image};
          if (separated) {
            const int solid = add_sphere(domain, image, r);
            cutting.push_back({gmsh::model::occ::getMaxTag(2), image_piece, r, {}, {}});
            gmsh::model::occ::remove({{3, solid}}, false);
          } else {
            requests.push_back({i, image});
            solid_piece.push_back(image_piece);
          }
        }
  }
  // The 3-D path's solids: spheres, and under merge the particles with their necks.
  for (int solid : add_particle_solids(decision, necks, requests, domain, sphere_maker)) solids.emplace_back(3, solid);
  check_cancel(progress);
  PackGeometry out;
  if (!separated) {
    progress.update(0.05, "fragmenting the domain with " + std::to_string(solids.size()) + " spheres and images");
    out.volume_piece = solids.empty() ? std::map<int, Piece>{{1, Piece{}}}
                                      : fragment_labelled({{3, 1}}, {Piece{}}, solids, solid_piece);
    out.fragmented = solids.size();
    gmsh::model::occ::synchronize();
    check_cancel(progress);
    return out;
  }

  progress.update(0.05, "cutting the domain faces with " + std::to_string(cutting.size()) +
                            " spheres and images; " + std::to_string(enclosed.size()) + " spheres enclosed");
  std::vector<int> remainder;
  if (cutting.empty()) {
    for (const auto& [dim, tag] : domain_faces) remainder.push_back(tag);
  } else {
    // A 2-D fragment (faces with faces) shares the cut curves as a 3-D fragment would, without
    // sorting the faces into solids, the step whose cost grew like N^1.5 and more.
    gmsh::vectorpair tools, pieces;
    for (const auto& c : cutting) tools.emplace_back(2, c.surface);
    std::vector<gmsh::vectorpair> map;
    gmsh::model::occ::fragment(domain_faces, tools, pieces, map);
    gmsh::model::occ::synchronize();
    gmsh::vectorpair outside;
    if (!sort_surface_pieces(domain, domain_faces.size(), map, cutting, remainder, outside)) {
      throw GeometryError("gmsh backend: a sphere covers a whole face of the domain, or a face cut could not be "
                          "sorted into particle caps and binder; use a larger domain or smaller particles");
    }
    std::sort(outside.begin(), outside.end());
    outside.erase(std::unique(outside.begin(), outside.end()), outside.end());
    if (!outside.empty()) gmsh::model::occ::remove(outside, true);
  }
  check_cancel(progress);

  // Volumes from shells of shared faces. gmsh 4.8 hands out tag -1 for every new surface loop
  // of the OpenCASCADE kernel (a volume then gets one shell twice), so the tags are given here;
  // OpenCASCADE's shape healing (Geometry.OCCAutoFix) would rebuild faces with holes and cut
  // faces, so that neighbouring volumes no longer shared them: it is off while the volumes are
  // built (the mesh needs the shared faces, not the shells' orientation).
  gmsh::option::setNumber("Geometry.OCCAutoFix", 0);
  auto new_loop = [](const std::vector<int>& surfaces) {
    return gmsh::model::occ::addSurfaceLoop(surfaces, gmsh::model::occ::getMaxTag(-2) + 1);
  };
  std::vector<int> binder_outer = remainder;
  for (const auto& c : cutting) {
    std::vector<int> shell = c.inside;
    shell.insert(shell.end(), c.discs.begin(), c.discs.end());
    binder_outer.insert(binder_outer.end(), c.inside.begin(), c.inside.end());
    out.volume_piece[gmsh::model::occ::addVolume({new_loop(shell)})] = c.piece;
  }
  std::vector<int> binder_shells{new_loop(binder_outer)};
  for (const auto& [r, piece] : enclosed) {
    const int volume = add_sphere(domain, piece.centre, r);
    out.volume_piece[volume] = piece;
    const int surface = gmsh::model::occ::getMaxTag(2);  // a sphere has one face, the newest
    binder_shells.push_back(new_loop({surface}));
  }
  out.volume_piece[gmsh::model::occ::addVolume(binder_shells)] = Piece{};
  gmsh::option::setNumber("Geometry.OCCAutoFix", 1);
  out.fragmented = cutting.size();
  out.enclosed = enclosed.size();
  gmsh::model::occ::synchronize();
  check_cancel(progress);
  return out;
}

}  // namespace packforge::mesh::detail
