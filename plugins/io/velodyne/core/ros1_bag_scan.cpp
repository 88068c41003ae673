#include "ros1_bag_scan.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <tuple>

namespace pnlidar::velodyne {

using namespace bag;

namespace {

constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::size_t kMagicSize = sizeof(kMagic) - 1;

std::string byte_text(std::uint64_t pos) { return "byte " + std::to_string(pos); }

}  // namespace

Ros1BagScan::Ros1BagScan(std::filesystem::path file) : file_(std::move(file)) {
  in_.open(file_, std::ios::binary);
  if (!in_) throw std::runtime_error("cannot open the file");
  file_size_ = std::filesystem::file_size(file_);
  char magic[kMagicSize];
  if (!in_.read(magic, kMagicSize) || std::memcmp(magic, kMagic, kMagicSize) != 0)
    throw std::runtime_error("not a ROS 1 bag of version 2.0 (no '#ROSBAG V2.0' line)");
  // The records outside the chunks first: for a whole, indexed bag they are all that is needed.
  survey(false);
  decide_indexed();
  if (!indexed_) {
    reset_survey();
    survey(true);
  }
  if (connections_.empty())
    throw std::runtime_error(truncated_at_ ? "it is cut short at " + byte_text(*truncated_at_) + ", before any message"
                                           : std::string("it holds no connection"));
}

// A record of the file itself (not inside a chunk): its header and where its data is.
struct Ros1BagScan::TopRecord {
  std::uint64_t pos = 0;
  Fields fields;
  std::uint64_t data_at = 0, data_size = 0;  // data_size: what the file holds of it
  bool cut = false;
};

void Ros1BagScan::reset_survey() {
  connections_.clear();
  counts_.clear();
  chunks_.clear();
  index_.clear();
  truncated_at_.reset();
  record_starts_.clear();
  chunk_starts_.clear();
}

// Walks the top-level records one by one, never holding more than one chunk; with
// `read_chunks`, the records inside each chunk too (a bag without an index has its connections
// and messages only there).
void Ros1BagScan::survey(bool read_chunks) {
  std::uint64_t pos = kMagicSize;
  while (pos < file_size_) {
    const std::optional<TopRecord> r = read_top_record(pos);
    if (!r) {
      truncated_at_ = pos;
      break;
    }
    record_starts_.insert(pos);
    if (!survey_record(*r, read_chunks)) break;
    pos = r->data_at + r->data_size;
  }
}

// Whether the index can be read: rosbag writes it, with a connection record for each
// connection, after the last chunk when the recording ends.
void Ros1BagScan::decide_indexed() {
  indexed_ = index_consistent_ && !truncated_at_ && index_pos_ != 0 && record_starts_.count(index_pos_) > 0;
  for (const IndexEntry& e : index_) {
    if (!indexed_) break;
    indexed_ = connections_.count(e.connection) > 0 && e.offset < chunks_[e.chunk].size;
  }
  if (!indexed_) return;
  for (const IndexEntry& e : index_) ++counts_[connections_.at(e.connection).topic];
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
bool Ros1BagScan::survey_record(const TopRecord& r, bool read_chunks) {
  const std::uint8_t op = r.fields.op();
  if (!r.cut && !index_record_consistent(r.fields, op, r.data_size)) index_consistent_ = false;
  if (op == kChunk) return survey_chunk(r, read_chunks);
  if (r.cut) {
    truncated_at_ = r.pos;
    return false;
  }
  if (op == kBagHeader) {
    index_pos_ = r.fields.u64_of("index_pos");
  } else if (op == kConnection) {
    read_data(r);
    connections_.emplace(r.fields.u32_of("conn"), connection_of(r.fields, raw_));
  } else if (op == kIndexData) {
    note_index_entries(r);
  } else if (op == kChunkInfo) {
    if (!chunk_starts_.count(r.fields.u64_of("chunk_pos"))) index_consistent_ = false;
  }
  return true;
}

bool Ros1BagScan::survey_chunk(const TopRecord& r, bool read_chunks) {
  Chunk c{r.pos, r.data_at, r.data_size, r.fields.at("compression"), r.fields.u32_of("size")};
  if (c.size > kMaxChunkBytes)
    throw std::runtime_error("a chunk at " + byte_text(r.pos) + " claims " + std::to_string(c.size) +
                             " bytes uncompressed");
  if (r.cut && (c.compression != "none" || !read_chunks)) {  // a compressed chunk cannot be read in part
    truncated_at_ = r.pos;
    return false;
  }
  chunks_.push_back(c);
  chunk_starts_.insert(r.pos);
  if (!read_chunks) return true;
  load_chunk(chunks_.size() - 1);
  survey_chunk_records(records_);
  if (r.cut && !truncated_at_) truncated_at_ = r.data_at + r.data_size;  // cut between two of its records
  return !truncated_at_;
}

// An index record follows its chunk: one entry (time, offset in the chunk) per message of
// one connection.
void Ros1BagScan::note_index_entries(const TopRecord& r) {
  if (chunks_.empty() || !index_record_consistent(r.fields, kIndexData, r.data_size)) {
    index_consistent_ = false;
    return;
  }
  read_data(r);
  const std::uint32_t connection = r.fields.u32_of("conn");
  const auto chunk = std::uint32_t(chunks_.size() - 1);
  for (std::size_t k = 0; k + 12 <= raw_.size(); k += 12) {
    const double time = double(u32(raw_.data() + k)) + double(u32(raw_.data() + k + 4)) * 1e-9;
    index_.push_back({time, connection, chunk, u32(raw_.data() + k + 8)});
  }
}

void Ros1BagScan::read_data(const TopRecord& r) {
  raw_.resize(r.data_size);
  in_.clear();
  in_.seekg(std::streamoff(r.data_at));
  if (!in_.read(reinterpret_cast<char*>(raw_.data()), std::streamsize(r.data_size)))
    throw std::runtime_error("cannot read the record at " + byte_text(r.pos));
}

// The records of one (decompressed) chunk: connections are learned, messages counted. A
// record cut short (an uncompressed chunk of a file cut short) ends the survey there.
void Ros1BagScan::survey_chunk_records(std::span<const std::uint8_t> records) {
  std::size_t pos = 0;
  while (pos < records.size()) {
    auto r = record_at(records, pos);
    if (!r) {
      truncated_at_ = chunks_.back().data_offset + pos;
      chunks_.back().data_size = pos;  // what reading may use
      return;
    }
    const std::uint8_t op = r->fields.op();
    if (op == kConnection) connections_.emplace(r->fields.u32_of("conn"), connection_of(r->fields, r->data));
    if (op == kMessageData) {
      auto c = connections_.find(r->fields.u32_of("conn"));
      if (c != connections_.end()) ++counts_[c->second.topic];
    }
    pos = r->end;
  }
}

// Reads chunk k's records into records_ (decompressed).
void Ros1BagScan::load_chunk(std::size_t k) {
  const Chunk& c = chunks_[k];
  loaded_chunk_ = k;
  raw_.resize(c.data_size);
  in_.clear();
  in_.seekg(std::streamoff(c.data_offset));
  if (!in_.read(reinterpret_cast<char*>(raw_.data()), std::streamsize(c.data_size)))
    throw std::runtime_error("cannot read the chunk at " + byte_text(c.pos));
  if (c.compression == "none")
    records_.swap(raw_);
  else
    decompress(c.compression, raw_, c.size, records_, "chunk at " + byte_text(c.pos));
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
  selected_.clear();
  for (const auto& entry : connections_)
    if (std::find(topics.begin(), topics.end(), entry.second.topic) != topics.end()) selected_.insert(entry.first);
  chunk_ = 0;
  loaded_chunk_ = SIZE_MAX;
  records_.clear();
  pos_ = 0;
  next_entry_ = 0;
  plan_.clear();
  if (!indexed_) return;
  for (const IndexEntry& e : index_)
    if (is_selected(e.connection)) plan_.push_back(e);
  // Time order, and the order recorded among messages of the same time.
  std::sort(plan_.begin(), plan_.end(), [](const IndexEntry& a, const IndexEntry& b) {
    return std::tie(a.time, a.chunk, a.offset) < std::tie(b.time, b.chunk, b.offset);
  });
}

bool Ros1BagScan::is_selected(std::uint32_t connection) const { return selected_.count(connection) > 0; }

bool Ros1BagScan::next(Message& out) { return indexed_ ? next_indexed(out) : next_in_order(out); }

bool Ros1BagScan::next_indexed(Message& out) {
  if (next_entry_ >= plan_.size()) return false;
  const IndexEntry& e = plan_[next_entry_++];
  if (loaded_chunk_ != e.chunk) load_chunk(e.chunk);
  auto r = record_at(records_, e.offset);
  if (!r || r->fields.op() != kMessageData || r->fields.u32_of("conn") != e.connection)
    throw std::runtime_error("the index points at byte " + std::to_string(e.offset) + " of the chunk at " +
                             byte_text(chunks_[e.chunk].pos) + ", where no message of its connection starts");
  out.connection = &connections_.at(e.connection);
  out.time = r->fields.time_of("time");
  out.bytes = r->data;
  return true;
}

bool Ros1BagScan::next_in_order(Message& out) {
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
    const std::uint32_t connection = r->fields.u32_of("conn");
    if (!is_selected(connection)) continue;
    out.connection = &connections_.at(connection);
    out.time = r->fields.time_of("time");
    out.bytes = r->data;
    return true;
  }
}

}  // namespace pnlidar::velodyne
