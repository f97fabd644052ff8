// SPDX-License-Identifier: MIT
/// @file The indexed heap of the packer keeps the smallest (time, id) on top through random
/// update-key sequences, checked against a linear scan and, for event-like sequences (the top
/// given a later key, sometimes +infinity, and a partner a new one), against an ordered set.
#include <gtest/gtest.h>

#include <limits>
#include <set>
#include <utility>
#include <vector>

#include "packer/event_queue.hpp"
#include "packer/random.hpp"

namespace packforge {
namespace {

std::uint32_t smallest(const std::vector<double>& keys) {
  std::uint32_t best = 0;
  for (std::uint32_t i = 1; i < keys.size(); ++i) {
    if (keys[i] < keys[best]) best = i;
  }
  return best;
}

TEST(LsEventQueue, RandomUpdatesMatchLinearScan) {
  Random random(3);
  const std::uint32_t n = 257;
  EventQueue queue(n);
  std::vector<double> keys(n, std::numeric_limits<double>::infinity());
  for (int step = 0; step < 20000; ++step) {
    const auto id = static_cast<std::uint32_t>(random.next() % n);
    // Few distinct values so that ties (broken by id) are common.
    const double t = static_cast<double>(random.next() % 50);
    queue.update(id, t);
    keys[id] = t;
    ASSERT_EQ(queue.top(), smallest(keys));
    ASSERT_EQ(queue.top_time(), keys[smallest(keys)]);
  }
  EXPECT_TRUE(queue.is_heap());
}

TEST(LsEventQueue, AssignBuildsAHeap) {
  Random random(5);
  std::vector<double> keys(1000);
  for (double& k : keys) k = random.uniform();
  EventQueue queue;
  queue.assign(keys);
  EXPECT_TRUE(queue.is_heap());
  EXPECT_EQ(queue.top(), smallest(keys));
  for (std::uint32_t i = 0; i < keys.size(); ++i) EXPECT_EQ(queue.time(i), keys[i]);
}

/// The packer's pattern: reset, one key per id in id order, then the top is given a later key
/// (sometimes +infinity) and a second id a new one, as a pair collision does. Keys are rounded to
/// a coarse grid so that ties, broken by id, are common.
/// The reference is an ordered set of (time, id); every id stays in the queue.
void check_event_sequence(std::uint32_t n, int steps, std::uint64_t seed) {
  Random random(seed);
  EventQueue queue(n);
  std::set<std::pair<double, std::uint32_t>> order;
  std::vector<double> key(n);
  const auto grid = [](double t) { return static_cast<double>(static_cast<long long>(t * 64)) / 64; };
  for (std::uint32_t i = 0; i < n; ++i) {
    key[i] = grid(random.uniform(0, 10));
    queue.update(i, key[i]);
    order.emplace(key[i], i);
  }
  const auto set_key = [&](std::uint32_t id, double t) {
    order.erase({key[id], id});
    key[id] = t;
    order.emplace(t, id);
    queue.update(id, t);
  };
  for (int step = 0; step < steps; ++step) {
    ASSERT_EQ(queue.top(), order.begin()->second) << "step " << step;
    ASSERT_EQ(queue.top_time(), order.begin()->first) << "step " << step;
    const std::uint32_t i = queue.top();
    const double now = queue.top_time();
    if (now == std::numeric_limits<double>::infinity()) break;
    // Mostly a later key a typical event time ahead; 1 % never again; 5 % just after now.
    const std::uint64_t kind = random.next() % 100;
    const double later = kind < 1 ? std::numeric_limits<double>::infinity()
                         : kind < 6 ? now + grid(random.uniform(0, 0.05))
                                    : now + grid(random.uniform(0, 10));
    set_key(i, later);
    if (random.next() % 2 == 0) {
      const auto j = static_cast<std::uint32_t>(random.next() % n);
      if (key[j] != std::numeric_limits<double>::infinity()) set_key(j, now + grid(random.uniform(0, 10)));
    }
    if (step % 997 == 0) {
      ASSERT_TRUE(queue.is_heap()) << "step " << step;
    }
  }
  EXPECT_TRUE(queue.is_heap());
  for (std::uint32_t id = 0; id < n; ++id) ASSERT_EQ(queue.time(id), key[id]);
}

TEST(LsEventQueue, EventSequenceMatchesOrderedSet) { check_event_sequence(5000, 60000, 11); }

TEST(LsEventQueue, SmallQueueEventSequenceMatchesOrderedSet) { check_event_sequence(40, 20000, 13); }

TEST(LsEventQueue, DrainsToInfinityWithIdZeroOnTop) {
  // Every key set to +infinity one by one from the top: the queue ends as after reset().
  EventQueue queue(3000);
  Random random(17);
  for (std::uint32_t i = 0; i < 3000; ++i) queue.update(i, random.uniform());
  double last = 0;
  for (std::uint32_t k = 0; k < 3000; ++k) {
    ASSERT_GE(queue.top_time(), last);
    last = queue.top_time();
    queue.update(queue.top(), std::numeric_limits<double>::infinity());
  }
  EXPECT_EQ(queue.top_time(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(queue.top(), 0u);
  EXPECT_TRUE(queue.is_heap());
}

TEST(LsEventQueue, ResetMakesEveryKeyInfinite) {
  EventQueue queue(4);
  queue.update(2, 1.0);
  queue.reset(4);
  EXPECT_EQ(queue.top_time(), std::numeric_limits<double>::infinity());
  EXPECT_EQ(queue.top(), 0u);
}

}  // namespace
}  // namespace packforge
