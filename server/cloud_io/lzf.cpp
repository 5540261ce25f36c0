#include "cloud_io/lzf.h"

#include <algorithm>
#include <cstring>
#include <new>
#include <string>

namespace affmap {
namespace {

// The stream is a sequence of chunks, each starting with a control byte:
//   000LLLLL                       a literal run of L+1 bytes follows;
//   LLLooooo [LLLLLLLL] oooooooo   a back reference: copy len+2 bytes starting offset+1 bytes
//                                  before the output end (len 7 takes an extra length byte).
constexpr uint32_t kMaxLiteralRun = 32;
constexpr uint32_t kMaxOffset = 1u << 13;          // 13 offset bits
constexpr uint32_t kShortLengthLimit = 7;          // len field value meaning "extra byte follows"
constexpr uint32_t kMaxMatchLength = 7 + 255 + 2;  // longest back reference, in bytes
constexpr uint32_t kMinMatchLength = 3;
constexpr int kHashBits = 14;
constexpr size_t kMaxExpansion = kMaxMatchLength / 3 + 1;  // 3 stream bytes give 264 bytes

constexpr size_t kBlock = 16;
constexpr size_t kCopySlack = kBlock;

/// Copies length bytes in whole 16-byte blocks, writing up to 15 bytes past dst + length. Safe
/// for an overlapping source at least 16 bytes behind dst: each block reads what earlier blocks
/// wrote, as a byte-by-byte copy would.
void CopyBlocks(uint8_t* dst, const uint8_t* src, size_t length) {
  for (size_t i = 0; i < length; i += kBlock) std::memcpy(dst + i, src + i, kBlock);
}

Status CorruptStream(size_t position, const std::string& what) {
  return Status(ErrorCode::kInvalidArgument,
                "corrupt LZF stream at byte " + std::to_string(position) + ": " + what);
}

uint32_t HashOfThreeBytes(const uint8_t* p) {
  const uint32_t v = (uint32_t{p[0]} << 16) | (uint32_t{p[1]} << 8) | p[2];
  return ((v * 2654435761u) >> (32 - kHashBits)) & ((1u << kHashBits) - 1);
}

void AppendLiterals(std::span<const uint8_t> literals, std::vector<uint8_t>& out) {
  while (!literals.empty()) {
    const size_t run = std::min<size_t>(literals.size(), kMaxLiteralRun);
    out.push_back(static_cast<uint8_t>(run - 1));
    out.insert(out.end(), literals.begin(), literals.begin() + static_cast<ptrdiff_t>(run));
    literals = literals.subspan(run);
  }
}

void AppendBackReference(uint32_t length, uint32_t offset, std::vector<uint8_t>& out) {
  const uint32_t len_field = length - 2;
  const auto offset_high = static_cast<uint8_t>(offset >> 8);
  if (len_field < kShortLengthLimit) {
    out.push_back(static_cast<uint8_t>((len_field << 5) | offset_high));
  } else {
    out.push_back(static_cast<uint8_t>((kShortLengthLimit << 5) | offset_high));
    out.push_back(static_cast<uint8_t>(len_field - kShortLengthLimit));
  }
  out.push_back(static_cast<uint8_t>(offset & 0xff));
}

size_t MatchLength(std::span<const uint8_t> in, size_t ref, size_t pos) {
  const size_t limit = std::min<size_t>(kMaxMatchLength, in.size() - pos);
  size_t length = 0;
  while (length < limit && in[ref + length] == in[pos + length]) ++length;
  return length;
}

Result<std::vector<uint8_t>> DecompressUnguarded(std::span<const uint8_t> in,
                                                 size_t expected_size) {
  // A stream cannot expand more than kMaxExpansion times: a short stream claiming a huge size
  // fails before a huge allocation.
  const size_t capacity = std::min(expected_size, in.size() * kMaxExpansion);
  // kCopySlack bytes past the end let short copies move whole 16-byte blocks.
  std::vector<uint8_t> out(capacity + kCopySlack);
  uint8_t* const begin = out.data();
  uint8_t* const end = begin + capacity;
  uint8_t* op = begin;
  size_t ip = 0;
  while (ip < in.size()) {
    const uint32_t ctrl = in[ip++];
    if (ctrl < kMaxLiteralRun) {
      const size_t run = ctrl + 1;
      if (run > in.size() - ip) return CorruptStream(ip, "literal run past the end of the input");
      if (run > static_cast<size_t>(end - op)) {
        return CorruptStream(ip, "expands beyond " + std::to_string(expected_size) + " bytes");
      }
      if (in.size() - ip >= kMaxLiteralRun) {
        CopyBlocks(op, in.data() + ip, run);  // may write up to 16 bytes past: the slack
      } else {
        std::memcpy(op, in.data() + ip, run);
      }
      op += run;
      ip += run;
      continue;
    }
    size_t length = ctrl >> 5;
    size_t offset = size_t{ctrl & 0x1f} << 8;
    if (length == kShortLengthLimit) {
      if (ip >= in.size()) return CorruptStream(ip, "back reference cut off");
      length += in[ip++];
    }
    if (ip >= in.size()) return CorruptStream(ip, "back reference cut off");
    offset += in[ip++];
    length += 2;
    if (offset + 1 > static_cast<size_t>(op - begin)) {
      return CorruptStream(ip, "back reference before the start of the output");
    }
    if (length > static_cast<size_t>(end - op)) {
      return CorruptStream(ip, "expands beyond " + std::to_string(expected_size) + " bytes");
    }
    const uint8_t* ref = op - offset - 1;
    if (offset + 1 >= kBlock) {
      CopyBlocks(op, ref, length);  // each block reads bytes written before it
      op += length;
    } else {
      // Byte by byte: the reference overlaps the bytes it produces (a run).
      for (size_t i = 0; i < length; ++i) *op++ = ref[i];
    }
  }
  const auto produced = static_cast<size_t>(op - begin);
  if (produced != expected_size) {
    return Status(ErrorCode::kInvalidArgument, "corrupt LZF stream: expands to " +
                                                   std::to_string(produced) + " bytes, expected " +
                                                   std::to_string(expected_size));
  }
  out.resize(produced);
  return out;
}

}  // namespace

Result<std::vector<uint8_t>> LzfDecompress(std::span<const uint8_t> in, size_t expected_size) {
  try {
    return DecompressUnguarded(in, expected_size);
  } catch (const std::bad_alloc&) {
    return Status(ErrorCode::kTooLarge, "out of memory decompressing LZF data");
  }
}

std::vector<uint8_t> LzfCompress(std::span<const uint8_t> in) {
  std::vector<uint8_t> out;
  out.reserve(in.size() + in.size() / kMaxLiteralRun + 1);
  // Last position + 1 where each 3-byte hash was seen; 0 means never.
  std::vector<size_t> last_seen(size_t{1} << kHashBits, 0);
  size_t literal_start = 0;
  size_t pos = 0;
  while (pos + kMinMatchLength <= in.size()) {
    const uint32_t hash = HashOfThreeBytes(&in[pos]);
    const size_t candidate = last_seen[hash];
    last_seen[hash] = pos + 1;
    if (candidate != 0 && pos - (candidate - 1) <= kMaxOffset) {
      const size_t ref = candidate - 1;
      const size_t length = MatchLength(in, ref, pos);
      if (length >= kMinMatchLength) {
        AppendLiterals(in.subspan(literal_start, pos - literal_start), out);
        AppendBackReference(static_cast<uint32_t>(length), static_cast<uint32_t>(pos - ref - 1),
                            out);
        pos += length;
        literal_start = pos;
        continue;
      }
    }
    ++pos;
  }
  AppendLiterals(in.subspan(literal_start), out);
  return out;
}

}  // namespace affmap
