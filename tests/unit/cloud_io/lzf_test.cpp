#include "cloud_io/lzf.h"

#include <gtest/gtest.h>

#include <random>

#include "test_util.h"

namespace affmap {
namespace {

using test::Bytes;
using test::ExpectRefused;

std::vector<uint8_t> RoundTrip(const std::vector<uint8_t>& input) {
  const std::vector<uint8_t> compressed = LzfCompress(input);
  Result<std::vector<uint8_t>> restored = LzfDecompress(compressed, input.size());
  EXPECT_TRUE(restored.ok()) << restored.status().ToString();
  return restored.ok() ? restored.value() : std::vector<uint8_t>{};
}

std::vector<uint8_t> RandomBytes(size_t size, uint32_t seed) {
  std::mt19937 generator(seed);
  std::vector<uint8_t> bytes(size);
  for (uint8_t& b : bytes) b = static_cast<uint8_t>(generator());
  return bytes;
}

TEST(LzfTest, DecodesHandWrittenStream) {
  // Literal run "abc", then a back reference of length 3 at distance 3.
  const std::vector<uint8_t> stream = {0x02, 'a', 'b', 'c', 0x20, 0x02};
  Result<std::vector<uint8_t>> out = LzfDecompress(stream, 6);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(out.value(), Bytes("abcabc"));
}

TEST(LzfTest, DecodesLongOverlappingReference) {
  // "x", then length 7 + 1 + 2 = 10 at distance 1: a run of x.
  const std::vector<uint8_t> stream = {0x00, 'x', 0xE0, 0x01, 0x00};
  Result<std::vector<uint8_t>> out = LzfDecompress(stream, 11);
  ASSERT_TRUE(out.ok()) << out.status().ToString();
  EXPECT_EQ(out.value(), Bytes("xxxxxxxxxxx"));
  // "ab", then length 3 + 2 = 5 at distance 2: the copy reads bytes it writes itself.
  const std::vector<uint8_t> pattern = {0x01, 'a', 'b', 0x60, 0x01};
  Result<std::vector<uint8_t>> repeated = LzfDecompress(pattern, 7);
  ASSERT_TRUE(repeated.ok()) << repeated.status().ToString();
  EXPECT_EQ(repeated.value(), Bytes("abababa"));
}

TEST(LzfTest, RoundTripsEmptyShortRandomAndRepetitiveData) {
  EXPECT_TRUE(LzfCompress({}).empty());
  EXPECT_EQ(RoundTrip({}), std::vector<uint8_t>{});
  EXPECT_EQ(RoundTrip(Bytes("a")), Bytes("a"));
  EXPECT_EQ(RoundTrip(Bytes("abcab")), Bytes("abcab"));
  const std::vector<uint8_t> random = RandomBytes(100'000, 1);
  EXPECT_EQ(RoundTrip(random), random);
  std::vector<uint8_t> text;
  for (int i = 0; i < 5000; ++i) test::Append(text, "point " + std::to_string(i % 97) + " nan\n");
  EXPECT_EQ(RoundTrip(text), text);
}

TEST(LzfTest, CompressesRunsAndFarRepeats) {
  const std::vector<uint8_t> zeros(200'000, 0);
  EXPECT_LT(LzfCompress(zeros).size(), zeros.size() / 50);
  EXPECT_EQ(RoundTrip(zeros), zeros);
  // A block repeated at a distance beyond the 8 KiB window, and one within it.
  std::vector<uint8_t> block = RandomBytes(5000, 2);
  std::vector<uint8_t> input = block;
  input.insert(input.end(), block.begin(), block.end());
  const std::vector<uint8_t> gap = RandomBytes(9000, 3);
  input.insert(input.end(), gap.begin(), gap.end());
  input.insert(input.end(), block.begin(), block.end());
  EXPECT_EQ(RoundTrip(input), input);
  EXPECT_LT(LzfCompress(input).size(), input.size() - 4000);
}

TEST(LzfTest, IncompressibleDataGrowsByAtMostOneByteIn32) {
  const std::vector<uint8_t> random = RandomBytes(32 * 1000, 4);
  EXPECT_LE(LzfCompress(random).size(), random.size() + random.size() / 32 + 1);
}

TEST(LzfTest, RefusesBackReferenceBeforeTheStart) {
  ExpectRefused(LzfDecompress(std::vector<uint8_t>{0x20, 0x05}, 10), ErrorCode::kInvalidArgument,
                "before the start");
  // One byte of output, then a reference two bytes back.
  ExpectRefused(LzfDecompress(std::vector<uint8_t>{0x00, 'a', 0x20, 0x01}, 4),
                ErrorCode::kInvalidArgument, "before the start");
}

TEST(LzfTest, RefusesTruncatedStreams) {
  ExpectRefused(LzfDecompress(std::vector<uint8_t>{0x05, 'a', 'b'}, 6), ErrorCode::kInvalidArgument,
                "past the end");
  ExpectRefused(LzfDecompress(std::vector<uint8_t>{0x00, 'a', 0x20}, 4),
                ErrorCode::kInvalidArgument, "cut off");
  ExpectRefused(LzfDecompress(std::vector<uint8_t>{0x00, 'a', 0xE0, 0x01}, 12),
                ErrorCode::kInvalidArgument, "cut off");
}

TEST(LzfTest, RefusesStreamsOfTheWrongExpandedSize) {
  const std::vector<uint8_t> stream = {0x02, 'a', 'b', 'c', 0x20, 0x02};
  ExpectRefused(LzfDecompress(stream, 5), ErrorCode::kInvalidArgument, "expands beyond 5 bytes");
  ExpectRefused(LzfDecompress(stream, 2), ErrorCode::kInvalidArgument, "expands beyond 2 bytes");
  ExpectRefused(LzfDecompress(stream, 7), ErrorCode::kInvalidArgument,
                "expands to 6 bytes, expected 7");
}

TEST(LzfTest, RandomStreamsNeverDecodeToAWrongSize) {
  std::mt19937 generator(5);
  int decoded = 0;
  for (int trial = 0; trial < 2000; ++trial) {
    const std::vector<uint8_t> stream = RandomBytes(1 + generator() % 64, trial);
    const size_t expected = generator() % 256;
    Result<std::vector<uint8_t>> out = LzfDecompress(stream, expected);
    if (out.ok()) {
      EXPECT_EQ(out->size(), expected);
      ++decoded;
    } else {
      EXPECT_EQ(out.status().code(), ErrorCode::kInvalidArgument);
    }
  }
  EXPECT_LT(decoded, 2000);
}

}  // namespace
}  // namespace affmap
