// Response bodies: a valid example of each passes; one edited field fails, naming its path.
#include <set>

#include "response_examples.h"
#include "schema_test_util.h"

namespace affmap::schema_test {
namespace {

json Edit(const ResponseCase& test) {
  json value = test.valid;
  json::json_pointer pointer(test.pointer);
  if (test.erase) {
    value[pointer.parent_pointer()].erase(pointer.back());
  } else {
    value[pointer] = test.bad_value;
  }
  return value;
}

TEST(ResponseSchemas, ValidExamplesPassAndEditsFailWithTheirPath) {
  for (const ResponseCase& test : ResponseCases()) {
    SCOPED_TRACE(test.schema + " " + test.pointer);
    EXPECT_TRUE(Passes(Check(test.schema, test.valid)));
    EXPECT_TRUE(FailsWith(Check(test.schema, Edit(test)), test.expected));
  }
}

TEST(ResponseSchemas, EveryResponseFileHasACase) {
  std::set<std::string> covered;
  for (const ResponseCase& test : ResponseCases()) covered.insert(test.schema);
  for (const std::string& name : SchemaSet::Embedded().Names()) {
    if (name == "common.schema.json" || name == "config.schema.json") continue;
    if (name == "scan_meta.schema.json" || name == "map_put.schema.json" ||
        name == "labels_put.schema.json" || name == "model_post.schema.json") {
      continue;  // requests: request_schemas_test.cpp
    }
    EXPECT_EQ(covered.count(name), 1u) << name << " has no response case";
  }
}

TEST(ResponseSchemas, NullablesAcceptNull) {
  json segment = SegmentExample();
  segment["labels"] = nullptr;
  segment["object"] = 3;
  EXPECT_TRUE(Passes(Check("common.schema.json#/$defs/Segment", segment)));
  json model = ModelExample();
  model["metrics"] = nullptr;
  model["source"] = "embedded";
  EXPECT_TRUE(Passes(Check("common.schema.json#/$defs/Model", model)));
  json scan = ScanExample();
  scan["captured_at"] = "2026-12-12T00:00:00Z";
  scan["model_id"] = nullptr;
  scan["name"] = nullptr;
  EXPECT_TRUE(Passes(Check("common.schema.json#/$defs/Scan", scan)));
  json queued = JobExample();
  queued["state"] = "queued";
  queued["progress"] = 0;
  queued["result"] = nullptr;
  EXPECT_TRUE(Passes(Check("common.schema.json#/$defs/Job", queued)));
}

TEST(ResponseSchemas, SegmentMessagesForCommonMistakes) {
  const std::string segment = "common.schema.json#/$defs/Segment";
  json wrong_labels = SegmentExample();
  wrong_labels["labels"]["liftable"] = "yes";
  EXPECT_TRUE(FailsWith(Check(segment, wrong_labels), "labels.liftable: expected boolean"));
  json five = SegmentExample();
  five["probabilities"].erase("graspable");
  EXPECT_TRUE(FailsWith(Check(segment, five), "probabilities: missing required field 'graspable'"));
  json seven = SegmentExample();
  seven["probabilities"]["sittable"] = 0.5;
  EXPECT_TRUE(FailsWith(Check(segment, seven), "probabilities: unknown field 'sittable'"));
  json zero_id = SegmentExample();
  zero_id["id"] = 0;
  EXPECT_TRUE(FailsWith(Check(segment, zero_id), "id: must be >= 1, got 0"));
}

}  // namespace
}  // namespace affmap::schema_test
