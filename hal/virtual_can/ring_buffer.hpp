#pragma once
// A fixed-capacity FIFO: the queues of the virtual bus and of the drivers
// never allocate once built, like a CAN controller's mailboxes.
#include <cstddef>

namespace wbc::hal {

template <typename T, size_t Capacity>
class RingBuffer {
 public:
  bool Push(const T& value) {
    if (size_ == Capacity) return false;
    items_[(head_ + size_) % Capacity] = value;
    ++size_;
    return true;
  }
  bool Pop(T& value) {
    if (size_ == 0) return false;
    value = items_[head_];
    head_ = (head_ + 1) % Capacity;
    --size_;
    return true;
  }
  const T& Front() const { return items_[head_]; }
  T& Front() { return items_[head_]; }
  size_t Size() const { return size_; }
  bool Empty() const { return size_ == 0; }
  void Clear() { head_ = size_ = 0; }
  static constexpr size_t capacity() { return Capacity; }

 private:
  T items_[Capacity] = {};
  size_t head_ = 0;
  size_t size_ = 0;
};

}  // namespace wbc::hal
