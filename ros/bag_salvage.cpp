#include "ros/bag_salvage.hpp"

#include <bzlib.h>
#include <rosbag/bag.h>
#include <roslz4/lz4s.h>
#include <topic_tools/shape_shifter.h>

#include <cstring>
#include <fstream>
#include <map>
#include <stdexcept>

namespace dronebee::ros {
namespace {

// Bag format 2.0 (http://wiki.ros.org/Bags/Format/2.0): "#ROSBAG V2.0\n", then records
// <u32 header_len><header: fields <u32 len>name=value><u32 data_len><data>, little endian.
constexpr char kMagic[] = "#ROSBAG V2.0\n";
constexpr std::size_t kMagicSize = sizeof kMagic - 1;
constexpr std::uint8_t kOpMessage = 0x02, kOpIndex = 0x04, kOpChunk = 0x05, kOpChunkInfo = 0x06, kOpConnection = 0x07,
                       kOpBagHeader = 0x03;

using Fields = std::map<std::string, std::string>;

std::uint32_t u32(const char* p) {
  std::uint32_t v;
  std::memcpy(&v, p, 4);
  return v;
}

bool parseFields(const char* p, std::size_t len, Fields& out) {
  std::size_t i = 0;
  while (i < len) {
    if (len - i < 4) return false;
    const std::uint32_t n = u32(p + i);
    i += 4;
    if (n > len - i) return false;
    const char* f = p + i;
    const char* eq = static_cast<const char*>(std::memchr(f, '=', n));
    if (!eq) return false;
    out[std::string(f, eq)] = std::string(eq + 1, f + n);
    i += n;
  }
  return true;
}

struct Record {
  Fields header;
  std::uint8_t op = 0;
  std::size_t data = 0, data_len = 0, end = 0;
};
enum class Read { kWhole, kCut, kBad };

// The record at `pos` of buf[0, size): kCut when its data runs past `size` (its header is read).
Read readRecord(const char* buf, std::size_t size, std::size_t pos, Record& r) {
  if (size - pos < 4) return pos == size ? Read::kCut : Read::kBad;
  const std::uint32_t header_len = u32(buf + pos);
  if (header_len > size - pos - 4 || size - pos - 4 - header_len < 4) return Read::kCut;
  r.header.clear();
  if (!parseFields(buf + pos + 4, header_len, r.header)) return Read::kBad;
  auto op = r.header.find("op");
  if (op == r.header.end() || op->second.size() != 1) return Read::kBad;
  r.op = static_cast<std::uint8_t>(op->second[0]);
  r.data = pos + 8 + header_len;
  r.data_len = u32(buf + pos + 4 + header_len);
  r.end = r.data + r.data_len;
  return r.data_len > size - r.data ? Read::kCut : Read::kWhole;
}

struct Connection {
  std::string topic, datatype, md5sum, definition;
  bool latching = false;
};

class Salvager {
 public:
  explicit Salvager(SalvagedBag& out) : out_(out) {}

  // Connection and message records (a chunk's content); false at the first one not whole.
  bool readChunkContent(const char* buf, std::size_t size, std::size_t* consumed) {
    std::size_t pos = 0;
    Record r;
    while (pos < size) {
      if (readRecord(buf, size, pos, r) != Read::kWhole) {
        *consumed = pos;
        return false;
      }
      handle(buf, r);
      pos = r.end;
    }
    *consumed = pos;
    return true;
  }

  void handle(const char* buf, const Record& r) {
    if (r.op == kOpConnection) {
      Fields def;
      if (!parseFields(buf + r.data, r.data_len, def)) return;
      auto conn = r.header.find("conn");
      if (conn == r.header.end() || conn->second.size() != 4) return;
      Connection& c = connections_[u32(conn->second.data())];
      c.topic = r.header.count("topic") ? r.header.at("topic") : def["topic"];
      c.datatype = def["type"];
      c.md5sum = def["md5sum"];
      c.definition = def["message_definition"];
      c.latching = def["latching"] == "1";
    } else if (r.op == kOpMessage) {
      auto conn = r.header.find("conn");
      auto time = r.header.find("time");
      if (conn == r.header.end() || time == r.header.end() || conn->second.size() != 4 || time->second.size() != 8)
        return;
      auto c = connections_.find(u32(conn->second.data()));
      if (c == connections_.end()) return;
      const std::uint64_t stamp = u32(time->second.data()) * 1000000000ull + u32(time->second.data() + 4);
      out_.messages.push_back(SalvagedMessage{c->second.topic, c->second.datatype, c->second.md5sum,
                                              c->second.definition, stamp, std::string(buf + r.data, r.data_len),
                                              c->second.latching});
      out_.damage.last_stamp_ns = std::max(out_.damage.last_stamp_ns, stamp);
    }
  }

