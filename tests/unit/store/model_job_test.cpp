#include <gtest/gtest.h>

#include "store/clock.h"
#include "store_test_util.h"

namespace affmap::store {
namespace {

using test::StoreTest;

ModelRecord MakeModel(const std::string& name, bool active) {
  ModelRecord model;
  model.name = name;
  model.source = "trained";
  model.model_json = R"({"format":"affmap-model","name":")" + name + "\"}";
  model.metrics_json = R"({"threshold":0.5})";
  model.active = active;
  return model;
}

std::vector<int64_t> ActiveIds(Store& store) {
  std::vector<int64_t> ids;
  Result<std::vector<ModelRecord>> models = store.ListModels();
  EXPECT_TRUE(models.ok());
  if (!models.ok()) return ids;
  for (const ModelRecord& model : models.value()) {
    EXPECT_TRUE(model.model_json.empty());
    if (model.active) ids.push_back(model.id);
  }
  return ids;
}

TEST_F(StoreTest, OnlyOneModelIsActive) {
  EXPECT_EQ(store_->ActiveModelId().status().code(), ErrorCode::kNotFound);
  Result<int64_t> a = store_->InsertModel(MakeModel("a", true));
  Result<int64_t> b = store_->InsertModel(MakeModel("b", false));
  ASSERT_TRUE(a.ok() && b.ok()) << a.status().ToString() << b.status().ToString();
  EXPECT_EQ(store_->ActiveModelId().value(), a.value());
  ASSERT_TRUE(store_->SetActiveModel(b.value()).ok());
  EXPECT_EQ(store_->ActiveModelId().value(), b.value());
  EXPECT_EQ(ActiveIds(*store_), std::vector<int64_t>{b.value()});
  Result<int64_t> c = store_->InsertModel(MakeModel("c", true));
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(ActiveIds(*store_), std::vector<int64_t>{c.value()});

  EXPECT_EQ(store_->SetActiveModel(12345).code(), ErrorCode::kNotFound);
  EXPECT_EQ(store_->ActiveModelId().value(), c.value());  // the failed switch rolled back

  Result<ModelRecord> got = store_->GetModel(a.value());
  ASSERT_TRUE(got.ok());
  EXPECT_EQ(got->name, "a");
  EXPECT_EQ(got->source, "trained");
  EXPECT_EQ(got->model_json, MakeModel("a", true).model_json);
  EXPECT_EQ(got->metrics_json, R"({"threshold":0.5})");
  EXPECT_FALSE(got->created_at.empty());
  EXPECT_FALSE(got->active);
  EXPECT_EQ(store_->GetModel(999).status().code(), ErrorCode::kNotFound);
}

TEST_F(StoreTest, JobsAreUpdatedAndUnfinishedOnesFailAfterARestart) {
  JobRecord job;
  job.kind = "train";
  job.state = "queued";
  job.params_json = R"({"folds":5})";
  Result<int64_t> queued = store_->InsertJob(job);
  job.state = "running";
  Result<int64_t> running = store_->InsertJob(job);
  job.state = "succeeded";
  Result<int64_t> done = store_->InsertJob(job);
  ASSERT_TRUE(queued.ok() && running.ok() && done.ok());

  Result<JobRecord> got = store_->GetJob(running.value());
  ASSERT_TRUE(got.ok());
  got->progress = 0.5;
  got->message = "fold 3 of 5";
  got->updated_at = "";
  ASSERT_TRUE(store_->UpdateJob(got.value()).ok());
  Result<JobRecord> updated = store_->GetJob(running.value());
  ASSERT_TRUE(updated.ok());
  EXPECT_DOUBLE_EQ(updated->progress, 0.5);
  EXPECT_EQ(updated->message, "fold 3 of 5");
  EXPECT_EQ(updated->params_json, R"({"folds":5})");
  EXPECT_EQ(updated->kind, "train");
  JobRecord ghost;
  ghost.id = 999;
  ghost.state = "failed";
  EXPECT_EQ(store_->UpdateJob(ghost).code(), ErrorCode::kNotFound);

  Reopen();
  const std::string at = NowRfc3339();
  ASSERT_TRUE(store_->FailUnfinishedJobs(at).ok());
  for (int64_t id : {queued.value(), running.value()}) {
    Result<JobRecord> failed = store_->GetJob(id);
    ASSERT_TRUE(failed.ok());
    EXPECT_EQ(failed->state, "failed");
    EXPECT_EQ(failed->updated_at, at);
    EXPECT_NE(failed->error_json.find("interrupted"), std::string::npos) << failed->error_json;
  }
  Result<JobRecord> kept = store_->GetJob(done.value());
  ASSERT_TRUE(kept.ok());
  EXPECT_EQ(kept->state, "succeeded");
  EXPECT_TRUE(kept->error_json.empty());
}

TEST(ClockTest, NowIsRfc3339UtcWithMilliseconds) {
  const std::string now = NowRfc3339();
  ASSERT_EQ(now.size(), 24u) << now;
  EXPECT_EQ(now[4], '-');
  EXPECT_EQ(now[10], 'T');
  EXPECT_EQ(now[19], '.');
  EXPECT_EQ(now.back(), 'Z');
  EXPECT_GE(now.substr(0, 4), "2024");
}

}  // namespace
}  // namespace affmap::store
