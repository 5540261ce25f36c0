// Training a model from generated scenes as a job, and activating it (stored segments are
// re-scored), then going back to the embedded model.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <map>
#include <set>
#include <thread>

#include "http_util.h"
#include "suite_server.h"
#include "test_clouds.h"

namespace affmap::itest {
namespace {

class ModelsTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() { server_.Start({}); }
  static void TearDownTestSuite() { server_.Stop(); }
  void SetUp() override {
    AFFMAP_REQUIRE_SERVER(server_);
    client_ = server_.get()->Client();
  }
  httplib::Result PostModel(const std::string& body) {
    return client_->Post("/v1/models", body, "application/json");
  }
  /// Uploads the box scene into map and returns the map's segments (up to 1000).
  json UploadBoxScene(const std::string& map) {
    const BoxScene scene;
    auto up = UploadScan(*client_, map, BoxScenePcd(scene, PcdEncoding::kBinary),
                         BoxSceneMeta(scene, map));
    EXPECT_TRUE(IsJson(up, 201, "scan_created.schema.json"));
    return BodyJson(client_->Get(("/v1/maps/" + map + "/segments?limit=1000").c_str()));
  }
  /// Polls the job until it ends (up to 5 minutes); its last state.
  json WaitForJob(int64_t id) {
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::minutes(5);
    json job;
    double progress = 0;
    while (std::chrono::steady_clock::now() < deadline) {
      auto res = client_->Get(("/v1/jobs/" + std::to_string(id)).c_str());
      EXPECT_TRUE(IsJson(res, 200, "common.schema.json#/$defs/Job"));
      job = BodyJson(res);
      if (job["state"] == "succeeded" || job["state"] == "failed") return job;
      EXPECT_GE(job["progress"].get<double>(), progress - 1e-12) << "progress went back";
      progress = job.value("progress", 0.0);
      std::this_thread::sleep_for(std::chrono::milliseconds(500));
    }
    ADD_FAILURE() << "job " << id << " did not end in 5 minutes: " << job.dump();
    return job;
  }

  static inline SuiteServer server_;
  std::unique_ptr<httplib::Client> client_;
};

TEST_F(ModelsTest, BadTrainingRequests) {
  EXPECT_TRUE(IsError(PostModel("{\"folds\": "), 400, "bad_request"));
  EXPECT_TRUE(IsError(PostModel(R"({"synthetic_seeds": "1-2", "flods": 2})"), 400, "bad_request"));
  EXPECT_TRUE(IsErrorAmong(PostModel(R"({"synthetic_seeds": "1-2", "folds": 1})"), {400, 422}));
  EXPECT_TRUE(IsErrorAmong(PostModel(R"({"synthetic_seeds": "1-2", "l2": -1})"), {400, 422}));
  EXPECT_TRUE(IsErrorAmong(PostModel("{}"), {400, 422}));  // no source
  EXPECT_TRUE(IsErrorAmong(PostModel(R"({"synthetic_seeds": "banana"})"), {400, 422}));
  EXPECT_TRUE(IsError(PostModel(R"({"maps": ["no-such-map"]})"), 404, "not_found"));
  EXPECT_TRUE(IsError(PostModel(R"({"synthetic_seeds": "1", "classifier": "classifier_svm"})"), 422,
                      "invalid_value"));
  EXPECT_TRUE(IsError(PostModel(R"({"synthetic_seeds": "1", "classifier": "Bad Name"})"), 400,
                      "bad_request"));
  EXPECT_TRUE(IsError(PostModel(R"({"synthetic_seeds": "1", "options": 5})"), 400, "bad_request"));
  EXPECT_TRUE(
      IsError(PostModel(R"({"synthetic_seeds": "1", "prior": "median"})"), 400, "bad_request"));
  auto balanced = PostModel(R"({"synthetic_seeds": "1", "prior": "scored",
                                "options": {"balance_classes": true}})");
  ASSERT_TRUE(balanced);
  EXPECT_TRUE(IsError(balanced, 422, "invalid_value"));
  EXPECT_NE(balanced->body.find("balance_classes"), std::string::npos) << balanced->body;
  // The plugin judges its own options before any job starts, naming the key.
  auto bad_weight = PostModel(
      R"({"synthetic_seeds": "1", "classifier": "classifier_gbt", "options": {"positive_weight": 0}})");
  ASSERT_TRUE(bad_weight);
  EXPECT_TRUE(IsError(bad_weight, 422, "invalid_value"));
  EXPECT_NE(bad_weight->body.find("positive_weight"), std::string::npos) << bad_weight->body;
  EXPECT_TRUE(IsError(PostModel(R"({"synthetic_seeds": "1", "options": {"lambda": 1}})"), 422,
                      "invalid_value"));
  // Monotone constraints by name are resolved against the server's feature layout first.
  auto bad_feature = PostModel(
      R"({"synthetic_seeds": "1", "classifier": "classifier_gbt",
          "options": {"monotone": {"liftable": {"weight_kg": -1}}}})");
  ASSERT_TRUE(bad_feature);
  EXPECT_TRUE(IsError(bad_feature, 422, "invalid_value"));
  EXPECT_NE(bad_feature->body.find("weight_kg"), std::string::npos) << bad_feature->body;
  EXPECT_TRUE(IsError(PostModel(R"({"synthetic_seeds": "1", "options": {"monotone": "physical"}})"),
                      422, "invalid_value"));  // the logistic regression has no such option
  // member_seeds: two or more disjoint ranges, with maps and without synthetic_seeds.
  EXPECT_TRUE(IsError(PostModel(R"({"maps": ["m"], "member_seeds": ["1"]})"), 400, "bad_request"));
  const std::pair<const char*, const char*> refused_members[] = {
      {R"({"member_seeds": ["1", "2"]})", "member_seeds needs 'maps'"},
      {R"({"maps": ["m"], "member_seeds": ["1-3", "3-4"]})", "range 3-4 overlaps another"},
      {R"({"maps": ["m"], "member_seeds": ["1", "2"], "synthetic_seeds": "3"})", "not both"},
      {R"({"maps": ["m"], "member_seeds": ["1", "0-2"]})", "member_seeds must be 'first-last'"},
      {R"({"maps": ["m"], "member_seeds": ["1-201", "202"]})", "at most 200 seeds"},
      {R"({"maps": ["m"], "member_seeds": ["1-200", "201-400", "401"]})",
       "member_seeds: 401 seeds in all, at most 400"}};
  for (const auto& [body, message] : refused_members) {
    auto refused = PostModel(body);
    ASSERT_TRUE(refused);
    EXPECT_TRUE(IsError(refused, 422, "invalid_value")) << body;
    EXPECT_NE(refused->body.find(message), std::string::npos) << refused->body;
  }
}

