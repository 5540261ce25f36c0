#include "cloud_io/cloud_decode.h"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <new>
#include <system_error>
#include <utility>

#include "cloud_io/decode_common.h"
#include "cloud_io/pcd_reader.h"
#include "cloud_io/ply_reader.h"

namespace affmap {
namespace {

using namespace cloud_io_internal;

bool IsAllWhitespace(std::span<const uint8_t> bytes) {
  return AsText(bytes).find_first_not_of(" \t\r\n") == std::string_view::npos;
}

Status WithFileName(const std::filesystem::path& path, const Status& status) {
  return Status(status.code(), path.filename().string() + ": " + status.message());
}

/// The whole file, refused before reading when it is over max_bytes.
Result<std::vector<uint8_t>> ReadFileBytes(const std::filesystem::path& path,
                                           const DecodeLimits& limits) {
  std::error_code error;
  const std::filesystem::file_status status = std::filesystem::status(path, error);
  if (!std::filesystem::exists(status)) {
    return Status(ErrorCode::kNotFound, "no such file: " + path.string());
  }
  if (!std::filesystem::is_regular_file(status)) {
    return Status(ErrorCode::kIo, "not a regular file: " + path.string());
  }
  const uintmax_t size = std::filesystem::file_size(path, error);
  if (error) return Status(ErrorCode::kIo, "cannot stat " + path.string() + ": " + error.message());
  if (size > limits.max_bytes) {
    return TooLarge(path.filename().string() + " is " + std::to_string(size) +
                    " bytes, over max_bytes (" + std::to_string(limits.max_bytes) + ")");
  }
  std::vector<uint8_t> bytes(static_cast<size_t>(size));
  std::ifstream file(path, std::ios::binary);
  file.read(reinterpret_cast<char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  if (!file || static_cast<uintmax_t>(file.gcount()) != size) {
    return Status(ErrorCode::kIo, "cannot read " + path.string());
  }
  return bytes;
}

Result<DecodedCloud> DecodeFile(const std::filesystem::path& path, const DecodeLimits& limits) {
  try {
    Result<std::vector<uint8_t>> bytes = ReadFileBytes(path, limits);
    if (!bytes.ok()) return bytes.status();
    Result<DecodedCloud> decoded = DecodeCloudWithInfo(*bytes, limits);
    if (!decoded.ok()) return WithFileName(path, decoded.status());
    return decoded;
  } catch (const std::bad_alloc&) {
    return TooLarge("out of memory reading " + path.string());
  } catch (const std::exception& error) {
    return Status(ErrorCode::kIo, "cannot read " + path.string() + ": " + error.what());
  }
}

std::string Printf(const char* format, double a, double b) {
  char text[96];
  std::snprintf(text, sizeof(text), format, a, b);
  return text;
}

std::string FieldText(const FieldInfo& field, CloudFormat format) {
  if (format == CloudFormat::kPly) return field.name + " (" + field.type + ")";
  std::string text = field.name + " (" + field.type + " " + std::to_string(field.size_bytes);
  if (field.count != 1) text += " x" + std::to_string(field.count);
  return text + ")";
}

std::string FieldsLine(const CloudInfo& info, bool used) {
  std::string line;
  for (const FieldInfo& field : info.fields) {
    if (field.used != used) continue;
    line += (line.empty() ? "" : ", ") + FieldText(field, info.format);
  }
  return line;
}

std::string ShapeLine(const CloudInfo& info) {
  std::string line = "points: " + std::to_string(info.points);
  if (info.height > 1) {
    line +=
        " (" + std::to_string(info.width) + " x " + std::to_string(info.height) + ", organised)";
  } else {
    line += " (unorganised)";
  }
  const double percent = info.points ? 100.0 * info.finite_points / info.points : 0.0;
  return line + ", finite: " + std::to_string(info.finite_points) +
         Printf(" (%.1f%%)", percent, 0.0);
}

std::string BoundsLine(const BoundingBox& box) {
  std::string line = "bounds of finite points:";
  for (int axis = 0; axis < 3; ++axis) {
    line += std::string(" ") + "xyz"[axis] + Printf(" [%.3f, %.3f]", box.min[axis], box.max[axis]);
  }
  return line;
}

std::string ChannelsLine(const CloudInfo& info) {
  std::string line;
  for (auto [present, name] : {std::pair{info.has_rgb, "rgb"}, std::pair{info.has_label, "label"},
                               std::pair{info.has_normals, "normals"}}) {
    if (present) line += (line.empty() ? "" : ", ") + std::string(name);
  }
  return "channels: " + (line.empty() ? std::string("x y z only") : line);
}

Result<DecodedCloud> DecodeUnguarded(std::span<const uint8_t> bytes, const DecodeLimits& limits) {
  if (bytes.empty()) return Malformed("empty input");
  if (bytes.size() > limits.max_bytes) {
    return TooLarge("input of " + std::to_string(bytes.size()) + " bytes exceeds max_bytes (" +
                    std::to_string(limits.max_bytes) + ")");
  }
  if (LooksLikePly(bytes)) return DecodePly(bytes, limits);
  if (LooksLikePcd(bytes)) return DecodePcd(bytes, limits);
  if (IsAllWhitespace(bytes)) return Malformed("empty input (whitespace only)");
  return Unsupported("not a PCD or PLY file (starts with " +
                     Quoted(AsText(bytes.first(std::min<size_t>(bytes.size(), 16)))) + ")");
}

}  // namespace

const char* CloudFormatName(CloudFormat format) {
  return format == CloudFormat::kPly ? "PLY" : "PCD";
}

Result<DecodedCloud> DecodeCloudWithInfo(std::span<const uint8_t> bytes,
                                         const DecodeLimits& limits) {
  try {
    return DecodeUnguarded(bytes, limits);
  } catch (const std::bad_alloc&) {
    return TooLarge("out of memory decoding the cloud");
  } catch (const std::exception& error) {
    return Status(ErrorCode::kInternal, std::string("decoding failed: ") + error.what());
  }
}

Result<Cloud> DecodeCloud(std::span<const uint8_t> bytes, const DecodeLimits& limits) {
  Result<DecodedCloud> decoded = DecodeCloudWithInfo(bytes, limits);
  if (!decoded.ok()) return decoded.status();
  return std::move(decoded.value().cloud);
}

Result<Cloud> ReadCloudFile(const std::filesystem::path& path, const DecodeLimits& limits) {
  Result<DecodedCloud> decoded = DecodeFile(path, limits);
  if (!decoded.ok()) return decoded.status();
  return std::move(decoded.value().cloud);
}

Result<CloudInfo> InspectCloud(std::span<const uint8_t> bytes, const DecodeLimits& limits) {
  Result<DecodedCloud> decoded = DecodeCloudWithInfo(bytes, limits);
  if (!decoded.ok()) return decoded.status();
  return std::move(decoded.value().info);
}

Result<CloudInfo> InspectCloudFile(const std::filesystem::path& path, const DecodeLimits& limits) {
  Result<DecodedCloud> decoded = DecodeFile(path, limits);
  if (!decoded.ok()) return decoded.status();
  return std::move(decoded.value().info);
}

std::string FormatCloudInfo(const CloudInfo& info) {
  std::string text = "format: " + std::string(CloudFormatName(info.format));
  if (!info.version.empty()) text += " " + info.version;
  text += ", " + info.encoding + "\n";
  text += "fields read: " + FieldsLine(info, true) + "\n";
  if (const std::string skipped = FieldsLine(info, false); !skipped.empty()) {
    text += "fields skipped: " + skipped + "\n";
  }
  for (const std::string& element : info.skipped_elements) {
    text += "element skipped: " + element + "\n";
  }
  text +=
      ShapeLine(info) + "\n" + BoundsLine(info.finite_bounds) + "\n" + ChannelsLine(info) + "\n";
  if (!info.viewpoint.empty())
    text += "viewpoint: " + info.viewpoint + " (a viewer hint, not applied)\n";
  for (const std::string& warning : info.warnings) text += "warning: " + warning + "\n";
  return text;
}

std::string DescribeCloud(std::span<const uint8_t> bytes, const DecodeLimits& limits) {
  Result<CloudInfo> info = InspectCloud(bytes, limits);
  if (!info.ok()) return "refused: " + info.status().ToString() + "\n";
  return FormatCloudInfo(*info);
}

std::string DescribeCloudFile(const std::filesystem::path& path, const DecodeLimits& limits) {
  Result<CloudInfo> info = InspectCloudFile(path, limits);
  if (!info.ok()) return "refused: " + info.status().ToString() + "\n";
  return FormatCloudInfo(*info);
}

}  // namespace affmap
