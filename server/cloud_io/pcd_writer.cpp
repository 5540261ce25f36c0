#include "cloud_io/pcd_writer.h"

#include <bit>
#include <charconv>
#include <fstream>
#include <functional>
#include <new>
#include <string>
#include <system_error>

#include "cloud_io/lzf.h"

namespace affmap {
namespace {

/// One 4-byte field of the written file and how to get its bits for point i.
struct OutputField {
  std::string name;
  char type;          ///< 'F' or 'U'
  bool integer_text;  ///< ascii writes the bits as an unsigned integer (rgb, label)
  std::function<uint32_t(size_t)> bits_of_point;
};

uint32_t FloatBits(float value) { return std::bit_cast<uint32_t>(value); }

std::vector<OutputField> OutputFieldsOf(const Cloud& cloud) {
  const size_t n = cloud.size();
  std::vector<OutputField> fields;
  for (int axis = 0; axis < 3; ++axis) {
    fields.push_back({std::string(1, "xyz"[axis]), 'F', false,
                      [&cloud, axis](size_t i) { return FloatBits(cloud.points[i][axis]); }});
  }
  if (cloud.rgb.size() == n && n > 0) {
    // PCL stores ascii rgb as the integer of its bits: many opaque colours pun to NaN.
    fields.push_back({"rgb", 'F', true, [&cloud](size_t i) { return cloud.rgb[i] & 0xffffffu; }});
  }
  if (cloud.label.size() == n && n > 0) {
    fields.push_back({"label", 'U', true, [&cloud](size_t i) { return cloud.label[i]; }});
  }
  if (cloud.normals.size() == n && n > 0) {
    for (int axis = 0; axis < 3; ++axis) {
      fields.push_back({std::string("normal_") + "xyz"[axis], 'F', false,
                        [&cloud, axis](size_t i) { return FloatBits(cloud.normals[i][axis]); }});
    }
  }
  return fields;
}

std::string JoinedFieldAttribute(const std::vector<OutputField>& fields,
                                 const std::function<std::string(const OutputField&)>& attribute) {
  std::string line;
  for (const OutputField& field : fields) {
    line += ' ';
    line += attribute(field);
  }
  return line;
}

std::string HeaderText(const Cloud& cloud, const std::vector<OutputField>& fields,
                       PcdEncoding encoding) {
  const bool shape_ok = uint64_t{cloud.width} * cloud.height == cloud.size();
  const uint64_t width = shape_ok ? cloud.width : cloud.size();
  const uint64_t height = shape_ok ? cloud.height : 1;
  std::string header = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\n";
  header += "FIELDS" + JoinedFieldAttribute(fields, [](auto& f) { return f.name; }) + "\n";
  header += "SIZE" + JoinedFieldAttribute(fields, [](auto&) { return std::string("4"); }) + "\n";
  header += "TYPE" + JoinedFieldAttribute(fields, [](auto& f) { return std::string(1, f.type); });
  header += "\nCOUNT" + JoinedFieldAttribute(fields, [](auto&) { return std::string("1"); });
  header += "\nWIDTH " + std::to_string(width) + "\nHEIGHT " + std::to_string(height);
  header += "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(cloud.size());
  header += std::string("\nDATA ") + PcdEncodingName(encoding) + "\n";
  return header;
}

void AppendLittleEndian32(uint32_t value, std::vector<uint8_t>& out) {
  for (int shift = 0; shift < 32; shift += 8) out.push_back(static_cast<uint8_t>(value >> shift));
}

void AppendAsciiValue(const OutputField& field, uint32_t bits, std::string& line) {
  char text[32];
  std::to_chars_result written =
      field.integer_text || field.type == 'U'
          ? std::to_chars(text, text + sizeof(text), bits)
          : std::to_chars(text, text + sizeof(text), std::bit_cast<float>(bits));
  line.append(text, written.ptr);
}

void AppendAsciiData(const std::vector<OutputField>& fields, size_t point_count,
                     std::vector<uint8_t>& out) {
  std::string line;
  for (size_t i = 0; i < point_count; ++i) {
    line.clear();
    for (size_t f = 0; f < fields.size(); ++f) {
      if (f > 0) line += ' ';
      AppendAsciiValue(fields[f], fields[f].bits_of_point(i), line);
    }
    line += '\n';
    out.insert(out.end(), line.begin(), line.end());
  }
}

void AppendBinaryData(const std::vector<OutputField>& fields, size_t point_count,
                      std::vector<uint8_t>& out) {
  for (size_t i = 0; i < point_count; ++i) {
    for (const OutputField& field : fields) AppendLittleEndian32(field.bits_of_point(i), out);
  }
}

void AppendCompressedData(const std::vector<OutputField>& fields, size_t point_count,
                          std::vector<uint8_t>& out) {
  std::vector<uint8_t> field_major;
  field_major.reserve(fields.size() * point_count * 4);
  for (const OutputField& field : fields) {
    for (size_t i = 0; i < point_count; ++i)
      AppendLittleEndian32(field.bits_of_point(i), field_major);
  }
  const std::vector<uint8_t> compressed = LzfCompress(field_major);
  AppendLittleEndian32(static_cast<uint32_t>(compressed.size()), out);
  AppendLittleEndian32(static_cast<uint32_t>(field_major.size()), out);
  out.insert(out.end(), compressed.begin(), compressed.end());
}

Status ChannelSizeError(const char* channel, size_t size, size_t points) {
  return Status(ErrorCode::kInvalidArgument, std::string("cloud has ") + std::to_string(size) +
                                                 " " + channel + " values for " +
                                                 std::to_string(points) + " points");
}

}  // namespace

const char* PcdEncodingName(PcdEncoding encoding) {
  switch (encoding) {
    case PcdEncoding::kAscii:
      return "ascii";
    case PcdEncoding::kBinary:
      return "binary";
    case PcdEncoding::kBinaryCompressed:
      return "binary_compressed";
  }
  return "binary_compressed";
}

Status ValidateCloudShape(const Cloud& cloud) {
  const size_t n = cloud.size();
  if (uint64_t{cloud.width} * cloud.height != n) {
    return Status(ErrorCode::kInvalidArgument, "cloud width " + std::to_string(cloud.width) +
                                                   " x height " + std::to_string(cloud.height) +
                                                   " disagrees with its " + std::to_string(n) +
                                                   " points");
  }
  if (!cloud.rgb.empty() && cloud.rgb.size() != n)
    return ChannelSizeError("rgb", cloud.rgb.size(), n);
  if (!cloud.label.empty() && cloud.label.size() != n) {
    return ChannelSizeError("label", cloud.label.size(), n);
  }
  if (!cloud.normals.empty() && cloud.normals.size() != n) {
    return ChannelSizeError("normal", cloud.normals.size(), n);
  }
  return Status::Ok();
}

std::vector<uint8_t> EncodePcd(const Cloud& cloud, PcdEncoding encoding) {
  try {
    const std::vector<OutputField> fields = OutputFieldsOf(cloud);
    const std::string header = HeaderText(cloud, fields, encoding);
    std::vector<uint8_t> out(header.begin(), header.end());
    switch (encoding) {
      case PcdEncoding::kAscii:
        AppendAsciiData(fields, cloud.size(), out);
        break;
      case PcdEncoding::kBinary:
        AppendBinaryData(fields, cloud.size(), out);
        break;
      case PcdEncoding::kBinaryCompressed:
        AppendCompressedData(fields, cloud.size(), out);
        break;
    }
    return out;
  } catch (const std::bad_alloc&) {
    return {};
  }
}

Status WritePcdFile(const std::filesystem::path& path, const Cloud& cloud, PcdEncoding encoding) {
  if (Status shape = ValidateCloudShape(cloud); !shape.ok()) return shape;
  const std::vector<uint8_t> bytes = EncodePcd(cloud, encoding);
  if (bytes.empty()) return Status(ErrorCode::kInternal, "out of memory encoding " + path.string());
  // Write beside the target, then rename: readers never see a half-written file.
  std::filesystem::path temporary = path;
  temporary += ".tmp";
  {
    std::ofstream file(temporary, std::ios::binary | std::ios::trunc);
    file.write(reinterpret_cast<const char*>(bytes.data()),
               static_cast<std::streamsize>(bytes.size()));
    if (!file.good()) {
      return Status(ErrorCode::kIo, "cannot write " + temporary.string());
    }
  }
  std::error_code error;
  std::filesystem::rename(temporary, path, error);
  if (error) {
    std::filesystem::remove(temporary, error);
    return Status(ErrorCode::kIo, "cannot rename to " + path.string() + ": " + error.message());
  }
  return Status::Ok();
}

}  // namespace affmap
