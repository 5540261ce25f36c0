// Every prefix and many random corruptions of valid files: refused cleanly or read, never a
// crash, an internal error or an unbounded allocation (run under AFFMAP_SANITIZE to check).
#include <gtest/gtest.h>

#include <random>

#include "cloud_io/cloud_decode.h"
#include "cloud_io/pcd_writer.h"
#include "test_util.h"

namespace affmap {
namespace {

Cloud TestCloud() {
  Cloud cloud;
  cloud.width = 8;
  cloud.height = 6;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  for (uint32_t i = 0; i < 48; ++i) {
    cloud.points.push_back(i % 7 == 3 ? Eigen::Vector3f(nan, nan, nan)
                                      : Eigen::Vector3f(0.01f * i, -0.02f * i, 1.0f + 0.001f * i));
    cloud.rgb.push_back(i * 0x030201);
    cloud.label.push_back(i / 10);
  }
  return cloud;
}

std::vector<uint8_t> BinaryPly() {
  std::vector<uint8_t> bytes = test::Bytes(
      "ply\nformat binary_little_endian 1.0\nelement face 2\nproperty list uchar int idx\n"
      "element vertex 4\nproperty float x\nproperty float y\nproperty float z\n"
      "property uchar red\nproperty uchar green\nproperty uchar blue\nend_header\n");
  for (int face = 0; face < 2; ++face) {
    test::AppendValue<uint8_t>(bytes, 3);
    for (int32_t index : {0, 1, 2}) test::AppendValue(bytes, index);
  }
  for (int v = 0; v < 4; ++v) {
    test::AppendFloats(bytes, {float(v), 1, 2});
    for (int c = 0; c < 3; ++c) test::AppendValue<uint8_t>(bytes, static_cast<uint8_t>(v * c));
  }
  return bytes;
}

std::vector<std::vector<uint8_t>> ValidInputs() {
  return {EncodePcd(TestCloud(), PcdEncoding::kAscii), EncodePcd(TestCloud(), PcdEncoding::kBinary),
          EncodePcd(TestCloud(), PcdEncoding::kBinaryCompressed), BinaryPly(),
          test::Bytes("ply\nformat ascii 1.0\nelement vertex 3\nproperty float x\n"
                      "property float y\nproperty float z\nelement face 1\n"
                      "property list uchar int vertex_indices\nend_header\n"
                      "0 0 1\n1 0 1\n0 1 1\n3 0 1 2\n")};
}

void ExpectCleanOutcome(const Result<Cloud>& result, const char* what, size_t detail) {
  if (result.ok()) {
    EXPECT_EQ(uint64_t{result->width} * result->height, result->size()) << what << " " << detail;
    return;
  }
  const ErrorCode code = result.status().code();
  EXPECT_TRUE(code == ErrorCode::kInvalidArgument || code == ErrorCode::kUnsupported ||
              code == ErrorCode::kTooLarge)
      << what << " " << detail << ": " << result.status().ToString();
  EXPECT_FALSE(result.status().message().empty());
}

TEST(RobustnessTest, ValidInputsDecode) {
  for (const auto& input : ValidInputs()) {
    Result<Cloud> cloud = DecodeCloud(input);
    EXPECT_TRUE(cloud.ok()) << cloud.status().ToString();
  }
}

TEST(RobustnessTest, EveryPrefixIsHandled) {
  const auto inputs = ValidInputs();
  for (size_t k = 0; k < inputs.size(); ++k) {
    const bool binary = k == 1 || k == 2 || k == 3;
    for (size_t length = 0; length < inputs[k].size(); ++length) {
      Result<Cloud> result = DecodeCloud(std::span(inputs[k]).first(length));
      ExpectCleanOutcome(result, "prefix", length);
      if (binary) {
        EXPECT_FALSE(result.ok()) << "input " << k << " cut to " << length;
      }
    }
  }
}

TEST(RobustnessTest, RandomCorruptionsAreHandled) {
  std::mt19937 generator(11);
  for (const auto& input : ValidInputs()) {
    for (int trial = 0; trial < 1500; ++trial) {
      std::vector<uint8_t> corrupt = input;
      const int edits = 1 + static_cast<int>(generator() % 4);
      for (int e = 0; e < edits; ++e) {
        corrupt[generator() % corrupt.size()] = static_cast<uint8_t>(generator());
      }
      ExpectCleanOutcome(DecodeCloud(corrupt), "trial", static_cast<size_t>(trial));
    }
  }
}

}  // namespace
}  // namespace affmap
