#include "cloud_io/decode_common.h"

#include <algorithm>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>

namespace affmap::cloud_io_internal {
namespace {

constexpr bool kHostIsBigEndian = std::endian::native == std::endian::big;

template <typename T>
T LoadAs(const uint8_t* p, bool big_endian) {
  uint8_t raw[sizeof(T)];
  std::memcpy(raw, p, sizeof(T));
  if (big_endian != kHostIsBigEndian) std::reverse(raw, raw + sizeof(T));
  T value;
  std::memcpy(&value, raw, sizeof(T));
  return value;
}

template <typename T>
void StoreAsLittleEndian(T value, uint8_t* p) {
  std::memcpy(p, &value, sizeof(T));
  if (kHostIsBigEndian) std::reverse(p, p + sizeof(T));
}

template <typename T>
bool FitsInteger(double value) {
  return value >= static_cast<double>(std::numeric_limits<T>::lowest()) &&
         value <= static_cast<double>(std::numeric_limits<T>::max());
}

bool FitsType(double value, ScalarType type) {
  switch (type) {
    case ScalarType::kInt8:
      return FitsInteger<int8_t>(value);
    case ScalarType::kUint8:
      return FitsInteger<uint8_t>(value);
    case ScalarType::kInt16:
      return FitsInteger<int16_t>(value);
    case ScalarType::kUint16:
      return FitsInteger<uint16_t>(value);
    case ScalarType::kInt32:
      return FitsInteger<int32_t>(value);
    case ScalarType::kUint32:
      return FitsInteger<uint32_t>(value);
    case ScalarType::kInt64:
      return FitsInteger<int64_t>(value);
    case ScalarType::kUint64:
      return FitsInteger<uint64_t>(value);
    case ScalarType::kFloat32:
    case ScalarType::kFloat64:
      return true;
  }
  return false;
}

template <typename T>
std::optional<T> ParseWhole(std::string_view token) {
  T value{};
  const char* end = token.data() + token.size();
  auto [ptr, error] = std::from_chars(token.data(), end, value);
  if (error != std::errc() || ptr != end) return std::nullopt;
  return value;
}

std::optional<double> ParseIntegerToken(std::string_view token, ScalarType type) {
  const bool is_signed = type == ScalarType::kInt8 || type == ScalarType::kInt16 ||
                         type == ScalarType::kInt32 || type == ScalarType::kInt64;
  std::optional<double> value;
  if (is_signed) {
    if (auto parsed = ParseWhole<int64_t>(token)) value = static_cast<double>(*parsed);
  } else if (auto parsed = ParseWhole<uint64_t>(token)) {
    value = static_cast<double>(*parsed);
  }
  if (!value) {
    // Some writers print integers as "3.0": accept integral decimals.
    auto decimal = ParseWhole<double>(token);
    if (!decimal || !std::isfinite(*decimal) || std::floor(*decimal) != *decimal)
      return std::nullopt;
    value = decimal;
  }
  if (!FitsType(*value, type)) return std::nullopt;
  return value;
}

}  // namespace

size_t ScalarSizeBytes(ScalarType type) {
  switch (type) {
    case ScalarType::kInt8:
    case ScalarType::kUint8:
      return 1;
    case ScalarType::kInt16:
    case ScalarType::kUint16:
      return 2;
    case ScalarType::kInt32:
    case ScalarType::kUint32:
    case ScalarType::kFloat32:
      return 4;
    case ScalarType::kInt64:
    case ScalarType::kUint64:
    case ScalarType::kFloat64:
      return 8;
  }
  return 0;
}

bool IsFloatType(ScalarType type) {
  return type == ScalarType::kFloat32 || type == ScalarType::kFloat64;
}

double LoadScalar(const uint8_t* p, ScalarType type, bool big_endian) {
  switch (type) {
    case ScalarType::kInt8:
      return LoadAs<int8_t>(p, big_endian);
    case ScalarType::kUint8:
      return LoadAs<uint8_t>(p, big_endian);
    case ScalarType::kInt16:
      return LoadAs<int16_t>(p, big_endian);
    case ScalarType::kUint16:
      return LoadAs<uint16_t>(p, big_endian);
    case ScalarType::kInt32:
      return LoadAs<int32_t>(p, big_endian);
    case ScalarType::kUint32:
      return LoadAs<uint32_t>(p, big_endian);
    case ScalarType::kInt64:
      return static_cast<double>(LoadAs<int64_t>(p, big_endian));
    case ScalarType::kUint64:
      return static_cast<double>(LoadAs<uint64_t>(p, big_endian));
    case ScalarType::kFloat32:
      return LoadAs<float>(p, big_endian);
    case ScalarType::kFloat64:
      return LoadAs<double>(p, big_endian);
  }
  return 0.0;
}

uint32_t LoadBits32(const uint8_t* p, bool big_endian) { return LoadAs<uint32_t>(p, big_endian); }

void StoreScalar(double value, ScalarType type, uint8_t* p) {
  switch (type) {
    case ScalarType::kInt8:
      return StoreAsLittleEndian(static_cast<int8_t>(value), p);
    case ScalarType::kUint8:
      return StoreAsLittleEndian(static_cast<uint8_t>(value), p);
    case ScalarType::kInt16:
      return StoreAsLittleEndian(static_cast<int16_t>(value), p);
    case ScalarType::kUint16:
      return StoreAsLittleEndian(static_cast<uint16_t>(value), p);
    case ScalarType::kInt32:
      return StoreAsLittleEndian(static_cast<int32_t>(value), p);
    case ScalarType::kUint32:
      return StoreAsLittleEndian(static_cast<uint32_t>(value), p);
    case ScalarType::kInt64:
      return StoreAsLittleEndian(static_cast<int64_t>(value), p);
    case ScalarType::kUint64:
      return StoreAsLittleEndian(static_cast<uint64_t>(value), p);
    case ScalarType::kFloat32:
      return StoreAsLittleEndian(static_cast<float>(value), p);
    case ScalarType::kFloat64:
      return StoreAsLittleEndian(value, p);
  }
}

std::optional<double> ParseScalarToken(std::string_view token, ScalarType type) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-') token.remove_prefix(1);
  if (token.empty()) return std::nullopt;
  if (!IsFloatType(type)) return ParseIntegerToken(token, type);
  auto value = ParseWhole<double>(token);
  if (!value) return std::nullopt;
  if (type == ScalarType::kFloat32 && std::isfinite(*value) &&
      std::abs(*value) > std::numeric_limits<float>::max()) {
    return std::nullopt;  // would silently become infinite
  }
  return value;
}

