#include "map/bt_format.h"

#include <charconv>
#include <cmath>
#include <sstream>

namespace affmap::map_internal {
namespace {

constexpr std::string_view kMagicLine = "# Octomap OcTree binary file";
constexpr size_t kMaxHeaderBytes = 4096;
/// OctoMap trees have 16 levels below the root; leaves are at depth 16.
constexpr unsigned kTreeDepth = 16;

Status Invalid(std::string message) {
  return Status(ErrorCode::kInvalidArgument, "octomap .bt: " + std::move(message));
}

Status TooLarge() {
  return Status(ErrorCode::kTooLarge, "octomap .bt: the tree would take over " +
                                          std::to_string(kMaxBtTreeBytes >> 20) + " MiB");
}

template <typename T>
bool ParseNumber(std::string_view text, T& value) {
  const char* end = text.data() + text.size();
  auto [ptr, error] = std::from_chars(text.data(), end, value);
  return error == std::errc() && ptr == end;
}

/// Applies one header line ("id X", "size N", "res R"); false when it is none of them.
bool ApplyHeaderLine(std::string_view line, BtHeader& header, int& fields_seen) {
  const size_t space = line.find(' ');
  if (space == std::string_view::npos) return false;
  const std::string_view key = line.substr(0, space);
  const std::string_view value = line.substr(space + 1);
  if (key == "id" && !value.empty() && value.find(' ') == std::string_view::npos) {
    header.id = std::string(value);
    fields_seen |= 1;
    return true;
  }
  if (key == "size" && ParseNumber(value, header.num_nodes)) {
    fields_seen |= 2;
    return true;
  }
  if (key == "res" && ParseNumber(value, header.resolution_m)) {
    fields_seen |= 4;
    return true;
  }
  return false;
}

/// Depth-first walk of the node bits; depth is bounded by kTreeDepth, so is the recursion.
class BtWalker {
 public:
  explicit BtWalker(std::string_view data) : data_(data) {}

  Status Walk(unsigned depth) {
    if (data_.size() - offset_ < 2) return Invalid("node data ends early");
    const auto low = static_cast<uint8_t>(data_[offset_]);
    const auto high = static_cast<uint8_t>(data_[offset_ + 1]);
    offset_ += 2;
    const uint32_t bits = low | uint32_t{high} << 8;
    if (bits == 0 && depth > 0) return Invalid("an inner node without children");
    if (bits != 0) ++inner_nodes_;
    for (unsigned child = 0; child < 8; ++child) {
      if (((bits >> (2 * child)) & 3) != 0) ++nodes_;
    }
    if (nodes_ * kBtBytesPerNode + inner_nodes_ * kBtBytesPerInnerNode > kMaxBtTreeBytes) {
      return TooLarge();
    }
    for (unsigned child = 0; child < 8; ++child) {
      if (((bits >> (2 * child)) & 3) != 3) continue;
      if (depth + 1 >= kTreeDepth) return Invalid("inner node below the leaf level");
      Status status = Walk(depth + 1);
      if (!status.ok()) return status;
    }
    return Status::Ok();
  }
  uint64_t nodes() const { return nodes_; }
  size_t offset() const { return offset_; }

 private:
  std::string_view data_;
  size_t offset_ = 0;
  uint64_t nodes_ = 1;  // the root
  uint64_t inner_nodes_ = 0;
};

}  // namespace

Result<BtHeader> ParseBtHeader(std::string_view bytes) {
  BtHeader header;
  int fields_seen = 0;
  size_t at = 0;
  bool first = true;
  while (true) {
    const size_t newline = bytes.find('\n', at);
    if (newline == std::string_view::npos || newline >= kMaxHeaderBytes) {
      return Invalid("no \"data\" line in the first " + std::to_string(kMaxHeaderBytes) + " bytes");
    }
    std::string_view line = bytes.substr(at, newline - at);
    at = newline + 1;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (first) {
      if (!line.starts_with(kMagicLine)) return Invalid("not an OctoMap binary tree");
      first = false;
      continue;
    }
    if (line == "data") break;
    if (line.starts_with('#')) continue;
    if (!ApplyHeaderLine(line, header, fields_seen)) {
      return Invalid("unexpected header line \"" + std::string(line.substr(0, 40)) + "\"");
    }
  }
  if (fields_seen != 7) return Invalid("the header lacks id, size or res");
  if (header.id != "OcTree") return Invalid("tree type \"" + header.id + "\" is not OcTree");
  if (!std::isfinite(header.resolution_m) || header.resolution_m <= 0) {
    return Invalid("bad resolution");
  }
  header.data_offset = at;
  return header;
}

Status CheckBtData(std::string_view data, uint64_t declared_nodes) {
  if (declared_nodes > kMaxBtTreeBytes / kBtBytesPerNode) return TooLarge();
  if (declared_nodes == 0) {
    return data.empty() ? Status::Ok() : Invalid("node data in an empty tree");
  }
  BtWalker walker(data);
  Status status = walker.Walk(0);
  if (!status.ok()) return status;
  if (walker.offset() != data.size()) return Invalid("bytes after the node data");
  if (walker.nodes() != declared_nodes) {
    return Invalid("the header declares " + std::to_string(declared_nodes) + " nodes, the data " +
                   std::to_string(walker.nodes()));
  }
  return Status::Ok();
}

std::string BtHeaderText(uint64_t num_nodes, double resolution_m) {
  std::ostringstream out;  // the resolution as OctoMap's writer prints it (6 digits)
  out << kMagicLine
      << "\n# (feel free to add / change comments, but leave the first line as it is!)\n#\n"
      << "id OcTree\nsize " << num_nodes << "\nres " << resolution_m << "\ndata\n";
  return std::move(out).str();
}

}  // namespace affmap::map_internal
