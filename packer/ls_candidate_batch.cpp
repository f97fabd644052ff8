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
// Four candidates per iteration: their two half-lines (x, y, z, t) and (vx, vy, vz, a) are
// transposed into one register per component.
[[gnu::target("avx2")]] void contact_times_avx2(const LsBody* bodies, const CandidateBatch& b, const PairQuery& q,
                                                double* times) {
  const __m256d now = _mm256_set1_pd(q.now);
  const __m256d cx = _mm256_set1_pd(q.centre.x), cy = _mm256_set1_pd(q.centre.y), cz = _mm256_set1_pd(q.centre.z);
  const __m256d wx = _mm256_set1_pd(q.velocity.x), wy = _mm256_set1_pd(q.velocity.y),
                wz = _mm256_set1_pd(q.velocity.z);
  const __m256d rate = _mm256_set1_pd(q.rate), scale = _mm256_set1_pd(q.scale);
  const __m256d zero = _mm256_setzero_pd(), sign = _mm256_set1_pd(-0.0);
  const __m256d never = _mm256_set1_pd(kNever);
  for (int k = 0; k < b.count; k += 4) {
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
    const __m256d dt = _mm256_sub_pd(now, t);
    const __m256d dx = _mm256_sub_pd(_mm256_add_pd(_mm256_add_pd(x, _mm256_mul_pd(vx, dt)), _mm256_load_pd(b.shift_x + k)), cx);
    const __m256d dy = _mm256_sub_pd(_mm256_add_pd(_mm256_add_pd(y, _mm256_mul_pd(vy, dt)), _mm256_load_pd(b.shift_y + k)), cy);
    const __m256d dz = _mm256_sub_pd(_mm256_add_pd(_mm256_add_pd(z, _mm256_mul_pd(vz, dt)), _mm256_load_pd(b.shift_z + k)), cz);
    const __m256d ux = _mm256_sub_pd(vx, wx), uy = _mm256_sub_pd(vy, wy), uz = _mm256_sub_pd(vz, wz);
    const __m256d rates = _mm256_add_pd(rate, a);
    const __m256d sum_radii = _mm256_mul_pd(rates, scale);
    // pair_contact_time: qb = d.u - R A, qa = |u|^2 - A^2, qc = |d|^2 - R^2.
    const __m256d du = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, ux), _mm256_mul_pd(dy, uy)), _mm256_mul_pd(dz, uz));
    const __m256d uu = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(ux, ux), _mm256_mul_pd(uy, uy)), _mm256_mul_pd(uz, uz));
    const __m256d dd = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
    const __m256d qb = _mm256_sub_pd(du, _mm256_mul_pd(sum_radii, rates));
    const __m256d qa = _mm256_sub_pd(uu, _mm256_mul_pd(rates, rates));
    const __m256d qc = _mm256_sub_pd(dd, _mm256_mul_pd(sum_radii, sum_radii));
    // first_downward_root, both cases at once.
    const __m256d disc = _mm256_sub_pd(_mm256_mul_pd(qb, qb), _mm256_mul_pd(qa, qc));
    const __m256d root = _mm256_sqrt_pd(_mm256_max_pd(disc, zero));
    const __m256d apart = _mm256_cmp_pd(qc, zero, _CMP_GT_OQ);
    const __m256d closing = _mm256_cmp_pd(qb, zero, _CMP_LT_OQ);
    const __m256d receding = _mm256_and_pd(_mm256_cmp_pd(qb, zero, _CMP_GE_OQ), _mm256_cmp_pd(qa, zero, _CMP_GE_OQ));
    // Apart and closing: qc / (sqrt D - qb); otherwise the larger root (qb + sqrt D) / (-qa).
    const __m256d near_root = _mm256_and_pd(apart, closing);
    const __m256d numerator = _mm256_blendv_pd(_mm256_add_pd(qb, root), qc, near_root);
    const __m256d denominator = _mm256_blendv_pd(_mm256_xor_pd(qa, sign), _mm256_sub_pd(root, qb), near_root);
    __m256d tau = _mm256_div_pd(numerator, denominator);
    // Never: receding (either case), or apart with a negative discriminant.
    const __m256d none = _mm256_or_pd(receding, _mm256_and_pd(apart, _mm256_cmp_pd(disc, zero, _CMP_LT_OQ)));
    // Touching and closing: now.
    tau = _mm256_blendv_pd(tau, zero, _mm256_andnot_pd(apart, closing));
    tau = _mm256_blendv_pd(tau, never, none);
    _mm256_storeu_pd(times + k, tau);
  }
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
