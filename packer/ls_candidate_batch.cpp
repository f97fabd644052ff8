// SPDX-License-Identifier: MIT
/// @file The scalar and the AVX2 kernel of the batched candidate test, and the choice between them.
///
/// The vector kernels compute every step of pair_contact_time() and first_downward_root() on all
/// lanes, both branches of each condition, and select the result by masks. They use only plain
/// IEEE operations in the scalar code's order: the file is compiled with -ffp-contract=off
/// (packer/CMakeLists.txt), so that no multiply and add fuse into an FMA (which rounds once
/// instead of twice), and each lane's result is the scalar kernel's to the bit.
#include "packer/ls_candidate_batch.hpp"

#include <limits>

#include "packer/ls_collision_time.hpp"

#if defined(__x86_64__) && defined(__GNUC__)
#include <immintrin.h>
#define PACKFORGE_HAVE_VECTOR_KERNELS 1
#endif

namespace packforge {
namespace {

constexpr double kNever = std::numeric_limits<double>::infinity();
// The order of a lane that holds no entry yet: after every entry (its time is +infinity).
constexpr double kLaneOrderNone = 1e9;

/// Puts (@p time, @p order) into @p two if it is among the two earliest by (time, order).
void keep_earliest(EarliestTwo& two, double time, int order) {
  auto before = [](double ta, int oa, double tb, int ob) { return ta < tb || (ta == tb && oa < ob); };
  if (before(time, order, two.time[0], two.order[0])) {
    two.time[1] = two.time[0];
    two.order[1] = two.order[0];
    two.time[0] = time;
    two.order[0] = order;
  } else if (before(time, order, two.time[1], two.order[1])) {
    two.time[1] = time;
    two.order[1] = order;
  }
}

void pad(std::uint32_t pad_id, CandidateBatch& b) {
  for (int k = b.count; k % CandidateBatch::lanes != 0; ++k) {
    b.id[k] = pad_id;
    b.shift_x[k] = b.shift_y[k] = b.shift_z[k] = 0;
  }
}

void contact_times_scalar(const LsBody* bodies, const CandidateBatch& b, const PairQuery& q, double* times) {
  for (int k = 0; k < b.count; ++k) {
    const LsBody& c = bodies[b.id[k]];
    const Vec3 d = c.x + c.v * (q.now - c.t) + Vec3{b.shift_x[k], b.shift_y[k], b.shift_z[k]} - q.centre;
    const Vec3 v = c.v - q.velocity;
    const double rates = q.rate + c.a;
    times[k] = pair_contact_time(d, v, rates * q.scale, rates);
  }
}

#ifdef PACKFORGE_HAVE_VECTOR_KERNELS
// The broadcast query of the vector kernels.
struct QueryAvx2 {
  __m256d now, cx, cy, cz, wx, wy, wz, rate, scale, zero, sign, never;
};

[[gnu::target("avx2")]] QueryAvx2 broadcast(const PairQuery& q) {
  return {_mm256_set1_pd(q.now),        _mm256_set1_pd(q.centre.x),   _mm256_set1_pd(q.centre.y),
          _mm256_set1_pd(q.centre.z),   _mm256_set1_pd(q.velocity.x), _mm256_set1_pd(q.velocity.y),
          _mm256_set1_pd(q.velocity.z), _mm256_set1_pd(q.rate),       _mm256_set1_pd(q.scale),
          _mm256_setzero_pd(),          _mm256_set1_pd(-0.0),         _mm256_set1_pd(kNever)};
}

// The contact times of batch entries k .. k + 3: their two half-lines (x, y, z, t) and
// (vx, vy, vz, a) are transposed into one register per component.
[[gnu::target("avx2"), gnu::always_inline]] inline __m256d contact_times4(const LsBody* bodies, const CandidateBatch& b,
                                                                        int k, const QueryAvx2& q) {
  const double* p0 = &bodies[b.id[k]].x.x;
  const double* p1 = &bodies[b.id[k + 1]].x.x;
  const double* p2 = &bodies[b.id[k + 2]].x.x;
  const double* p3 = &bodies[b.id[k + 3]].x.x;
  __m256d r0 = _mm256_load_pd(p0), r1 = _mm256_load_pd(p1), r2 = _mm256_load_pd(p2), r3 = _mm256_load_pd(p3);
  __m256d lo01 = _mm256_unpacklo_pd(r0, r1), hi01 = _mm256_unpackhi_pd(r0, r1);  // x0 x1 z0 z1 | y0 y1 t0 t1
  __m256d lo23 = _mm256_unpacklo_pd(r2, r3), hi23 = _mm256_unpackhi_pd(r2, r3);
  const __m256d x = _mm256_permute2f128_pd(lo01, lo23, 0x20), z = _mm256_permute2f128_pd(lo01, lo23, 0x31);
  const __m256d y = _mm256_permute2f128_pd(hi01, hi23, 0x20), t = _mm256_permute2f128_pd(hi01, hi23, 0x31);
  r0 = _mm256_load_pd(p0 + 4), r1 = _mm256_load_pd(p1 + 4), r2 = _mm256_load_pd(p2 + 4), r3 = _mm256_load_pd(p3 + 4);
  lo01 = _mm256_unpacklo_pd(r0, r1), hi01 = _mm256_unpackhi_pd(r0, r1);
  lo23 = _mm256_unpacklo_pd(r2, r3), hi23 = _mm256_unpackhi_pd(r2, r3);
  const __m256d vx = _mm256_permute2f128_pd(lo01, lo23, 0x20), vz = _mm256_permute2f128_pd(lo01, lo23, 0x31);
  const __m256d vy = _mm256_permute2f128_pd(hi01, hi23, 0x20), a = _mm256_permute2f128_pd(hi01, hi23, 0x31);
  // d = x + v (now - t) + shift - centre; u = v - velocity.
  const __m256d dt = _mm256_sub_pd(q.now, t);
  const __m256d dx = _mm256_sub_pd(_mm256_add_pd(_mm256_add_pd(x, _mm256_mul_pd(vx, dt)), _mm256_load_pd(b.shift_x + k)), q.cx);
  const __m256d dy = _mm256_sub_pd(_mm256_add_pd(_mm256_add_pd(y, _mm256_mul_pd(vy, dt)), _mm256_load_pd(b.shift_y + k)), q.cy);
  const __m256d dz = _mm256_sub_pd(_mm256_add_pd(_mm256_add_pd(z, _mm256_mul_pd(vz, dt)), _mm256_load_pd(b.shift_z + k)), q.cz);
  const __m256d ux = _mm256_sub_pd(vx, q.wx), uy = _mm256_sub_pd(vy, q.wy), uz = _mm256_sub_pd(vz, q.wz);
  const __m256d rates = _mm256_add_pd(q.rate, a);
  const __m256d sum_radii = _mm256_mul_pd(rates, q.scale);
  // pair_contact_time: qb = d.u - R A, qa = |u|^2 - A^2, qc = |d|^2 - R^2.
  const __m256d du = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, ux), _mm256_mul_pd(dy, uy)), _mm256_mul_pd(dz, uz));
  const __m256d uu = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(ux, ux), _mm256_mul_pd(uy, uy)), _mm256_mul_pd(uz, uz));
  const __m256d dd = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
  const __m256d qb = _mm256_sub_pd(du, _mm256_mul_pd(sum_radii, rates));
  const __m256d qa = _mm256_sub_pd(uu, _mm256_mul_pd(rates, rates));
  const __m256d qc = _mm256_sub_pd(dd, _mm256_mul_pd(sum_radii, sum_radii));
  // first_downward_root, both cases at once.
  const __m256d disc = _mm256_sub_pd(_mm256_mul_pd(qb, qb), _mm256_mul_pd(qa, qc));
  const __m256d root = _mm256_sqrt_pd(_mm256_max_pd(disc, q.zero));
  const __m256d apart = _mm256_cmp_pd(qc, q.zero, _CMP_GT_OQ);
  const __m256d closing = _mm256_cmp_pd(qb, q.zero, _CMP_LT_OQ);
  const __m256d receding = _mm256_and_pd(_mm256_cmp_pd(qb, q.zero, _CMP_GE_OQ), _mm256_cmp_pd(qa, q.zero, _CMP_GE_OQ));
  // Apart and closing: qc / (sqrt D - qb); otherwise the larger root (qb + sqrt D) / (-qa).
  const __m256d near_root = _mm256_and_pd(apart, closing);
  const __m256d numerator = _mm256_blendv_pd(_mm256_add_pd(qb, root), qc, near_root);
  const __m256d denominator = _mm256_blendv_pd(_mm256_xor_pd(qa, q.sign), _mm256_sub_pd(root, qb), near_root);
  __m256d tau = _mm256_div_pd(numerator, denominator);
  // Never: receding (either case), or apart with a negative discriminant.
  const __m256d none = _mm256_or_pd(receding, _mm256_and_pd(apart, _mm256_cmp_pd(disc, q.zero, _CMP_LT_OQ)));
  // Touching and closing: now.
  tau = _mm256_blendv_pd(tau, q.zero, _mm256_andnot_pd(apart, closing));
  return _mm256_blendv_pd(tau, q.never, none);
}

