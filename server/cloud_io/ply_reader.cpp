#include "cloud_io/ply_reader.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <new>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "cloud_io/decode_common.h"
#include "cloud_io/ply_header.h"

namespace affmap {
namespace {

using namespace cloud_io_internal;

constexpr double kMaxListCount = 1e18;

/// The result of reading one value from a body.
enum class ReadOutcome { kOk, kEnd, kBadNumber };

/// Values of an ascii body, one whitespace-separated token each.
class AsciiValues {
 public:
  explicit AsciiValues(std::string_view text) : text_(text) {}

  ReadOutcome Next(ScalarType type, double& value) {
    const size_t start = text_.find_first_not_of(" \t\r\n", pos_);
    if (start == std::string_view::npos) return ReadOutcome::kEnd;
    size_t end = text_.find_first_of(" \t\r\n", start);
    if (end == std::string_view::npos) end = text_.size();
    last_token_ = text_.substr(start, end - start);
    pos_ = end;
    const std::optional<double> parsed = ParseScalarToken(last_token_, type);
    if (!parsed) return ReadOutcome::kBadNumber;
    value = *parsed;
    return ReadOutcome::kOk;
  }
  /// Skips count values of the type (a list's items).
  ReadOutcome Skip(ScalarType type, uint64_t count) {
    double ignored = 0;
    for (uint64_t i = 0; i < count; ++i) {
      if (ReadOutcome outcome = Next(type, ignored); outcome != ReadOutcome::kOk) return outcome;
    }
    return ReadOutcome::kOk;
  }
  size_t remaining_bytes() const { return text_.size() - pos_; }
  bool AtEnd() const { return text_.find_first_not_of(" \t\r\n", pos_) == std::string_view::npos; }
  std::string_view last_token() const { return last_token_; }

 private:
  std::string_view text_;
  size_t pos_ = 0;
  std::string_view last_token_;
};

/// Values of a binary body, in the file's byte order.
class BinaryValues {
 public:
  BinaryValues(std::span<const uint8_t> bytes, bool big_endian)
      : bytes_(bytes), big_endian_(big_endian) {}

  ReadOutcome Next(ScalarType type, double& value) {
    const size_t size = ScalarSizeBytes(type);
    if (size > remaining_bytes()) return ReadOutcome::kEnd;
    value = LoadScalar(bytes_.data() + pos_, type, big_endian_);
    pos_ += size;
    return ReadOutcome::kOk;
  }
  ReadOutcome Skip(ScalarType type, uint64_t count) {
    const std::optional<uint64_t> size = CheckedMultiply(count, ScalarSizeBytes(type));
    if (!size || *size > remaining_bytes()) return ReadOutcome::kEnd;
    pos_ += *size;
    return ReadOutcome::kOk;
  }
  size_t remaining_bytes() const { return bytes_.size() - pos_; }
  std::string_view last_token() const { return {}; }

