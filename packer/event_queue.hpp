// SPDX-License-Identifier: MIT
/// @file The event queue of the event-driven packer: one predicted event time per particle, with
/// update-key (seed paper, section III: "a priority queue for event handling"). An indexed 4-ary
/// min-heap holds the events of a time window ahead of the earliest one; the later events wait in
/// a flat per-particle array and enter the heap when the window drains.
#pragma once

#include <cstddef>
#include <cstdint>
#include <limits>
#include <new>
#include <vector>

#include "packer/huge_page_allocator.hpp"

namespace packforge {

/// One key per particle id 0..n-1, ordered by (time, id) so that ties break deterministically.
///
/// **Two levels.** The heap holds exactly the ids whose key is at most a threshold (the window);
/// every other id is "far": its key lies only in a flat array indexed by id. Every far key is
/// greater than the threshold and every heap key at most the threshold, so the heap's top is the
/// smallest (time, id) of all ids, and the queue pops what one heap over all ids would pop, tie
/// for tie. An update moves an id between the levels when its key crosses the threshold. When
/// the heap drains, the next query refills it (refill()): a sample of the far keys places the
/// threshold at about the window_target()-th smallest (n/8), one pass moves the ids at or below
/// it into the heap, and Floyd's construction orders them. At n = 10^5 the heap then holds at
/// about 12 500 entries (200 kB, in L2; 6 400 on average in a replay) instead of 10^5 (1.6 MB),
/// two levels fewer, and the event's new key, usually beyond the threshold, costs a store instead
/// of a sift to the bottom of the whole heap. A refill streams the 8n bytes of far keys once for
/// at least window_target() popped events: 64 bytes an event.
///
/// **The heap.** 4-ary: half the depth of a binary heap, and the four children of a node
/// (16-byte (time, id) entries, 64 bytes together) lie in one cache line (the array is
/// line-aligned and offset by three entries, so that every group of siblings starts on a line).
/// Sifting down also prefetches the grandchildren, so that the miss of the next level overlaps
/// the comparisons of this one.
///
/// The window is a cache of the order, not part of the queue's value: the const queries refill
/// it when it has drained (hence the mutable members), so that the n updates after reset() cost
/// no scans.
class EventQueue {
 public:
  /// An empty queue; call reset() before use.
  EventQueue() = default;
  /// @param size number of ids; every key starts at +infinity
  explicit EventQueue(std::uint32_t size) { reset(size); }

  /// Makes the queue hold ids 0..size-1, all with key +infinity.
  void reset(std::uint32_t size);
  /// Number of ids held.
  std::uint32_t size() const { return size_; }
  /// The id with the smallest key (smallest id among equal keys). Undefined on an empty queue.
  std::uint32_t top() const {
    fill_window();
    // An empty window after fill_window(): every key is +infinity, and id 0 is the smallest.
    return heap_count() == 0 ? 0 : heap_[kPad].id;
  }
  /// The id that would be on top if the top's key grew, when it is in the window: the smallest of
  /// the root's children (the top itself when it has none). The likely next event, for
  /// prefetching.
  std::uint32_t runner_up() const {
    fill_window();
    const std::uint32_t n = heap_count();
    if (n < 2) return top();
    std::uint32_t best = 1;
    for (std::uint32_t c = 2; c <= kArity && c < n; ++c) {
      if (before(node(c), node(best))) best = c;
    }
    return node(best).id;
  }
  /// The id at heap node @p node (< size()): node 0 is the top, nodes 1 to 4 its children, which
  /// hold the likely next events (for prefetching). A node beyond the window gives the top.
  std::uint32_t id_at(std::uint32_t node) const {
    fill_window();
    return node < heap_count() ? heap_[kPad + node].id : top();
  }
  /// The smallest key, in the packer's time units (+infinity on an empty queue).
  double top_time() const {
    fill_window();
    return heap_count() == 0 ? std::numeric_limits<double>::infinity() : heap_[kPad].time;
  }
  /// The key of @p id.
  double time(std::uint32_t id) const { return slot_[id] == kFar ? far_time_[id] : node(slot_[id]).time; }
  /// Sets the key of @p id to @p time (any order: moves it between the window and the far keys,
  /// or sifts it up or down in the heap).
  void update(std::uint32_t id, double time);
  /// Sets every key at once from one key per id, in O(n) (the window is filled by the next query).
  void assign(const std::vector<double>& times);
  /// True when the heap order, the positions, the threshold's split and the count of finite far
  /// keys all hold (for tests).
  bool is_heap() const;
  /// Number of ids now in the window's heap (for tests and measurements).
  std::uint32_t window_size() const { return heap_count(); }
  /// The number of ids a refill aims to move into the heap: n/8, at least 256.
  std::uint32_t window_target() const { return size_ / 8 > 256 ? size_ / 8 : 256; }

 private:
  struct Entry {
    double time;
    std::uint32_t id;
  };
  static constexpr std::uint32_t kArity = 4;
  // Node k is heap_[kPad + k]; its children 4k+1..4k+4 then start at entry 4(k+1) of the
  // line-aligned array, on a line.
  static constexpr std::uint32_t kPad = kArity - 1;
  /// slot_ of an id outside the window.
  static constexpr std::uint32_t kFar = std::numeric_limits<std::uint32_t>::max();
  static constexpr double kInfinity = std::numeric_limits<double>::infinity();
  /// About how many far keys a refill samples to place the threshold.
  static constexpr std::uint32_t kSampleSize = 1024;

  std::uint32_t heap_count() const { return count_; }
  Entry& node(std::uint32_t k) const { return heap_[kPad + k]; }
  static bool before(const Entry& a, const Entry& b) {
    return a.time < b.time || (a.time == b.time && a.id < b.id);
  }
  /// before() without short-circuit, for the compiler to evaluate as flags instead of branches.
  static bool before_flag(const Entry& a, const Entry& b) {
    return (a.time < b.time) | ((a.time == b.time) & (a.id < b.id));
  }
  /// Refills the window when it has drained and some far key is finite.
  void fill_window() const {
    if (count_ == 0 && finite_far_ > 0) refill();
  }
  void refill() const;
  /// Takes heap node @p k out of the heap (its id's slot is set by the caller).
  void remove_node(std::uint32_t k) const;
  void sift_up(std::uint32_t k) const;
  /// Sifts node @p k down; with @p kSetSlots false the positions are left for the caller (the
  /// refill's heap construction sets them all at the end).
  template <bool kSetSlots = true>
  void sift_down(std::uint32_t k) const;

  std::uint32_t size_ = 0;
  // Line-aligned (huge pages for large queues): kPad entries of padding, then room for every id
  // (the refill writes its candidates in place); the window's nodes are the first count_.
  mutable std::vector<Entry, HugePageAllocator<Entry>> heap_;
  mutable std::uint32_t count_ = 0;
  // slot_[id]: the heap node of id, or kFar.
  mutable std::vector<std::uint32_t, HugePageAllocator<std::uint32_t>> slot_;
  // far_time_[id]: the key of a far id (stale while id is in the heap).
  mutable std::vector<double, HugePageAllocator<double>> far_time_;
  // The heap holds exactly the ids with key <= threshold_ (-infinity: none, until a refill).
  mutable double threshold_ = -kInfinity;
  // The refill's sample of far keys (kept to reuse its storage).
  mutable std::vector<double> sample_;
  // Number of far ids with a finite key (a drained window with none left stays empty).
  mutable std::uint32_t finite_far_ = 0;
};

}  // namespace packforge
