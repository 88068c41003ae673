#pragma once

// A ROS 1 bag (format 2.0) read with our own record reader, which checks every length and
// position against the file (Debian's librosbag_storage trusts them: fuzzing made it read past
// its buffers and ask for gigabytes).
// - A bag whose index agrees with its records is read through the index, in time order, as
//   rosbag reads it; opening it reads only the records outside the chunks, and each chunk is
//   read (and decompressed) once, when its messages are reached.
// - A bag whose recording did not end (rosbag record killed, a disk that filled) has no index:
//   it is surveyed chunk by chunk and read in the order recorded, every complete message before
//   the cut. A compressed chunk cut short is lost whole, an uncompressed one is read up to its
//   last complete message.
// Chunks may be uncompressed (rosbag record's default), lz4 or bz2. Framework-free.

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

#include "ros1_bag_records.hpp"

namespace pnlidar::velodyne {

class Ros1BagScan {
 public:
  using Connection = bag::Connection;
  struct Topic {
    std::string name, datatype;
    std::uint64_t messages = 0;
  };
  struct Message {
    const Connection* connection = nullptr;
    double time = 0;
    std::span<const std::uint8_t> bytes;  // valid until the next call
  };

  // Surveys the file: connections, message counts, chunks, the index, where it is cut. Throws
  // std::runtime_error when it is not a version 2.0 bag.
  explicit Ros1BagScan(std::filesystem::path file);

  std::vector<Topic> topics() const;
  // Starts over with the messages of these topics.
  void select(const std::vector<std::string>& topics);
  // The next selected message; false at the end. Throws std::runtime_error where a chunk does
  // not decompress or the index points at no message.
  bool next(Message& out);

  // The byte offset of the first record that is cut short; nullopt for a file that is whole.
  std::optional<std::uint64_t> truncated_at() const { return truncated_at_; }
  // The file is whole and its index agrees with its records: the bag header's index position,
  // every chunk-info position and every index entry's connection. Such a bag is read through
  // its index (an entry that points at no message is found when its chunk is read).
  bool indexed() const { return indexed_; }

 private:
  struct Chunk {
    std::uint64_t pos = 0;                         // the chunk record, in the file
    std::uint64_t data_offset = 0, data_size = 0;  // its data, in the file
    std::string compression;
    std::uint32_t size = 0;                        // uncompressed
  };
  struct IndexEntry {
    double time = 0;
    std::uint32_t connection = 0, chunk = 0, offset = 0;  // offset: in the uncompressed chunk
  };
  struct TopRecord;
  void reset_survey();
  void survey(bool read_chunks);
  void decide_indexed();
  std::optional<TopRecord> read_top_record(std::uint64_t pos);
  bool survey_record(const TopRecord& r, bool read_chunks);
  bool survey_chunk(const TopRecord& r, bool read_chunks);
  void note_index_entries(const TopRecord& r);
  void read_data(const TopRecord& r);
  void survey_chunk_records(std::span<const std::uint8_t> records);
  void load_chunk(std::size_t k);
  bool next_indexed(Message& out);
  bool next_in_order(Message& out);
  bool is_selected(std::uint32_t connection) const;

  std::filesystem::path file_;
  std::ifstream in_;
  std::uint64_t file_size_ = 0;
  std::map<std::uint32_t, Connection> connections_;
  std::map<std::string, std::uint64_t> counts_;
  std::vector<Chunk> chunks_;
  std::vector<IndexEntry> index_;
  std::optional<std::uint64_t> truncated_at_;
  // What the index may be trusted for (see indexed()).
  std::uint64_t index_pos_ = 0;
  bool index_consistent_ = true, indexed_ = false;
  std::set<std::uint64_t> record_starts_, chunk_starts_;
  std::vector<std::uint8_t> head_;
  // Reading.
  std::set<std::uint32_t> selected_;
  std::vector<IndexEntry> plan_;  // indexed: the selected messages in time order
  std::size_t next_entry_ = 0;
  std::size_t chunk_ = 0, loaded_chunk_ = SIZE_MAX;
  std::vector<std::uint8_t> raw_, records_;
  std::size_t pos_ = 0;
};

}  // namespace pnlidar::velodyne
