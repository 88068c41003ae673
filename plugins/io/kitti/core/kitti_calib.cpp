#include "pnlidar/io/kitti_calib.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <stdexcept>

#include "pnlidar/io/text_records.h"
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/LU>

namespace pnlidar::kitti {

namespace {

// Keys as the object benchmark names them; the tracking benchmark's spellings map onto them.
std::string canonical_key(std::string key) {
  if (!key.empty() && key.back() == ':') key.pop_back();
  if (key == "R_rect") return "R0_rect";
  if (key == "Tr_velo_cam") return "Tr_velo_to_cam";
  return key;
}

std::size_t expected_values(const std::string& key) {
  if (key == "R0_rect") return 9;
  if (key == "Tr_velo_to_cam" || key == "Tr_imu_to_velo" || (key.size() == 2 && key[0] == 'P')) return 12;
  return 0;  // a key we do not use: any length
}

Eigen::Matrix4d rigid_4x4(const std::vector<double>& v) {  // 12 values, row-major 3x4
  Eigen::Matrix4d m = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) m(r, c) = v[std::size_t(r * 4 + c)];
  return m;
}

}  // namespace

Eigen::Vector3d KittiCalib::to_velo(const Eigen::Vector3d& rect) const {
  return (rect_to_velo * rect.homogeneous()).head<3>();
}
Eigen::Vector3d KittiCalib::to_rect(const Eigen::Vector3d& velo) const {
  return (velo_to_rect * velo.homogeneous()).head<3>();
}
Eigen::Vector3d KittiCalib::direction_to_velo(const Eigen::Vector3d& rect) const {
  return rect_to_velo.topLeftCorner<3, 3>() * rect;
}
Eigen::Vector3d KittiCalib::direction_to_rect(const Eigen::Vector3d& velo) const {
  return velo_to_rect.topLeftCorner<3, 3>() * velo;
}

KittiCalib parse_kitti_calib(std::string_view text, const std::string& file) {
  std::map<std::string, std::vector<double>> values;
  std::istringstream in{std::string(text)};
  int line_no = 0;
  for (std::string line; std::getline(in, line);) {
    ++line_no;
    std::istringstream words(line);
    std::string key;
    if (!(words >> key)) continue;
    key = canonical_key(key);
    std::vector<double> v;
    for (std::string w; words >> w;) {
      double x = 0;
      auto [end, ec] = std::from_chars(w.data(), w.data() + w.size(), x);
      if (ec != std::errc() || end != w.data() + w.size() || !std::isfinite(x))
        io::fail_at(file, line_no, key + ": '" + w + "' is not a finite number");
      v.push_back(x);
    }
    const std::size_t want = expected_values(key);
    if (want != 0 && v.size() != want)
      io::fail_at(file, line_no, key + " needs " + std::to_string(want) + " values, found " + std::to_string(v.size()));
    values[key] = std::move(v);
  }
  for (const char* key : {"R0_rect", "Tr_velo_to_cam"})
    if (!values.count(key)) throw std::runtime_error(file + ": no " + key + " line");

  Eigen::Matrix4d r0 = Eigen::Matrix4d::Identity();
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) r0(r, c) = values["R0_rect"][std::size_t(r * 3 + c)];
  KittiCalib calib;
  calib.velo_to_rect = r0 * rigid_4x4(values["Tr_velo_to_cam"]);
  if (std::fabs(calib.velo_to_rect.determinant()) < 1e-6)
    throw std::runtime_error(file + ": R0_rect * Tr_velo_to_cam is not invertible");
  calib.rect_to_velo = calib.velo_to_rect.inverse();
  if (auto it = values.find("P2"); it != values.end()) {
    calib.has_p2 = true;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 4; ++c) calib.p2(r, c) = it->second[std::size_t(r * 4 + c)];
  }
  return calib;
}

KittiCalib read_kitti_calib(const std::filesystem::path& file) {
  return parse_kitti_calib(io::read_text_file(file, "the calibration file"), file.string());
}

}  // namespace pnlidar::kitti