// The boosted trees plugin trains through the same job and its model is used for uploads.
TEST_F(ModelsTest, TrainsAndActivatesTheBoostedTreesClassifier) {
  auto post = PostModel(
      R"({"name": "trees", "synthetic_seeds": "3", "folds": 2, "classifier": "classifier_gbt",
          "options": {"num_trees": 40, "positive_weight": 0.7, "monotone": "physical"},
          "prior": "scored", "activate": true})");
  ASSERT_TRUE(IsJson(post, 202, "job_accepted.schema.json"));
  const json done = WaitForJob(BodyJson(post)["job"]["id"]);
  ASSERT_EQ(done["state"], "succeeded") << done.dump();
  const int64_t trained = done["result"]["model_id"];
  const json model = BodyJson(client_->Get(("/v1/models/" + std::to_string(trained)).c_str()));
  EXPECT_EQ(model["classifier"], "classifier_gbt") << model.dump();
  EXPECT_TRUE(model["active"].get<bool>());
  EXPECT_EQ(model["training_options"]["num_trees"], 40) << model.dump();
  EXPECT_EQ(model["training_options"]["positive_weight"], 0.7) << model.dump();
  EXPECT_EQ(model["training_options"]["monotone"].size(), 6u) << model.dump();
  EXPECT_EQ(model["pipeline_differences"], json::array()) << model.dump();
  // No labelled scans: the generated scenes are the scored rows, so there is nothing to shift.
  EXPECT_EQ(model["log_odds_offsets"], json::array({0.0, 0.0, 0.0, 0.0, 0.0, 0.0})) << model.dump();
  const json segments = UploadBoxScene("trees");
  ASSERT_FALSE(segments["segments"].empty());
  const json models = BodyJson(client_->Get("/v1/models"));
  for (const auto& m : models["models"]) {
    if (m["source"] != "embedded") continue;
    auto back = client_->Post(("/v1/models/" + m["id"].dump() + "/activate").c_str(), "",
                              "application/json");
    EXPECT_TRUE(IsJson(back, 200, "model_activated.schema.json"));
  }
}

// A model trained under another pipeline configuration still loads, and says where it differs:
// in the model's detail and in the server's log.
TEST(ModelPipelineTest, AServerUnderAnotherGroupingNamesTheDifference) {
  if (auto missing = MissingBinaryMessage(); !missing.empty()) GTEST_FAIL() << missing;
  ServerProcess process;
  ServerOptions options;
  options.config_json = R"({"pipeline": {"features_context": {"grouping": "rules"}}})";
  const StartResult started = process.Start(options);
  ASSERT_TRUE(started.serving) << started.message;
  auto client = process.Client();
  const json models = BodyJson(client->Get("/v1/models"));
  const json model = BodyJson(client->Get(("/v1/models/" + models["active"].dump()).c_str()));
  const std::string line =
      "features_context.grouping: trained with its default, this run uses \"rules\"";
  EXPECT_EQ(model["pipeline_differences"], json::array({line})) << model.dump();
  EXPECT_EQ(process.Stop(), 0);
  EXPECT_NE(process.StderrText().find("was trained under another pipeline: " + line),
            std::string::npos)
      << process.StderrText();
}

