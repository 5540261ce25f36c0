// The Table II JSON the learning module writes (affmap train, model metrics, job results)
// matches common.schema.json#/$defs/table2.
#include "learning/metrics.h"
#include "schema_test_util.h"

namespace affmap::schema_test {
namespace {

const char kTable2[] = "common.schema.json#/$defs/table2";

TEST(Table2Contract, LearningOutputMatchesTheSchema) {
  std::array<ConfusionCounts, kNumLabels> counts{};
  for (int label = 0; label < kNumLabels; ++label) {
    counts[label] = {10 + label, 2, 3 * label, 40};
  }
  json table = Table2ToJson(Table2FromCounts(counts));
  EXPECT_TRUE(Passes(Check(kTable2, table))) << table.dump();
  table["labels"][1]["precision"] = 1.5;
  EXPECT_TRUE(FailsWith(Check(kTable2, table), "labels[1].precision: must be <= 1, got 1.5"));
}

TEST(Table2Contract, EmptyClassesStayInRange) {
  std::array<ConfusionCounts, kNumLabels> counts{};  // no rows at all: every ratio is 1.0
  EXPECT_TRUE(Passes(Check(kTable2, Table2ToJson(Table2FromCounts(counts)))));
}

}  // namespace
}  // namespace affmap::schema_test
