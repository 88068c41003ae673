#include "pnlidar/io/ros1_bag.hpp"

#include "ros1_bag_scan.hpp"

namespace pnlidar::velodyne {

struct Ros1BagReader::Impl {
  std::unique_ptr<Ros1BagScan> scan;
  std::uint64_t index = 0;
};

Ros1BagReader::Ros1BagReader(std::filesystem::path file) : file_(std::move(file)), impl_(std::make_unique<Impl>()) {
  try {
    impl_->scan = std::make_unique<Ros1BagScan>(file_);
  } catch (const std::exception& e) {
    throw BagError(file_.string() + ": cannot read as a ROS 1 bag: " + e.what());
  }
  truncated_at_ = impl_->scan->truncated_at();
  if (impl_->scan->indexed()) return;
  unindexed_ = truncated_at_ ? "the recording did not end: the file stops inside a record"
                             : "its index is missing, or does not match its records";
}

Ros1BagReader::~Ros1BagReader() = default;

std::vector<Ros1BagReader::Topic> Ros1BagReader::topics() const {
  std::vector<Topic> out;
  for (const auto& t : impl_->scan->topics()) out.push_back({t.name, t.datatype, t.messages});
  return out;
}

void Ros1BagReader::select(const std::vector<std::string>& topics) {
  impl_->index = 0;
  impl_->scan->select(topics);
}

bool Ros1BagReader::next(Message& out) {
  Impl& m = *impl_;
  Ros1BagScan::Message msg;
  try {
    if (!m.scan->next(msg)) return false;
  } catch (const std::exception& e) {
    throw BagError(file_.string() + ": message " + std::to_string(m.index) + ": " + e.what());
  }
  out.topic = &msg.connection->topic;
  out.datatype = &msg.connection->datatype;
  out.time = msg.time;
  out.bytes = msg.bytes;
  out.index = m.index++;
  return true;
}

}  // namespace pnlidar::velodyne