 private:
  std::span<const uint8_t> bytes_;
  bool big_endian_;
  size_t pos_ = 0;
};

/// Which vertex properties feed the cloud: property indices, or empty.
struct VertexLayout {
  std::optional<size_t> x, y, z, nx, ny, nz, red, green, blue;
  bool has_normals() const { return nx && ny && nz; }
  bool has_colour() const { return red && green && blue; }
};

std::optional<size_t> PropertyIndex(const PlyElement& vertex, std::string_view name) {
  for (size_t i = 0; i < vertex.properties.size(); ++i) {
    if (vertex.properties[i].name == name && !vertex.properties[i].is_list) return i;
  }
  return std::nullopt;
}

Result<VertexLayout> LayoutOf(const PlyElement& vertex) {
  VertexLayout layout;
  layout.x = PropertyIndex(vertex, "x");
  layout.y = PropertyIndex(vertex, "y");
  layout.z = PropertyIndex(vertex, "z");
  if (!layout.x || !layout.y || !layout.z) return Malformed("no x y z properties in PLY vertex");
  layout.nx = PropertyIndex(vertex, "nx");
  layout.ny = PropertyIndex(vertex, "ny");
  layout.nz = PropertyIndex(vertex, "nz");
  layout.red = PropertyIndex(vertex, "red");
  layout.green = PropertyIndex(vertex, "green");
  layout.blue = PropertyIndex(vertex, "blue");
  return layout;
}

bool IsUsed(const VertexLayout& layout, size_t index) {
  auto is = [index](const std::optional<size_t>& slot) { return slot && *slot == index; };
  return is(layout.x) || is(layout.y) || is(layout.z) ||
         (layout.has_normals() && (is(layout.nx) || is(layout.ny) || is(layout.nz))) ||
         (layout.has_colour() && (is(layout.red) || is(layout.green) || is(layout.blue)));
}

uint32_t ColourChannel(double value, ScalarType type) {
  const double scaled = IsFloatType(type) ? value * 255.0 : value;
  if (!(scaled > 0)) return 0;  // also NaN
  return static_cast<uint32_t>(std::lround(std::min(scaled, 255.0)));
}

/// Stores one vertex's property values in the cloud.
void StoreVertex(const PlyElement& vertex, const VertexLayout& layout,
                 const std::vector<double>& values, size_t i, Cloud& cloud) {
  auto f = [&values](const std::optional<size_t>& slot) {
    return static_cast<float>(values[*slot]);
  };
  cloud.points[i] = {f(layout.x), f(layout.y), f(layout.z)};
  if (layout.has_normals()) cloud.normals[i] = {f(layout.nx), f(layout.ny), f(layout.nz)};
  if (layout.has_colour()) {
    auto channel = [&](const std::optional<size_t>& slot) {
      return ColourChannel(values[*slot], vertex.properties[*slot].type);
    };
    cloud.rgb[i] =
        (channel(layout.red) << 16) | (channel(layout.green) << 8) | channel(layout.blue);
  }
}

Status ItemError(ReadOutcome outcome, const PlyElement& element, uint64_t item,
                 std::string_view token) {
  const std::string where = "element " + element.name + " item " + std::to_string(item) + " of " +
                            std::to_string(element.count);
  if (outcome == ReadOutcome::kBadNumber)
    return Malformed("bad number " + Quoted(token) + " in " + where);
  return Malformed("truncated PLY data in " + where);
}

/// Reads one item's properties into values (NaN for lists, which are skipped).
template <typename Values>
ReadOutcome ReadItem(Values& source, const PlyElement& element, std::vector<double>& values) {
  for (size_t p = 0; p < element.properties.size(); ++p) {
    const PlyProperty& property = element.properties[p];
    ReadOutcome outcome = ReadOutcome::kOk;
    if (!property.is_list) {
      outcome = source.Next(property.type, values[p]);
    } else {
      double count = 0;
      outcome = source.Next(property.count_type, count);
      // Negative counts are malformed; absurd ones cannot fit the data (and must not overflow).
      if (outcome == ReadOutcome::kOk && count < 0) outcome = ReadOutcome::kBadNumber;
      if (outcome == ReadOutcome::kOk && count > kMaxListCount) outcome = ReadOutcome::kEnd;
      if (outcome == ReadOutcome::kOk)
        outcome = source.Skip(property.type, static_cast<uint64_t>(count));
      values[p] = std::numeric_limits<double>::quiet_NaN();
    }
    if (outcome != ReadOutcome::kOk) return outcome;
  }
  return ReadOutcome::kOk;
}

/// Fewest body bytes one item of the element can take.
uint64_t MinItemBytes(const PlyElement& element, bool ascii) {
  uint64_t bytes = 0;
  for (const PlyProperty& property : element.properties) {
    bytes += ascii ? 2 : ScalarSizeBytes(property.is_list ? property.count_type : property.type);
  }
  return bytes;
}

/// Reads (vertex) or skips (other) all items of an element.
template <typename Values>
Status ReadElement(Values& source, const PlyElement& element, bool ascii, Cloud* cloud) {
  std::optional<VertexLayout> layout;
  if (cloud) {
    Result<VertexLayout> found = LayoutOf(element);
    if (!found.ok()) return found.status();
    layout = *found;
  }
  if (element.properties.empty()) return Status::Ok();
  const std::optional<uint64_t> min_bytes =
      CheckedMultiply(element.count, MinItemBytes(element, ascii));
  if (!min_bytes || *min_bytes > source.remaining_bytes() + (ascii ? 1 : 0)) {
    return Malformed("truncated PLY data: " + std::to_string(source.remaining_bytes()) +
                     " bytes cannot hold " + std::to_string(element.count) + " items of element " +
                     element.name);
  }
  if (cloud) {
    cloud->points.resize(element.count);
    if (layout->has_normals()) cloud->normals.resize(element.count);
    if (layout->has_colour()) cloud->rgb.resize(element.count);
  }
  std::vector<double> values(element.properties.size());
  for (uint64_t item = 0; item < element.count; ++item) {
    if (ReadOutcome outcome = ReadItem(source, element, values); outcome != ReadOutcome::kOk) {
      return ItemError(outcome, element, item, source.last_token());
    }
    if (cloud) StoreVertex(element, *layout, values, item, *cloud);
  }
  return Status::Ok();
}

Status CheckAsciiEnd(const AsciiValues& source) {
  if (source.AtEnd()) return Status::Ok();
  return Malformed("PLY ascii data holds more values than the header declares (wrong counts?)");
}

template <typename Values>
Status ReadBody(Values& source, const PlyHeader& header, DecodedCloud& decoded) {
  const bool ascii = header.encoding == PlyEncoding::kAscii;
  bool vertex_seen = false;
  for (const PlyElement& element : header.elements) {
    const bool is_vertex = element.name == "vertex";
    vertex_seen = vertex_seen || is_vertex;
    if (!is_vertex) {
      decoded.info.skipped_elements.push_back(element.name + " (" + std::to_string(element.count) +
                                              ")");
    }
    Status status = ReadElement(source, element, ascii, is_vertex ? &decoded.cloud : nullptr);
    if (!status.ok()) return status;
  }
  if (!vertex_seen) return Malformed("no vertex element in the PLY header (no x y z)");
  return Status::Ok();
}

CloudInfo InfoOfHeader(const PlyHeader& header) {
  CloudInfo info;
  info.format = CloudFormat::kPly;
  info.version = header.version;
  info.encoding = header.encoding_name;
  for (const PlyElement& element : header.elements) {
    if (element.name != "vertex") continue;
    Result<VertexLayout> layout = LayoutOf(element);
    for (size_t i = 0; i < element.properties.size(); ++i) {
      const PlyProperty& p = element.properties[i];
      const auto size = static_cast<uint32_t>(p.is_list ? 0 : ScalarSizeBytes(p.type));
      info.fields.push_back({p.name, p.is_list ? "list " + p.type_name : p.type_name, size,
                             p.is_list ? 0u : 1u, layout.ok() && IsUsed(*layout, i)});
    }
  }
  return info;
}

Result<DecodedCloud> DecodePlyUnguarded(std::span<const uint8_t> bytes,
                                        const DecodeLimits& limits) {
  if (bytes.empty()) return Malformed("empty input");
  Result<PlyHeader> header = ParsePlyHeader(bytes, limits);
  if (!header.ok()) return header.status();
  DecodedCloud decoded;
  decoded.info = InfoOfHeader(*header);
  const std::span<const uint8_t> body = bytes.subspan(header->data_offset_bytes);
  if (header->encoding == PlyEncoding::kAscii) {
    AsciiValues source(AsText(body));
    if (Status status = ReadBody(source, *header, decoded); !status.ok()) return status;
    if (Status status = CheckAsciiEnd(source); !status.ok()) return status;
  } else {
    BinaryValues source(body, header->encoding == PlyEncoding::kBinaryBigEndian);
    if (Status status = ReadBody(source, *header, decoded); !status.ok()) return status;
    if (source.remaining_bytes() > 0) {
      decoded.info.warnings.push_back(std::to_string(source.remaining_bytes()) +
                                      " bytes after the last element ignored");
    }
  }
  decoded.cloud.width = static_cast<uint32_t>(decoded.cloud.points.size());
  decoded.cloud.height = 1;
  return FinishDecodedCloud(std::move(decoded));
}

}  // namespace

bool LooksLikePly(std::span<const uint8_t> bytes) { return LooksLikePlyHeader(bytes); }

Result<DecodedCloud> DecodePly(std::span<const uint8_t> bytes, const DecodeLimits& limits) {
  try {
    return DecodePlyUnguarded(bytes, limits);
  } catch (const std::bad_alloc&) {
    return TooLarge("out of memory decoding the PLY data");
  } catch (const std::exception& error) {
    return Status(ErrorCode::kInternal, std::string("PLY decoding failed: ") + error.what());
  }
}

}  // namespace affmap
