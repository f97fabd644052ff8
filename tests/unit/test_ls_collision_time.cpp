// SPDX-License-Identifier: MIT
/// @file The cancellation-free contact times of growing spheres agree with brute-force bisection
/// on random and adversarial cases: grazing, touching to 1e-12, size ratio 1000, large times,
/// the cylinder wall, and the escape of a growing sphere from its bounding sphere.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "packer/ls_collision_rule.hpp"
#include "packer/ls_collision_time.hpp"
#include "packer/random.hpp"

namespace packforge {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();

/// First zero of a convex gap function g on [0, infinity), by ternary search for its minimum and
/// bisection below it; +infinity when g stays positive. Convexity holds for both gaps used here:
/// a norm of an affine function minus an affine function.
template <class Gap>
double bisection_root(Gap gap, double horizon) {
  if (gap(0.0) <= 0) return 0;
  double lo = 0, hi = horizon;
  for (int k = 0; k < 400; ++k) {
    const double m1 = lo + (hi - lo) / 3, m2 = hi - (hi - lo) / 3;
    if (gap(m1) < gap(m2)) {
      hi = m2;
    } else {
      lo = m1;
    }
  }
  const double minimum_at = 0.5 * (lo + hi);
  if (gap(minimum_at) > 0) return kNever;
  lo = 0;
  hi = minimum_at;
  for (int k = 0; k < 400 && hi - lo > 0; ++k) {
    const double mid = 0.5 * (lo + hi);
    if (mid == lo || mid == hi) break;
    (gap(mid) > 0 ? lo : hi) = mid;
  }
  return hi;
}

struct PairCase {
  Vec3 d, v;
  double radii, rates;
};

double pair_gap(const PairCase& c, double t) { return norm(c.d + c.v * t) - (c.radii + c.rates * t); }

/// The predicted time is a contact (gap ~ 0 relative to the sizes involved) and none comes first.
void expect_agrees(const PairCase& c) {
  const double predicted = pair_contact_time(c.d, c.v, c.radii, c.rates);
  const double scale = norm(c.d) + c.radii;
  const double horizon = 1e3 * (scale + 1) / std::max(c.rates, 1e-300);
  const double reference = bisection_root([&](double t) { return pair_gap(c, t); }, horizon);
  if (reference == kNever) {
    // Bisection may miss a contact that only grazes to a few ulps; then the prediction must be a
    // near-contact too.
    if (predicted != kNever) {
      EXPECT_LE(pair_gap(c, predicted), 1e-9 * (scale + c.rates * predicted));
    }
    return;
  }
  ASSERT_NE(predicted, kNever) << "missed contact at " << reference;
  const double size = scale + (norm(c.v) + c.rates) * reference;
  EXPECT_LE(std::abs(pair_gap(c, predicted)), 1e-9 * size) << predicted << " vs " << reference;
  // Not later than the first contact, and not much earlier.
  EXPECT_LE(predicted, reference * (1 + 1e-9) + 1e-12 * size / (norm(c.v) + c.rates));
  EXPECT_GE(predicted, reference * (1 - 1e-6) - 1e-9 * size / (norm(c.v) + c.rates));
}

Vec3 random_unit(Random& random) {
  for (;;) {
    const Vec3 p{random.uniform(-1, 1), random.uniform(-1, 1), random.uniform(-1, 1)};
    if (norm2(p) > 1e-4 && norm2(p) <= 1) return p * (1 / norm(p));
  }
}

TEST(LsCollisionTime, RandomPairsMatchBisection) {
  Random random(11);
  for (int k = 0; k < 3000; ++k) {
    PairCase c;
    c.radii = random.uniform(0.01, 2);
    c.d = random_unit(random) * (c.radii * (1 + random.uniform(1e-6, 5)));
    c.v = random_unit(random) * random.uniform(0, 10);
    c.rates = random.uniform(1e-3, 3);
    expect_agrees(c);
  }
}

TEST(LsCollisionTime, GrazingPairsMatchBisection) {
  Random random(12);
  for (int k = 0; k < 2000; ++k) {
    PairCase c;
    c.radii = 1;
    const double offset = 1 + std::pow(10.0, random.uniform(-9, -1));
    c.d = {10, c.radii * offset, 0};  // passes just outside contact if it did not grow
    c.v = {-random.uniform(0.1, 10), 0, 0};
    c.rates = std::pow(10.0, random.uniform(-12, -3));
    expect_agrees(c);
  }
}

TEST(LsCollisionTime, TouchingToOneInATrillion) {
  Random random(13);
  for (int k = 0; k < 2000; ++k) {
    PairCase c;
    c.radii = random.uniform(0.5, 2);
    c.d = random_unit(random) * (c.radii * (1 + 1e-12 * random.uniform(0.5, 2)));
    c.v = random_unit(random) * random.uniform(0, 2);
    c.rates = random.uniform(0.1, 2);
    expect_agrees(c);
  }
}

TEST(LsCollisionTime, SizeRatioThousandAndLargeTimes) {
  Random random(14);
  for (int k = 0; k < 2000; ++k) {
    PairCase c;
    // r_i = 1000 r_j, and a_i = 1000 a_j as the growth rates of the packer are.
    const double small = random.uniform(0.001, 0.01);
    c.radii = 1001 * small;
    c.rates = 1001e-3 * random.uniform(0.5, 1);
    c.d = random_unit(random) * (c.radii + random.uniform(1e-9, 1e3));
    c.v = random_unit(random) * random.uniform(0, 1e-2);
    expect_agrees(c);
    // Large times: slow relative motion far apart.
    PairCase far;
    far.radii = 1;
    far.d = random_unit(random) * random.uniform(1e5, 1e7);
    far.v = random_unit(random) * 1e-3;
    far.rates = 1e-2;
    expect_agrees(far);
  }
}

TEST(LsCollisionTime, SeparatingTouchingPairNeverCollidesAgain) {
  // After the collision rule the surfaces separate; the prediction from the same instant must not
  // return 0 (which would loop) even with the overlap rounding leaves.
  Random random(15);
  for (int k = 0; k < 2000; ++k) {
    const double ri = random.uniform(0.1, 1), rj = random.uniform(0.1, 1);
    const double ai = ri, aj = rj;  // rates proportional to radii
    const Vec3 n = random_unit(random);
    Vec3 vi = random_unit(random) * random.uniform(0, 3), vj = random_unit(random) * random.uniform(0, 3);
    if (dot(vj - vi, n) > 0) std::swap(vi, vj);
    collide_pair(n, ai, aj, vi, vj);
    const Vec3 d = n * ((ri + rj) * (1 - 1e-15));
    EXPECT_GT(pair_contact_time(d, vj - vi, ri + rj, ai + aj), 0.0);
  }
}

TEST(LsCollisionTime, EarlyRejectionAgreesWithTheFullRoot) {
  Random random(17);
  for (int k = 0; k < 20000; ++k) {
    const double radii = random.uniform(0.01, 2);
    const Vec3 d = random_unit(random) * (radii * (1 + random.uniform(-1e-12, 3)));
    const Vec3 v = random_unit(random) * random.uniform(0, 10);
    const double rates = random.uniform(1e-3, 3);
    const double full = pair_contact_time(d, v, radii, rates);
    const double limit = k % 7 == 0 ? kNever : random.uniform(0, 2);
    const double early = pair_contact_time_before(d, v, radii, rates, limit);
    if (full < limit) {
      EXPECT_EQ(early, full);
    } else {
      EXPECT_EQ(early, kNever) << full << " " << limit;
    }
  }
}

TEST(LsCollisionTime, PlaneContact) {
  EXPECT_DOUBLE_EQ(plane_contact_time(1.0, 2.0), 0.5);
  EXPECT_EQ(plane_contact_time(1.0, -1.0), kNever);
  EXPECT_EQ(plane_contact_time(-1e-17, 1.0), 0.0);
}

TEST(LsCollisionTime, CylinderWallMatchesBisection) {
  Random random(16);
  for (int k = 0; k < 3000; ++k) {
    const double radius = 5;
    const double r = random.uniform(0.01, 1);
    const double rho = random.uniform(0, radius - r) * (k % 10 == 0 ? 1 - 1e-12 : random.uniform(0, 1));
    const double angle = random.uniform(0, 6.283185307179586);
    const Vec3 p{rho * std::cos(angle), rho * std::sin(angle), 0};
    const Vec3 w = Vec3{random.uniform(-1, 1), random.uniform(-1, 1), 0} * std::pow(10.0, random.uniform(-3, 2));
    const double rate = std::pow(10.0, random.uniform(-3, 1));
    const double room = radius - r;
    const auto gap = [&](double t) {
      return (room - rate * t) - std::hypot(p.x + w.x * t, p.y + w.y * t);
    };
    // The gap is concave here (affine minus a norm): its first zero is bracketed by [0, room/rate].
    const double predicted = cylinder_contact_time(p, w, room, rate);
    ASSERT_NE(predicted, kNever);
    double lo = 0, hi = room / rate;
    for (int it = 0; it < 300; ++it) {
      const double mid = 0.5 * (lo + hi);
      (gap(mid) > 0 ? lo : hi) = mid;
    }
    EXPECT_NEAR(predicted, hi, 1e-9 * (hi + room / (rate + norm(w))));
  }
}

/// First t in [0, room/rate] with |p + w t| + a t = room, by bisection: the gap
/// room - a t - |p + w t| is concave (affine minus a norm), positive at 0 and <= 0 at room/rate,
/// so its zero there is unique.
double escape_by_bisection(const Vec3& p, const Vec3& w, double room, double rate) {
  const auto gap = [&](double t) { return (room - rate * t) - norm(p + w * t); };
  double lo = 0, hi = room / rate;
  for (int it = 0; it < 300; ++it) {
    const double mid = 0.5 * (lo + hi);
    (gap(mid) > 0 ? lo : hi) = mid;
  }
  return hi;
}

TEST(LsCollisionTime, SphereEscapeMatchesBisection) {
  Random random(23);
  for (int k = 0; k < 20000; ++k) {
    const double room = std::pow(10.0, random.uniform(-6, 0));
    // Adversarial starts among the random ones: at the centre, on the surface to 1e-12, and
    // speeds from 1e-9 to 1e4 times the growth rate (rattling, free flight, growth alone).
    double offset = random.uniform(0, 1);
    if (k % 10 == 0) offset = 1 - 1e-12;
    if (k % 10 == 1) offset = 0;
    const Vec3 p = random_unit(random) * (room * offset);
    const double rate = std::pow(10.0, random.uniform(-4, 1));
    Vec3 w = random_unit(random) * (rate * std::pow(10.0, random.uniform(-9, 4)));
    if (k % 10 == 2) w = p * (-random.uniform(0.1, 100) * rate / std::max(norm(p), 1e-300));  // towards the centre
    const double predicted = sphere_escape_time(p, w, room, rate);
    const double truth = escape_by_bisection(p, w, room, rate);
    ASSERT_NEAR(predicted, truth, 1e-9 * (truth + room / (rate + norm(w)))) << "case " << k;
    ASSERT_LE(predicted, room / rate);
  }
  // At rest the sphere escapes when its growth alone fills the room.
  EXPECT_DOUBLE_EQ(sphere_escape_time({0, 0, 0}, {0, 0, 0}, 0.3, 0.1), 3.0);
  EXPECT_NEAR(sphere_escape_time({0.1, 0, 0}, {1, 0, 0}, 0.5, 1.0), 0.2, 1e-15);
  // Not inside (already at or past the surface): escape now.
  EXPECT_EQ(sphere_escape_time({0.5, 0, 0}, {1, 0, 0}, 0.5, 1.0), 0.0);
  EXPECT_EQ(sphere_escape_time({0, 0, 0}, {1, 0, 0}, -1e-17, 1.0), 0.0);
}

// A particle within an ulp or two of its bounding sphere's surface and moving along it, 1e5 to 1e9
// times as fast as it grows (T0 >= 1e9 in Eq. (5)): it leaves the sphere almost at once. In the
// discriminant |a p + room w|^2 - |p x w|^2 the two terms are then both ~|w|^2 room^2 and differ
// by |w|^2 qc + a^2 |p|^2, far below their rounding; a negative or too small result made the
// escape late (at room / rate, the growth alone filling the sphere), and the particle flew out
// of its sphere unseen by the lists. An escape may be early (it only renews the list), never late:
// at the predicted time the particle is still inside to rounding.
TEST(LsCollisionTime, SphereEscapeOfAFastParticleGrazingTheSurfaceIsNotLate) {
  Random random(31);
  for (int k = 0; k < 20000; ++k) {
    const double room = std::pow(10.0, random.uniform(-3, 0));
    const Vec3 dir = random_unit(random);
    double distance = std::nextafter(room, 0.0);
    for (int ulp = 0; ulp < k % 4; ++ulp) distance = std::nextafter(distance, 0.0);
    const Vec3 p = dir * distance;
    Vec3 t = random_unit(random);
    t = t - dir * dot(t, dir);
    t = t * (1 / norm(t));
    const double rate = std::pow(10.0, random.uniform(-4, 0));
    const double speed = rate * std::pow(10.0, random.uniform(5, 9));
    const Vec3 w = t * speed + dir * (speed * 1e-9 * random.uniform(-1, 1));
    const double tau = sphere_escape_time(p, w, room, rate);
    const double outside = norm(p + w * tau) + rate * tau - room;
    ASSERT_LE(outside, 1e-12 * room) << "case " << k << ": escape at " << tau << " is late";
  }
}

}  // namespace
}  // namespace packforge
