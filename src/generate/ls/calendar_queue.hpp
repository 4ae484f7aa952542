// A calendar queue for the LS engine's events (Brown 1988; with the current bucket kept in a small heap, as
// in Paul's 2007 bounded priority queue for event-driven MD): O(1) per update where the binary heap pays
// O(log N) steps, each a cache miss once the heap outgrows the cache. It keeps the contract of
// event_calendar.hpp; why it is the default: docs/decisions-ls.md.
//
// Time is cut into buckets of width w. The entries of the current bucket (and of any earlier one) are in a
// binary heap ordered by (time, id), exactly as BinaryHeapCalendar orders everything; later entries wait,
// unsorted, in doubly-linked lists: one per bucket for the next `ring` buckets, one overflow list beyond.
// bucket(t) = floor(t / w) never decreases as t grows, so everything outside the heap is strictly later than
// everything in it: the top is the same particle the binary heap would give, and the runs are bit-identical.
// When the heap runs empty the next non-empty bucket is moved into it. An update is an unlink and a push
// (one list head, a few stores), where a heap update walks O(log N) random levels.
//
// w is tuned from the measured time between processed events (an update of the top particle counts as one),
// a few events per bucket: at each reset from the previous cycle, and, in the first cycle, once 3n events
// have been processed (until then every entry stays in the heap: a plain binary heap).
#pragma once
#include <cmath>
#include <cstdint>
#include <limits>
#include <vector>

#include "generate/ls/event_calendar.hpp"
#include "util/huge_pages.hpp"

namespace granpack::ls {

class CalendarQueue {
 public:
  void reset(std::size_t n, double time);
  std::size_t size() const { return node_.size(); }
  std::uint32_t top() const { return heap_[0].id; }
  double top_time() const { return heap_[0].time; }
  double time(std::uint32_t i) const { return node_[i].time; }
  void prefetch(std::uint32_t i) const { __builtin_prefetch(&node_[i]); }
  void update(std::uint32_t i, double t);

  // Diagnostics (tests, benchmarks): the bucket width (0 while untuned) and the entries outside the heap.
  double bucket_width() const { return inv_width_ > 0 ? 1.0 / inv_width_ : 0.0; }
  std::size_t waiting() const { return ring_count_ + overflow_count_; }

 private:
  // in the heap: a = heap slot, b = kInHeap. In a list: a = next (kNil at the end), b = previous entry, or
  // kRingHead / kOverflowHead for the first of a list; entries of the overflow list carry kOverflowBit in b.
  struct Node {
    double time;
    std::uint32_t a, b;
  };
  static constexpr std::uint32_t kNil = 0xFFFFFFFFu;
  static constexpr std::uint32_t kInHeap = 0xFFFFFFFFu;
  static constexpr std::uint32_t kRingHead = 0x7FFFFFFFu;      // not a particle: ids are below 2^31 - 1
  static constexpr std::uint32_t kOverflowHead = 0xFFFFFFFEu;
  static constexpr std::uint32_t kOverflowBit = 0x80000000u;
  static constexpr std::int64_t kFar = std::int64_t(1) << 61;  // the bucket of t = inf (or beyond 2^61 w)
  static constexpr double kEventsPerBucket = 2.0;

  std::int64_t bucket(double t) const {
    const double x = t * inv_width_;
    if (!(x < 2.0e18)) return kFar;  // inf, or inf * 0 while untuned
    return x >= 0 ? std::int64_t(x) : std::int64_t(std::floor(x));
  }
  void place(std::size_t k, const CalendarEntry& e) {
    heap_[k] = e;
    node_[e.id].a = std::uint32_t(k);
  }
  void heap_push(std::uint32_t i);
  void heap_remove(std::uint32_t k);
  void heap_fix(std::size_t k);  // the entry at k changed its key
  void list_push(std::uint32_t i, std::int64_t b);
  void insert(std::uint32_t i, std::int64_t b) {  // i, in no structure now, at bucket b
    if (b <= current_) heap_push(i);
    else list_push(i, b);
  }
  void unlink(std::uint32_t i);
  void settle();      // refill an empty heap from the next bucket
  void redistribute(); // move overflow entries that now fall within the ring
  void retune(double width);