// member_seeds over HTTP: two labelled scans, one member per seed range; the model lists as two
// members and its detail validates.
TEST_F(ModelsTest, TrainsAModelOfMembersFromSeedRanges) {
  UploadBoxScene("members");
  const json segments = UploadBoxScene("members");  // a second scan of the same scene
  json labels = {{"labels",
                  {{"pushable_forward", true},
                   {"pushable_backward", false},
                   {"pushable_left", true},
                   {"pushable_right", false},
                   {"liftable", false},
                   {"graspable", true}}},
                 {"apply_to", "segment"}};
  std::set<int64_t> scans;
  for (const auto& segment : segments["segments"]) {
    const std::string path = "/v1/maps/members/segments/" + segment["id"].dump() + "/labels";
    ASSERT_TRUE(IsJson(client_->Put(path.c_str(), labels.dump(), "application/json"), 200,
                       "labels_updated.schema.json"));
    scans.insert(segment["scan"].get<int64_t>());
  }
  ASSERT_EQ(scans.size(), 2u);
  auto post = PostModel(R"({"name": "two members", "maps": ["members"],
                            "member_seeds": ["1", "2"], "folds": 2})");
  ASSERT_TRUE(IsJson(post, 202, "job_accepted.schema.json"));
  const json done = WaitForJob(BodyJson(post)["job"]["id"]);
  ASSERT_EQ(done["state"], "succeeded") << done.dump();
  const json detail =
      BodyJson(client_->Get(("/v1/models/" + done["result"]["model_id"].dump()).c_str()));
  EXPECT_TRUE(MatchesSchema(detail, "model_detail.schema.json")) << detail.dump();
  EXPECT_EQ(detail["num_members"], 2);
  EXPECT_EQ(detail["metrics"]["segments"], segments["segments"].size());  // the scans scored
}

TEST_F(ModelsTest, TrainActivateRescore) {
  const json before = UploadBoxScene("models");
  ASSERT_FALSE(before["segments"].empty());
  const json models_before = BodyJson(client_->Get("/v1/models"));
  const int64_t embedded = models_before["active"];

  auto post = PostModel(R"({"name": "itest", "synthetic_seeds": "1-2", "folds": 2})");
  ASSERT_TRUE(IsJson(post, 202, "job_accepted.schema.json"));
  const json job = BodyJson(post)["job"];
  EXPECT_EQ(job["kind"], "train");
  EXPECT_EQ(post->get_header_value("Location"), "/v1/jobs/" + job["id"].dump());
  const json done = WaitForJob(job["id"]);
  ASSERT_EQ(done["state"], "succeeded") << done.dump();
  EXPECT_NEAR(done["progress"].get<double>(), 1.0, 1e-9);
  ASSERT_TRUE(done["result"].is_object());
  const json table2 = done["result"]["table2"];
  EXPECT_TRUE(MatchesSchema(table2, "common.schema.json#/$defs/table2"));
  EXPECT_EQ(table2["labels"].size(), 6u);
  EXPECT_GT(table2["segments"].get<int>(), 0);
  const int64_t trained = done["result"]["model_id"];

  const json models = BodyJson(client_->Get("/v1/models"));
  EXPECT_EQ(models["active"], embedded) << "training must not activate unless asked";
  bool listed = false;
  for (const auto& m : models["models"]) {
    if (m["id"] != trained) continue;
    listed = true;
    EXPECT_EQ(m["name"], "itest");
    EXPECT_EQ(m["source"], "trained");
    EXPECT_FALSE(m["active"].get<bool>());
    EXPECT_TRUE(m["metrics"].is_object());
  }
  EXPECT_TRUE(listed) << models.dump();

  auto activate = client_->Post(("/v1/models/" + std::to_string(trained) + "/activate").c_str(), "",
                                "application/json");
  ASSERT_TRUE(IsJson(activate, 200, "model_activated.schema.json"));
  const json activated = BodyJson(activate);
  EXPECT_EQ(activated["model"]["id"], trained);
  EXPECT_TRUE(activated["model"]["active"].get<bool>());
  EXPECT_GE(activated["rescored_segments"].get<int>(), before["total"].get<int>());
  EXPECT_EQ(BodyJson(client_->Get("/v1/models"))["active"], trained);
  const json after = BodyJson(client_->Get("/v1/maps/models/segments?limit=1000"));
  ASSERT_EQ(after["segments"].size(), before["segments"].size());
  bool changed = false;
  for (size_t i = 0; i < after["segments"].size(); ++i) {
    changed =
        changed || after["segments"][i]["probabilities"] != before["segments"][i]["probabilities"];
  }
  EXPECT_TRUE(changed) << "no stored segment was re-scored by the new model";

  auto back = client_->Post(("/v1/models/" + std::to_string(embedded) + "/activate").c_str(), "",
                            "application/json");
  ASSERT_TRUE(IsJson(back, 200, "model_activated.schema.json"));
  const json restored = BodyJson(client_->Get("/v1/maps/models/segments?limit=1000"));
  for (size_t i = 0; i < restored["segments"].size(); ++i) {
    for (const auto& [label, p] : before["segments"][i]["probabilities"].items()) {
      EXPECT_NEAR(restored["segments"][i]["probabilities"][label].get<double>(), p.get<double>(),
                  1e-9);
    }
  }
}

