#pragma once

// A ROS 1 bag read record by record, without its index: for bags whose recording did not end
// (rosbag record killed, a disk that filled), which librosbag_storage refuses as unindexed.
// Every complete message before the cut is read, in the order it was recorded. Chunks may be
// uncompressed (rosbag record's default), lz4 or bz2; a compressed chunk cut short is lost
// whole, an uncompressed one is read up to its last complete message. Framework-free.
// Format: http://wiki.ros.org/Bags/Format/2.0

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <map>
#include <optional>
#include <set>
#include <span>
#include <string>
#include <vector>

namespace pnlidar::velodyne {

class Ros1BagScan {
 public:
  struct Connection {
    std::string topic, datatype;
  };
  struct Topic {
    std::string name, datatype;
    std::uint64_t messages = 0;
  };
  struct Message {
    const Connection* connection = nullptr;
    double time = 0;
    std::span<const std::uint8_t> bytes;  // valid until the next call
  };

  // Surveys the file: connections, message counts, chunks, where it is cut. Throws
  // std::runtime_error when it is not a version 2.0 bag.
  explicit Ros1BagScan(std::filesystem::path file);

  std::vector<Topic> topics() const;
  // Starts over with the messages of these topics.
  void select(const std::vector<std::string>& topics);
  bool next(Message& out);

  // The byte offset of the first record that is cut short; nullopt for a file that is
  // whole (but unindexed).
  std::optional<std::uint64_t> truncated_at() const { return truncated_at_; }
  // The file is whole and its index agrees with its records: the bag header's index position,
  // every chunk-info position and every index entry point at records that are there. Only
  // then may librosbag_storage read it.
  bool index_is_sound() const { return index_sound_; }

 private:
  struct Chunk {
    std::uint64_t data_offset = 0, data_size = 0;  // in the file
    std::string compression;
    std::uint32_t size = 0;                        // uncompressed
  };
  struct TopRecord;
  void survey();
  std::optional<TopRecord> read_top_record(std::uint64_t pos);
  bool survey_record(const TopRecord& r);
  void read_data(const TopRecord& r);
  void survey_records(std::span<const std::uint8_t> records);
  bool load_chunk(std::size_t k);

  std::filesystem::path file_;
  std::ifstream in_;
  std::uint64_t file_size_ = 0;
  std::map<std::uint32_t, Connection> connections_;
  std::map<std::string, std::uint64_t> counts_;
  std::vector<Chunk> chunks_;
  std::optional<std::uint64_t> truncated_at_;
  // What the index may be trusted for (see index_is_sound()).
  std::uint64_t index_pos_ = 0;
  bool index_sound_ = true;
  std::set<std::uint64_t> record_starts_, chunk_starts_, chunk_record_starts_;
  std::vector<std::uint8_t> head_;
  // Reading.
  std::vector<std::string> selected_;
  std::size_t chunk_ = 0;
  std::vector<std::uint8_t> raw_, records_;
  std::size_t pos_ = 0;
};

}  // namespace pnlidar::velodyne
