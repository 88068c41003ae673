// The only file of the plugin that includes PCL: PCD decoding (ascii, binary and
// binary_compressed) is PCL's; field lookup and type conversion are ours.

#include <algorithm>
#include <array>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <span>
#include <sstream>
#include <stdexcept>

#include <pcl/PCLPointCloud2.h>
#include <pcl/io/pcd_io.h>

#include "pnlidar/io/pcd_header.h"
#include "pnlidar/io/pcd_scan.h"

namespace pnlidar::pcd {

namespace {

// Reads one element of a PCD field, whatever its stored type, as a double.
class FieldReader {
 public:
  FieldReader() = default;
  explicit FieldReader(const pcl::PCLPointField& f) : offset_(f.offset), datatype_(f.datatype), present_(true) {}

  bool present() const { return present_; }
  bool is_float() const {
    return datatype_ == pcl::PCLPointField::FLOAT32 || datatype_ == pcl::PCLPointField::FLOAT64;
  }
  double at(const std::uint8_t* point) const {
    const std::uint8_t* p = point + offset_;
    switch (datatype_) {
      case pcl::PCLPointField::INT8: return load<std::int8_t>(p);
      case pcl::PCLPointField::UINT8: return load<std::uint8_t>(p);
      case pcl::PCLPointField::INT16: return load<std::int16_t>(p);
      case pcl::PCLPointField::UINT16: return load<std::uint16_t>(p);
      case pcl::PCLPointField::INT32: return load<std::int32_t>(p);
      case pcl::PCLPointField::UINT32: return load<std::uint32_t>(p);
      case pcl::PCLPointField::FLOAT32: return load<float>(p);
      case pcl::PCLPointField::FLOAT64: return load<double>(p);
      case pcl::PCLPointField::INT64: return double(load<std::int64_t>(p));
      case pcl::PCLPointField::UINT64: return double(load<std::uint64_t>(p));
      default: return std::numeric_limits<double>::quiet_NaN();
    }
  }