[[gnu::target("avx2")]] void contact_times_avx2(const LsBody* bodies, const CandidateBatch& b, const PairQuery& query,
                                                double* times) {
  const QueryAvx2 q = broadcast(query);
  for (int k = 0; k < b.count; k += 4) _mm256_storeu_pd(times + k, contact_times4(bodies, b, k, q));
}

// Each lane keeps the two earliest of its entries (k = lane mod 4) by (time, order): entries
// come in order and only a strictly earlier time displaces, so the lanes' pairs hold the two
// earliest overall, which the merge picks. No branch: which candidate wins is a coin toss.
[[gnu::target("avx2")]] void earliest_lanes_avx2(const LsBody* bodies, std::uint32_t self, const CandidateBatch& b,
                                                 const PairQuery& query, double (&time)[2][4], double (&order)[2][4]) {
  const QueryAvx2 q = broadcast(query);
  const __m128i selves = _mm_set1_epi32(static_cast<int>(self));
  const __m256d four = _mm256_set1_pd(4);
  __m256d k_order = _mm256_setr_pd(0, 1, 2, 3);
  __m256d first = q.never, second = q.never;
  __m256d first_order = _mm256_set1_pd(kLaneOrderNone), second_order = first_order;
  for (int k = 0; k < b.count; k += 4) {
    const __m256d tau = contact_times4(bodies, b, k, q);
    const __m128i ids = _mm_loadu_si128(reinterpret_cast<const __m128i*>(b.id + k));
    const __m256d is_self = _mm256_castsi256_pd(_mm256_cvtepi32_epi64(_mm_cmpeq_epi32(ids, selves)));
    const __m256d t = _mm256_blendv_pd(tau, q.never, is_self);
    const __m256d earlier = _mm256_cmp_pd(t, first, _CMP_LT_OQ);
    const __m256d loser = _mm256_blendv_pd(t, first, earlier);
    const __m256d loser_order = _mm256_blendv_pd(k_order, first_order, earlier);
    first = _mm256_blendv_pd(first, t, earlier);
    first_order = _mm256_blendv_pd(first_order, k_order, earlier);
    // A displaced first comes before the second (also on equal times); a candidate only if earlier.
    const __m256d second_place = _mm256_or_pd(earlier, _mm256_cmp_pd(t, second, _CMP_LT_OQ));
    second = _mm256_blendv_pd(second, loser, second_place);
    second_order = _mm256_blendv_pd(second_order, loser_order, second_place);
    k_order = _mm256_add_pd(k_order, four);
  }
  _mm256_storeu_pd(time[0], first);
  _mm256_storeu_pd(time[1], second);
  _mm256_storeu_pd(order[0], first_order);
  _mm256_storeu_pd(order[1], second_order);
}