/// The probabilities of a map's segments, scan by scan, each scan's in segment order.
std::map<int64_t, std::vector<json>> ProbabilitiesByScan(const json& segments) {
  std::map<int64_t, std::vector<json>> by_scan;
  for (const auto& s : segments["segments"]) by_scan[s["scan"]].push_back(s["probabilities"]);
  return by_scan;
}

// Uploads that run while the active model changes back and forth end with the scores of the
// model active at the end: none keeps those of a model it took just before a swap.
TEST_F(ModelsTest, UploadsDuringActivationsEndWithTheActiveModelsScores) {
  const json reference = UploadBoxScene("swap-reference");
  ASSERT_FALSE(reference["segments"].empty());
  const std::vector<json> expected = ProbabilitiesByScan(reference).begin()->second;
  const int64_t first = BodyJson(client_->Get("/v1/models"))["active"];
  auto post = PostModel(R"({"name": "swap", "synthetic_seeds": "4", "folds": 2})");
  ASSERT_TRUE(IsJson(post, 202, "job_accepted.schema.json"));
  const json done = WaitForJob(BodyJson(post)["job"]["id"]);
  ASSERT_EQ(done["state"], "succeeded") << done.dump();
  const int64_t other = done["result"]["model_id"];

  constexpr int kUploads = 16;
  std::atomic<int> uploaded{0};
  std::thread uploader([&] {
    auto client = server_.get()->Client();
    const BoxScene scene;
    for (int i = 0; i < kUploads; ++i) {
      auto up = UploadScan(*client, "swap", BoxScenePcd(scene, PcdEncoding::kBinary),
                           BoxSceneMeta(scene, "swap"));
      EXPECT_TRUE(IsJson(up, 201, "scan_created.schema.json"));
      ++uploaded;
    }
  });
  while (uploaded == 0) std::this_thread::sleep_for(std::chrono::milliseconds(5));
  // Swap in pairs (the other model, then back) while uploads go on, at least one pair.
  int swaps = 0;
  bool activated = true;
  do {
    const int64_t next = swaps % 2 == 0 ? other : first;
    auto res = client_->Post(("/v1/models/" + std::to_string(next) + "/activate").c_str(), "",
                             "application/json");
    activated = IsJson(res, 200, "model_activated.schema.json");
    EXPECT_TRUE(activated) << "activation " << swaps;
    ++swaps;
  } while (activated && (uploaded < kUploads || swaps % 2 == 1));
  uploader.join();
  ASSERT_TRUE(activated);
  EXPECT_EQ(BodyJson(client_->Get("/v1/models"))["active"], first);

  const auto by_scan =
      ProbabilitiesByScan(BodyJson(client_->Get("/v1/maps/swap/segments?limit=1000")));
  ASSERT_EQ(by_scan.size(), static_cast<size_t>(kUploads));
  for (const auto& [scan, probabilities] : by_scan) {
    ASSERT_EQ(probabilities.size(), expected.size()) << "scan " << scan;
    for (size_t i = 0; i < expected.size(); ++i) {
      for (const auto& [label, p] : expected[i].items()) {
        EXPECT_NEAR(probabilities[i][label].get<double>(), p.get<double>(), 1e-9)
            << "scan " << scan << " segment " << i << " " << label << " after " << swaps
            << " swaps";
      }
    }
    const json detail =
        BodyJson(client_->Get(("/v1/maps/swap/scans/" + std::to_string(scan)).c_str()));
    EXPECT_EQ(detail["model_id"], first) << detail.dump();
  }
}

}  // namespace
}  // namespace affmap::itest
