#include "ros1_bag_scan.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>

#include <bzlib.h>
#include <roslz4/lz4s.h>

namespace pnlidar::velodyne {

namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;
constexpr std::uint8_t kMessageData = 0x02, kChunk = 0x05, kConnection = 0x07;

std::uint32_t u32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

// A record header: fields "name=value", each preceded by its length.
struct Fields {
  std::map<std::string, std::string> values;
  bool has(const std::string& k) const { return values.count(k) > 0; }
  const std::string& at(const std::string& k) const {
    auto it = values.find(k);
    if (it == values.end()) throw std::runtime_error("a record header has no field '" + k + "'");
    return it->second;
  }
  std::uint8_t op() const {
    const std::string& v = at("op");
    if (v.size() != 1) throw std::runtime_error("a record header's op is not one byte");
    return std::uint8_t(v[0]);
  }
  std::uint32_t u32_of(const std::string& k) const {
    const std::string& v = at(k);
    if (v.size() != 4) throw std::runtime_error("a record header's '" + k + "' is not 4 bytes");
    return u32(reinterpret_cast<const std::uint8_t*>(v.data()));
  }
};

Fields parse_fields(std::span<const std::uint8_t> h) {
  Fields f;
  std::size_t i = 0;
  while (i + 4 <= h.size()) {
    const std::uint32_t n = u32(h.data() + i);
    i += 4;
    if (n > h.size() - i) throw std::runtime_error("a record header field runs past its header");
    const std::string field(reinterpret_cast<const char*>(h.data() + i), n);
    i += n;
    const auto eq = field.find('=');
    if (eq == std::string::npos) throw std::runtime_error("a record header field has no '='");
    f.values[field.substr(0, eq)] = field.substr(eq + 1);
  }
  return f;
}

// One record in `bytes` at `pos`: its header fields and data; nullopt when it is cut short.
struct Record {
  Fields fields;
  std::span<const std::uint8_t> data;
  std::size_t end = 0;
};
std::optional<Record> record_at(std::span<const std::uint8_t> bytes, std::size_t pos) {
  if (bytes.size() - pos < 4) return std::nullopt;
  const std::uint32_t hlen = u32(bytes.data() + pos);
  if (bytes.size() - pos - 4 < std::uint64_t(hlen) + 4) return std::nullopt;
  Record r;
  r.fields = parse_fields(bytes.subspan(pos + 4, hlen));
  const std::size_t data_at = pos + 4 + hlen + 4;
  const std::uint32_t dlen = u32(bytes.data() + pos + 4 + hlen);
  if (bytes.size() - data_at < dlen) return std::nullopt;
  r.data = bytes.subspan(data_at, dlen);
  r.end = data_at + dlen;
  return r;
}

Ros1BagScan::Connection connection_of(const Record& r) {
  const Fields c = parse_fields(r.data);  // the connection header: topic, type, md5sum, ...
  return {r.fields.at("topic"), c.has("type") ? c.at("type") : std::string()};
}

}  // namespace

Ros1BagScan::Ros1BagScan(std::filesystem::path file) : file_(std::move(file)) {
  in_.open(file_, std::ios::binary);
  if (!in_) throw std::runtime_error("cannot open the file");
  file_size_ = std::filesystem::file_size(file_);
  char magic[kMagicSize];
  if (!in_.read(magic, kMagicSize) || std::memcmp(magic, kMagic, kMagicSize) != 0)
    throw std::runtime_error("not a ROS 1 bag of version 2.0 (no '#ROSBAG V2.0' line)");
  survey();
  if (connections_.empty())
    throw std::runtime_error(truncated_at_ ? "it is cut short at byte " + std::to_string(*truncated_at_) +
                                                 ", before any message"
                                           : std::string("it holds no connection"));
}

// Walks the top-level records one by one, never holding more than one chunk.
void Ros1BagScan::survey() {
  std::uint64_t pos = kMagicSize;
  std::vector<std::uint8_t> head(8);
  while (pos < file_size_) {
    in_.seekg(std::streamoff(pos));
    std::uint32_t hlen = 0, dlen = 0;
    if (file_size_ - pos < 4 || !in_.read(reinterpret_cast<char*>(&hlen), 4) || file_size_ - pos - 4 < hlen + 4ull) {
      truncated_at_ = pos;
      return;
    }
    head.resize(hlen);
    in_.read(reinterpret_cast<char*>(head.data()), hlen);
    in_.read(reinterpret_cast<char*>(&dlen), 4);
    const Fields f = parse_fields(head);
    const std::uint64_t data_at = pos + 4 + hlen + 4, available = file_size_ - data_at;
    const bool cut = available < dlen;
    const std::uint8_t op = f.op();
    if (op == kChunk) {
      Chunk c{data_at, cut ? available : dlen, f.at("compression"), f.u32_of("size")};
      if (cut && c.compression != "none") {  // a compressed chunk cannot be read in part
        truncated_at_ = pos;
        return;
      }
      chunks_.push_back(c);
      if (!load_chunk(chunks_.size() - 1)) return;  // cut inside: load_chunk said where
      survey_records(records_);
      if (truncated_at_) return;
    } else if (op == kConnection && !cut) {
      raw_.resize(dlen);
      in_.read(reinterpret_cast<char*>(raw_.data()), dlen);
      Record r{f, raw_, 0};
      connections_.emplace(f.u32_of("conn"), connection_of(r));
    }
    if (cut) {
      if (op != kChunk) truncated_at_ = pos;
      return;
    }
    pos = data_at + dlen;
  }
}

