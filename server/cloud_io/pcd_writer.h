// Writing clouds as PCD v0.7 files, in the three encodings PCL reads.
#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include "core/cloud.h"
#include "core/status.h"

namespace affmap {

/// How the point data of a PCD file is stored.
enum class PcdEncoding {
  kAscii,             ///< DATA ascii: one text line per point
  kBinary,            ///< DATA binary: point after point, little-endian
  kBinaryCompressed,  ///< DATA binary_compressed: field after field, LZF-compressed
};

/// The DATA keyword of an encoding: "ascii", "binary" or "binary_compressed".
const char* PcdEncodingName(PcdEncoding encoding);

/// Checks that the cloud can be written: width * height equals the point count, and every
/// optional channel (rgb, label, normals) is empty or has one entry per point.
Status ValidateCloudShape(const Cloud& cloud);

/// Encodes the cloud as a PCD v0.7 file: fields x y z, then rgb (TYPE F, the 0x00RRGGBB bits
/// punned to a float, as PCL does) when it has colour, label (TYPE U) when it has labels, and
/// normal_x normal_y normal_z when it has normals. Expects ValidateCloudShape to pass; a cloud
/// that does not is written unorganised with the channels that do not fit left out.
std::vector<uint8_t> EncodePcd(const Cloud& cloud, PcdEncoding encoding);

/// Encodes the cloud (see EncodePcd) and writes it to path, replacing any file there.
/// kInvalidArgument when ValidateCloudShape fails, kIo when the file cannot be written.
Status WritePcdFile(const std::filesystem::path& path, const Cloud& cloud,
                    PcdEncoding encoding = PcdEncoding::kBinaryCompressed);

}  // namespace affmap
