#include "cloud_io/ply_header.h"

#include <array>
#include <optional>
#include <string_view>
#include <utility>

namespace affmap::cloud_io_internal {
namespace {

std::optional<ScalarType> PlyScalarType(std::string_view name) {
  static constexpr std::array<std::pair<std::string_view, ScalarType>, 16> kTypes = {{
      {"char", ScalarType::kInt8},
      {"uchar", ScalarType::kUint8},
      {"short", ScalarType::kInt16},
      {"ushort", ScalarType::kUint16},
      {"int", ScalarType::kInt32},
      {"uint", ScalarType::kUint32},
      {"float", ScalarType::kFloat32},
      {"double", ScalarType::kFloat64},
      {"int8", ScalarType::kInt8},
      {"uint8", ScalarType::kUint8},
      {"int16", ScalarType::kInt16},
      {"uint16", ScalarType::kUint16},
      {"int32", ScalarType::kInt32},
      {"uint32", ScalarType::kUint32},
      {"float32", ScalarType::kFloat32},
      {"float64", ScalarType::kFloat64},
  }};
  for (const auto& [type_name, type] : kTypes) {
    if (type_name == name) return type;
  }
  return std::nullopt;
}

Result<ScalarType> KnownType(std::string_view name) {
  std::optional<ScalarType> type = PlyScalarType(name);
  if (!type) return Malformed("unknown PLY property type " + Quoted(name));
  return *type;
}

Status ReadFormatLine(const std::vector<std::string_view>& words, PlyHeader& header) {
  if (words.size() != 3) return Malformed("bad PLY format line (expected: format KIND 1.0)");
  const std::string_view kind = words[1];
  if (kind == "ascii") {
    header.encoding = PlyEncoding::kAscii;
  } else if (kind == "binary_little_endian") {
    header.encoding = PlyEncoding::kBinaryLittleEndian;
  } else if (kind == "binary_big_endian") {
    header.encoding = PlyEncoding::kBinaryBigEndian;
  } else {
    return Unsupported("unknown PLY format " + Quoted(kind));
  }
  if (words[2] != "1.0") return Unsupported("PLY version " + Quoted(words[2]) + " (expected 1.0)");
  header.encoding_name = std::string(kind);
  header.version = std::string(words[2]);
  return Status::Ok();
}

Status ReadElementLine(const std::vector<std::string_view>& words, PlyHeader& header) {
  const std::optional<uint64_t> count = words.size() == 3 ? ParseUnsigned(words[2]) : std::nullopt;
  if (!count) return Malformed("bad PLY element line (expected: element NAME COUNT)");
  for (const PlyElement& element : header.elements) {
    if (element.name == words[1])
      return Malformed("PLY header has two elements " + Quoted(words[1]));
  }
  header.elements.push_back({std::string(words[1]), *count, {}});
  return Status::Ok();
}

Result<PlyProperty> MakeProperty(const std::vector<std::string_view>& words) {
  PlyProperty property;
  if (words.size() == 5 && words[1] == "list") {
    Result<ScalarType> count_type = KnownType(words[2]);
    Result<ScalarType> item_type = KnownType(words[3]);
    if (!count_type.ok()) return count_type.status();
    if (!item_type.ok()) return item_type.status();
    if (IsFloatType(*count_type)) return Malformed("PLY list count type must be an integer type");
    property = {std::string(words[4]), std::string(words[3]), *item_type, true, *count_type};
    return property;
  }
  if (words.size() != 3) return Malformed("bad PLY property line (expected: property TYPE NAME)");
  Result<ScalarType> type = KnownType(words[1]);
  if (!type.ok()) return type.status();
  property = {std::string(words[2]), std::string(words[1]), *type, false, ScalarType::kUint8};
  return property;
}

Status ReadPropertyLine(const std::vector<std::string_view>& words, PlyHeader& header) {
  if (header.elements.empty()) return Malformed("PLY property line before any element line");
  Result<PlyProperty> property = MakeProperty(words);
  if (!property.ok()) return property.status();
  PlyElement& element = header.elements.back();
  for (const PlyProperty& existing : element.properties) {
    if (existing.name == property->name) {
      return Malformed("element " + element.name + " has two properties " + Quoted(existing.name));
    }
  }
  element.properties.push_back(std::move(property.value()));
  return Status::Ok();
}

Status ReadHeaderLine(const std::vector<std::string_view>& words, PlyHeader& header) {
  const std::string_view keyword = words[0];
  if (keyword == "comment" || keyword == "obj_info") return Status::Ok();
  if (keyword == "format") return ReadFormatLine(words, header);
  if (keyword == "element") return ReadElementLine(words, header);
  if (keyword == "property") return ReadPropertyLine(words, header);
  return Malformed("unknown PLY header line starting " + Quoted(keyword));
}

Status CheckHeader(const PlyHeader& header, const DecodeLimits& limits) {
  if (header.encoding_name.empty()) return Malformed("PLY header has no format line");
  for (const PlyElement& element : header.elements) {
    if (element.name == "vertex" && element.count > limits.max_points) {
      return TooLarge("PLY vertex count " + std::to_string(element.count) +
                      " exceeds max_points (" + std::to_string(limits.max_points) + ")");
    }
  }
  return Status::Ok();
}

}  // namespace

bool LooksLikePlyHeader(std::span<const uint8_t> bytes) {
  const std::string_view text = AsText(bytes);
  return text.starts_with("ply\n") || text.starts_with("ply\r\n");
}

Result<PlyHeader> ParsePlyHeader(std::span<const uint8_t> bytes, const DecodeLimits& limits) {
  const std::string_view text = AsText(bytes);
  if (!LooksLikePlyHeader(bytes)) return Malformed("not a PLY file: no 'ply' first line");
  PlyHeader header;
  size_t offset = text.find('\n') + 1;
  while (offset < text.size()) {
    const size_t newline = text.find('\n', offset);
    if (newline == std::string_view::npos) break;
    if (newline >= limits.max_header_bytes) {
      return TooLarge("PLY header longer than max_header_bytes (" +
                      std::to_string(limits.max_header_bytes) + ")");
    }
    const std::vector<std::string_view> words = SplitWords(text.substr(offset, newline - offset));
    offset = newline + 1;
    if (words.empty()) continue;
    if (words[0] == "end_header") {
      header.data_offset_bytes = offset;
      if (Status status = CheckHeader(header, limits); !status.ok()) return status;
      return header;
    }
    if (Status status = ReadHeaderLine(words, header); !status.ok()) return status;
  }
  return Malformed("PLY header has no end_header line (truncated header?)");
}

}  // namespace affmap::cloud_io_internal