// The records of one (decompressed) chunk: connections are learned, messages counted. A
// record cut short (an uncompressed chunk of a file cut short) ends the survey there.
void Ros1BagScan::survey_records(std::span<const std::uint8_t> records) {
  std::size_t pos = 0;
  while (pos < records.size()) {
    auto r = record_at(records, pos);
    if (!r) {
      truncated_at_ = chunks_.back().data_offset + pos;
      chunks_.back().data_size = pos;  // what reading may use
      return;
    }
    const std::uint8_t op = r->fields.op();
    if (op == kConnection) connections_.emplace(r->fields.u32_of("conn"), connection_of(*r));
    if (op == kMessageData) {
      auto c = connections_.find(r->fields.u32_of("conn"));
      if (c != connections_.end()) ++counts_[c->second.topic];
    }
    pos = r->end;
  }
}

// Reads chunk k's records into records_ (decompressed); false when it cannot be.
bool Ros1BagScan::load_chunk(std::size_t k) {
  const Chunk& c = chunks_[k];
  raw_.resize(c.data_size);
  in_.clear();
  in_.seekg(std::streamoff(c.data_offset));
  if (!in_.read(reinterpret_cast<char*>(raw_.data()), std::streamsize(c.data_size)))
    throw std::runtime_error("cannot read a chunk at byte " + std::to_string(c.data_offset));
  if (c.compression == "none") {
    records_.swap(raw_);
    return true;
  }
  records_.resize(c.size);
  unsigned int size = c.size;
  int rc = -1;
  if (c.compression == "lz4")
    rc = roslz4_buffToBuffDecompress(reinterpret_cast<char*>(raw_.data()), unsigned(raw_.size()),
                                     reinterpret_cast<char*>(records_.data()), &size);
  else if (c.compression == "bz2")
    rc = BZ2_bzBuffToBuffDecompress(reinterpret_cast<char*>(records_.data()), &size,
                                    reinterpret_cast<char*>(raw_.data()), unsigned(raw_.size()), 0, 0);
  else
    throw std::runtime_error("a chunk has the unknown compression '" + c.compression + "'");
  if (rc != 0 || size != c.size)
    throw std::runtime_error("a " + c.compression + " chunk at byte " + std::to_string(c.data_offset) +
                             " does not decompress");
  return true;
}

std::vector<Ros1BagScan::Topic> Ros1BagScan::topics() const {
  std::vector<Topic> out;
  for (const auto& [id, c] : connections_) {
    if (std::any_of(out.begin(), out.end(), [&](const Topic& t) { return t.name == c.topic; })) continue;
    auto n = counts_.find(c.topic);
    out.push_back({c.topic, c.datatype, n == counts_.end() ? 0 : n->second});
  }
  return out;
}

void Ros1BagScan::select(const std::vector<std::string>& topics) {
  selected_ = topics;
  chunk_ = 0;
  records_.clear();
  pos_ = 0;
}

bool Ros1BagScan::next(Message& out) {
  for (;;) {
    if (pos_ >= records_.size()) {
      if (chunk_ >= chunks_.size()) return false;
      load_chunk(chunk_++);
      pos_ = 0;
      continue;
    }
    auto r = record_at(records_, pos_);
    if (!r) {
      pos_ = records_.size();
      continue;
    }
    pos_ = r->end;
    if (r->fields.op() != kMessageData) continue;
    auto c = connections_.find(r->fields.u32_of("conn"));
    if (c == connections_.end()) continue;
    if (std::find(selected_.begin(), selected_.end(), c->second.topic) == selected_.end()) continue;
    const std::string& t = r->fields.at("time");
    if (t.size() != 8) throw std::runtime_error("a message's time is not 8 bytes");
    const auto* tb = reinterpret_cast<const std::uint8_t*>(t.data());
    out.connection = &c->second;
    out.time = double(u32(tb)) + double(u32(tb + 4)) * 1e-9;
    out.bytes = r->data;
    return true;
  }
}

}  // namespace pnlidar::velodyne
