// The text header of OctoMap binary trees (.bt), and checks of .bt bytes before OctoMap's
// reader sees them. Private to module map. OctoMap's reader trusts its input (it recurses as
// deep as the data says and allocates what it declares), so FromBinary only hands it node
// data that passed these checks.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <string_view>

#include "core/status.h"

namespace affmap::map_internal {

/// Most .bt bytes FromBinary reads.
inline constexpr size_t kMaxBtBytes = 64u << 20;
/// Most memory the tree read from a .bt file may take, as estimated from its node structure
/// (kBtBytesPerNode per node plus kBtBytesPerInnerNode per node with children, heap overhead
/// included): about 16 million nodes of a typical map.
inline constexpr uint64_t kMaxBtTreeBytes = 512ull << 20;
inline constexpr uint64_t kBtBytesPerNode = 32;
inline constexpr uint64_t kBtBytesPerInnerNode = 80;

/// The header of a .bt file as OcTree::writeBinary writes it.
struct BtHeader {
  std::string id;           ///< tree type, "OcTree"
  uint64_t num_nodes = 0;   ///< "size": nodes in the tree
  double resolution_m = 0;  ///< "res"
  size_t data_offset = 0;   ///< where the node bits start
};

/// Parses the text header: the "# Octomap OcTree binary file" line, then comment lines and
/// "id", "size", "res" lines up to "data". kInvalidArgument when malformed.
Result<BtHeader> ParseBtHeader(std::string_view bytes);

/// Walks the node bits (2 bits per child, depth first, as OctoMap writes them): no node below
/// the leaf depth, no inner node without children, exactly the declared number of nodes and
/// no bytes left over. kInvalidArgument otherwise, kTooLarge over kMaxBtTreeBytes.
Status CheckBtData(std::string_view data, uint64_t declared_nodes);

/// The header OcTree::writeBinaryConst writes, byte for byte (it is written here because
/// liboctomap is built with debug output: its writeBinaryConst prints to stderr each time).
std::string BtHeaderText(uint64_t num_nodes, double resolution_m);

}  // namespace affmap::map_internal
