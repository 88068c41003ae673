#pragma once

#include <cstdint>
#include <memory>
#include <mutex>
#include <string>

#include "pnlidar/export.h"
#include "pnlidar/payload.h"

namespace pnlidar {

// One named shared resource of a running pipeline. A value published at any time, from any
// thread, becomes visible to readers at the next frame boundary, all at once: within one
// frame every reader sees the same value. This is how a background trainer hands a new
// model to the classifier without a cycle in the stream graph.
class PNLIDAR_API ResourceCell {
 public:
  ResourceCell(std::string name, std::string type);

  const std::string& name() const { return name_; }
  const std::string& type() const { return type_; }

  // Thread-safe. The value must be of the cell's type (checked; throws std::logic_error).
  void publish(Packet value);
  // The value as of the current frame (nullptr before anything was published).
  const Packet& current() const { return current_; }
  // Number of values made visible so far.
  std::uint64_t version() const { return version_; }
  // Called by the executor between frames only. Returns true if a new value became visible.
  bool commit();

 private:
  std::string name_, type_;
  std::mutex mutex_;
  Packet pending_;
  bool has_pending_ = false;
  Packet current_;
  std::uint64_t version_ = 0;
};

// A stage's typed view of one resource.
template <PayloadType T>
class Resource {
 public:
  Resource() = default;
  explicit Resource(ResourceCell* cell) : cell_(cell) {}

  explicit operator bool() const { return cell_ != nullptr; }
  void publish(std::shared_ptr<const T> value) { cell_->publish(std::move(value)); }
  std::shared_ptr<const T> get() const { return payload_cast<T>(cell_->current()); }
  std::uint64_t version() const { return cell_->version(); }

 private:
  ResourceCell* cell_ = nullptr;
};

}  // namespace pnlidar
