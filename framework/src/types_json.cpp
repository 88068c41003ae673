// JSON views of the framework's payloads (for sinks.jsonl and outside tools).

#include <nlohmann/json.hpp>

#include "pnlidar/types/clusters.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/point_cloud.h"

namespace pnlidar {

namespace {

nlohmann::json header_json(const FrameHeader& h) {
  nlohmann::json j = {{"sequence", h.sequence}, {"stamp", h.stamp}, {"sensor", h.sensor}};
  if (h.has_pose)
    j["sensor_pose"] = {{"x", h.sensor_pose.x},       {"y", h.sensor_pose.y},         {"z", h.sensor_pose.z},
                        {"roll", h.sensor_pose.roll}, {"pitch", h.sensor_pose.pitch}, {"yaw", h.sensor_pose.yaw}};
  return j;
}

nlohmann::json box_json(const Box3& b) { return {{"min", b.min}, {"max", b.max}}; }

}  // namespace

nlohmann::json Payload::to_json() const { return {{"type", std::string(type_name())}}; }

nlohmann::json PointCloud::to_json() const {
  return {{"type", std::string(kTypeName)}, {"header", header_json(header)}, {"points", points.size()},
          {"has_ring", has_ring}, {"has_time", has_time}};
}

nlohmann::json GroundTruth::to_json() const {
  nlohmann::json objs = nlohmann::json::array();
  for (const auto& o : objects) {
    nlohmann::json j = {{"id", o.id},          {"class", o.cls},        {"box", box_json(o.box)},
                        {"centroid", o.centroid}, {"visibility", o.visibility}, {"points", o.point_count}};
    if (o.has_world_state) j["world"] = {{"position", o.world_position}, {"velocity", o.world_velocity}};
    objs.push_back(std::move(j));
  }
  return {{"type", std::string(kTypeName)}, {"header", header_json(header)}, {"objects", objs}};
}

nlohmann::json ClusterList::to_json() const {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t k = 0; k < size(); ++k)
    list.push_back({{"points", offsets[k + 1] - offsets[k]}, {"box", box_json(boxes[k])}, {"centroid", centroids[k]}});
  return {{"type", std::string(kTypeName)}, {"header", header_json(header)}, {"clusters", list}};
}

}  // namespace pnlidar
