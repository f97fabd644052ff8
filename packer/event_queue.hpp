// SPDX-License-Identifier: MIT
/// @file The event queue of the event-driven packer: an indexed 4-ary min-heap holding one
/// predicted event time per particle, with update-key (seed paper, section III: "a priority queue
/// for event handling").
#pragma once

#include <cstddef>
#include <cstdint>
#include <new>
#include <vector>

#include "packer/huge_page_allocator.hpp"

namespace packforge {

/// One key per particle id 0..n-1, ordered by (time, id) so that ties break deterministically.
///
/// The heap is 4-ary: half the depth of a binary heap, and the four children of a node (16-byte
/// entries, 64 bytes together) lie in one cache line (the array is line-aligned and offset by
/// three entries, so that every group of siblings starts on a line): sifting down at large N
/// touches a quarter of the lines a binary heap does. Sifting down also prefetches the
/// grandchildren, so that the miss of the next level overlaps the comparisons of this one.
///
/// Unlike std::priority_queue, every id is always present and its key can be changed in place in
/// O(log n); the heap stores (time, id) pairs contiguously so that sifting touches one array.
class EventQueue {
 public:
  /// An empty queue; call reset() before use.
  EventQueue() = default;
  /// @param size number of ids; every key starts at +infinity
  explicit EventQueue(std::uint32_t size) { reset(size); }

  /// Makes the queue hold ids 0..size-1, all with key +infinity.
  void reset(std::uint32_t size);
  /// Number of ids held.
  std::uint32_t size() const { return static_cast<std::uint32_t>(heap_.size()) - kPad; }
  /// The id with the smallest key (smallest id among equal keys). Undefined on an empty queue.
  std::uint32_t top() const { return heap_[kPad].id; }
  /// The id at heap node @p node (< size()): node 0 is the top, nodes 1 to 4 its children, which
  /// hold the likely next events (for prefetching).
  std::uint32_t id_at(std::uint32_t node) const { return heap_[kPad + node].id; }
  /// The smallest key, in the packer's time units (+infinity on an empty queue).
  double top_time() const;
  /// The key of @p id.
  double time(std::uint32_t id) const { return heap_[kPad + slot_[id]].time; }
  /// Sets the key of @p id to @p time (any order: sifts up or down as needed).
  void update(std::uint32_t id, double time);
  /// Rebuilds the heap from one key per id in O(n) (Floyd's heap construction).
  void assign(const std::vector<double>& times);
  /// True when the heap order holds everywhere (for tests).
  bool is_heap() const;

 private:
  struct Entry {
    double time;
    std::uint32_t id;
  };
  static constexpr std::uint32_t kArity = 4;
  // Node k is heap_[kPad + k]; its children 4k+1..4k+4 then start at entry 4(k+1) of the
  // line-aligned array, on a line.
  static constexpr std::uint32_t kPad = kArity - 1;
  Entry& node(std::uint32_t k) { return heap_[kPad + k]; }
  const Entry& node(std::uint32_t k) const { return heap_[kPad + k]; }
  static bool before(const Entry& a, const Entry& b) {
    return a.time < b.time || (a.time == b.time && a.id < b.id);
  }
  /// before() without short-circuit, for the compiler to evaluate as flags instead of branches.
  static bool before_flag(const Entry& a, const Entry& b) {
    return (a.time < b.time) | ((a.time == b.time) & (a.id < b.id));
  }
  void sift_up(std::uint32_t k);
  void sift_down(std::uint32_t k);

  // Line-aligned (huge pages for large queues): kPad entries of padding, then the nodes.
  std::vector<Entry, HugePageAllocator<Entry>> heap_;
  std::vector<std::uint32_t, HugePageAllocator<std::uint32_t>> slot_;                // slot_[id]: node of id
};

}  // namespace packforge