  HugePageVector<Node> node_;
  HugePageVector<CalendarEntry> heap_;
  HugePageVector<std::uint32_t> head_;  // ring bucket -> first entry (kNil if empty)
  std::uint32_t overflow_head_ = kNil;
  std::size_t ring_count_ = 0, overflow_count_ = 0;
  std::int64_t current_ = 0;   // the heap holds every entry with bucket <= current_
  std::int64_t horizon_ = 0;   // the ring holds current_ < bucket < horizon_ (<= current_ + ring size)
  std::uint64_t mask_ = 0;     // ring size - 1 (a power of two)
  double inv_width_ = 0;       // 1 / w; 0 until tuned
  // The event rate, for tuning: events processed since the reset and the time they covered.
  double reset_time_ = 0;
  std::uint64_t processed_ = 0;
  double measured_width_ = 0;  // from the last cycle, used at the next reset
};

inline void CalendarQueue::reset(std::size_t n, double time) {
  // The previous cycle's event rate sets the width for this one.
  if (processed_ > 0 && !heap_.empty() && top_time() > reset_time_ && std::isfinite(top_time()))
    measured_width_ = kEventsPerBucket * (top_time() - reset_time_) / double(processed_);
  node_.resize(n);
  heap_.resize(n);
  std::size_t ring = 64;
  while (ring < 2 * n) ring *= 2;
  head_.assign(ring, kNil);
  mask_ = ring - 1;
  overflow_head_ = kNil;
  ring_count_ = overflow_count_ = 0;
  inv_width_ = measured_width_ > 0 && std::isfinite(1.0 / measured_width_) ? 1.0 / measured_width_ : 0.0;
  current_ = bucket(time);
  horizon_ = current_ + std::int64_t(ring);
  // All at the same time, in id order: already a heap.
  for (std::size_t k = 0; k < n; ++k) {
    node_[k] = {time, std::uint32_t(k), kInHeap};
    heap_[k] = {time, std::uint32_t(k)};
  }
  reset_time_ = time;
  processed_ = 0;
}

inline void CalendarQueue::update(std::uint32_t i, double t) {
  const bool processed = i == heap_[0].id;
  Node& nd = node_[i];
  const double was = nd.time;
  const std::int64_t b = bucket(t);
  if (nd.b == kInHeap) {
    if (b <= current_) {
      heap_[nd.a].time = t;
      nd.time = t;
      heap_fix(nd.a);
    } else {
      heap_remove(nd.a);
      nd.time = t;
      list_push(i, b);
    }
  } else {
    unlink(i);
    nd.time = t;
    insert(i, b);
  }
  if (processed) {
    ++processed_;
    // The first cycle (nothing measured yet): tune after 3n processed events (n of them are the engine's
    // re-predictions at the reset time, which take no time; the width comes out ~2/3 of the aim: harmless).
    if (inv_width_ == 0 && processed_ >= 3 * node_.size() && was > reset_time_ && std::isfinite(was)) {
      retune(kEventsPerBucket * (was - reset_time_) / double(processed_));
      return;
    }
  }
  if (heap_.empty()) settle();
}

inline void CalendarQueue::heap_push(std::uint32_t i) {
  node_[i].b = kInHeap;
  heap_.push_back({node_[i].time, i});
  node_[i].a = std::uint32_t(heap_.size() - 1);
  heap_fix(heap_.size() - 1);
}

inline void CalendarQueue::heap_remove(std::uint32_t k) {
  const CalendarEntry last = heap_.back();
  heap_.pop_back();
  if (k < heap_.size()) {
    place(k, last);
    heap_fix(k);
  }
}

inline void CalendarQueue::heap_fix(std::size_t k) {
  const CalendarEntry e = heap_[k];
  while (k > 0) {
    const std::size_t parent = (k - 1) / 2;
    if (!earlier(e, heap_[parent])) break;
    place(k, heap_[parent]);
    k = parent;
  }
  const std::size_t n = heap_.size();
  while (true) {
    std::size_t child = 2 * k + 1;
    if (child >= n) break;
    if (child + 1 < n && earlier(heap_[child + 1], heap_[child])) ++child;
    if (!earlier(heap_[child], e)) break;
    place(k, heap_[child]);
    k = child;
  }
  place(k, e);
}

inline void CalendarQueue::list_push(std::uint32_t i, std::int64_t b) {
  Node& nd = node_[i];
  if (b < horizon_) {
    std::uint32_t& head = head_[std::uint64_t(b) & mask_];
    nd.a = head;
    nd.b = kRingHead;
    if (head != kNil) node_[head].b = i;
    head = i;
    ++ring_count_;
  } else {
    nd.a = overflow_head_;
    nd.b = kOverflowHead;
    if (overflow_head_ != kNil) node_[overflow_head_].b = i | kOverflowBit;
    overflow_head_ = i;
    ++overflow_count_;
  }
}

inline void CalendarQueue::unlink(std::uint32_t i) {
  const Node& nd = node_[i];
  if (nd.b == kRingHead) {
    head_[std::uint64_t(bucket(nd.time)) & mask_] = nd.a;
  } else if (nd.b == kOverflowHead) {
    overflow_head_ = nd.a;
  } else {
    node_[nd.b & ~kOverflowBit].a = nd.a;
  }
  if (nd.a != kNil) node_[nd.a].b = nd.b;
  if (nd.b & kOverflowBit) --overflow_count_;  // kOverflowHead has the bit, kRingHead not
  else --ring_count_;
}

inline void CalendarQueue::settle() {
  while (heap_.empty()) {
    if (ring_count_ == 0) {
      if (overflow_count_ == 0) return;  // nothing at all (n = 0)
      // Jump to the earliest overflow bucket.
      std::int64_t first = kFar;
      for (std::uint32_t k = overflow_head_; k != kNil; k = node_[k].a) first = std::min(first, bucket(node_[k].time));
      current_ = first - 1;
      horizon_ = current_ + 1;  // so that the advance below redistributes
    }
    ++current_;
    if (current_ >= horizon_) redistribute();
    std::uint32_t& head = head_[std::uint64_t(current_) & mask_];
    for (std::uint32_t k = head; k != kNil;) {
      const std::uint32_t next = node_[k].a;
      --ring_count_;
      heap_push(k);
      k = next;
    }
    head = kNil;
  }
  // Walking a bucket is a chain of cache misses (node to node): ask for the first entries of the next two
  // buckets now, a settle or two before they are walked.
  for (std::int64_t ahead = 1; ahead <= 2; ++ahead) {
    const std::uint32_t first = head_[std::uint64_t(current_ + ahead) & mask_];
    if (first != kNil) __builtin_prefetch(&node_[first]);
  }
}

inline void CalendarQueue::redistribute() {
  horizon_ = current_ + std::int64_t(mask_ + 1);
  std::uint32_t k = overflow_head_;
  overflow_head_ = kNil;
  overflow_count_ = 0;
  while (k != kNil) {
    const std::uint32_t next = node_[k].a;
    insert(k, bucket(node_[k].time));
    k = next;
  }
}

inline void CalendarQueue::retune(double width) {
  // Take everything out, set the new width, put everything back.
  std::vector<std::uint32_t> all;
  all.reserve(node_.size());
  for (const CalendarEntry& e : heap_) all.push_back(e.id);
  for (std::uint64_t r = 0; r <= mask_; ++r)
    for (std::uint32_t k = head_[r]; k != kNil; k = node_[k].a) all.push_back(k);
  for (std::uint32_t k = overflow_head_; k != kNil; k = node_[k].a) all.push_back(k);
  std::fill(head_.begin(), head_.end(), kNil);
  heap_.clear();
  overflow_head_ = kNil;
  ring_count_ = overflow_count_ = 0;
  inv_width_ = width > 0 && std::isfinite(1.0 / width) ? 1.0 / width : 0.0;
  double earliest = std::numeric_limits<double>::infinity();
  for (std::uint32_t k : all) earliest = std::min(earliest, node_[k].time);
  current_ = bucket(earliest);
  horizon_ = current_ + std::int64_t(mask_ + 1);
  for (std::uint32_t k : all) {
    const std::int64_t b = bucket(node_[k].time);
    insert(k, b);
  }
  if (heap_.empty()) settle();
}

}  // namespace granpack::ls
