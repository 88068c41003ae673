#pragma once

// A mailbox of one: the subscriber thread puts each message in, the pipeline takes the latest.
// A message that is replaced before it was taken is a frame the pipeline could not keep up
// with: it is counted, never queued, so a slow frame costs one scan and no memory.

#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <mutex>
#include <optional>
#include <utility>

namespace pnlidar::roslive {

template <class T>
class LatestSlot {
 public:
  // Returns true when `value` replaced a message nobody took (one more dropped).
  bool put(T value) {
    bool replaced;
    {
      std::lock_guard lock(mutex_);
      replaced = value_.has_value();
      if (replaced) ++dropped_;
      value_ = std::move(value);
      ++put_;
    }
    ready_.notify_one();
    return replaced;
  }

  // The latest message, waiting up to `timeout`; nullopt when none came or the slot closed.
  template <class Rep, class Period>
  std::optional<T> take(std::chrono::duration<Rep, Period> timeout) {
    std::unique_lock lock(mutex_);
    ready_.wait_for(lock, timeout, [&] { return value_.has_value() || closed_; });
    std::optional<T> out = std::move(value_);
    value_.reset();
    return out;
  }

  // Wakes a waiting take() for good (shutdown).
  void close() {
    {
      std::lock_guard lock(mutex_);
      closed_ = true;
    }
    ready_.notify_all();
  }

  std::uint64_t dropped() const {
    std::lock_guard lock(mutex_);
    return dropped_;
  }
  std::uint64_t received() const {
    std::lock_guard lock(mutex_);
    return put_;
  }

 private:
  mutable std::mutex mutex_;
  std::condition_variable ready_;
  std::optional<T> value_;
  bool closed_ = false;
  std::uint64_t dropped_ = 0, put_ = 0;
};

}  // namespace pnlidar::roslive
