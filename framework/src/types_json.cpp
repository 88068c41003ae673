// JSON views of the framework's payloads (for sinks.jsonl and outside tools).

#include <cmath>

#include <nlohmann/json.hpp>

#include "pnlidar/types/clusters.h"
#include "pnlidar/types/detections.h"
#include "pnlidar/types/features.h"
#include "pnlidar/types/ground_truth.h"
#include "pnlidar/types/model.h"
#include "pnlidar/types/point_cloud.h"
#include "pnlidar/types/samples.h"
#include "pnlidar/types/tracks.h"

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

nlohmann::json rows_json(const LabelledRows& r) {
  return {{"signature", r.signature}, {"dimension", r.dimension}, {"positives", r.positives()},
          {"negatives", r.negatives()}};
}

nlohmann::json point_json(const TrackPoint& p) {
  return {{"sequence", p.sequence}, {"stamp", p.stamp}, {"x", p.x},         {"y", p.y},
          {"vx", p.vx},             {"vy", p.vy},       {"var_x", p.var_x}, {"var_y", p.var_y},
          {"cov_xy", p.cov_xy},     {"cluster", p.cluster}};
}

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

nlohmann::json FeatureMatrix::to_json() const {
  nlohmann::json blocks = nlohmann::json::array();
  for (const auto& b : layout) blocks.push_back({{"name", b.name}, {"offset", b.offset}, {"size", b.size}});
  return {{"type", std::string(kTypeName)}, {"header", header_json(header)}, {"signature", signature},
          {"dimension", dimension}, {"rows", rows()}, {"layout", blocks}};
}

nlohmann::json Detections::to_json() const {
  nlohmann::json list = nlohmann::json::array();
  for (std::size_t k = 0; k < size(); ++k) {
    nlohmann::json d = {{"cluster", k}, {"human", bool(human[k])}};
    d["probability"] = std::isfinite(probability[k]) ? nlohmann::json(probability[k]) : nlohmann::json(nullptr);
    if (clusters && k < clusters->size()) {
      d["box"] = box_json(clusters->boxes[k]);
      d["centroid"] = clusters->centroids[k];
    }
    list.push_back(std::move(d));
  }
  return {{"type", std::string(kTypeName)}, {"header", header_json(header)}, {"classifier", classifier},
          {"model_round", model_round}, {"threshold", threshold}, {"detections", list}};
}

nlohmann::json SampleBatch::to_json() const {
  nlohmann::json j = rows_json(*this);
  j["type"] = std::string(kTypeName);
  j["header"] = header_json(header);
  return j;
}

nlohmann::json TrainingSet::to_json() const {
  nlohmann::json j = rows_json(*this);
  j["type"] = std::string(kTypeName);
  j["round"] = round;
  j["sequence"] = sequence;
  j["validation"] = rows_json(validation);
  return j;
}

nlohmann::json ClassifierModel::to_json() const {
  return {{"type", std::string(kTypeName)}, {"family", std::string(family())}, {"signature", signature},
          {"dimension", dimension}, {"round", round}, {"positives", positives}, {"negatives", negatives},
          {"training", training}};
}

nlohmann::json ModelVerdict::to_json() const {
  auto number = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  return {{"type", std::string(kTypeName)},
          {"round", round},
          {"accepted", accepted},
          {"reason", reason},
          {"score_old", number(score_old)},
          {"score_new", number(score_new)},
          {"validation_positives", validation_positives},
          {"validation_negatives", validation_negatives},
          {"round_in_use", round_in_use}};
}

nlohmann::json EarlierModels::to_json() const {
  nlohmann::json rounds = nlohmann::json::array();
  for (const auto& m : models) rounds.push_back(m ? nlohmann::json(m->round) : nlohmann::json(nullptr));
  return {{"type", std::string(kTypeName)}, {"rounds", rounds}};
}

nlohmann::json TrackList::to_json() const {
  nlohmann::json live = nlohmann::json::array();
  for (const auto& t : tracks) {
    nlohmann::json j = point_json(t.now);
    j["id"] = t.id;
    j["age"] = t.age;
    j["hits"] = t.hits;
    j["misses"] = t.misses;
    live.push_back(std::move(j));
  }
  nlohmann::json gone = nlohmann::json::array();
  for (const auto& h : ended) gone.push_back({{"id", h.id}, {"points", h.points.size()}});
  return {{"type", std::string(kTypeName)}, {"header", header_json(header)}, {"tracks", live}, {"ended", gone}};
}

}  // namespace pnlidar
