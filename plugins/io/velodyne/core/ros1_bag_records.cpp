#include "ros1_bag_records.hpp"

#include <algorithm>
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

namespace {

// bz2 decompressed in steps into a buffer that grows with what actually comes out, up to
// `size`: a corrupt chunk that claims a gigabyte costs what its data holds, not what it claims.
// Returns the bytes produced, or -1 when the data is not one whole bz2 stream.
long long bz2_decompress(std::span<const std::uint8_t> in, std::uint32_t size, std::vector<std::uint8_t>& out) {
  bz_stream s{};
  if (BZ2_bzDecompressInit(&s, 0, 0) != BZ_OK) return -1;
  s.next_in = const_cast<char*>(reinterpret_cast<const char*>(in.data()));  // bzlib only reads it
  s.avail_in = unsigned(in.size());
  // One byte beyond the claim: a stream of exactly `size` bytes ends with room to spare, a
  // longer one fills it.
  const std::size_t cap = std::size_t(size) + 1;
  out.resize(std::min<std::size_t>(cap, std::max<std::size_t>(4 * in.size(), 1 << 16)));
  std::size_t produced = 0;
  int rc = BZ_OK;
  while (rc == BZ_OK) {
    if (produced == out.size()) {
      if (out.size() == cap) break;  // more than it claims
      out.resize(std::min<std::size_t>(cap, 2 * out.size()));
    }
    s.next_out = reinterpret_cast<char*>(out.data() + produced);
    s.avail_out = unsigned(out.size() - produced);
    rc = BZ2_bzDecompress(&s);
    produced = out.size() - s.avail_out;
    if (rc == BZ_OK && s.avail_in == 0 && s.avail_out > 0) rc = BZ_DATA_ERROR;  // ends before its stream does
  }
  BZ2_bzDecompressEnd(&s);
  return rc == BZ_STREAM_END ? (long long)produced : -1;
}

}  // namespace

void decompress(const std::string& compression, std::span<const std::uint8_t> compressed, std::uint32_t size,
                std::vector<std::uint8_t>& out, const std::string& where) {
  long long got = -1;
  if (compression == "lz4") {
    // LZ4 holds at most about 255 bytes for each compressed byte: a larger claim is corrupt,
    // and allocating it would be the damage.
    if (std::uint64_t(size) > 256 * std::uint64_t(compressed.size()) + 65536)
      throw std::runtime_error("a lz4 " + where + " claims " + std::to_string(size) + " bytes from " +
                               std::to_string(compressed.size()) + ": more than lz4 can hold");
    out.resize(size);
    unsigned int n = size;
    auto* in = const_cast<char*>(reinterpret_cast<const char*>(compressed.data()));  // roslz4 only reads it
    if (roslz4_buffToBuffDecompress(in, unsigned(compressed.size()), reinterpret_cast<char*>(out.data()), &n) == 0)
      got = n;
  } else if (compression == "bz2") {
    got = bz2_decompress(compressed, size, out);
  } else {
    throw std::runtime_error(where + " has the unknown compression '" + compression + "'");
  }
  if (got != (long long)size) throw std::runtime_error("a " + compression + " " + where + " does not decompress");
  out.resize(size);
}

}  // namespace pnlidar::velodyne::bag
