#include "ros1_bag.hpp"

#include <set>

#include <rosbag/bag.h>
#include <rosbag/view.h>

#include "ros1_bag_scan.hpp"

namespace pnlidar::velodyne {

struct Ros1BagReader::Impl {
  rosbag::Bag bag;
  std::unique_ptr<rosbag::View> view;
  rosbag::View::iterator it;
  bool started = false;
  std::uint64_t index = 0;
  std::vector<std::uint8_t> buffer;
  std::string topic, datatype;
  std::unique_ptr<Ros1BagScan> scan;  // a bag without its index, read record by record
};

Ros1BagReader::Ros1BagReader(std::filesystem::path file) : file_(std::move(file)), impl_(std::make_unique<Impl>()) {
  // librosbag_storage trusts the lengths and fields of a bag's records: a corrupt bag makes it
  // read past its buffers or ask for gigabytes (found by fuzzing). Our own reader surveys every
  // record first, checking each, and librosbag reads only a bag found well formed and whole.
  std::unique_ptr<Ros1BagScan> scan;
  try {
    scan = std::make_unique<Ros1BagScan>(file_);
  } catch (const std::exception& e) {
    throw BagError(file_.string() + ": cannot read as a ROS 1 bag: " + e.what());
  }
  if (scan->index_is_sound()) {
    try {
      impl_->bag.open(file_.string(), rosbag::bagmode::Read);
      return;
    } catch (const std::exception& indexed) {
      unindexed_ = indexed.what();
    }
  } else if (scan->truncated_at()) {
    unindexed_ = "the recording did not end: the file stops inside a record";
  } else {
    unindexed_ = "its index is missing, or does not match its records";
  }
  // A recording that did not end has no index (and may be cut short): read it in order.
  impl_->scan = std::move(scan);
  truncated_at_ = impl_->scan->truncated_at();
}

Ros1BagReader::~Ros1BagReader() = default;

std::vector<Ros1BagReader::Topic> Ros1BagReader::topics() const {
  if (impl_->scan) {
    std::vector<Topic> out;
    for (const auto& t : impl_->scan->topics()) out.push_back({t.name, t.datatype, t.messages});
    return out;
  }
  try {
    rosbag::View all(impl_->bag);
    std::vector<Topic> out;
    std::set<std::string> seen;
    for (const rosbag::ConnectionInfo* c : all.getConnections()) {
      if (!seen.insert(c->topic).second) continue;
      rosbag::View one(impl_->bag, rosbag::TopicQuery(c->topic));
      out.push_back({c->topic, c->datatype, one.size()});
    }
    return out;
  } catch (const std::exception& e) {
    throw BagError(file_.string() + ": cannot list the topics: " + e.what());
  }
}

void Ros1BagReader::select(const std::vector<std::string>& topics) {
  impl_->index = 0;
  if (impl_->scan) return impl_->scan->select(topics);
  try {
    impl_->view = std::make_unique<rosbag::View>(impl_->bag, rosbag::TopicQuery(topics));
    impl_->started = false;
    impl_->index = 0;
  } catch (const std::exception& e) {
    throw BagError(file_.string() + ": cannot query the topics: " + e.what());
  }
}

bool Ros1BagReader::next(Message& out) {
  Impl& m = *impl_;
  if (m.scan) return next_unindexed(out);
  if (!m.view) return false;
  try {
    if (!m.started) {
      m.it = m.view->begin();
      m.started = true;
    } else {
      ++m.it;
    }
    if (m.it == m.view->end()) return false;
    const rosbag::MessageInstance& msg = *m.it;
    m.buffer.resize(msg.size());
    ros::serialization::OStream stream(m.buffer.data(), std::uint32_t(m.buffer.size()));
    msg.write(stream);
    m.topic = msg.getTopic();
    m.datatype = msg.getDataType();
    out.topic = &m.topic;
    out.datatype = &m.datatype;
    out.time = msg.getTime().toSec();
    out.bytes = m.buffer;
    out.index = m.index++;
    return true;
  } catch (const std::exception& e) {
    throw BagError(file_.string() + ": message " + std::to_string(m.index) + ": " + e.what());
  }
}

bool Ros1BagReader::next_unindexed(Message& out) {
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
