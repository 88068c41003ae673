#include <ros/ros.h>

#include "cloud_messages_ros.h"

namespace pnlidar::roslive {

struct CloudPublisher::Impl {
  ros::NodeHandle node;
  ros::Publisher publisher;
  sensor_msgs::PointCloud2 message;  // its buffers are reused frame after frame
};

CloudPublisher::CloudPublisher(const std::string& topic, std::uint32_t queue) : impl_(std::make_unique<Impl>()) {
  impl_->publisher = impl_->node.advertise<sensor_msgs::PointCloud2>(topic, queue);
}

CloudPublisher::~CloudPublisher() { impl_->publisher.shutdown(); }

void CloudPublisher::publish_points(const CloudPoint* points, std::size_t n, double stamp, const std::string& frame_id) {
  if (impl_->publisher.getNumSubscribers() == 0) return;  // nobody looks: no copy
  fill_points_message(points, n, stamp, frame_id, impl_->message);
  impl_->publisher.publish(impl_->message);
}

void CloudPublisher::publish_segments(const CloudPoint* points, const std::uint32_t* segment_of, std::size_t n,
                                      double stamp, const std::string& frame_id) {
  if (impl_->publisher.getNumSubscribers() == 0) return;
  fill_segments_message(points, segment_of, n, stamp, frame_id, impl_->message);
  impl_->publisher.publish(impl_->message);
}

std::string CloudPublisher::topic() const { return impl_->publisher.getTopic(); }

}  // namespace pnlidar::roslive
