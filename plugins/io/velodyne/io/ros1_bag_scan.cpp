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
constexpr std::uint8_t kMessageData = 0x02, kBagHeader = 0x03, kIndexData = 0x04, kChunk = 0x05, kChunkInfo = 0x06,
                        kConnection = 0x07;
// rosbag record cuts chunks at 768 KiB; a chunk that claims more than this is corrupt, and
// allocating what it claims would be the damage.
constexpr std::uint32_t kMaxChunkBytes = 1u << 30;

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
  std::uint64_t u64_of(const std::string& k) const {
    const std::string& v = at(k);
    if (v.size() != 8) throw std::runtime_error("a record header's '" + k + "' is not 8 bytes");
    std::uint64_t x;
    std::memcpy(&x, v.data(), 8);
    return x;
  }
};

// Whether an index record agrees with its own size: the counts of index and chunk-info
// records against their data (librosbag_storage reads as many entries as the count says).
bool index_record_consistent(const Fields& f, std::uint8_t op, std::uint64_t data_size) {
  if (op == kIndexData) return f.u32_of("ver") == 1 && std::uint64_t(f.u32_of("count")) * 12 == data_size;
  if (op == kChunkInfo) return f.u32_of("ver") == 1 && std::uint64_t(f.u32_of("count")) * 8 == data_size;
  return true;
}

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

// A record of the file itself (not inside a chunk): its header and where its data is.
struct Ros1BagScan::TopRecord {
  std::uint64_t pos = 0;
  Fields fields;
  std::uint64_t data_at = 0, data_size = 0;  // data_size: what the file holds of it
  bool cut = false;
};

// Walks the top-level records one by one, never holding more than one chunk. Whether the
// index can be trusted is decided here too: librosbag_storage follows its positions unchecked.
void Ros1BagScan::survey() {
  std::uint64_t pos = kMagicSize;
  while (pos < file_size_) {
    const std::optional<TopRecord> r = read_top_record(pos);
    if (!r) {
      truncated_at_ = pos;
      break;
    }
    record_starts_.insert(pos);
    if (!survey_record(*r)) break;
    pos = r->data_at + r->data_size;
  }
  index_sound_ = index_sound_ && !truncated_at_ && index_pos_ != 0 && record_starts_.count(index_pos_) > 0;
}

// The header of the record at `pos`; nullopt when the file ends before its data length.
std::optional<Ros1BagScan::TopRecord> Ros1BagScan::read_top_record(std::uint64_t pos) {
  in_.clear();
  in_.seekg(std::streamoff(pos));
  std::uint32_t hlen = 0, dlen = 0;
  if (file_size_ - pos < 4 || !in_.read(reinterpret_cast<char*>(&hlen), 4) || file_size_ - pos - 4 < hlen + 4ull)
    return std::nullopt;
  head_.resize(hlen);
  in_.read(reinterpret_cast<char*>(head_.data()), hlen);
  in_.read(reinterpret_cast<char*>(&dlen), 4);
  TopRecord r{pos, parse_fields(head_), pos + 4 + hlen + 4, dlen, false};
  const std::uint64_t available = file_size_ - r.data_at;
  r.cut = available < dlen;
  if (r.cut) r.data_size = available;
  return r;
}

// One top-level record; false when the survey ends at it (the file is cut short there).
bool Ros1BagScan::survey_record(const TopRecord& r) {
  const std::uint8_t op = r.fields.op();
  if (!r.cut && !index_record_consistent(r.fields, op, r.data_size)) index_sound_ = false;
  if (op == kBagHeader) {
    index_pos_ = r.fields.u64_of("index_pos");
  } else if (op == kChunk) {
    Chunk c{r.data_at, r.data_size, r.fields.at("compression"), r.fields.u32_of("size")};
    if (c.size > kMaxChunkBytes)
      throw std::runtime_error("a chunk at byte " + std::to_string(r.pos) + " claims " + std::to_string(c.size) +
                               " bytes uncompressed");
    if (r.cut && c.compression != "none") {  // a compressed chunk cannot be read in part
      truncated_at_ = r.pos;
      return false;
    }
    chunks_.push_back(c);
    chunk_starts_.insert(r.pos);
    load_chunk(chunks_.size() - 1);
    survey_records(records_);
    if (truncated_at_) return false;
  } else if (op == kConnection && !r.cut) {
    read_data(r);
    connections_.emplace(r.fields.u32_of("conn"), connection_of(Record{r.fields, raw_, 0}));
  } else if (op == kIndexData && !r.cut) {
    // Each entry (time, offset) must point at a record of the chunk just read.
    read_data(r);
    for (std::size_t k = 0; k + 12 <= raw_.size(); k += 12)
      if (!chunk_record_starts_.count(u32(raw_.data() + k + 8))) index_sound_ = false;
  } else if (op == kChunkInfo && !r.cut) {
    if (!chunk_starts_.count(r.fields.u64_of("chunk_pos"))) index_sound_ = false;
  }
  if (r.cut) {
    if (op != kChunk) truncated_at_ = r.pos;
    return false;
  }
  return true;
}

void Ros1BagScan::read_data(const TopRecord& r) {
  raw_.resize(r.data_size);
  in_.seekg(std::streamoff(r.data_at));
  if (!in_.read(reinterpret_cast<char*>(raw_.data()), std::streamsize(r.data_size)))
    throw std::runtime_error("cannot read the record at byte " + std::to_string(r.pos));
}

// The records of one (decompressed) chunk: connections are learned, messages counted. A
// record cut short (an uncompressed chunk of a file cut short) ends the survey there.
void Ros1BagScan::survey_records(std::span<const std::uint8_t> records) {
  std::size_t pos = 0;
  chunk_record_starts_.clear();
  while (pos < records.size()) {
    chunk_record_starts_.insert(pos);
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
  for (const auto& entry : connections_) {
    const auto& c = entry.second;  // not a structured binding: clang 15 cannot capture those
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
