// Helpers the PCD and PLY readers share: scalar types, byte loads, number parsing, errors,
// and the final validation of a decoded cloud. Internal to cloud_io.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "cloud_io/cloud_decode.h"
#include "core/status.h"

namespace affmap::cloud_io_internal {

/// The numeric types PCD and PLY files store.
enum class ScalarType {
  kInt8,
  kUint8,
  kInt16,
  kUint16,
  kInt32,
  kUint32,
  kInt64,
  kUint64,
  kFloat32,
  kFloat64
};

/// Bytes one value of the type takes.
size_t ScalarSizeBytes(ScalarType type);
/// True for kFloat32 and kFloat64.
bool IsFloatType(ScalarType type);

/// Loads one value stored at p (ScalarSizeBytes(type) readable bytes) as a double.
double LoadScalar(const uint8_t* p, ScalarType type, bool big_endian);
/// Loads the 4 bytes at p as an unsigned integer (the bits of a punned float colour).
uint32_t LoadBits32(const uint8_t* p, bool big_endian);
/// Stores value (already checked to fit the type) at p, little-endian.
void StoreScalar(double value, ScalarType type, uint8_t* p);

/// Parses an ascii number for a field of the type: integers must be integral and in range.
/// Accepts a leading '+', and nan / inf for float types. Empty optional when malformed.
std::optional<double> ParseScalarToken(std::string_view token, ScalarType type);
/// Parses a whole token as an unsigned decimal integer.
std::optional<uint64_t> ParseUnsigned(std::string_view token);

/// a * b, or empty when it overflows 64 bits.
std::optional<uint64_t> CheckedMultiply(uint64_t a, uint64_t b);
/// a + b, or empty when it overflows 64 bits.
std::optional<uint64_t> CheckedAdd(uint64_t a, uint64_t b);

/// kInvalidArgument: the input is malformed.
Status Malformed(std::string message);
/// kTooLarge: the input is over a configured limit.
Status TooLarge(std::string message);
/// kUnsupported: a format or feature this module does not read.
Status Unsupported(std::string message);

/// The text of bytes, for string_view parsing.
std::string_view AsText(std::span<const uint8_t> bytes);
/// Splits on spaces, tabs and carriage returns, dropping empty pieces.
std::vector<std::string_view> SplitWords(std::string_view text);
/// Removes leading and trailing spaces, tabs and carriage returns.
std::string_view TrimSpace(std::string_view text);
/// The token shortened for an error message.
std::string Quoted(std::string_view token);

/// Refuses points with an infinite coordinate or NaN in some but not all of x y z, and clouds
/// with no finite point; fills the finite count, bounds and channel flags of info.
Result<DecodedCloud> FinishDecodedCloud(DecodedCloud decoded);

}  // namespace affmap::cloud_io_internal
