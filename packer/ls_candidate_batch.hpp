// SPDX-License-Identifier: MIT
/// @file The batched candidate test of the packer's collision search: the contact times of a
/// particle with a handful of candidates at once, four to a SIMD register where the CPU has AVX2.
///
/// A prediction tests ~20-40 candidates of which one at most wins. Tested one at a time, each
/// test is a chain of dependent operations ended by a data-dependent branch; collected into a
/// batch, four tests share each instruction and the branchy part shrinks to one comparison per
/// candidate with the best time so far. The batch computes the exact root of every candidate
/// (no early rejection against the best time), with the operations of pair_contact_time() in the
/// same order and without fused multiply-adds, so the vector and the scalar kernel give the same
/// bits, and a search gives the same events on every x86-64 CPU.
#pragma once

#include <cstdint>

#include "packer/vec3.hpp"

namespace packforge {

/// The lazy state of one particle, in one cache line: position x at its own time t, velocity v,
/// growth rate a (the search reads all four of every candidate; the vector kernel loads the
/// two halves (x, t) and (v, a) as one register each).
struct alignas(64) LsBody {
  Vec3 x;    ///< centre at time t, world units (unwrapped between resynchronisations)
  double t;  ///< the particle's own time, relative to the last resynchronisation
  Vec3 v;    ///< velocity, world units per unit time
  double a;  ///< growth rate a_i, world units per unit time
};

/// The particle whose next collision is sought, at the instant of the search.
struct PairQuery {
  Vec3 centre;      ///< its centre now, world units
  Vec3 velocity;    ///< world units per unit time
  double rate = 0;  ///< its growth rate a_i, world units per unit time
  double scale = 0; ///< the growth scale s now (radius a s), packer time units
  double now = 0;   ///< the clock, relative to the last resynchronisation
};

/// Up to @c capacity candidates, each a particle id and the periodic image shift to add to its
/// position, in the order the search met them.
struct CandidateBatch {
  static constexpr int capacity = 32;
  static constexpr int lanes = 4;  ///< the vector kernel reads ids and shifts in groups of this many
  std::uint32_t id[capacity + lanes - 1];
  alignas(32) double shift_x[capacity + lanes - 1];
  alignas(32) double shift_y[capacity + lanes - 1];
  alignas(32) double shift_z[capacity + lanes - 1];
  int count = 0;
};

/// Writes to @p times[k] the time until the query particle and candidate k of @p batch touch
/// (relative to now, +infinity if never), for k < batch.count, exactly as pair_contact_time()
/// computes it from d = x_k + v_k (now - t_k) + shift_k - centre and v = v_k - velocity.
/// The batch's entries from count up to the next multiple of CandidateBatch::lanes are
/// overwritten (with @p pad_id, a valid index into @p bodies, and zero shifts); @p times must hold
/// that many entries.
/// @param bodies the particle states, indexed by id
void contact_times(const LsBody* bodies, std::uint32_t pad_id, CandidateBatch& batch, const PairQuery& query,
                   double* times);

/// Which kernel contact_times() runs on this CPU: "avx2" or "scalar" (for benchmarks and
/// reports; both give the same results).
const char* contact_kernel();
/// Makes contact_times() use the scalar kernel (@p scalar true) or the fastest this CPU has
/// (false): for tests that compare the kernels.
void force_scalar_contact_kernel(bool scalar);


}  // namespace packforge
