#pragma once

// A ROS 1 subscription that hands over each message as its serialized bytes, of whatever
// type the publisher has (md5sum "*"), so the Velodyne core's parsers read PointCloud2 of any
// field layout and raw packets without generated message code. The callbacks run on the
// subscription's own spinner thread, never on the pipeline's.

#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace pnlidar::roslive {

struct RawMessage {
  std::string datatype;             // the publisher's, e.g. "sensor_msgs/PointCloud2"
  std::vector<std::uint8_t> bytes;  // ROS 1 serialization
  double received = 0;              // steady clock, seconds
};

class RawSubscriber {
 public:
  using Callback = std::function<void(std::shared_ptr<const RawMessage>)>;
  // Subscribes on its own callback queue, served by one thread of its own. ros::init must
  // have run (see ensure_ros()). `queue` bounds what roscpp buffers before the callback.
  RawSubscriber(const std::string& topic, std::uint32_t queue, Callback on_message);
  ~RawSubscriber();  // unsubscribes and joins the thread
  RawSubscriber(const RawSubscriber&) = delete;
  RawSubscriber& operator=(const RawSubscriber&) = delete;

  const std::string& topic() const;  // resolved name
  std::uint32_t publishers() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// Seconds on the steady clock, the time base of RawMessage::received and FrameHeader::received.
double steady_seconds();

}  // namespace pnlidar::roslive
