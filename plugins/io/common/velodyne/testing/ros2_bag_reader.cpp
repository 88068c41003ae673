#include "ros2_bag_reader.hpp"

#include <cstring>
#include <memory>
#include <stdexcept>

#include <sqlite3.h>

namespace pnlidar::velodyne::testing {

namespace {

// CDR (little-endian encapsulation): primitives aligned to their size, counted from the end
// of the 4-byte encapsulation header.
class Cdr {
 public:
  Cdr(const std::uint8_t* p, std::size_t n) : p_(p), n_(n) {
    if (n < 4 || p[1] != 0x01) throw std::runtime_error("not little-endian CDR");
  }
  template <class T>
  T get() {
    align(sizeof(T));
    T v;
    std::memcpy(&v, take(sizeof(T)), sizeof(T));
    return v;
  }
  std::string string() {
    auto n = get<std::uint32_t>();  // includes the terminating NUL
    const auto* s = take(n);
    return std::string(reinterpret_cast<const char*>(s), n ? n - 1 : 0);
  }
  const std::uint8_t* take(std::size_t k) {
    if (pos_ + k > n_) throw std::runtime_error("CDR message cut short");
    const std::uint8_t* s = p_ + pos_;
    pos_ += k;
    return s;
  }

 private:
  void align(std::size_t a) {
    std::size_t off = pos_ - 4;
    pos_ += (a - off % a) % a;
  }
  const std::uint8_t* p_;
  std::size_t n_, pos_ = 4;
};

}  // namespace

std::vector<Ros2VelodyneScan> read_ros2_velodyne_scans(const std::filesystem::path& db3, const std::string& topic) {
  sqlite3* raw = nullptr;
  if (sqlite3_open_v2(db3.c_str(), &raw, SQLITE_OPEN_READONLY, nullptr) != SQLITE_OK) {
    std::string e = raw ? sqlite3_errmsg(raw) : "out of memory";
    sqlite3_close(raw);
    throw std::runtime_error(db3.string() + ": " + e);
  }
  std::unique_ptr<sqlite3, decltype(&sqlite3_close)> db(raw, sqlite3_close);
  const char* sql =
      "SELECT m.timestamp, m.data FROM messages m JOIN topics t ON m.topic_id = t.id "
      "WHERE t.name = ? ORDER BY m.timestamp";
  sqlite3_stmt* st = nullptr;
  if (sqlite3_prepare_v2(db.get(), sql, -1, &st, nullptr) != SQLITE_OK)
    throw std::runtime_error(db3.string() + ": " + sqlite3_errmsg(db.get()));
  std::unique_ptr<sqlite3_stmt, decltype(&sqlite3_finalize)> stmt(st, sqlite3_finalize);
  sqlite3_bind_text(st, 1, topic.c_str(), -1, SQLITE_TRANSIENT);
  std::vector<Ros2VelodyneScan> out;
  while (sqlite3_step(st) == SQLITE_ROW) {
    Ros2VelodyneScan scan;
    scan.bag_time_ns = sqlite3_column_int64(st, 0);
    const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(st, 1));
    Cdr cdr(blob, std::size_t(sqlite3_column_bytes(st, 1)));
    const auto sec = cdr.get<std::int32_t>();
    const auto nsec = cdr.get<std::uint32_t>();
    scan.stamp = sec + nsec * 1e-9;
    scan.frame_id = cdr.string();
    scan.packets.resize(cdr.get<std::uint32_t>());
    for (auto& p : scan.packets) {
      const auto s = cdr.get<std::int32_t>();
      const auto ns = cdr.get<std::uint32_t>();
      p.stamp = s + ns * 1e-9;
      std::memcpy(p.data.data(), cdr.take(p.data.size()), p.data.size());
    }
    out.push_back(std::move(scan));
  }
  return out;
}

}  // namespace pnlidar::velodyne::testing
