#pragma once
// A ring of compile-time capacity that keeps the newest entries: when it is full, a push
// overwrites the oldest entry, and the overwrite is counted. The storage of the LCDP queue and
// of the detection peaks (why each drops the oldest is said there).
#include <array>
#include <cstddef>
#include <cstdint>

#include "firmware/sensing/counter.hpp"

namespace cpt::siz {

template <typename T, std::size_t Capacity>
class OverwritingRing {
  static_assert(Capacity > 0 && Capacity <= 65535, "capacity must fit a 16-bit count");

 public:
  // Appends `entry` as the newest; true when it overwrote the oldest (the ring was full).
  bool push(const T& entry) {
    if (count_ < Capacity) {
      ring_[(head_ + count_) % Capacity] = entry;
      ++count_;
      return false;
    }
    ring_[head_] = entry;  // the slot of the oldest becomes the newest
    head_ = (head_ + 1) % Capacity;
    sensing::saturating_increment(overwritten_);
    return true;
  }

  // The i-th held entry, 0 = oldest. Precondition: i < size() (checked: an out-of-range index
  // returns the newest entry rather than reading outside the ring).
  const T& at(std::size_t i) const { return ring_[slot(i)]; }
  T& at(std::size_t i) { return ring_[slot(i)]; }

  std::size_t size() const { return count_; }
  bool empty() const { return count_ == 0; }
  bool full() const { return count_ == Capacity; }
  std::uint32_t overwritten() const { return overwritten_; }

 private:
  std::size_t slot(std::size_t i) const {
    if (i >= count_) i = count_ == 0 ? 0 : count_ - 1;
    return (head_ + i) % Capacity;
  }

  std::array<T, Capacity> ring_{};
  std::size_t head_ = 0;  // index of the oldest entry
  std::size_t count_ = 0;
  std::uint32_t overwritten_ = 0;
};

}  // namespace cpt::siz