enum class Kernel { scalar, avx2 };

Kernel best_kernel() {
  __builtin_cpu_init();
  if (__builtin_cpu_supports("avx2")) return Kernel::avx2;
  return Kernel::scalar;
}
#else
enum class Kernel { scalar };
Kernel best_kernel() { return Kernel::scalar; }
#endif

bool g_force_scalar = false;

Kernel kernel() {
  static const Kernel fastest = best_kernel();
  return g_force_scalar ? Kernel::scalar : fastest;
}

}  // namespace

const char* contact_kernel() {
  return kernel() == Kernel::scalar ? "scalar" : "avx2";
}

void force_scalar_contact_kernel(bool scalar) { g_force_scalar = scalar; }

void earliest_contacts(const LsBody* bodies, std::uint32_t self, CandidateBatch& batch, const PairQuery& query,
                       EarliestTwo& two) {
  pad(self, batch);
#ifdef PACKFORGE_HAVE_VECTOR_KERNELS
  if (kernel() == Kernel::avx2) {
    double time[2][4], order[2][4];
    earliest_lanes_avx2(bodies, self, batch, query, time, order);
    for (int place = 0; place < 2; ++place) {
      for (int lane = 0; lane < 4; ++lane) {
        if (order[place][lane] < kLaneOrderNone) keep_earliest(two, time[place][lane], static_cast<int>(order[place][lane]));
      }
    }
    return;
  }
#endif
  double times[CandidateBatch::capacity + CandidateBatch::lanes - 1];
  contact_times_scalar(bodies, batch, query, times);
  for (int k = 0; k < batch.count; ++k) {
    if (batch.id[k] != self) keep_earliest(two, times[k], k);
  }
}

void contact_times(const LsBody* bodies, std::uint32_t pad_id, CandidateBatch& batch, const PairQuery& query,
                   double* times) {
  pad(pad_id, batch);
#ifdef PACKFORGE_HAVE_VECTOR_KERNELS
  if (kernel() == Kernel::avx2) {
    contact_times_avx2(bodies, batch, query, times);
    return;
  }
#endif
  contact_times_scalar(bodies, batch, query, times);
}

}  // namespace packforge
