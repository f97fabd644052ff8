// SPDX-License-Identifier: MIT
/// @file When two growing spheres, or a growing sphere and a wall, first touch: the collision
/// prediction of the Lubachevsky-Stillinger packer (seed paper, sections II and IV).
///
/// Every prediction reduces to the first downward zero crossing of a quadratic
/// f(tau) = qa tau^2 + 2 qb tau + qc, solved without cancellation. The functions are inline
/// because they are the innermost loop of the packer (several per event).
#pragma once

#include <algorithm>
#include <cmath>
#include <limits>

#include "packer/vec3.hpp"

namespace packforge {

/// The first tau >= 0 at which f(tau) = qa tau^2 + 2 qb tau + qc goes from positive to negative,
/// or +infinity when it never does.
///
/// qc > 0 means apart now. qc <= 0 (touching, or overlapping by rounding) gives 0 when f is
/// falling (qb < 0), and otherwise the time at which f turns down again: the larger root, or the
/// vertex -qb/qa when rounding has pushed the maximum below zero (so that a pair left overlapping
/// by rounding still collides instead of passing through each other).
/// Roots are taken as qc / (-qb + sqrt D) or (qb + sqrt D) / (-qa), whichever adds terms of one
/// sign (Numerical Recipes, section 5.6), so no digits cancel.
inline double first_downward_root(double qa, double qb, double qc) {
  constexpr double never = std::numeric_limits<double>::infinity();
  if (qc > 0) {
    if (qb >= 0 && qa >= 0) return never;
    const double disc = qb * qb - qa * qc;
    if (disc < 0) return never;  // only possible with qa > 0: f has a positive minimum
    if (qb < 0) return qc / (std::sqrt(disc) - qb);
    return (qb + std::sqrt(disc)) / (-qa);  // qb >= 0 and qa < 0 here
  }
  if (qb < 0) return 0;
  if (qa >= 0) return never;
  const double disc = std::max(qb * qb - qa * qc, 0.0);
  return (qb + std::sqrt(disc)) / (-qa);
}

/// Time until spheres i and j touch, from a common instant.
/// @param d centre of j minus centre of i (the periodic image under test), world units
/// @param v velocity of j minus velocity of i, world units per unit time
/// @param sum_radii r_i + r_j at that instant, world units
/// @param sum_rates a_i + a_j, the growth rate of r_i + r_j, world units per unit time
/// @return tau >= 0 in the packer's time units, or +infinity if they never touch
inline double pair_contact_time(const Vec3& d, const Vec3& v, double sum_radii, double sum_rates) {
  // |d + v tau|^2 = (R + A tau)^2 at contact.
  const double qb = dot(d, v) - sum_radii * sum_rates;
  const double qa = norm2(v) - sum_rates * sum_rates;
  if (qb >= 0 && qa >= 0) return std::numeric_limits<double>::infinity();
  const double qc = norm2(d) - sum_radii * sum_radii;
  return first_downward_root(qa, qb, qc);
}

/// pair_contact_time() when it is earlier than @p limit, else +infinity: the search's common case
/// (a candidate that cannot beat the best event so far) is decided by a few multiplications, with
/// neither a square root nor a division, and with one well-predicted branch.
///
/// With qc > 0 (apart now) f has a downward crossing before L = limit exactly when f(L) < 0, or
/// when f is convex (qa > 0) with its vertex -qb/qa inside (0, L) and a non-negative discriminant
/// (both roots before L). Candidates passing that test, and touching pairs (qc <= 0), get the
/// exact root of first_downward_root().
/// @param limit the best event time so far (>= 0, may be +infinity)
inline double pair_contact_time_before(const Vec3& d, const Vec3& v, double sum_radii, double sum_rates,
                                       double limit) {
  constexpr double never = std::numeric_limits<double>::infinity();
  const double qb = dot(d, v) - sum_radii * sum_rates;
  const double qa = norm2(v) - sum_rates * sum_rates;
  const double qc = norm2(d) - sum_radii * sum_radii;
  if (limit < never) {
    const double f_limit = (qa * limit + 2 * qb) * limit + qc;
    // Bitwise & and |: one branch on the combined outcome instead of one per condition.
    const bool vertex_inside = (qa > 0) & (qb < 0) & (qb + qa * limit > 0) & (qb * qb >= qa * qc);
    if (!((f_limit < 0) | vertex_inside | (qc <= 0))) return never;
  }
  const double t = first_downward_root(qa, qb, qc);
  return t < limit ? t : never;
}

/// Time until a growing sphere reaches a rigid plane.
/// @param gap distance from the sphere's surface to the plane now (negative if past it), world units
/// @param closing_speed rate at which the gap shrinks: growth rate plus the velocity component
///   towards the plane, world units per unit time
/// @return tau >= 0, or +infinity
inline double plane_contact_time(double gap, double closing_speed) {
  if (closing_speed <= 0) return std::numeric_limits<double>::infinity();
  return gap > 0 ? gap / closing_speed : 0.0;
}

/// Time until a growing sphere reaches the wall of a cylinder along z, by projecting its motion
/// onto the plane normal to the axis: contact when |p + w tau| = R - r - a tau.
/// @param p centre's (x, y) offset from the axis (z ignored), world units
/// @param w velocity's (x, y) components (z ignored), world units per unit time
/// @param room R - r, the cylinder radius less the sphere's radius, world units (> 0)
/// @param rate the sphere's growth rate a, world units per unit time (> 0)
/// @return tau >= 0, or +infinity
inline double cylinder_contact_time(const Vec3& p, const Vec3& w, double room, double rate) {
  const double pw = p.x * w.x + p.y * w.y;
  const double pp = p.x * p.x + p.y * p.y;
  const double ww = w.x * w.x + w.y * w.y;
  // The gap (R - r - a tau)^2 - |p + w tau|^2 falls through zero at contact.
  const double qa = rate * rate - ww;
  const double qb = -pw - room * rate;
  const double qc = room * room - pp;
  const double tau = first_downward_root(qa, qb, qc);
  // A sphere that grows faster than it moves across the axis must reach the wall
  // (at the latest when it fills the cylinder); rounding near contact must not hide that.
  if (tau == std::numeric_limits<double>::infinity() && qa >= 0) {
    return qc > 0 && qa > 0 ? std::max(-qb / qa, 0.0) : 0.0;
  }
  return tau;
}

/// Time until a growing sphere that moves inside a fixed sphere (its bounding sphere, of the
/// neighbour lists: Donev, Torquato and Stillinger, J. Comput. Phys. 202 (2005) 737, section 3)
/// first reaches that sphere's surface from inside: the first tau with
/// |p + w tau| + r + a tau = R, the first downward zero crossing of
/// g(tau) = (R - r - a tau)^2 - |p + w tau|^2 = qa tau^2 + 2 qb tau + qc, which stays positive
/// while the particle is inside (R - r - a tau > 0 there, so the squared equation has no earlier
/// crossing).
///
/// Without cancellation: qc = (room - |p|)(room + |p|), and the discriminant qb^2 - qa qc as it
/// stands for a particle faster than it grows (qa <= 0: both terms >= 0), and as
/// |a p + room w|^2 - |p x w|^2 for a slower one (the terms a^2 room^2 cancel exactly on paper,
/// and in floating point they would leave nothing of a slow particle's |w|^2 room^2). The roots
/// are then taken as in first_downward_root().
/// @param p the particle's centre minus the bounding sphere's centre, world units
/// @param w the particle's velocity, world units per unit time
/// @param room R - r, the bounding radius less the particle's radius now, world units
/// @param rate the particle's growth rate a, world units per unit time (> 0)
/// @return tau >= 0, never later than room / rate (when the particle alone fills the sphere),
///   and 0 when the particle is not inside (room <= 0, or |p| >= room by rounding)
inline double sphere_escape_time(const Vec3& p, const Vec3& w, double room, double rate) {
  const double distance = norm(p);
  if (room <= distance) return 0.0;
  const double fill = room / rate;  // growth alone fills the sphere then
  const double qa = rate * rate - norm2(w);
  const double qb = -dot(p, w) - room * rate;
  const double qc = (room - distance) * (room + distance);
  double disc;
  if (qa <= 0) {
    // Faster than it grows: qb^2 - qa qc is a sum of terms >= 0 (-qa = |w|^2 - a^2, qc >= 0),
    // so nothing cancels. (The form below does here: for a particle at the surface moving along
    // it both of its terms are ~|w|^2 room^2 and differ by |w|^2 qc, below their rounding at
    // |w| > 1e5 a.) qa itself is rounded to ~1 ulp of |w|^2, as (|w| - a)(|w| + a) would be,
    // without a square root on the prediction's path.
    disc = qb * qb - qa * qc;
  } else {
    const Vec3 spread = p * rate + w * room;
    const Vec3 turn{p.y * w.z - p.z * w.y, p.z * w.x - p.x * w.z, p.x * w.y - p.y * w.x};  // p x w
    disc = norm2(spread) - norm2(turn);
  }
  // Only by rounding, at the surface: escape now (an early escape only renews the list; a late
  // one would let the particle leave its sphere).
  if (disc < 0) return 0.0;
  double tau = fill;
  if (qb < 0) {
    tau = qc / (std::sqrt(disc) - qb);
  } else if (qa < 0) {
    tau = (qb + std::sqrt(disc)) / (-qa);
  }
  return std::min(tau, fill);
}

}  // namespace packforge
