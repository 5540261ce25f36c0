// fuzz_make_seeds SHARED_DATA_DIR CORPUS_DIR: writes seeds derived from the real clouds and scene
// files under SHARED_DATA_DIR into CORPUS_DIR/<target>/: small crops of each cloud as PCD (all
// three encodings) and PLY (ascii and binary), LZF streams of their point bytes, octree maps of
// them (.bt and snapshot), and upload meta parts with the scenes' sensor poses. Whole real files
// are mostly too large to mutate quickly.
#include <algorithm>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "cloud_io/cloud_decode.h"
#include "cloud_io/lzf.h"
#include "cloud_io/pcd_writer.h"
#include "map/occupancy_map.h"

namespace fs = std::filesystem;
using affmap::Cloud;

namespace {

/// At most this many clouds and scene files are read (spread over the sorted list).
constexpr size_t kMaxClouds = 16;
constexpr size_t kMaxScenes = 12;

/// A window of at most cols x rows points around the centre of an organised cloud, or the
/// first cols * rows points of an unorganised one.
Cloud Crop(const Cloud& cloud, uint32_t cols, uint32_t rows) {
  Cloud out;
  const bool grid = cloud.height > 1;
  out.width = std::min(cols, cloud.width);
  out.height = grid ? std::min(rows, cloud.height) : 1;
  if (!grid) out.width = std::min<uint32_t>(cols * rows, cloud.width);
  const uint32_t col0 = grid ? (cloud.width - out.width) / 2 : 0;
  const uint32_t row0 = grid ? (cloud.height - out.height) / 2 : 0;
  for (uint32_t r = 0; r < out.height; ++r) {
    for (uint32_t c = 0; c < out.width; ++c) {
      const size_t i = static_cast<size_t>(row0 + r) * cloud.width + col0 + c;
      out.points.push_back(cloud.points[i]);
      if (cloud.has_rgb()) out.rgb.push_back(cloud.rgb[i]);
      if (cloud.has_label()) out.label.push_back(cloud.label[i]);
      if (cloud.has_normals()) out.normals.push_back(cloud.normals[i]);
    }
  }
  return out;
}

void WriteFile(const fs::path& path, const std::string& bytes) {
  fs::create_directories(path.parent_path());
  std::ofstream(path, std::ios::binary)
      .write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::string AsString(const std::vector<uint8_t>& bytes) {
  return std::string(bytes.begin(), bytes.end());
}

template <typename T>
void Append(std::string* out, const T& value) {
  out->append(reinterpret_cast<const char*>(&value), sizeof(value));
}

/// The cloud as a PLY file with x y z (and red green blue), ascii or binary little-endian.
std::string EncodePly(const Cloud& cloud, bool binary) {
  std::string out = "ply\nformat " + std::string(binary ? "binary_little_endian" : "ascii") +
                    " 1.0\nelement vertex " + std::to_string(cloud.size()) +
                    "\nproperty float x\nproperty float y\nproperty float z\n";
  if (cloud.has_rgb()) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "end_header\n";
  for (size_t i = 0; i < cloud.size(); ++i) {
    const auto& p = cloud.points[i];
    const uint32_t rgb = cloud.has_rgb() ? cloud.rgb[i] : 0;
    const uint8_t channels[3] = {uint8_t(rgb >> 16), uint8_t(rgb >> 8), uint8_t(rgb)};
    if (binary) {
      for (int a = 0; a < 3; ++a) Append(&out, p[a]);
      if (cloud.has_rgb()) out.append(reinterpret_cast<const char*>(channels), 3);
      continue;
    }
    out += std::to_string(p.x()) + " " + std::to_string(p.y()) + " " + std::to_string(p.z());
    if (cloud.has_rgb()) {
      for (uint8_t c : channels) out += " " + std::to_string(c);
    }
    out += "\n";
  }
  return out;
}

/// An LZF seed for fuzz_lzf: 4 bytes little-endian expected size, then the stream.
std::string LzfSeed(const Cloud& cloud) {
  std::vector<uint8_t> raw(cloud.size() * sizeof(Eigen::Vector3f));
  std::memcpy(raw.data(), cloud.points.data(), raw.size());
  std::string out;
  const uint32_t size = static_cast<uint32_t>(raw.size());
  for (int b = 0; b < 4; ++b) out.push_back(static_cast<char>(size >> (8 * b)));
  return out + AsString(affmap::LzfCompress(raw));
}

/// The crop cast into a map from the sensor origin, as a .bt file and as a snapshot.
int OctreeSeeds(const Cloud& crop, const std::string& stem, const fs::path& corpus) {
  auto map = affmap::OccupancyMap::Create({});
  if (!map.ok() || !(*map)->InsertScan(crop.points, Eigen::Vector3f::Zero()).ok()) return 0;
  WriteFile(corpus / "fuzz_octree" / (stem + ".bt"), (*map)->WriteBinary());
  WriteFile(corpus / "fuzz_octree" / (stem + ".snapshot"), (*map)->WriteSnapshot().value());
  return 2;
}

int CloudSeeds(const fs::path& file, const fs::path& corpus) {
  auto cloud = affmap::ReadCloudFile(file);
  if (!cloud.ok()) {
    std::fprintf(stderr, "skipped %s: %s\n", file.c_str(), cloud.status().message().c_str());
    return 0;
  }
  const std::string stem = file.parent_path().filename().string() + "_" + file.stem().string();
  const Cloud crop = Crop(*cloud, 16, 12);
  using affmap::PcdEncoding;
  for (PcdEncoding encoding :
       {PcdEncoding::kAscii, PcdEncoding::kBinary, PcdEncoding::kBinaryCompressed}) {
    WriteFile(corpus / "fuzz_pcd" / (stem + "_" + affmap::PcdEncodingName(encoding) + ".pcd"),
              AsString(affmap::EncodePcd(crop, encoding)));
  }
  WriteFile(corpus / "fuzz_ply" / (stem + "_ascii.ply"), EncodePly(crop, false));
  WriteFile(corpus / "fuzz_ply" / (stem + "_binary.ply"), EncodePly(crop, true));
  WriteFile(corpus / "fuzz_lzf" / (stem + ".lzf"), LzfSeed(crop));
  return 6 + OctreeSeeds(Crop(*cloud, 64, 48), stem, corpus);
}

/// One meta part per view of a scene file that has a sensor_pose.
int MetaSeeds(const fs::path& scene_file, const fs::path& corpus) {
  std::ifstream in(scene_file);
  auto scene = nlohmann::json::parse(in, nullptr, false);
  if (scene.is_discarded() || !scene.contains("views") || !scene["views"].is_array()) return 0;
  int written = 0;
  for (const auto& view : scene["views"]) {
    if (!view.is_object() || !view.contains("sensor_pose")) continue;
    nlohmann::json meta = {{"sensor_pose", view["sensor_pose"]},
                           {"name", scene.value("name", "scene") + "/" + view.value("file", "")}};
    if (written % 2 == 1)
      meta["base_pose"] = {{"t", {1.5, -0.25, 0}}, {"q", {0.7071068, 0, 0, 0.7071068}}};
    const std::string name =
        scene_file.parent_path().filename().string() + "_" + std::to_string(written++) + ".json";
    WriteFile(corpus / "fuzz_scan_meta" / name, meta.dump(written % 2 ? 1 : -1));
  }
  return written;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: fuzz_make_seeds SHARED_DATA_DIR CORPUS_DIR\n");
    return 2;
  }
  const fs::path data = argv[1], corpus = argv[2];
  std::vector<fs::path> clouds, scenes;
  for (const auto& entry : fs::recursive_directory_iterator(data)) {
    const fs::path& path = entry.path();
    if (!entry.is_regular_file()) continue;
    if (path.filename() == "scene.json") scenes.push_back(path);
    // Small files (edge-cases/) are copied whole by deploy/run-fuzz.sh.
    if (path.extension() == ".pcd" && entry.file_size() > 64 * 1024) clouds.push_back(path);
  }
  std::sort(clouds.begin(), clouds.end());
  std::sort(scenes.begin(), scenes.end());
  int written = 0;
  const size_t cloud_step = clouds.size() / kMaxClouds + 1;
  for (size_t i = 0; i < clouds.size(); i += cloud_step) written += CloudSeeds(clouds[i], corpus);
  const size_t scene_step = scenes.size() / kMaxScenes + 1;
  for (size_t i = 0; i < scenes.size(); i += scene_step) written += MetaSeeds(scenes[i], corpus);
  std::printf("fuzz_make_seeds: wrote %d seeds into %s\n", written, corpus.c_str());
  return 0;
}
