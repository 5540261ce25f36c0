// Decoding point clouds from memory (the server receives bytes) or files, with limits.
// PCD and PLY are told apart by content, never by file name.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <span>
#include <string>
#include <vector>

#include "core/cloud.h"
#include "core/status.h"

namespace affmap {

/// Bounds on what a decoder accepts; inputs beyond them are refused with kTooLarge before any
/// allocation they would cause.
struct DecodeLimits {
  /// Most points a file may declare (PCD WIDTH * HEIGHT and POINTS, PLY vertex count).
  uint64_t max_points = 4'000'000;
  /// Most bytes of input, and of point data once decompressed.
  uint64_t max_bytes = 256ull << 20;
  /// Most bytes of header text before the point data starts.
  size_t max_header_bytes = 64 * 1024;
};

/// The container format of a cloud file.
enum class CloudFormat { kPcd, kPly };

/// "PCD" or "PLY".
const char* CloudFormatName(CloudFormat format);

/// One field (PCD) or vertex property (PLY) as the file declares it.
struct FieldInfo {
  std::string name;
  std::string type;         ///< PCD TYPE letter (F, I, U) or PLY type name (float, uchar, ...)
  uint32_t size_bytes = 0;  ///< bytes per value (0 for a PLY list)
  uint32_t count = 1;       ///< values per point (PCD COUNT; 0 for a PLY list)
  bool used = false;        ///< read into the cloud; false when skipped
};

/// Axis-aligned box, in the units of the file (metres for sensor clouds).
struct BoundingBox {
  Eigen::Vector3f min = Eigen::Vector3f::Zero();  ///< smallest x, y and z
  Eigen::Vector3f max = Eigen::Vector3f::Zero();  ///< largest x, y and z
};

/// What a cloud file holds, as shown by `affmap info`.
struct CloudInfo {
  CloudFormat format = CloudFormat::kPcd;  ///< told from the content
  std::string version;   ///< PCD VERSION as written (".7", "0.7", ...) or PLY "1.0"
  std::string encoding;  ///< PCD DATA kind or PLY format (ascii, binary_little_endian, ...)
  std::vector<FieldInfo> fields;  ///< PCD FIELDS, or the PLY vertex properties, in file order
  std::vector<std::string> skipped_elements;  ///< PLY elements other than vertex, "face (12)"
  std::string viewpoint;       ///< PCD VIEWPOINT as written: a viewer hint, never applied
  uint32_t width = 0;          ///< of the decoded cloud (a WIDTH 1 column becomes a row)
  uint32_t height = 0;         ///< of the decoded cloud; 1 when unorganised
  uint64_t points = 0;         ///< points decoded, NaN ones included
  uint64_t finite_points = 0;  ///< points with finite x y z (never 0: such clouds are refused)
  BoundingBox finite_bounds;   ///< of the finite points
  bool has_rgb = false;        ///< the cloud got colour (rgb, rgba, or PLY red green blue)
  bool has_label = false;      ///< the cloud got labels
  bool has_normals = false;    ///< the cloud got normals
  std::vector<std::string> warnings;  ///< oddities read past (extra data, glued lines, ...)
};

/// A decoded cloud with the description of its file.
struct DecodedCloud {
  Cloud cloud;
  CloudInfo info;
};

/// Decodes a PCD or PLY file held in memory, and describes it.
/// Errors: kInvalidArgument (malformed; the message names the problem), kTooLarge (over a
/// limit), kUnsupported (neither PCD nor PLY, or a variant this module does not read).
Result<DecodedCloud> DecodeCloudWithInfo(std::span<const uint8_t> bytes,
                                         const DecodeLimits& limits = {});

/// Decodes a PCD or PLY file held in memory (see DecodeCloudWithInfo). Points whose x y z are
/// all NaN ("no return") are kept, in organised and unorganised clouds alike.
Result<Cloud> DecodeCloud(std::span<const uint8_t> bytes, const DecodeLimits& limits = {});

/// Reads and decodes a cloud file; refuses files over limits.max_bytes before reading them.
/// kNotFound when the file does not exist, kIo when it cannot be read.
Result<Cloud> ReadCloudFile(const std::filesystem::path& path, const DecodeLimits& limits = {});

/// Describes a cloud file held in memory; fails as DecodeCloud does.
Result<CloudInfo> InspectCloud(std::span<const uint8_t> bytes, const DecodeLimits& limits = {});

/// Describes a cloud file; fails as ReadCloudFile does.
Result<CloudInfo> InspectCloudFile(const std::filesystem::path& path,
                                   const DecodeLimits& limits = {});

/// Multi-line text for people: format, fields, size, finite points, bounds, warnings.
std::string FormatCloudInfo(const CloudInfo& info);

/// FormatCloudInfo of the bytes, or one line "refused: <code>: <reason>".
std::string DescribeCloud(std::span<const uint8_t> bytes, const DecodeLimits& limits = {});

/// FormatCloudInfo of the file, or one line "refused: <code>: <reason>" (for `affmap info`).
std::string DescribeCloudFile(const std::filesystem::path& path, const DecodeLimits& limits = {});

}  // namespace affmap
