// SPDX-License-Identifier: MIT
/// @file The two-level event queue: a 4-ary min-heap over a time window, flat far keys.
#include "packer/event_queue.hpp"

#include <algorithm>

namespace packforge {

void EventQueue::reset(std::uint32_t size) {
  size_ = size;
  heap_.assign(kPad + size, Entry{kInfinity, 0});
  count_ = 0;
  slot_.assign(size, kFar);
  far_time_.assign(size, kInfinity);
  threshold_ = -kInfinity;
  finite_far_ = 0;
}

void EventQueue::assign(const std::vector<double>& times) {
  reset(static_cast<std::uint32_t>(times.size()));
  std::copy(times.begin(), times.end(), far_time_.begin());
  finite_far_ = static_cast<std::uint32_t>(std::count_if(times.begin(), times.end(), [](double t) { return t < kInfinity; }));
}

void EventQueue::update(std::uint32_t id, double time) {
  const std::uint32_t k = slot_[id];
  if (k != kFar) {
    if (time <= threshold_) {
      // Stays in the window.
      const double old = node(k).time;
      node(k).time = time;
      if (time < old) {
        sift_up(k);
      } else {
        sift_down(k);
      }
      return;
    }
    // Leaves the window (the usual case for the event just processed).
    far_time_[id] = time;
    slot_[id] = kFar;
    finite_far_ += time < kInfinity;
    remove_node(k);
    return;
  }
  const bool was_finite = far_time_[id] < kInfinity;
  if (time <= threshold_) {
    // Enters the window.
    finite_far_ -= was_finite;
    node(count_) = Entry{time, id};
    sift_up(count_++);
    return;
  }
  far_time_[id] = time;
  finite_far_ += static_cast<std::uint32_t>(time < kInfinity) - static_cast<std::uint32_t>(was_finite);
}

void EventQueue::remove_node(std::uint32_t k) const {
  const Entry last = node(--count_);
  if (k == count_) return;  // it was the last node
  const bool up = before(last, node(k));
  node(k) = last;
  if (up) {
    sift_up(k);
  } else {
    sift_down(k);
  }
}

void EventQueue::refill() const {
  // The window has drained, so every id is far.
  const double* const t = far_time_.data();
  const std::uint32_t target = window_target();
  double limit = kInfinity;  // when all finite keys fit the target window
  if (finite_far_ > target) {
    // The limit: the target-th smallest finite key, estimated by the same rank in a sample of
    // the finite keys at a fixed id stride (an id says nothing about its key). A quantile, not a
    // span from the extremes, since a few keys lie very far out (a caged particle's transfer).
    sample_.clear();
    const std::uint32_t stride = std::max<std::uint32_t>(1, size_ / kSampleSize);
    for (std::uint32_t i = 0; i < size_; i += stride) {
      if (t[i] < kInfinity) sample_.push_back(t[i]);
    }
    const auto rank = static_cast<std::size_t>(static_cast<double>(target) * static_cast<double>(sample_.size()) / finite_far_);
    if (rank < sample_.size()) {
      std::nth_element(sample_.begin(), sample_.begin() + static_cast<std::ptrdiff_t>(rank), sample_.end());
      limit = sample_[rank];  // a key, so at least its id moves
    }
  }
  // The ids at or below the limit, in id order; with no limit, every finite key, and the
  // threshold is the largest of them (so that a later +infinity stays far).
  // Written without branches (each id's entry is stored, the count advances when it is taken):
  // whether an id is taken is a coin toss for the branch predictor.
  double largest = -kInfinity;
  Entry* const out = &node(0);
  std::uint32_t moved = 0;
  for (std::uint32_t i = 0; i < size_; ++i) {
    const bool take = (t[i] <= limit) & (t[i] < kInfinity);
    out[moved] = Entry{t[i], i};
    largest = std::max(largest, take ? t[i] : -kInfinity);
    moved += take;
  }
  count_ = moved;
  finite_far_ -= moved;
  threshold_ = limit < kInfinity ? limit : largest;
  // Floyd's heap construction, then the positions.
  for (std::uint32_t k = moved / kArity + 1; k-- > 0;) {
    if (k < moved) sift_down<false>(k);
  }
  for (std::uint32_t k = 0; k < moved; ++k) slot_[node(k).id] = k;
}

bool EventQueue::is_heap() const {
  const std::uint32_t n = heap_count();
  for (std::uint32_t k = 1; k < n; ++k) {
    if (before(node(k), node((k - 1) / kArity))) return false;
  }
  std::uint32_t in_heap = 0, finite_far = 0;
  for (std::uint32_t id = 0; id < size_; ++id) {
    const std::uint32_t k = slot_[id];
    if (k == kFar) {
      if (!(far_time_[id] > threshold_)) return false;
      finite_far += far_time_[id] < kInfinity;
    } else {
      if (k >= n || node(k).id != id || !(node(k).time <= threshold_)) return false;
      ++in_heap;
    }
  }
  return in_heap == n && finite_far == finite_far_;
}

void EventQueue::sift_up(std::uint32_t k) const {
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

template <bool kSetSlots>
void EventQueue::sift_down(std::uint32_t k) const {
  const std::uint32_t n = heap_count();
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
    if constexpr (kSetSlots) slot_[node(k).id] = k;
    k = child;
  }
  node(k) = moving;
  if constexpr (kSetSlots) slot_[moving.id] = k;
}

}  // namespace packforge
