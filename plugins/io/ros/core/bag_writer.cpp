#include "bag_writer.h"

#include <cmath>
#include <stdexcept>
#include <vector>

#include <nav_msgs/Odometry.h>
#include <rosbag/bag.h>
#include <tf2_msgs/TFMessage.h>

#include "cloud_messages_ros.h"

namespace pnlidar::roslive {

namespace {

geometry_msgs::Quaternion quaternion(double roll, double pitch, double yaw) {
  const double cr = std::cos(roll / 2), sr = std::sin(roll / 2), cp = std::cos(pitch / 2), sp = std::sin(pitch / 2),
               cy = std::cos(yaw / 2), sy = std::sin(yaw / 2);
  geometry_msgs::Quaternion q;
  q.w = cr * cp * cy + sr * sp * sy;
  q.x = sr * cp * cy - cr * sp * sy;
  q.y = cr * sp * cy + sr * cp * sy;
  q.z = cr * cp * sy - sr * sp * cy;
  return q;
}

geometry_msgs::TransformStamped transform(const StampedPose& p, const std::string& parent, const std::string& child) {
  geometry_msgs::TransformStamped t;
  t.header.stamp = to_ros_time(p.stamp);
  t.header.frame_id = parent;
  t.child_frame_id = child;
  t.transform.translation.x = p.x;
  t.transform.translation.y = p.y;
  t.transform.translation.z = p.z;
  t.transform.rotation = quaternion(p.roll, p.pitch, p.yaw);
  return t;
}

}  // namespace

struct BagWriter::Impl {
  std::string file;
  // On the heap so that a bag that cannot be closed can be let go (see close()).
  std::unique_ptr<rosbag::Bag> bag = std::make_unique<rosbag::Bag>();
  sensor_msgs::PointCloud2 message;

  // librosbag's messages ("Error writing to file: ...") do not say which file.
  template <typename Write>
  void guarded(Write&& write) {
    if (!bag) throw std::runtime_error(file + ": the bag could not be finished; nothing more is written to it");
    try {
      write();
    } catch (const std::exception& e) {
      throw std::runtime_error(file + ": " + e.what());
    }
  }
};

BagWriter::BagWriter(const std::string& file) : impl_(std::make_unique<Impl>()) {
  impl_->file = file;
  try {
    impl_->bag->open(file, rosbag::bagmode::Write);
  } catch (const std::exception& e) {
    throw std::runtime_error(file + ": cannot write a bag: " + e.what());
  }
}

BagWriter::~BagWriter() {
  try {
    close();
  } catch (...) {
    // A destructor never throws; close() reports to callers that call it.
  }
}

void BagWriter::write_points(const std::string& topic, const CloudPoint* points, std::size_t n, double stamp,
                             const std::string& frame_id, std::uint32_t seq) {
  fill_points_message(points, n, stamp, frame_id, impl_->message);
  impl_->message.header.seq = seq;
  impl_->guarded([&] { impl_->bag->write(topic, impl_->message.header.stamp, impl_->message); });
}

void BagWriter::write_tf(const StampedPose& pose, const std::string& parent, const std::string& child) {
  tf2_msgs::TFMessage tf;
  tf.transforms.push_back(transform(pose, parent, child));
  impl_->guarded([&] { impl_->bag->write("/tf", tf.transforms[0].header.stamp, tf); });
}

void BagWriter::write_odometry(const std::string& topic, const StampedPose& pose, const std::string& parent,
                               const std::string& child) {
  const geometry_msgs::TransformStamped t = transform(pose, parent, child);
  nav_msgs::Odometry o;
  o.header = t.header;
  o.child_frame_id = child;
  o.pose.pose.position.x = pose.x;
  o.pose.pose.position.y = pose.y;
  o.pose.pose.position.z = pose.z;
  o.pose.pose.orientation = t.transform.rotation;
  impl_->guarded([&] { impl_->bag->write(topic, t.header.stamp, o); });
}

void BagWriter::close() {
  if (!impl_->bag || !impl_->bag->isOpen()) return;
  try {
    impl_->bag->close();
  } catch (const std::exception& e) {
    // A bag whose index could not be written (a full disk) stays open, and rosbag::Bag's
    // destructor would throw closing it again, which ends the process. It is kept, never
    // destroyed, in a list that lives as long as the process (so it is not a leak either):
    // its file stays open until the process exits.
    static auto* const unclosable = new std::vector<std::unique_ptr<rosbag::Bag>>();
    unclosable->push_back(std::move(impl_->bag));
    throw std::runtime_error(impl_->file + ": cannot finish the bag (its index is not written; "
                             "sources.rosbag reads it without one): " + e.what());
  }
}

}  // namespace pnlidar::roslive
