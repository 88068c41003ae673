#include "ros1_bag_records.hpp"

#include <cstring>
#include <stdexcept>

#include <bzlib.h>
#include <roslz4/lz4s.h>

namespace pnlidar::velodyne::bag {

std::uint32_t u32(const std::uint8_t* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

const std::string& Fields::at(const std::string& k) const {
  auto it = values.find(k);
  if (it == values.end()) throw std::runtime_error("a record header has no field '" + k + "'");
  return it->second;
}

std::uint8_t Fields::op() const {
  const std::string& v = at("op");
  if (v.size() != 1) throw std::runtime_error("a record header's op is not one byte");
  return std::uint8_t(v[0]);
}

std::uint32_t Fields::u32_of(const std::string& k) const {
  const std::string& v = at(k);
  if (v.size() != 4) throw std::runtime_error("a record header's '" + k + "' is not 4 bytes");
  return u32(reinterpret_cast<const std::uint8_t*>(v.data()));
}

std::uint64_t Fields::u64_of(const std::string& k) const {
  const std::string& v = at(k);
  if (v.size() != 8) throw std::runtime_error("a record header's '" + k + "' is not 8 bytes");
  std::uint64_t x;
  std::memcpy(&x, v.data(), 8);
  return x;
}

double Fields::time_of(const std::string& k) const {
  const std::string& v = at(k);
  if (v.size() != 8) throw std::runtime_error("a record header's '" + k + "' is not 8 bytes");
  const auto* b = reinterpret_cast<const std::uint8_t*>(v.data());
  return double(u32(b)) + double(u32(b + 4)) * 1e-9;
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

std::optional<Record> record_at(std::span<const std::uint8_t> bytes, std::size_t pos) {
  if (pos > bytes.size() || bytes.size() - pos < 4) return std::nullopt;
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

Connection connection_of(const Fields& fields, std::span<const std::uint8_t> data) {
  const Fields c = parse_fields(data);  // the connection header: topic, type, md5sum, ...
  return {fields.at("topic"), c.has("type") ? c.at("type") : std::string()};
}

bool index_record_consistent(const Fields& f, std::uint8_t op, std::uint64_t data_size) {
  if (op == kIndexData) return f.u32_of("ver") == 1 && std::uint64_t(f.u32_of("count")) * 12 == data_size;
  if (op == kChunkInfo) return f.u32_of("ver") == 1 && std::uint64_t(f.u32_of("count")) * 8 == data_size;
  return true;
}

void decompress(const std::string& compression, std::span<const std::uint8_t> compressed, std::uint32_t size,
                std::vector<std::uint8_t>& out, const std::string& where) {
  out.resize(size);
  unsigned int got = size;
  int rc = -1;
  // Both libraries take non-const pointers but only read their input.
  auto* in = const_cast<char*>(reinterpret_cast<const char*>(compressed.data()));
  if (compression == "lz4")
    rc = roslz4_buffToBuffDecompress(in, unsigned(compressed.size()), reinterpret_cast<char*>(out.data()), &got);
  else if (compression == "bz2")
    rc = BZ2_bzBuffToBuffDecompress(reinterpret_cast<char*>(out.data()), &got, in, unsigned(compressed.size()), 0, 0);
  else
    throw std::runtime_error(where + " has the unknown compression '" + compression + "'");
  if (rc != 0 || got != size) throw std::runtime_error("a " + compression + " " + where + " does not decompress");
}

}  // namespace pnlidar::velodyne::bag
