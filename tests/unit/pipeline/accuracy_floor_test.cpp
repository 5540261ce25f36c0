// Accuracy regression floors: Table II of the embedded default model on the public labelled sets,
// exactly what `affmap eval --scenes DIR` prints. Reads ../shared/data/synthetic-office and
// ../shared/data/mosd-affordance (CI has them beside the checkout); skips when they are absent.
// The floors sit a little under the figures in the README's Accuracy section, so that a change
// that loses accuracy fails here instead of only in a table nobody re-measured.
#include <gtest/gtest.h>

#include <filesystem>
#include <sstream>

#include "pipeline/affordance_model.h"
#include "pipeline/labelled_rows.h"
#include "pipeline/model_evaluation.h"

namespace affmap {
namespace {

namespace fs = std::filesystem;

struct AccuracyFloor {
  const char* data_set;               ///< folder under ../shared/data
  double min_positive_precision = 0;  ///< average over labels, positive class
  double min_positive_recall = 0;
  double min_weighted_precision = 0;  ///< WEKA's class-weighted average
  double min_weighted_recall = 0;
};

/// Table II of the default model on every scene folder under root, as `affmap eval` makes it.
Result<Table2> DefaultModelTable(const fs::path& root) {
  auto folders = FindSceneFolders({root});
  if (!folders.ok()) return folders.status();
  auto model_file = EmbeddedDefaultModel();
  if (!model_file.ok()) return model_file.status();
  std::ostringstream progress;
  auto evaluation = EvaluateModel(*folders, *model_file, PipelineConfig{}, progress);
  if (!evaluation.ok()) return evaluation.status();
  return evaluation->table;
}

class AccuracyFloorTest : public ::testing::TestWithParam<AccuracyFloor> {};

TEST_P(AccuracyFloorTest, DefaultModelStaysAboveTheMeasuredFigures) {
  const AccuracyFloor& floor = GetParam();
  const fs::path root = fs::path(AFFMAP_SHARED_DATA_DIR) / floor.data_set;
  if (!fs::is_directory(root)) GTEST_SKIP() << root << " not found (../shared/data is not here)";
  auto table = DefaultModelTable(root);
  ASSERT_TRUE(table.ok()) << table.status().ToString();
  std::ostringstream shown;
  shown << floor.data_set << ", " << table->segments << " segments:\n" << FormatTable2(*table);
  EXPECT_GE(table->average_positive.precision, floor.min_positive_precision) << shown.str();
  EXPECT_GE(table->average_positive.recall, floor.min_positive_recall) << shown.str();
  EXPECT_GE(table->average_weighted.precision, floor.min_weighted_precision) << shown.str();
  EXPECT_GE(table->average_weighted.recall, floor.min_weighted_recall) << shown.str();
}

// Measured (README, Accuracy): synthetic-office 80.2 / 82.8 positive, 93.5 / 93.1 weighted;
// mosd-affordance 87.6 / 89.9 positive, 81.6 / 81.5 weighted.
INSTANTIATE_TEST_SUITE_P(
    SharedData, AccuracyFloorTest,
    ::testing::Values(AccuracyFloor{"synthetic-office", 0.80, 0.82, 0.93, 0.92},
                      AccuracyFloor{"mosd-affordance", 0.87, 0.89, 0.81, 0.81}),
    [](const ::testing::TestParamInfo<AccuracyFloor>& info) {
      return info.param.data_set[0] == 's' ? std::string("synthetic_office")
                                           : std::string("mosd_affordance");
    });

}  // namespace
}  // namespace affmap