 private:
  SalvagedBag& out_;
  std::map<std::uint32_t, Connection> connections_;
};

bool decompress(const std::string& compression, const char* in, std::size_t in_len, std::string& out) {
  if (compression == "lz4") {
    unsigned int n = static_cast<unsigned int>(out.size());
    return roslz4_buffToBuffDecompress(const_cast<char*>(in), static_cast<unsigned int>(in_len), out.data(), &n) ==
               ROSLZ4_OK &&
           n == out.size();
  }
  if (compression == "bz2") {
    unsigned int n = static_cast<unsigned int>(out.size());
    return BZ2_bzBuffToBuffDecompress(out.data(), &n, const_cast<char*>(in), static_cast<unsigned int>(in_len), 0, 0) ==
               BZ_OK &&
           n == out.size();
  }
  return false;
}

}  // namespace

SalvagedBag salvageBag(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error(path + ": cannot open: " + std::strerror(errno));
  const std::string file((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  SalvagedBag out;
  BagDamage& d = out.damage;
  d.file_bytes = file.size();
  if (file.compare(0, kMagicSize, kMagic) != 0)
    throw std::runtime_error(path + ": not a rosbag (format 2.0): the file does not start with '#ROSBAG V2.0'");
  const char* buf = file.data();
  const std::size_t size = file.size();
  Salvager s(out);
  std::size_t pos = kMagicSize;
  d.readable_bytes = pos;
  Record r;
  for (;;) {
    const Read got = readRecord(buf, size, pos, r);
    if (got == Read::kBad) break;
    if (got == Read::kCut) {
      // A chunk cut short: uncompressed, its whole records count; compressed, it is lost.
      if (pos < size && r.op == kOpChunk && r.header["compression"] == "none") {
        std::size_t consumed = 0;
        s.readChunkContent(buf + r.data, size - r.data, &consumed);
        if (consumed > 0) d.readable_bytes = r.data + consumed;
        ++d.open_chunks;
      } else if (pos < size && r.op == kOpChunk) {
        ++d.lost_chunks;
      }
      break;
    }
    if (r.op == kOpChunk) {
      const std::string compression = r.header["compression"];
      const std::string& size_field = r.header["size"];
      const std::uint32_t uncompressed = size_field.size() == 4 ? u32(size_field.data()) : 0;
      if (r.data_len == 0 && uncompressed == 0) {
        // A chunk still being written when the writer died: rosbag fills in its sizes when it
        // closes it. Uncompressed, its records follow; compressed, they are not readable.
        if (compression != "none") {
          ++d.lost_chunks;
          break;
        }
        std::size_t consumed = 0;
        const bool all = s.readChunkContent(buf + r.data, size - r.data, &consumed);
        d.readable_bytes = r.data + consumed;
        ++d.open_chunks;
        if (!all) break;
        pos = r.data + consumed;
        continue;
      }
      std::size_t consumed = 0;
      if (compression == "none") {
        s.readChunkContent(buf + r.data, r.data_len, &consumed);
      } else {
        std::string plain(uncompressed, '\0');
        if (!decompress(compression, buf + r.data, r.data_len, plain)) {
          ++d.lost_chunks;
          break;
        }
        s.readChunkContent(plain.data(), plain.size(), &consumed);
      }
      ++d.chunks;
    } else if (r.op == kOpMessage || r.op == kOpConnection) {
      s.handle(buf, r);  // connection records after the chunks (the index section)
    } else if (r.op != kOpIndex && r.op != kOpChunkInfo && r.op != kOpBagHeader) {
      break;
    }
    pos = r.end;
    d.readable_bytes = pos;
  }
  d.messages = out.messages.size();
  return out;
}

void writeSalvagedBag(const SalvagedBag& salvaged, const std::string& out) {
  try {
    rosbag::Bag bag;
    bag.open(out, rosbag::bagmode::Write);
    bag.setCompression(rosbag::compression::LZ4);
    for (const SalvagedMessage& m : salvaged.messages) {
      topic_tools::ShapeShifter msg;
      msg.morph(m.md5sum, m.datatype, m.definition, m.latching ? "1" : "0");
      std::vector<std::uint8_t> bytes(m.data.begin(), m.data.end());
      ::ros::serialization::IStream stream(bytes.data(), static_cast<std::uint32_t>(bytes.size()));
      msg.read(stream);
      ::ros::Time t;
      t.fromNSec(m.stamp_ns);
      bag.write(m.topic, std::max(t, ::ros::TIME_MIN), msg);
    }
    bag.close();
  } catch (const std::exception& e) {
    throw std::runtime_error(out + ": cannot write the repaired bag: " + e.what());
  }
}

std::string repairHint(const std::string& path) {
  std::string fixed = path;
  if (fixed.size() > 4 && fixed.compare(fixed.size() - 4, 4, ".bag") == 0) fixed.resize(fixed.size() - 4);
  fixed += ".repaired.bag";
  return "to repair it, run `dronebee review " + path + " --recover " + fixed +
         "` (writes an indexed copy) or `rosbag reindex " + path + "` (in place, keeps the original as " +
         (path.size() > 4 && path.compare(path.size() - 4, 4, ".bag") == 0 ? path.substr(0, path.size() - 4) : path) +
         ".orig.bag; Debian package python3-rosbag)";
}

}  // namespace dronebee::ros