 private:
  template <class T>
  static double load(const std::uint8_t* p) {
    T v;
    std::memcpy(&v, p, sizeof v);  // PCD records are packed: fields need not be aligned
    return double(v);
  }
  std::uint32_t offset_ = 0;
  std::uint8_t datatype_ = 0;
  bool present_ = false;
};

// The names each optional field goes by in the PCD files of other tools.
constexpr std::array<const char*, 2> kRingNames{"ring", "channel"};
constexpr std::array<const char*, 4> kTimeNames{"time", "t", "time_stamp", "timestamp"};

bool has_any(const PcdHeader& header, std::span<const char* const> names) {
  return std::any_of(names.begin(), names.end(), [&](const char* name) { return header.find(name) != nullptr; });
}

FieldReader field(const pcl::PCLPointCloud2& cloud, std::span<const char* const> names) {
  for (const char* name : names)
    for (const auto& f : cloud.fields)
      if (f.name == name) return FieldReader(f);
  return {};
}

std::array<const char*, 1> one(const char* name) { return {name}; }

float finite_or_zero(double v) { return std::isfinite(v) ? float(v) : 0.0f; }

template <class T>
T clamp_to(double v) {
  if (!std::isfinite(v)) return 0;
  return T(std::clamp(std::llround(v), (long long)std::numeric_limits<T>::min(),
                      (long long)std::numeric_limits<T>::max()));
}

// Per-point times are relative to the sweep start. Values already in [0, 1) s are taken as
// they are (so a file we wrote reads back unchanged); negative offsets (velodyne_pointcloud
// stamps the last firing) and absolute stamps are shifted to start at 0. Done in double:
// an absolute stamp in a float is only good to minutes.
void set_relative_times(const std::vector<double>& seconds, std::vector<ScanPoint>& points) {
  if (seconds.empty()) return;
  auto [lo, hi] = std::minmax_element(seconds.begin(), seconds.end());
  const double t0 = (*lo >= 0.0 && *hi < 1.0) ? 0.0 : *lo;
  for (std::size_t i = 0; i < points.size(); ++i) points[i].time = float(seconds[i] - t0);
}

std::uint64_t point_bytes_of(const PcdHeader& header) {
  std::uint64_t bytes = 0;
  for (const PcdField& f : header.fields) bytes += std::uint64_t(f.size) * std::uint64_t(f.count);
  return bytes;
}

// The bytes from the stream's position (the body, after the header) to the end of the file;
// the position is kept.
std::uint64_t bytes_left(std::istream& in) {
  const std::streampos body = in.tellg();
  in.seekg(0, std::ios::end);
  const std::uint64_t left = std::uint64_t(in.tellg() - body);
  in.seekg(body);
  return left;
}

// PCL's header reader does not stop at DATA: it goes on reading lines while they look like
// header lines, so a FIELDS, POINTS or second DATA line after ours would give PCL another
// layout than the one checked here (and POINTS is allocated on trust). Such a file is refused.
// Comment and VERSION lines PCL skips; the first other line ends its header, as here.
void check_no_header_after_data(std::istream& in, const std::string& name, int data_line) {
  const std::streampos body = in.tellg();
  std::string line;
  for (int number = data_line + 1; std::getline(in, line); ++number) {
    if (line.empty()) continue;
    std::istringstream words(line);
    std::string first;
    words >> first;
    if (first.starts_with('#') || first.starts_with("VERSION")) continue;
    for (const std::string_view keyword : kPcdHeaderEntries)
      if (first.starts_with(keyword))
        throw std::runtime_error(name + ":" + std::to_string(number) + ": a header line ('" + std::string(keyword) +
                                 "') after DATA: the file is corrupt");
    break;
  }
  in.clear();
  in.seekg(body);
}

// A binary body holds POINTS points of the fields' size, and the file must hold them: checked
// here in 64 bits, because PCL computes it in int.
void check_binary_size(std::istream& in, const PcdHeader& header, const std::string& name) {
  const std::uint64_t left = bytes_left(in);
  const std::uint64_t point_bytes = point_bytes_of(header);
  if (point_bytes != 0 && header.points > left / point_bytes)
    throw std::runtime_error(name + ": the binary body holds " + std::to_string(left) + " bytes; the header's " +
                             std::to_string(header.points) + " points of " + std::to_string(point_bytes) +
                             " bytes need more: the file is truncated or corrupt");
}

// PCL allocates POINTS points before it reads an ascii body, so the claim is checked against
// the file first: a point is a line of its values, each at least one character and a space
// or the line's end.
void check_ascii_size(std::istream& in, const PcdHeader& header, const std::string& name) {
  std::uint64_t values = 0;
  for (const PcdField& f : header.fields) values += std::uint64_t(f.count);
  const std::uint64_t left = bytes_left(in);
  if (values != 0 && header.points > left / (2 * values))
    throw std::runtime_error(name + ": the ascii body holds " + std::to_string(left) + " bytes; the header's " +
                             std::to_string(header.points) + " points of " + std::to_string(values) +
                             " values need at least " + std::to_string(2 * values) +
                             " bytes each: the file is truncated or corrupt");
}

// A binary_compressed body starts with its compressed and uncompressed sizes. PCL allocates
// what the second one claims before it checks anything (a corrupt file asked for 3.9 GB, found
// by fuzzing), so both are checked first: the uncompressed size is what the header's points
// take, the compressed one what the file holds.
void check_compressed_sizes(std::istream& in, const PcdHeader& header, const std::string& name) {
  const std::uint64_t point_bytes = point_bytes_of(header);
  const std::uint64_t left = bytes_left(in);
  std::uint32_t sizes[2] = {0, 0};
  if (left < 8 || !in.read(reinterpret_cast<char*>(sizes), 8))
    throw std::runtime_error(name + ": the binary_compressed body is cut short before its sizes");
  if (sizes[0] > left - 8)
    throw std::runtime_error(name + ": the binary_compressed body claims " + std::to_string(sizes[0]) +
                             " compressed bytes; the file holds " + std::to_string(left - 8));
  // LZF writes at most 264 bytes for 3 (its longest back-reference), so a body that claims to
  // expand more than 88-fold is corrupt; PCL would allocate the claim first.
  if (std::uint64_t(sizes[1]) > 88 * std::uint64_t(sizes[0]) + 64)
    throw std::runtime_error(name + ": the binary_compressed body claims " + std::to_string(sizes[1]) +
                             " bytes uncompressed from " + std::to_string(sizes[0]) +
                             " compressed; LZF expands at most 88-fold: the file is corrupt");
  const bool representable = point_bytes == 0 || header.points <= std::uint64_t(UINT32_MAX) / point_bytes;
  if (!representable || std::uint64_t(sizes[1]) != header.points * point_bytes)
    throw std::runtime_error(name + ": the binary_compressed body claims " + std::to_string(sizes[1]) +
                             " bytes uncompressed; the header's " + std::to_string(header.points) + " points of " +
                             std::to_string(point_bytes) + " bytes take " + std::to_string(header.points * point_bytes));
}

}  // namespace

Scan read_pcd(const std::filesystem::path& file) {
  const std::string name = file.string();
  std::ifstream in(file, std::ios::binary);
  if (!in) throw std::runtime_error(name + ": cannot open the file");
  const PcdHeader header = parse_pcd_header(in, name);
  check_no_header_after_data(in, name, header.data_line);
  if (header.data == "ascii") check_ascii_size(in, header, name);
  if (header.data == "binary") check_binary_size(in, header, name);
  if (header.data == "binary_compressed") check_compressed_sizes(in, header, name);
  in.close();
  // A scan with no returns is a valid frame, and PCL has nothing to read in it.
  if (header.points == 0) {
    Scan empty;
    empty.has_ring = has_any(header, kRingNames);
    empty.has_time = has_any(header, kTimeNames);
    return empty;
  }

  pcl::PCLPointCloud2 cloud;
  pcl::PCDReader reader;
  int read_status = -1;
  try {
    read_status = reader.read(name, cloud);
  } catch (const std::exception& e) {  // PCL's header reader throws std::out_of_range on some lines
    throw std::runtime_error(name + ": PCL cannot read the file (" + e.what() + "): the file is corrupt");
  }
  if (read_status < 0)
    throw std::runtime_error(name + ": the point data does not match the header (" +
                             std::to_string(header.points) + " points, DATA " + header.data +
                             "): the file is truncated or corrupt");

  const FieldReader x = field(cloud, one("x")), y = field(cloud, one("y")), z = field(cloud, one("z"));
  const FieldReader intensity = field(cloud, one("intensity"));
  const FieldReader ring = field(cloud, kRingNames);
  const FieldReader time = field(cloud, kTimeNames);
  const FieldReader instance = field(cloud, one("instance"));
  const FieldReader label = field(cloud, one("label"));
  // Integer time fields (Ouster `t`, nebula `time_stamp`) count nanoseconds.
  const double time_scale = time.is_float() ? 1.0 : 1e-9;

  Scan scan;
  scan.has_ring = ring.present();
  scan.has_time = time.present();
  const std::size_t n = std::size_t(cloud.width) * cloud.height;
  scan.points.reserve(n);
  std::vector<double> seconds;
  if (time.present()) seconds.reserve(n);
  if (instance.present()) {
    scan.instance.reserve(n);
    scan.label.reserve(n);
  }
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t* rec = cloud.data.data() + i * cloud.point_step;
    ScanPoint p;
    p.x = float(x.at(rec));
    p.y = float(y.at(rec));
    p.z = float(z.at(rec));
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z)) {
      ++scan.dropped_non_finite;
      continue;
    }
    if (intensity.present()) p.intensity = finite_or_zero(intensity.at(rec));
    if (ring.present()) p.ring = clamp_to<std::uint16_t>(ring.at(rec));
    if (time.present()) {
      const double t = time.at(rec) * time_scale;
      seconds.push_back(std::isfinite(t) ? t : 0.0);
    }
    scan.points.push_back(p);
    if (instance.present()) {
      scan.instance.push_back(clamp_to<std::int32_t>(instance.at(rec)));
      scan.label.push_back(label.present() ? clamp_to<std::uint8_t>(label.at(rec)) : 0);
    }
  }
  set_relative_times(seconds, scan.points);
  return scan;
}

}  // namespace pnlidar::pcd
