// SPDX-License-Identifier: MIT
/// @file The indexed 4-ary min-heap of predicted events.
#include "packer/event_queue.hpp"

#include <algorithm>
#include <limits>

namespace packforge {

void EventQueue::reset(std::uint32_t size) {
  heap_.assign(kPad + size, Entry{std::numeric_limits<double>::infinity(), 0});
  slot_.resize(size);
  for (std::uint32_t i = 0; i < size; ++i) {
    node(i).id = i;
    slot_[i] = i;
  }
}

double EventQueue::top_time() const {
  return size() == 0 ? std::numeric_limits<double>::infinity() : node(0).time;
}

void EventQueue::update(std::uint32_t id, double time) {
  const std::uint32_t k = slot_[id];
  const double old = node(k).time;
  node(k).time = time;
  if (time < old) {
    sift_up(k);
  } else {
    sift_down(k);
  }
}

void EventQueue::assign(const std::vector<double>& times) {
  const auto n = static_cast<std::uint32_t>(times.size());
  heap_.resize(kPad + n);
  slot_.resize(n);
  for (std::uint32_t i = 0; i < n; ++i) node(i) = {times[i], i};
  for (std::uint32_t k = n / kArity + 1; k-- > 0;) {
    if (k < n) sift_down(k);
  }
  for (std::uint32_t k = 0; k < n; ++k) slot_[node(k).id] = k;
}

bool EventQueue::is_heap() const {
  for (std::uint32_t k = 1; k < size(); ++k) {
    if (before(node(k), node((k - 1) / kArity))) return false;
  }
  for (std::uint32_t k = 0; k < size(); ++k) {
    if (slot_[node(k).id] != k) return false;
  }
  return true;
}

void EventQueue::sift_up(std::uint32_t k) {
  const Entry moving = node(k);
  while (k > 0) {
    const std::uint32_t parent = (k - 1) / kArity;
    if (!before(moving, node(parent))) break;
    node(k) = node(parent);
    slot_[node(k).id] = k;
    k = parent;
  }
  node(k) = moving;
  slot_[moving.id] = k;
}

void EventQueue::sift_down(std::uint32_t k) {
  const std::uint32_t n = size();
  const Entry moving = node(k);
  for (;;) {
    const std::uint32_t first = kArity * k + 1;
    if (first >= n) break;
    // The four groups of grandchildren (one line each) while this level is compared.
    const std::uint32_t grand = kArity * first + 1;
    for (std::uint32_t g = 0; g < kArity; ++g) {
      if (grand + kArity * g < n) __builtin_prefetch(&node(grand + kArity * g));
    }
    std::uint32_t child = first;
    if (first + kArity <= n) {
      // A full group (all but one per heap): a tournament of two pairs, the comparisons as
      // data (conditional moves), since which child is smallest is a coin toss for the branch
      // predictor. The order is total (ids are unique), so the choice is that of a linear scan.
      const std::uint32_t left = first + static_cast<std::uint32_t>(before_flag(node(first + 1), node(first)));
      const std::uint32_t right = first + 2 + static_cast<std::uint32_t>(before_flag(node(first + 3), node(first + 2)));
      child = before_flag(node(right), node(left)) ? right : left;
    } else {
      for (std::uint32_t c = first + 1; c < n; ++c) {
        if (before(node(c), node(child))) child = c;
      }
    }
    if (!before(node(child), moving)) break;
    node(k) = node(child);
    slot_[node(k).id] = k;
    k = child;
  }
  node(k) = moving;
  slot_[moving.id] = k;
}

}  // namespace packforge
