// A single-producer single-consumer ring of fixed-size records: how the control loop hands
// events (state changes, misses) to a non-real-time reporter without a lock, a syscall or the
// heap. Wait-free on both sides; a full ring drops the new record and counts it, so the loop
// never waits for a slow reader.
#pragma once

#include <atomic>
#include <cstdint>

namespace flipnet::control {

template <typename T, uint32_t Capacity>
class EventRing {
  static_assert(Capacity >= 2 && (Capacity & (Capacity - 1)) == 0, "Capacity: a power of two");
  static_assert(std::atomic<uint32_t>::is_always_lock_free, "the ring needs lock-free atomics");

 public:
  // Producer side (the loop).
  bool push(const T& item) {
    const uint32_t head = head_.load(std::memory_order_relaxed);
    const uint32_t tail = tail_.load(std::memory_order_acquire);
    if (head - tail >= Capacity) {
      dropped_.fetch_add(1, std::memory_order_relaxed);
      return false;
    }
    items_[head & (Capacity - 1)] = item;
    head_.store(head + 1, std::memory_order_release);
    return true;
  }

  // Consumer side (the reporter).
  bool pop(T* out) {
    const uint32_t tail = tail_.load(std::memory_order_relaxed);
    const uint32_t head = head_.load(std::memory_order_acquire);
    if (tail == head) return false;
    *out = items_[tail & (Capacity - 1)];
    tail_.store(tail + 1, std::memory_order_release);
    return true;
  }

  uint32_t dropped() const { return dropped_.load(std::memory_order_relaxed); }

 private:
  // Indices run freely and wrap; head - tail is the fill level in unsigned arithmetic.
  alignas(64) std::atomic<uint32_t> head_{0};
  alignas(64) std::atomic<uint32_t> tail_{0};
  alignas(64) std::atomic<uint32_t> dropped_{0};
  T items_[Capacity] = {};
};

}  // namespace flipnet::control
