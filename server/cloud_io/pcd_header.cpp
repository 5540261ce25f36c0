#include "cloud_io/pcd_header.h"

#include <algorithm>
#include <array>
#include <limits>
#include <map>
#include <optional>
#include <string_view>

namespace affmap::cloud_io_internal {
namespace {

constexpr std::array<std::string_view, 11> kPcdKeywords = {
    "VERSION", "FIELDS", "COLUMNS",   "SIZE",   "TYPE", "COUNT",
    "WIDTH",   "HEIGHT", "VIEWPOINT", "POINTS", "DATA"};

bool IsPcdKeyword(std::string_view word) {
  return std::find(kPcdKeywords.begin(), kPcdKeywords.end(), word) != kPcdKeywords.end();
}

/// The header lines by keyword, before any checking, and where the data starts.
struct RawPcdHeader {
  std::map<std::string, std::vector<std::string_view>, std::less<>> values_by_keyword;
  std::string data_kind_name;
  size_t data_offset_bytes = 0;
  std::vector<std::string> warnings;

  const std::vector<std::string_view>* Find(std::string_view keyword) const {
    auto it = values_by_keyword.find(keyword);
    return it == values_by_keyword.end() ? nullptr : &it->second;
  }
};

/// One line of text and where the next one starts.
struct TextLine {
  std::string_view text;
  size_t next_offset = 0;
};

TextLine LineAt(std::string_view text, size_t offset) {
  const size_t newline = text.find('\n', offset);
  if (newline == std::string_view::npos) return {text.substr(offset), text.size()};
  return {text.substr(offset, newline - offset), newline + 1};
}

bool IsBlankOrComment(std::string_view line) {
  const std::string_view trimmed = TrimSpace(line);
  return trimmed.empty() || trimmed.front() == '#';
}

size_t OffsetIn(std::string_view whole, std::string_view part) {
  return static_cast<size_t>(part.data() - whole.data());
}

/// Reads the DATA line: its kind, and where the data starts (on the same line when the first
/// ascii point is glued to it, as in some real files).
Status ReadDataLine(std::string_view text, const TextLine& line, RawPcdHeader& raw) {
  const std::vector<std::string_view> words = SplitWords(line.text);
  if (words.size() < 2) return Malformed("PCD DATA line names no encoding");
  const std::string_view kind = words[1];
  raw.data_offset_bytes = line.next_offset;
  if (kind == "binary" || kind == "binary_compressed" || kind == "ascii") {
    raw.data_kind_name = std::string(kind);
    if (kind == "ascii" && words.size() > 2) {
      raw.data_offset_bytes = OffsetIn(text, words[2]);
      raw.warnings.push_back("the first point is on the DATA line");
    }
    return Status::Ok();
  }
  if (kind.starts_with("ascii")) {
    raw.data_kind_name = "ascii";
    raw.data_offset_bytes = OffsetIn(text, kind) + std::string_view("ascii").size();
    raw.warnings.push_back("the DATA line has no line break: the first point is glued to it");
    return Status::Ok();
  }
  return Unsupported("unknown PCD DATA kind " + Quoted(kind) +
                     " (expected ascii, binary or binary_compressed)");
}

Status AddHeaderLine(const std::vector<std::string_view>& words, RawPcdHeader& raw) {
  std::string keyword(words[0]);
  if (keyword == "COLUMNS") keyword = "FIELDS";  // the name in VERSION .5 files
  if (!IsPcdKeyword(keyword)) {
    raw.warnings.push_back("ignored unknown header line starting " + Quoted(words[0]));
    return Status::Ok();
  }
  if (raw.Find(keyword)) return Malformed("PCD header has two " + keyword + " lines");
  raw.values_by_keyword[keyword].assign(words.begin() + 1, words.end());
  return Status::Ok();
}

Result<RawPcdHeader> ReadRawHeader(std::string_view text, const DecodeLimits& limits) {
  RawPcdHeader raw;
  size_t offset = 0;
  while (offset < text.size()) {
    const TextLine line = LineAt(text, offset);
    if (line.next_offset > limits.max_header_bytes) break;
    offset = line.next_offset;
    if (IsBlankOrComment(line.text)) continue;
    const std::vector<std::string_view> words = SplitWords(line.text);
    if (words[0] == "DATA") {
      if (Status status = ReadDataLine(text, line, raw); !status.ok()) return status;
      return raw;
    }
    if (Status status = AddHeaderLine(words, raw); !status.ok()) return status;
  }
  if (offset < text.size()) {
    return TooLarge("PCD header longer than max_header_bytes (" +
                    std::to_string(limits.max_header_bytes) + ") without a DATA line");
  }
  return Malformed("PCD header has no DATA line (truncated header?)");
}

Result<ScalarType> PcdScalarType(char letter, uint64_t size_bytes) {
  if (letter == 'F' && size_bytes == 4) return ScalarType::kFloat32;
  if (letter == 'F' && size_bytes == 8) return ScalarType::kFloat64;
  if (letter == 'I' || letter == 'U') {
    const bool is_signed = letter == 'I';
    switch (size_bytes) {
      case 1:
        return is_signed ? ScalarType::kInt8 : ScalarType::kUint8;
      case 2:
        return is_signed ? ScalarType::kInt16 : ScalarType::kUint16;
      case 4:
        return is_signed ? ScalarType::kInt32 : ScalarType::kUint32;
      case 8:
        return is_signed ? ScalarType::kInt64 : ScalarType::kUint64;
      default:
        break;
    }
  }
  return Malformed("TYPE " + std::string(1, letter) + " with SIZE " + std::to_string(size_bytes) +
                   " is not a PCD type (F 4/8, I or U 1/2/4/8)");
}

/// The values of a per-field line (SIZE, TYPE, COUNT), or fallback repeated when it is absent.
Result<std::vector<std::string_view>> PerFieldValues(const RawPcdHeader& raw,
                                                     std::string_view keyword,
                                                     std::string_view fallback, size_t fields,
                                                     std::vector<std::string>& warnings) {
  const std::vector<std::string_view>* values = raw.Find(keyword);
  if (!values) {
    if (keyword != "COUNT") {
      warnings.push_back("no " + std::string(keyword) + " line: assumed " + std::string(fallback));
    }
    return std::vector<std::string_view>(fields, fallback);
  }
  if (values->size() != fields) {
    return Malformed(std::string(keyword) + " lists " + std::to_string(values->size()) +
                     " values for " + std::to_string(fields) + " FIELDS");
  }
  return *values;
}

Result<PcdField> MakeField(std::string_view name, std::string_view size, std::string_view type,
                           std::string_view count) {
  PcdField field;
  field.name = std::string(name);
  const std::optional<uint64_t> size_bytes = ParseUnsigned(size);
  const std::optional<uint64_t> count_value = ParseUnsigned(count);
  if (!size_bytes) return Malformed("field " + field.name + ": bad SIZE " + Quoted(size));
  if (type.size() != 1) return Malformed("field " + field.name + ": bad TYPE " + Quoted(type));
  if (!count_value || *count_value == 0 || *count_value > std::numeric_limits<uint32_t>::max()) {
    return Malformed("field " + field.name + ": bad COUNT " + Quoted(count));
  }
  Result<ScalarType> scalar = PcdScalarType(type[0], *size_bytes);
  if (!scalar.ok()) return Malformed("field " + field.name + ": " + scalar.status().message());
  field.type_letter = type[0];
  field.size_bytes = static_cast<uint32_t>(*size_bytes);
  field.count = static_cast<uint32_t>(*count_value);
  field.scalar = *scalar;
  return field;
}

Status ReadFields(const RawPcdHeader& raw, const DecodeLimits& limits, PcdHeader& header) {
  const std::vector<std::string_view>* names = raw.Find("FIELDS");
  if (!names || names->empty()) return Malformed("PCD header has no FIELDS line");
  const size_t n = names->size();
  auto sizes = PerFieldValues(raw, "SIZE", "4", n, header.warnings);
  auto types = PerFieldValues(raw, "TYPE", "F", n, header.warnings);
  auto counts = PerFieldValues(raw, "COUNT", "1", n, header.warnings);
  for (const auto* values : {&sizes, &types, &counts}) {
    if (!values->ok()) return values->status();
  }
  uint64_t point_size = 0;
  for (size_t i = 0; i < n; ++i) {
    Result<PcdField> field = MakeField((*names)[i], (*sizes)[i], (*types)[i], (*counts)[i]);
    if (!field.ok()) return field.status();
    const std::optional<uint64_t> sum = CheckedAdd(point_size, field->bytes_per_point());
    if (!sum || *sum > limits.max_bytes) {
      return TooLarge("PCD point size (SIZE x COUNT over all fields) exceeds max_bytes");
    }
    point_size = *sum;
    header.fields.push_back(std::move(field.value()));
  }
  header.point_size_bytes = point_size;
  return Status::Ok();
}

/// The single unsigned value of a WIDTH, HEIGHT or POINTS line, if the line is present.
Result<std::optional<uint64_t>> CountLine(const RawPcdHeader& raw, std::string_view keyword,
                                          const DecodeLimits& limits) {
  const std::vector<std::string_view>* values = raw.Find(keyword);
  if (!values) return std::optional<uint64_t>();
  const std::optional<uint64_t> value =
      values->size() == 1 ? ParseUnsigned(values->front()) : std::nullopt;
  if (!value) {
    return Malformed("bad " + std::string(keyword) + " line: expected one unsigned integer");
  }
  if (*value > limits.max_points) {
    return TooLarge(std::string(keyword) + " " + std::to_string(*value) + " exceeds max_points (" +
                    std::to_string(limits.max_points) + ")");
  }
  return value;
}

Status ReadShape(const RawPcdHeader& raw, const DecodeLimits& limits, PcdHeader& header) {
  auto width = CountLine(raw, "WIDTH", limits);
  auto height = CountLine(raw, "HEIGHT", limits);
  auto points = CountLine(raw, "POINTS", limits);
  for (const auto* line : {&width, &height, &points}) {
    if (!line->ok()) return line->status();
  }
  if (!width->has_value() && height->has_value())
    return Malformed("PCD header has HEIGHT but no WIDTH");
  if (!width->has_value() && !points->has_value()) {
    return Malformed("PCD header has neither WIDTH nor POINTS");
  }
  const uint64_t w = width->has_value() ? **width : **points;
  const uint64_t h = height->value_or(1);
  const std::optional<uint64_t> grid = CheckedMultiply(w, h);
  if (!grid || *grid > limits.max_points) {
    return TooLarge("WIDTH " + std::to_string(w) + " x HEIGHT " + std::to_string(h) +
                    " exceeds max_points (" + std::to_string(limits.max_points) + ")");
  }
  const uint64_t n = points->value_or(*grid);
  if (n != *grid) {
    return Malformed("POINTS " + std::to_string(n) + " disagrees with WIDTH " + std::to_string(w) +
                     " x HEIGHT " + std::to_string(h) + " = " + std::to_string(*grid));
  }
  // max_points is far below 2^32 in practice; a larger limit must still fit the Cloud.
  if (w > std::numeric_limits<uint32_t>::max() || h > std::numeric_limits<uint32_t>::max()) {
    return TooLarge("WIDTH or HEIGHT does not fit 32 bits");
  }
  header.width = static_cast<uint32_t>(w);
  header.height = static_cast<uint32_t>(h);
  header.points = n;
  return Status::Ok();
}

Status ReadVersion(const RawPcdHeader& raw, PcdHeader& header) {
  const std::vector<std::string_view>* values = raw.Find("VERSION");
  if (!values) {
    header.warnings.push_back("no VERSION line: read as 0.7");
    return Status::Ok();
  }
  static constexpr std::array<std::string_view, 6> kKnown = {".5", ".6", ".7", "0.5", "0.6", "0.7"};
  const std::string_view version = values->empty() ? std::string_view() : values->front();
  if (values->size() != 1 || std::find(kKnown.begin(), kKnown.end(), version) == kKnown.end()) {
    return Unsupported("PCD VERSION " + Quoted(version) + " is not read (expected .5, .6 or .7)");
  }
  header.version = std::string(version);
  return Status::Ok();
}

std::string JoinWords(const std::vector<std::string_view>& words) {
  std::string joined;
  for (std::string_view word : words) {
    if (!joined.empty()) joined += ' ';
    joined += word;
  }
  return joined;
}

}  // namespace

bool LooksLikePcdHeader(std::span<const uint8_t> bytes) {
  const std::string_view text = AsText(bytes);
  size_t offset = 0;
  while (offset < text.size()) {
    const TextLine line = LineAt(text, offset);
    offset = line.next_offset;
    if (IsBlankOrComment(line.text)) continue;
    const std::string_view trimmed = TrimSpace(line.text);
    return IsPcdKeyword(trimmed.substr(0, trimmed.find_first_of(" \t")));
  }
  return false;
}

Result<PcdHeader> ParsePcdHeader(std::span<const uint8_t> bytes, const DecodeLimits& limits) {
  Result<RawPcdHeader> raw = ReadRawHeader(AsText(bytes), limits);
  if (!raw.ok()) return raw.status();
  PcdHeader header;
  header.warnings = raw->warnings;
  if (Status status = ReadVersion(*raw, header); !status.ok()) return status;
  if (Status status = ReadFields(*raw, limits, header); !status.ok()) return status;
  if (Status status = ReadShape(*raw, limits, header); !status.ok()) return status;
  if (const auto* viewpoint = raw->Find("VIEWPOINT")) header.viewpoint = JoinWords(*viewpoint);
  header.data_kind_name = raw->data_kind_name;
  header.data_kind = raw->data_kind_name == "ascii"    ? PcdDataKind::kAscii
                     : raw->data_kind_name == "binary" ? PcdDataKind::kBinary
                                                       : PcdDataKind::kBinaryCompressed;
  header.data_offset_bytes = raw->data_offset_bytes;
  return header;
}

}  // namespace affmap::cloud_io_internal
