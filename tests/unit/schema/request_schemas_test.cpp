// Request bodies: scan meta, map PUT, labels PUT and model POST.
#include "schema_test_util.h"

namespace affmap::schema_test {
namespace {

json Identity() { return {{"t", {0, 0, 0}}, {"q", {1, 0, 0, 0}}}; }

json Meta() {
  return {{"sensor_pose", {{"t", {0.1, 0, 1.2}}, {"q", {0.5, -0.5, 0.5, -0.5}}}},
          {"base_pose", Identity()},
          {"name", "office1 view 3"},
          {"captured_at", "2026-12-12T01:02:03.456Z"}};
}

json Edited(json value, const std::string& pointer, const json& replacement) {
  value[json::json_pointer(pointer)] = replacement;
  return value;
}

TEST(ScanMetaSchema, ValidMetas) {
  EXPECT_TRUE(Passes(Check("scan_meta.schema.json", Meta())));
  EXPECT_TRUE(Passes(Check("scan_meta.schema.json", json::object())));
  EXPECT_TRUE(Passes(Check("scan_meta.schema.json", {{"base_pose", Identity()}})));
  EXPECT_TRUE(
      Passes(Check("scan_meta.schema.json", {{"captured_at", "2026-01-01T00:00:00+02:00"}})));
}

TEST(ScanMetaSchema, QuaternionNeedsFourNumbers) {
  json five = Edited(Meta(), "/sensor_pose/q", {1, 0, 0, 0, 0});
  EXPECT_TRUE(FailsWith(Check("scan_meta.schema.json", five, "meta"),
                        "meta.sensor_pose.q: expected 4 items, got 5"));
  json three = Edited(Meta(), "/base_pose/q", {1, 0, 0});
  EXPECT_TRUE(
      FailsWith(Check("scan_meta.schema.json", three), "base_pose.q: expected 4 items, got 3"));
  json text = Edited(Meta(), "/base_pose/q/2", "0");
  EXPECT_TRUE(FailsWith(Check("scan_meta.schema.json", text),
                        "base_pose.q[2]: expected number, got string"));
}

TEST(ScanMetaSchema, OtherFields) {
  json no_q = Meta();
  no_q["sensor_pose"].erase("q");
  EXPECT_TRUE(
      FailsWith(Check("scan_meta.schema.json", no_q), "sensor_pose: missing required field 'q'"));
  EXPECT_TRUE(FailsWith(Check("scan_meta.schema.json", Edited(Meta(), "/sensor_pose/r", 1)),
                        "sensor_pose: unknown field 'r'"));
  EXPECT_TRUE(FailsWith(Check("scan_meta.schema.json", Edited(Meta(), "/base_pose/t", {1, 2})),
                        "base_pose.t: expected 3 items, got 2"));
  EXPECT_TRUE(
      FailsWith(Check("scan_meta.schema.json", Edited(Meta(), "/name", std::string(201, 'n'))),
                "name: must be at most 200 characters long, got 201"));
  EXPECT_TRUE(FailsWith(Check("scan_meta.schema.json", Edited(Meta(), "/captured_at", "yesterday")),
                        "captured_at: does not match pattern"));
  EXPECT_TRUE(FailsWith(Check("scan_meta.schema.json", Edited(Meta(), "/sensorpose", Identity())),
                        "(root): unknown field 'sensorpose'"));
}

TEST(MapPutSchema, Settings) {
  const char* schema = "map_put.schema.json";
  EXPECT_TRUE(Passes(Check(schema, json::object())));
  EXPECT_TRUE(Passes(Check(schema, {{"resolution_m", 0.02}, {"max_range_m", 8}})));
  EXPECT_TRUE(FailsWith(Check(schema, {{"resolution_m", 0.005}}),
                        "resolution_m: must be >= 0.01, got 0.005"));
  EXPECT_TRUE(FailsWith(Check(schema, {{"resolution_m", 2}}), "resolution_m: must be <= 1"));
  EXPECT_TRUE(FailsWith(Check(schema, {{"max_range_m", 0.4}}), "max_range_m: must be >= 0.5"));
  EXPECT_TRUE(FailsWith(Check(schema, {{"max_range_m", 101}}), "max_range_m: must be <= 100"));
  EXPECT_TRUE(
      FailsWith(Check(schema, {{"resolution", 0.1}}), "(root): unknown field 'resolution'"));
}

json LabelsPut() {
  return {{"labels",
           {{"pushable_forward", true},
            {"pushable_backward", false},
            {"pushable_left", false},
            {"pushable_right", true},
            {"liftable", true},
            {"graspable", false}}},
          {"apply_to", "object"}};
}

TEST(LabelsPutSchema, SixBooleans) {
  const char* schema = "labels_put.schema.json";
  EXPECT_TRUE(Passes(Check(schema, LabelsPut())));
  json segment_only = LabelsPut();
  segment_only.erase("apply_to");
  EXPECT_TRUE(Passes(Check(schema, segment_only)));
  json five = LabelsPut();
  five["labels"].erase("graspable");
  EXPECT_TRUE(FailsWith(Check(schema, five), "labels: missing required field 'graspable'"));
  EXPECT_TRUE(FailsWith(Check(schema, Edited(LabelsPut(), "/labels/liftable", 1)),
                        "labels.liftable: expected boolean, got integer"));
  EXPECT_TRUE(FailsWith(Check(schema, Edited(LabelsPut(), "/labels/sittable", true)),
                        "labels: unknown field 'sittable'"));
  EXPECT_TRUE(FailsWith(Check(schema, Edited(LabelsPut(), "/apply_to", "scan")),
                        "apply_to: must be one of segment, object"));
  EXPECT_TRUE(FailsWith(Check(schema, {{"apply_to", "segment"}}),
                        "(root): missing required field 'labels'"));
}

TEST(ModelPostSchema, Sources) {
  const char* schema = "model_post.schema.json";
  json full = {{"name", "office v2"},
               {"maps", {"office", "lab-2"}},
               {"synthetic_seeds", "1-20"},
               {"folds", 5},
               {"l2", 0.01},
               {"activate", true}};
  EXPECT_TRUE(Passes(Check(schema, full)));
  EXPECT_TRUE(Passes(Check(schema, {{"synthetic_seeds", "7"}})));
  EXPECT_TRUE(Passes(Check(schema, {{"maps", {"office"}}, {"l2", 0}})));
  EXPECT_TRUE(FailsWith(Check(schema, {{"name", "no source"}}),
                        "(root): matches none of the anyOf schemas"));
  EXPECT_TRUE(FailsWith(Check(schema, {{"maps", json::array()}}),
                        "maps: expected at least 1 items, got 0"));
}

TEST(ModelPostSchema, Values) {
  const char* schema = "model_post.schema.json";
  json base = {{"maps", {"office"}}};
  EXPECT_TRUE(FailsWith(Check(schema, Edited(base, "/folds", 1)), "folds: must be >= 2, got 1"));
  EXPECT_TRUE(FailsWith(Check(schema, Edited(base, "/folds", 11)), "folds: must be <= 10"));
  EXPECT_TRUE(
      FailsWith(Check(schema, Edited(base, "/folds", 2.5)), "folds: expected integer, got number"));
  EXPECT_TRUE(FailsWith(Check(schema, Edited(base, "/l2", -0.1)), "l2: must be >= 0, got -0.1"));
  EXPECT_TRUE(FailsWith(Check(schema, Edited(base, "/synthetic_seeds", "a-b")),
                        "synthetic_seeds: does not match pattern"));
  EXPECT_TRUE(Passes(Check(schema, Edited(base, "/member_seeds", {"1-60", "61-120"}))));
  EXPECT_TRUE(FailsWith(Check(schema, Edited(base, "/member_seeds", {"1-60"})),
                        "member_seeds: expected at least 2 items, got 1"));
  EXPECT_TRUE(FailsWith(Check(schema, Edited(base, "/member_seeds", {"1", "x"})),
                        "member_seeds[1]: does not match pattern"));
  EXPECT_TRUE(FailsWith(Check(schema, Edited(base, "/activate", "yes")),
                        "activate: expected boolean, got string"));
  EXPECT_TRUE(FailsWith(Check(schema, Edited(base, "/maps/0", "bad name")),
                        "maps[0]: does not match pattern"));
  EXPECT_TRUE(FailsWith(Check(schema, Edited(base, "/maps/0", "a..b")), "maps[0]: must not match"));
  EXPECT_TRUE(
      FailsWith(Check(schema, Edited(base, "/epochs", 3)), "(root): unknown field 'epochs'"));
}

TEST(MapName, ConventionsOfTheContract) {
  const char* name = "common.schema.json#/$defs/map_name";
  for (const std::string& good :
       std::vector<std::string>{"office", "a", "Lab_2.v-1", std::string(64, 'm')}) {
    EXPECT_TRUE(Passes(Check(name, good))) << good;
  }
  EXPECT_TRUE(FailsWith(Check(name, std::string(65, 'm')), "(root): does not match pattern"));
  EXPECT_TRUE(FailsWith(Check(name, "-lead"), "(root): does not match pattern"));
  EXPECT_TRUE(FailsWith(Check(name, "a/b"), "(root): does not match pattern"));
  EXPECT_TRUE(FailsWith(Check(name, "x..y"), "(root): must not match"));
  EXPECT_TRUE(FailsWith(Check(name, ""), "(root): does not match pattern"));
}

}  // namespace
}  // namespace affmap::schema_test
