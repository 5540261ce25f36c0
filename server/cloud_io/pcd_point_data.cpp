#include "cloud_io/pcd_point_data.h"

#include <algorithm>
#include <optional>
#include <string_view>

#include "cloud_io/lzf.h"

namespace affmap::cloud_io_internal {
namespace {

std::vector<FieldColumn> PointMajorColumns(const PcdHeader& header) {
  std::vector<FieldColumn> columns;
  size_t offset = 0;
  for (const PcdField& field : header.fields) {
    columns.push_back({offset, static_cast<size_t>(header.point_size_bytes)});
    offset += field.bytes_per_point();
  }
  return columns;
}

/// PCL stores binary_compressed field after field, leaving out "_" padding fields.
std::vector<FieldColumn> FieldMajorColumns(const PcdHeader& header, uint64_t* packed_size_bytes) {
  std::vector<FieldColumn> columns;
  uint64_t offset = 0;
  uint64_t packed_point = 0;
  for (const PcdField& field : header.fields) {
    if (field.name == "_") {
      columns.push_back({0, 0});  // never read: padding is skipped
      continue;
    }
    columns.push_back({static_cast<size_t>(offset), static_cast<size_t>(field.bytes_per_point())});
    offset += field.bytes_per_point() * header.points;
    packed_point += field.bytes_per_point();
  }
  *packed_size_bytes = packed_point * header.points;
  return columns;
}

Result<uint64_t> PointDataSize(const PcdHeader& header, uint64_t point_size,
                               const DecodeLimits& limits) {
  const std::optional<uint64_t> size = CheckedMultiply(header.points, point_size);
  if (!size || *size > limits.max_bytes) {
    return TooLarge("point data of " + std::to_string(header.points) + " points x " +
                    std::to_string(point_size) + " bytes exceeds max_bytes (" +
                    std::to_string(limits.max_bytes) + ")");
  }
  return *size;
}

/// Splits a line into words, stopping after max_words + 1 of them.
void SplitLineWords(std::string_view line, size_t max_words, std::vector<std::string_view>& words) {
  words.clear();
  size_t pos = 0;
  while (words.size() <= max_words) {
    const size_t start = line.find_first_not_of(" \t\r", pos);
    if (start == std::string_view::npos) return;
    size_t end = line.find_first_of(" \t\r", start);
    if (end == std::string_view::npos) end = line.size();
    words.push_back(line.substr(start, end - start));
    pos = end;
  }
}

/// An integer written for a float colour field is the bit pattern (PCL writes rgb that way).
bool IsIntegerText(std::string_view token) {
  return !token.empty() && token.find_first_not_of("0123456789") == std::string_view::npos;
}

Status StoreAsciiValue(std::string_view token, const PcdField& field, FieldRole role, size_t point,
                       uint8_t* destination) {
  const bool colour = role == FieldRole::kRgb || role == FieldRole::kRgba;
  if (colour && field.type_letter == 'F' && IsIntegerText(token)) {
    std::optional<double> bits = ParseScalarToken(token, ScalarType::kUint32);
    if (bits) {
      StoreScalar(*bits, ScalarType::kUint32, destination);
      return Status::Ok();
    }
  }
  const std::optional<double> value = ParseScalarToken(token, field.scalar);
  if (!value) {
    return Malformed("point " + std::to_string(point) + ": bad number " + Quoted(token) +
                     " for field " + field.name + " (TYPE " + field.type_letter + " SIZE " +
                     std::to_string(field.size_bytes) + ")");
  }
  StoreScalar(*value, field.scalar, destination);
  return Status::Ok();
}

Status StoreAsciiPoint(const std::vector<std::string_view>& words, const PcdHeader& header,
                       const std::vector<FieldRole>& roles, size_t point, uint8_t* destination) {
  size_t word = 0;
  for (size_t f = 0; f < header.fields.size(); ++f) {
    const PcdField& field = header.fields[f];
    for (uint32_t c = 0; c < field.count; ++c, ++word, destination += field.size_bytes) {
      if (roles[f] == FieldRole::kSkipped) continue;  // not read, so not checked either
      Status status = StoreAsciiValue(words[word], field, roles[f], point, destination);
      if (!status.ok()) return status;
    }
  }
  return Status::Ok();
}

size_t CountNonBlankLines(std::string_view text) {
  size_t count = 0;
  size_t pos = 0;
  while (pos < text.size()) {
    size_t newline = text.find('\n', pos);
    if (newline == std::string_view::npos) newline = text.size();
    if (!TrimSpace(text.substr(pos, newline - pos)).empty()) ++count;
    pos = newline + 1;
  }
  return count;
}

Result<PointData> ReadAsciiData(std::string_view text, const PcdHeader& header,
                                const std::vector<FieldRole>& roles, const DecodeLimits& limits,
                                std::vector<std::string>& warnings) {
  uint64_t values_per_point = 0;
  for (const PcdField& field : header.fields) values_per_point += field.count;
  // Every value takes at least one character and one separator: refuse before allocating.
  const std::optional<uint64_t> min_chars = CheckedMultiply(header.points, 2 * values_per_point);
  if (!min_chars || *min_chars > text.size() + 1) {
    return Malformed("truncated ascii data: " + std::to_string(text.size()) +
                     " bytes cannot hold POINTS " + std::to_string(header.points));
  }
  Result<uint64_t> size = PointDataSize(header, header.point_size_bytes, limits);
  if (!size.ok()) return size.status();
  PointData data;
  data.owned.resize(*size);
  std::vector<std::string_view> words;
  size_t pos = 0;
  for (size_t point = 0; point < header.points;) {
    if (pos >= text.size()) {
      return Malformed("truncated ascii data: POINTS says " + std::to_string(header.points) +
                       " but the data holds " + std::to_string(point));
    }
    size_t newline = text.find('\n', pos);
    if (newline == std::string_view::npos) newline = text.size();
    const std::string_view line = text.substr(pos, newline - pos);
    pos = newline + 1;
    SplitLineWords(line, values_per_point, words);
    if (words.empty()) continue;
    if (words.size() != values_per_point) {
      return Malformed("point " + std::to_string(point) + ": expected " +
                       std::to_string(values_per_point) + " values, found " +
                       (words.size() > values_per_point ? "more" : std::to_string(words.size())));
    }
    uint8_t* destination = data.owned.data() + point * header.point_size_bytes;
    if (Status status = StoreAsciiPoint(words, header, roles, point, destination); !status.ok()) {
      return status;
    }
    ++point;
  }
  if (pos < text.size()) {
    if (const size_t extra = CountNonBlankLines(text.substr(pos)); extra > 0) {
      warnings.push_back("the data holds " + std::to_string(extra) +
                         " more point line(s) than POINTS " + std::to_string(header.points) +
                         ": ignored");
    }
  }
  data.bytes = data.owned;
  data.columns = PointMajorColumns(header);
  return data;
}

/// PCL pads its files with zero bytes after the data; anything else there is worth a warning.
void WarnAboutTrailingBytes(std::span<const uint8_t> trailing, const char* after,
                            std::vector<std::string>& warnings) {
  if (std::all_of(trailing.begin(), trailing.end(), [](uint8_t b) { return b == 0; })) return;
  warnings.push_back(std::to_string(trailing.size()) + " bytes after the " + after + " ignored");
}

Result<PointData> ReadBinaryData(std::span<const uint8_t> bytes, const PcdHeader& header,
                                 const DecodeLimits& limits, std::vector<std::string>& warnings) {
  Result<uint64_t> size = PointDataSize(header, header.point_size_bytes, limits);
  if (!size.ok()) return size.status();
  if (bytes.size() < *size) {
    return Malformed("truncated binary data: " + std::to_string(header.points) + " points need " +
                     std::to_string(*size) + " bytes, found " + std::to_string(bytes.size()));
  }
  WarnAboutTrailingBytes(bytes.subspan(*size), "point data", warnings);
  PointData data;
  data.bytes = bytes.first(*size);
  data.columns = PointMajorColumns(header);
  return data;
}

Result<PointData> ReadCompressedData(std::span<const uint8_t> bytes, const PcdHeader& header,
                                     const DecodeLimits& limits,
                                     std::vector<std::string>& warnings) {
  uint64_t expected_size = 0;
  PointData data;
  data.columns = FieldMajorColumns(header, &expected_size);
  if (expected_size > limits.max_bytes) {
    return TooLarge("decompressed point data of " + std::to_string(expected_size) +
                    " bytes exceeds max_bytes (" + std::to_string(limits.max_bytes) + ")");
  }
  constexpr size_t kSizeWordsBytes = 8;
  if (bytes.size() < kSizeWordsBytes) {
    return Malformed("truncated binary_compressed data: the two size words are missing");
  }
  const uint32_t compressed_size = LoadBits32(bytes.data(), false);
  const uint32_t uncompressed_size = LoadBits32(bytes.data() + 4, false);
  const std::span<const uint8_t> payload = bytes.subspan(kSizeWordsBytes);
  if (compressed_size > payload.size()) {
    return Malformed("binary_compressed: compressed size " + std::to_string(compressed_size) +
                     " is larger than the " + std::to_string(payload.size()) +
                     " bytes present (truncated?)");
  }
  if (uncompressed_size != expected_size) {
    return Malformed("binary_compressed: uncompressed size " + std::to_string(uncompressed_size) +
                     " disagrees with the fields (POINTS x point size = " +
                     std::to_string(expected_size) + " bytes)");
  }
  WarnAboutTrailingBytes(payload.subspan(compressed_size), "compressed data", warnings);
  Result<std::vector<uint8_t>> decompressed =
      LzfDecompress(payload.first(compressed_size), expected_size);
  if (!decompressed.ok()) {
    return Malformed("binary_compressed: " + decompressed.status().message());
  }
  data.owned = std::move(decompressed.value());
  data.bytes = data.owned;
  return data;
}

}  // namespace

Result<PointData> ReadPcdPointData(std::span<const uint8_t> bytes, const PcdHeader& header,
                                   const std::vector<FieldRole>& roles, const DecodeLimits& limits,
                                   std::vector<std::string>& warnings) {
  const std::span<const uint8_t> body = bytes.subspan(header.data_offset_bytes);
  switch (header.data_kind) {
    case PcdDataKind::kAscii:
      return ReadAsciiData(AsText(body), header, roles, limits, warnings);
    case PcdDataKind::kBinary:
      return ReadBinaryData(body, header, limits, warnings);
    case PcdDataKind::kBinaryCompressed:
      return ReadCompressedData(body, header, limits, warnings);
  }
  return Status(ErrorCode::kInternal, "unknown PCD data kind");
}

}  // namespace affmap::cloud_io_internal
