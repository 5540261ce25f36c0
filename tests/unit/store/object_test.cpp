#include <gtest/gtest.h>

#include "store_test_util.h"

namespace affmap::store {
namespace {

using test::StoreTest;

ObjectRecord MakeObject(int64_t id, std::vector<int64_t> members) {
  ObjectRecord object;
  object.id = id;
  object.probabilities = {0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.6f};
  object.entropy = 0.75;
  object.num_points = 1000 + id;
  object.member_segments = std::move(members);
  return object;
}

std::optional<int64_t> ObjectOf(Store& store, const std::string& map, int64_t segment_id) {
  Result<SegmentRecord> segment = store.GetSegment(map, segment_id);
  EXPECT_TRUE(segment.ok()) << segment.status().ToString();
  return segment.ok() ? segment->object_id : std::nullopt;
}

TEST_F(StoreTest, ReplaceObjectsSetsObjectIdsAndClearsTheRest) {
  std::vector<SegmentRecord> s;
  test::InsertSample(*store_, "lab", 4, &s);
  ASSERT_TRUE(
      store_->ReplaceObjects("lab", {MakeObject(1, {s[0].id, s[1].id}), MakeObject(2, {s[2].id})})
          .ok());
  EXPECT_EQ(ObjectOf(*store_, "lab", s[0].id), 1);
  EXPECT_EQ(ObjectOf(*store_, "lab", s[1].id), 1);
  EXPECT_EQ(ObjectOf(*store_, "lab", s[2].id), 2);
  EXPECT_EQ(ObjectOf(*store_, "lab", s[3].id), std::nullopt);

  Result<std::vector<ObjectRecord>> objects = store_->ListObjects("lab");
  ASSERT_TRUE(objects.ok()) << objects.status().ToString();
  ASSERT_EQ(objects->size(), 2u);
  EXPECT_EQ((*objects)[0].id, 1);
  EXPECT_EQ((*objects)[0].map, "lab");
  EXPECT_EQ((*objects)[0].member_segments, (std::vector<int64_t>{s[0].id, s[1].id}));
  EXPECT_EQ((*objects)[0].probabilities, MakeObject(1, {}).probabilities);
  EXPECT_DOUBLE_EQ((*objects)[0].entropy, 0.75);
  EXPECT_EQ((*objects)[1].num_points, 1002);

  // A second merge replaces everything: object 1 is gone, s[0] is free, s[3] joins 5.
  ASSERT_TRUE(store_->ReplaceObjects("lab", {MakeObject(5, {s[1].id, s[3].id})}).ok());
  EXPECT_EQ(ObjectOf(*store_, "lab", s[0].id), std::nullopt);
  EXPECT_EQ(ObjectOf(*store_, "lab", s[2].id), std::nullopt);
  EXPECT_EQ(ObjectOf(*store_, "lab", s[3].id), 5);
  objects = store_->ListObjects("lab");
  ASSERT_TRUE(objects.ok());
  ASSERT_EQ(objects->size(), 1u);
  EXPECT_EQ((*objects)[0].member_segments, (std::vector<int64_t>{s[1].id, s[3].id}));
  Result<std::vector<SegmentRecord>> listed = store_->ListSegments("lab");
  ASSERT_TRUE(listed.ok());
  EXPECT_EQ((*listed)[3].object_id, 5);
}

TEST_F(StoreTest, ReplaceObjectsRefusesForeignOrSharedMembersAndKeepsTheOldObjects) {
  std::vector<SegmentRecord> lab, other;
  test::InsertSample(*store_, "lab", 2, &lab);
  test::InsertSample(*store_, "other", 1, &other);
  ASSERT_TRUE(store_->ReplaceObjects("lab", {MakeObject(1, {lab[0].id})}).ok());

  Status status = store_->ReplaceObjects("lab", {MakeObject(2, {lab[1].id, other[0].id})});
  EXPECT_EQ(status.code(), ErrorCode::kNotFound) << status.ToString();
  status = store_->ReplaceObjects("lab", {MakeObject(2, {lab[1].id}), MakeObject(3, {lab[1].id})});
  EXPECT_EQ(status.code(), ErrorCode::kInvalidValue) << status.ToString();
  status = store_->ReplaceObjects("lab", {MakeObject(2, {}), MakeObject(2, {})});
  EXPECT_EQ(status.code(), ErrorCode::kInvalidValue) << status.ToString();

  Result<std::vector<ObjectRecord>> objects = store_->ListObjects("lab");
  ASSERT_TRUE(objects.ok());
  ASSERT_EQ(objects->size(), 1u);
  EXPECT_EQ((*objects)[0].id, 1);
  EXPECT_EQ(ObjectOf(*store_, "lab", lab[0].id), 1);
  EXPECT_EQ(ObjectOf(*store_, "lab", lab[1].id), std::nullopt);
  EXPECT_EQ(ObjectOf(*store_, "other", other[0].id), std::nullopt);
  EXPECT_EQ(store_->ReplaceObjects("nowhere", {}).code(), ErrorCode::kNotFound);
}

TEST_F(StoreTest, OctreeIsSavedReplacedAndLoaded) {
  ASSERT_TRUE(store_->EnsureMap({"lab", 0.05, 5.0, ""}).ok());
  EXPECT_EQ(store_->LoadOctree("lab").status().code(), ErrorCode::kNotFound);
  const std::string bt = test::RandomBytes(10000, 3) + std::string(5, '\0');
  ASSERT_TRUE(store_->SaveOctree("lab", bt, 7).ok());
  Result<std::pair<std::string, int64_t>> loaded = store_->LoadOctree("lab");
  ASSERT_TRUE(loaded.ok()) << loaded.status().ToString();
  EXPECT_EQ(loaded->first, bt);
  EXPECT_EQ(loaded->second, 7);
  ASSERT_TRUE(store_->SaveOctree("lab", "newer", 9).ok());
  loaded = store_->LoadOctree("lab");
  ASSERT_TRUE(loaded.ok());
  EXPECT_EQ(loaded->first, "newer");
  EXPECT_EQ(loaded->second, 9);
  EXPECT_EQ(store_->SaveOctree("nowhere", bt, 1).code(), ErrorCode::kNotFound);
}

}  // namespace
}  // namespace affmap::store
