#include <ros/ros.h>

#include "markers_ros.h"

namespace pnlidar::roslive {

struct MarkerPublisher::Impl {
  ros::NodeHandle node;
  ros::Publisher markers, people;
};

MarkerPublisher::MarkerPublisher(const std::string& markers_topic, const std::string& people_topic)
    : impl_(std::make_unique<Impl>()) {
  impl_->markers = impl_->node.advertise<visualization_msgs::MarkerArray>(markers_topic, 5);
  impl_->people = impl_->node.advertise<geometry_msgs::PoseArray>(people_topic, 5);
}

MarkerPublisher::~MarkerPublisher() {
  impl_->markers.shutdown();
  impl_->people.shutdown();
}

// Built whether anybody listens or not, so that the latency a sink reports is the same with
// and without RViz.
void MarkerPublisher::publish(const MarkerFrame& frame) {
  impl_->markers.publish(make_markers(frame));
  impl_->people.publish(make_people_poses(frame));
}

std::string MarkerPublisher::markers_topic() const { return impl_->markers.getTopic(); }
std::string MarkerPublisher::people_topic() const { return impl_->people.getTopic(); }

}  // namespace pnlidar::roslive
