#include "cloud_io/pcd_reader.h"

#include <bit>
#include <cstring>
#include <limits>
#include <new>
#include <string>
#include <vector>

#include "cloud_io/decode_common.h"
#include "cloud_io/pcd_header.h"
#include "cloud_io/pcd_point_data.h"
#include "cloud_io/pcd_roles.h"

namespace affmap {
namespace {

using namespace cloud_io_internal;

/// Calls store(i, bytes of point i) for one field of every point.
template <typename Store>
void ForEachValue(const PointData& data, size_t field, size_t points, Store store) {
  const FieldColumn& column = data.columns[field];
  for (size_t i = 0; i < points; ++i) store(i, data.bytes.data() + column.base + i * column.stride);
}

/// Stores one float per point from a field, through store(i, value): float32 fields (nearly
/// all clouds) load directly, other types through LoadScalar's conversion.
template <typename Store>
void ForEachFloat(const PcdField& field, const PointData& data, size_t f, size_t points,
                  Store store) {
  static_assert(std::endian::native == std::endian::little, "the fast path reads host floats");
  if (field.scalar == ScalarType::kFloat32) {
    ForEachValue(data, f, points, [&](size_t i, const uint8_t* p) {
      float value;
      std::memcpy(&value, p, sizeof value);  // PCD data is little-endian, as this host
      store(i, value);
    });
    return;
  }
  ForEachValue(data, f, points, [&](size_t i, const uint8_t* p) {
    store(i, static_cast<float>(LoadScalar(p, field.scalar, false)));
  });
}

void FillChannel(const PcdField& field, FieldRole role, size_t f, const PointData& data,
                 Cloud& cloud, size_t& invalid_labels) {
  const size_t n = cloud.points.size();
  switch (role) {
    case FieldRole::kX:
    case FieldRole::kY:
    case FieldRole::kZ: {
      const int axis = static_cast<int>(role) - static_cast<int>(FieldRole::kX);
      ForEachFloat(field, data, f, n,
                   [&](size_t i, float value) { cloud.points[i][axis] = value; });
      break;
    }
    case FieldRole::kRgb:
    case FieldRole::kRgba:
      cloud.rgb.resize(n);
      ForEachValue(data, f, n, [&](size_t i, const uint8_t* p) {
        cloud.rgb[i] = LoadBits32(p, false) & 0xffffffu;
      });
      break;
    case FieldRole::kLabel:
      cloud.label.resize(n);
      ForEachValue(data, f, n, [&](size_t i, const uint8_t* p) {
        const double value = LoadScalar(p, field.scalar, false);
        // Negative, or beyond uint32 (a 64-bit label): no object id.
        const bool valid = value >= 0 && value <= std::numeric_limits<uint32_t>::max();
        invalid_labels += valid ? 0 : 1;
        cloud.label[i] = valid ? static_cast<uint32_t>(value) : 0u;
      });
      break;
    case FieldRole::kNormalX:
    case FieldRole::kNormalY:
    case FieldRole::kNormalZ: {
      const int axis = static_cast<int>(role) - static_cast<int>(FieldRole::kNormalX);
      cloud.normals.resize(n);
      ForEachFloat(field, data, f, n,
                   [&](size_t i, float value) { cloud.normals[i][axis] = value; });
      break;
    }
    case FieldRole::kSkipped:
      break;
  }
}

void SetShape(const PcdHeader& header, Cloud& cloud, std::vector<std::string>& warnings) {
  if (header.width > 1 && header.height > 1) {
    cloud.width = header.width;
    cloud.height = header.height;
    return;
  }
  if (header.height > 1) {
    warnings.push_back("WIDTH 1 x HEIGHT " + std::to_string(header.height) +
                       " is a column: read as an unorganised cloud");
  }
  cloud.width = static_cast<uint32_t>(header.points);
  cloud.height = 1;
}

Cloud BuildCloud(const PcdHeader& header, const PointData& data,
                 const std::vector<FieldRole>& roles, std::vector<std::string>& warnings) {
  Cloud cloud;
  cloud.points.resize(header.points);
  size_t invalid_labels = 0;
  for (size_t f = 0; f < header.fields.size(); ++f) {
    FillChannel(header.fields[f], roles[f], f, data, cloud, invalid_labels);
  }
  if (invalid_labels > 0) {
    warnings.push_back(std::to_string(invalid_labels) + " labels negative or over " +
                       std::to_string(std::numeric_limits<uint32_t>::max()) + " read as 0 (none)");
  }
  SetShape(header, cloud, warnings);
  return cloud;
}

CloudInfo InfoOfHeader(const PcdHeader& header, const std::vector<FieldRole>& roles) {
  CloudInfo info;
  info.format = CloudFormat::kPcd;
  info.version = header.version;
  info.encoding = header.data_kind_name;
  info.viewpoint = header.viewpoint;
  for (size_t f = 0; f < header.fields.size(); ++f) {
    const PcdField& field = header.fields[f];
    info.fields.push_back({field.name, std::string(1, field.type_letter), field.size_bytes,
                           field.count, roles[f] != FieldRole::kSkipped});
  }
  return info;
}

Result<DecodedCloud> DecodePcdUnguarded(std::span<const uint8_t> bytes,
                                        const DecodeLimits& limits) {
  if (bytes.empty()) return Malformed("empty input");
  Result<PcdHeader> header = ParsePcdHeader(bytes, limits);
  if (!header.ok()) return header.status();
  std::vector<std::string> warnings = header->warnings;
  Result<std::vector<FieldRole>> roles = AssignPcdFieldRoles(*header, warnings);
  if (!roles.ok()) return roles.status();
  Result<PointData> data = ReadPcdPointData(bytes, *header, *roles, limits, warnings);
  if (!data.ok()) return data.status();
  DecodedCloud decoded;
  decoded.cloud = BuildCloud(*header, *data, *roles, warnings);
  decoded.info = InfoOfHeader(*header, *roles);
  decoded.info.warnings = std::move(warnings);
  return FinishDecodedCloud(std::move(decoded));
}

}  // namespace

bool LooksLikePcd(std::span<const uint8_t> bytes) { return LooksLikePcdHeader(bytes); }

Result<DecodedCloud> DecodePcd(std::span<const uint8_t> bytes, const DecodeLimits& limits) {
  try {
    return DecodePcdUnguarded(bytes, limits);
  } catch (const std::bad_alloc&) {
    return TooLarge("out of memory decoding the PCD data");
  } catch (const std::exception& error) {
    return Status(ErrorCode::kInternal, std::string("PCD decoding failed: ") + error.what());
  }
}

}  // namespace affmap