std::optional<uint64_t> ParseUnsigned(std::string_view token) {
  return ParseWhole<uint64_t>(token);
}

std::optional<uint64_t> CheckedMultiply(uint64_t a, uint64_t b) {
  uint64_t product = 0;
  if (__builtin_mul_overflow(a, b, &product)) return std::nullopt;
  return product;
}

std::optional<uint64_t> CheckedAdd(uint64_t a, uint64_t b) {
  uint64_t sum = 0;
  if (__builtin_add_overflow(a, b, &sum)) return std::nullopt;
  return sum;
}

Status Malformed(std::string message) {
  return Status(ErrorCode::kInvalidArgument, std::move(message));
}

Status TooLarge(std::string message) { return Status(ErrorCode::kTooLarge, std::move(message)); }

Status Unsupported(std::string message) {
  return Status(ErrorCode::kUnsupported, std::move(message));
}

std::string_view AsText(std::span<const uint8_t> bytes) {
  return {reinterpret_cast<const char*>(bytes.data()), bytes.size()};
}

std::vector<std::string_view> SplitWords(std::string_view text) {
  std::vector<std::string_view> words;
  size_t pos = 0;
  while (pos < text.size()) {
    const size_t start = text.find_first_not_of(" \t\r", pos);
    if (start == std::string_view::npos) break;
    size_t end = text.find_first_of(" \t\r", start);
    if (end == std::string_view::npos) end = text.size();
    words.push_back(text.substr(start, end - start));
    pos = end;
  }
  return words;
}

std::string_view TrimSpace(std::string_view text) {
  const size_t start = text.find_first_not_of(" \t\r");
  if (start == std::string_view::npos) return {};
  const size_t end = text.find_last_not_of(" \t\r");
  return text.substr(start, end - start + 1);
}

std::string Quoted(std::string_view token) {
  constexpr size_t kMaxShown = 40;
  std::string shown;
  for (char c : token.substr(0, kMaxShown)) {
    const bool printable = c >= 0x20 && c < 0x7f;
    shown += printable ? c : '?';
  }
  if (token.size() > kMaxShown) shown += "...";
  return "'" + shown + "'";
}

Result<DecodedCloud> FinishDecodedCloud(DecodedCloud decoded) {
  Cloud& cloud = decoded.cloud;
  CloudInfo& info = decoded.info;
  uint64_t partly_nan = 0;
  BoundingBox box{Eigen::Vector3f::Constant(std::numeric_limits<float>::max()),
                  Eigen::Vector3f::Constant(std::numeric_limits<float>::lowest())};
  uint64_t finite = 0;
  for (size_t i = 0; i < cloud.points.size(); ++i) {
    Eigen::Vector3f& p = cloud.points[i];
    const int nan_count = std::isnan(p.x()) + std::isnan(p.y()) + std::isnan(p.z());
    if (nan_count == 3) continue;
    if (std::isinf(p.x()) || std::isinf(p.y()) || std::isinf(p.z())) {
      return Malformed("point " + std::to_string(i) + " has an infinite coordinate");
    }
    if (nan_count > 0) {  // real scans (mOSD) mark invalid points with a NaN z only
      p = Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN());
      ++partly_nan;
      continue;
    }
    box.min = box.min.cwiseMin(p);
    box.max = box.max.cwiseMax(p);
    ++finite;
  }
  if (finite == 0) {
    return Malformed("no finite point: all " + std::to_string(cloud.points.size()) +
                     " points are NaN or the cloud is empty");
  }
  if (partly_nan > 0) {
    info.warnings.push_back(std::to_string(partly_nan) +
                            " points with NaN in some but not all of x y z read as no return");
  }
  info.width = cloud.width;
  info.height = cloud.height;
  info.points = cloud.points.size();
  info.finite_points = finite;
  info.finite_bounds = box;
  info.has_rgb = cloud.has_rgb();
  info.has_label = cloud.has_label();
  info.has_normals = cloud.has_normals();
  return decoded;
}

}  // namespace affmap::cloud_io_internal
