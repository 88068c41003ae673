#pragma once

// Messages of a ROS 1 bag as raw serialized bytes (no generated message headers needed),
// read by our own checked record reader (ros1_bag_scan.hpp). Framework-free.

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace pnlidar::velodyne {

class BagError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

class Ros1BagReader {
 public:
  struct Topic {
    std::string name, datatype;
    std::uint64_t messages = 0;
  };
  struct Message {
    const std::string* topic = nullptr;
    const std::string* datatype = nullptr;
    double time = 0;                      // the bag's record time, seconds
    std::span<const std::uint8_t> bytes;  // valid until the next call
    std::uint64_t index = 0;              // 0-based among the selected messages
  };

  // Throws BagError naming the file when it is not a readable bag.
  explicit Ros1BagReader(std::filesystem::path file);
  ~Ros1BagReader();
  Ros1BagReader(const Ros1BagReader&) = delete;
  Ros1BagReader& operator=(const Ros1BagReader&) = delete;

  // Every topic in the bag, in the order of its connections.
  std::vector<Topic> topics() const;
  // Starts reading the messages of these topics, in time order.
  void select(const std::vector<std::string>& topics);
  // The next selected message; false at the end. Throws BagError naming the file and message.
  bool next(Message& out);

  const std::filesystem::path& file() const { return file_; }
  // A bag whose recording did not end has no index: it is read record by record, in the
  // order it was recorded. Empty for an indexed bag; else why its index is not used.
  const std::string& unindexed() const { return unindexed_; }
  // Where such a bag is cut short (the first incomplete record); every message before it is read.
  std::optional<std::uint64_t> truncated_at() const { return truncated_at_; }

 private:
  std::filesystem::path file_;
  std::string unindexed_;
  std::optional<std::uint64_t> truncated_at_;
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace pnlidar::velodyne
