#pragma once
// A bounded multi-producer / single-consumer queue (mutex + condition variable). Producers never
// wait for the consumer: a full (or closed) queue refuses the item and counts it as dropped. The
// consumer takes everything queued in one swap, so the lock is held for a few pointer moves only.
#include <algorithm>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <deque>
#include <mutex>

namespace dronebee::ros {

template <class T>
class BoundedQueue {
 public:
  explicit BoundedQueue(std::size_t capacity) : capacity_(std::max<std::size_t>(capacity, 1)) {}

  /// Never blocks on the consumer. False (and dropped() + 1) when full or closed.
  bool tryPush(T&& item) {
    bool wake = false;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      if (closed_ || items_.size() >= capacity_) {
        ++dropped_;
        return false;
      }
      items_.push_back(std::move(item));
      ++accepted_;
      high_water_ = std::max<std::uint64_t>(high_water_, items_.size());
      wake = consumer_waiting_;  // wake the consumer only when it sleeps: one wake-up per batch
      consumer_waiting_ = false;
    }
    if (wake) ready_.notify_one();
    return true;
  }

  /// Waits until something is queued or the queue is closed, then moves everything into `out`.
  /// False once the queue is closed and empty.
  bool popAll(std::deque<T>& out) {
    std::unique_lock<std::mutex> lock(mutex_);
    while (!closed_ && items_.empty()) {
      consumer_waiting_ = true;
      ready_.wait(lock);
    }
    consumer_waiting_ = false;
    if (items_.empty()) return false;
    out.swap(items_);
    return true;
  }

  enum class Pop { kItems, kTimeout, kClosed };
  /// popAll() that gives up after `timeout` of wall time with nothing queued (kTimeout).
  Pop popAllFor(std::deque<T>& out, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(mutex_);
    const auto deadline = std::chrono::steady_clock::now() + timeout;
    while (!closed_ && items_.empty()) {
      consumer_waiting_ = true;
      if (ready_.wait_until(lock, deadline) == std::cv_status::timeout && items_.empty() && !closed_) {
        consumer_waiting_ = false;
        return Pop::kTimeout;
      }
    }
    consumer_waiting_ = false;
    if (items_.empty()) return Pop::kClosed;
    out.swap(items_);
    return Pop::kItems;
  }

  void close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
  }

  std::size_t capacity() const { return capacity_; }
  std::uint64_t accepted() const { return locked(accepted_); }
  std::uint64_t dropped() const { return locked(dropped_); }
  std::uint64_t highWater() const { return locked(high_water_); }

 private:
  std::uint64_t locked(const std::uint64_t& v) const {
    std::lock_guard<std::mutex> lock(mutex_);
    return v;
  }
  const std::size_t capacity_;
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::deque<T> items_;
  bool closed_ = false;
  bool consumer_waiting_ = false;
  std::uint64_t accepted_ = 0;
  std::uint64_t dropped_ = 0;
  std::uint64_t high_water_ = 0;
};

}  // namespace dronebee::ros
