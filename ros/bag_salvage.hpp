#pragma once
// What a damaged bag still holds. A bag whose writer was killed has no index (rosbag refuses to
// open it: "bag unindexed"); a bag cut short (a full disk, a copy interrupted, `truncate`) has an
// index that points past its end. Both keep their complete chunks: salvageBag() reads the file
// record by record (bag format 2.0: chunks, their connection and message records; none, lz4 and
// bz2 compression) without the index, as `rosbag reindex` does, and writeSalvagedBag() writes
// them into a new, indexed bag. ROS-free header; rosbag is used inside.
#include <cstdint>
#include <string>
#include <vector>

namespace dronebee::ros {

struct SalvagedMessage {
  std::string topic, datatype, md5sum, definition;
  std::uint64_t stamp_ns = 0;  // the bag time
  std::string data;            // the serialized message
  bool latching = false;
};

/// What was found, and what could not be read.
struct BagDamage {
  std::string problem;               // why rosbag did not read it ("not indexed", its error message)
  std::uint64_t file_bytes = 0;      // size of the file
  std::uint64_t readable_bytes = 0;  // up to the end of the last whole record read
  std::uint64_t chunks = 0;          // whole chunks read
  std::uint64_t open_chunks = 0;     // a chunk still being written (uncompressed: read as far as it goes)
  std::uint64_t lost_chunks = 0;     // a compressed chunk cut short or unfinished: unreadable
  std::uint64_t messages = 0;
  std::uint64_t last_stamp_ns = 0;  // the latest bag time read
};

struct SalvagedBag {
  std::vector<SalvagedMessage> messages;  // in file order
  BagDamage damage;
};

/// Reads every whole record of a bag-format-2.0 file, ignoring its index. Throws
/// std::runtime_error (with the path) when the file cannot be read or is not a 2.0 bag.
SalvagedBag salvageBag(const std::string& path);

/// Writes `bag`'s messages into a new, indexed bag `out` (LZ4 chunks). Throws std::runtime_error.
void writeSalvagedBag(const SalvagedBag& bag, const std::string& out);

/// The commands that repair `path` in place or into a copy, as one sentence for a person.
std::string repairHint(const std::string& path);

}  // namespace dronebee::ros
