// The service end to end on generated office views: upload, queries, labels, objects, delete,
// restart from the same data folder, and a full queue. A real SQLite file in a temp folder.
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <map>
#include <random>
#include <set>
#include <thread>

#include "cloud_io/pcd_writer.h"
#include "learning/model_file.h"
#include "service/affmap_service.h"
#include "synth/generator.h"

namespace affmap {
namespace {

std::filesystem::path FreshFolder() {
  std::random_device random;
  auto folder =
      std::filesystem::temp_directory_path() / ("affmap-service-test-" + std::to_string(random()));
  std::filesystem::remove_all(folder);
  return folder;
}

/// Upload requests for the two views of generated scene `seed`.
std::vector<UploadRequest> SceneUploads(uint64_t seed, const std::string& map) {
  auto scene = synth::GenerateScene(seed, 2, RobotProfile{});
  EXPECT_TRUE(scene.ok());
  auto clouds = synth::RenderViews(*scene);
  EXPECT_TRUE(clouds.ok());
  std::vector<UploadRequest> uploads;
  for (size_t v = 0; v < clouds->size(); ++v) {
    const std::vector<uint8_t> bytes = EncodePcd((*clouds)[v], PcdEncoding::kBinary);
    UploadRequest request;
    request.map = map;
    request.cloud_bytes.assign(bytes.begin(), bytes.end());
    request.meta = {{"sensor_pose", PoseToJson(scene->views[v].T_base_sensor)},
                    {"base_pose", PoseToJson(scene->T_world_base)},
                    {"name", "view" + std::to_string(v)}};
    uploads.push_back(std::move(request));
  }
  return uploads;
}

class ServiceTest : public ::testing::Test {
 protected:
  void SetUp() override { config_.data_dir = FreshFolder().string(); }
  void TearDown() override { std::filesystem::remove_all(config_.data_dir); }
  std::unique_ptr<AffmapService> Open() {
    auto service = AffmapService::Open(config_);
    EXPECT_TRUE(service.ok()) << service.status().ToString();
    return service.ok() ? std::move(service).value() : nullptr;
  }
  ServiceConfig config_;
};

TEST_F(ServiceTest, UploadsAreStoredQueriedMergedAndSurviveARestart) {
  std::vector<int64_t> scan_ids;
  size_t segments = 0;
  {
    auto service = Open();
    ASSERT_TRUE(service);
    for (UploadRequest& upload : SceneUploads(5, "lab")) {
      auto stored = service->Upload(std::move(upload));
      ASSERT_TRUE(stored.ok()) << stored.status().ToString();
      EXPECT_EQ(stored->num_points, 640u * 480u);
      EXPECT_GT(stored->num_segments, 10u);
      EXPECT_TRUE(stored->timings_ms.count("segment"));
      scan_ids.push_back(stored->id);
      segments += stored->num_segments;
    }
    auto map = service->GetMap("lab");
    ASSERT_TRUE(map.ok());
    EXPECT_EQ(map->num_scans, 2);
    EXPECT_EQ(map->num_segments, segments);
    EXPECT_GT(map->num_objects, 0u);
    EXPECT_LT(map->num_objects, segments);  // the merge grouped something

    CandidateQuery query;
    query.affordance = kLiftable;
    auto ranked = service->Candidates("lab", query);
    ASSERT_TRUE(ranked.ok());
    ASSERT_FALSE(ranked->empty());
    for (size_t i = 1; i < ranked->size(); ++i)
      EXPECT_GE((*ranked)[i - 1].score, (*ranked)[i].score);

    auto segmentation = service->Segmentation("lab", scan_ids[0]);
    ASSERT_TRUE(segmentation.ok());
    ASSERT_EQ(segmentation->point_segment.size(), 640u * 480u);
    const int32_t first_segment =
        *std::max_element(segmentation->point_segment.begin(), segmentation->point_segment.end());
    auto detail = service->Segment("lab", first_segment);
    ASSERT_TRUE(detail.ok()) << detail.status().ToString();
    EXPECT_EQ(detail->summary.scan_id, scan_ids[0]);
    EXPECT_EQ(detail->features.size(), service->FeatureNames().size());

    store::LabelRecord labels;
    labels.labels[kLiftable] = true;
    labels.by = "tester";
    labels.at = "2026-12-12T00:00:00.000Z";
    auto labelled = service->PutLabels("lab", first_segment, labels, true);
    ASSERT_TRUE(labelled.ok());
    EXPECT_FALSE(labelled->empty());
    auto relabelled = service->Segment("lab", labelled->front());
    ASSERT_TRUE(relabelled.ok());
    ASSERT_TRUE(relabelled->summary.labels.has_value());
    EXPECT_EQ(relabelled->summary.labels->by, "tester");

    auto tree = service->Tree("lab", KMeansTreeOptions{});
    ASSERT_TRUE(tree.ok());
    EXPECT_FALSE((*tree)["nodes"].empty());
    auto occupancy_binary = service->OctomapBinary("lab");
    ASSERT_TRUE(occupancy_binary.ok());
    EXPECT_NE(occupancy_binary->find("# Octomap OcTree binary file"), std::string::npos);
  }
  auto reopened = Open();
  ASSERT_TRUE(reopened);
  auto map = reopened->GetMap("lab");
  ASSERT_TRUE(map.ok());
  EXPECT_EQ(map->num_scans, 2);
  EXPECT_EQ(map->num_segments, segments);
  EXPECT_GT(map->num_objects, 0u);
  SegmentFilter labelled;
  labelled.limit = 1000;
  int64_t total = 0;
  size_t with_labels = 0;
  auto all_segments = reopened->Segments("lab", labelled, &total);
  ASSERT_TRUE(all_segments.ok());
  for (const auto& s : *all_segments) with_labels += s.labels.has_value();
  EXPECT_GT(with_labels, 0u) << total << " segments";

  ASSERT_TRUE(reopened->DeleteScan("lab", scan_ids[0]).ok());
  EXPECT_EQ(reopened->GetScan("lab", scan_ids[0]).status().code(), ErrorCode::kNotFound);
  map = reopened->GetMap("lab");
  EXPECT_EQ(map->num_scans, 1);
  EXPECT_LT(map->num_segments, segments);
}

/// Every object of a map, with its scans, id ascending.
std::vector<ObjectSummary> AllObjects(const AffmapService& service, const std::string& map) {
  int64_t total = 0;
  auto objects = service.Objects(map, 100000, 0, &total);
  EXPECT_TRUE(objects.ok()) << objects.status().ToString();
  return objects.ok() ? *objects : std::vector<ObjectSummary>{};
}

/// Every segment's object id must be the id of the object that lists it.
void ExpectSegmentsNameTheirObjects(const AffmapService& service, const std::string& map) {
  int64_t total = 0;
  SegmentFilter all;
  all.limit = 100000;
  auto segments = service.Segments(map, all, &total);
  ASSERT_TRUE(segments.ok());
  std::map<int64_t, int64_t> object_of;
  for (const ObjectSummary& o : AllObjects(service, map)) {
    for (int64_t member : o.members) object_of[member] = o.id;
  }
  for (const SegmentSummary& s : *segments) EXPECT_EQ(s.object_id, object_of[s.id]) << s.id;
}

/// Two object lists agree in everything the API shows.
void ExpectSameObjects(const std::vector<ObjectSummary>& a, const std::vector<ObjectSummary>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].members, b[i].members) << "object " << a[i].id;
    EXPECT_EQ(a[i].scans, b[i].scans) << "object " << a[i].id;
    EXPECT_EQ(a[i].probabilities, b[i].probabilities) << "object " << a[i].id;
    EXPECT_EQ(a[i].num_points, b[i].num_points) << "object " << a[i].id;
  }
}

/// The objects per upload are published incrementally (only those holding the new scan's
/// segments); deleting a scan publishes the whole merge again. The store must hold what the
/// read model does, and deleting a scan far from the rest must leave every other object exactly
/// as the uploads published it.
TEST_F(ServiceTest, ObjectsPublishedPerUploadEqualTheWholeMergeRepublished) {
  std::vector<UploadRequest> uploads = SceneUploads(5, "lab");
  for (UploadRequest& far : SceneUploads(6, "lab")) {
    Pose base = PoseFromJson(far.meta["base_pose"]).value();
    base.t_m.x() += 100.0;  // another room, 100 m away
    far.meta["base_pose"] = PoseToJson(base);
    uploads.push_back(std::move(far));
  }
  std::vector<int64_t> scan_ids;
  std::vector<ObjectSummary> published;
  {
    auto service = Open();
    ASSERT_TRUE(service);
    for (UploadRequest& upload : uploads) {
      auto stored = service->Upload(std::move(upload));
      ASSERT_TRUE(stored.ok()) << stored.status().ToString();
      scan_ids.push_back(stored->id);
    }
    ExpectSegmentsNameTheirObjects(*service, "lab");
    published = AllObjects(*service, "lab");
  }
  auto service = Open();  // the objects as the store holds them
  ASSERT_TRUE(service);
  ExpectSameObjects(AllObjects(*service, "lab"), published);

  const auto near_only = [&](std::vector<ObjectSummary> objects) {
    std::erase_if(objects, [&](const ObjectSummary& o) {
      return std::any_of(o.scans.begin(), o.scans.end(),
                         [&](int64_t scan) { return scan == scan_ids[2] || scan == scan_ids[3]; });
    });
    return objects;
  };
  const std::vector<ObjectSummary> incremental = near_only(published);
  ASSERT_GT(incremental.size(), 5u);
  EXPECT_TRUE(std::any_of(incremental.begin(), incremental.end(), [](const ObjectSummary& o) {
    return o.scans.size() == 2;
  })) << "no object joins the two views";
  ASSERT_TRUE(service->DeleteScan("lab", scan_ids[3]).ok());
  ExpectSameObjects(near_only(AllObjects(*service, "lab")), incremental);
}

/// Waits (at most 300 s) for a job to end; its last record.
store::JobRecord WaitForJob(const AffmapService& service, int64_t id) {
  for (int i = 0; i < 3000; ++i) {
    auto job = service.GetJob(id);
    EXPECT_TRUE(job.ok());
    if (!job.ok() || job->state == "succeeded" || job->state == "failed") return *job;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ADD_FAILURE() << "job " << id << " did not end";
  return {};
}

/// Uploads scene 7's views to map and labels a third of each scan's segments (graspable, and
/// liftable every other one); the number labelled, 0 after a failure.
size_t UploadAndLabelAThird(AffmapService& service, const std::string& map) {
  for (UploadRequest& upload : SceneUploads(7, map)) {
    if (!service.Upload(std::move(upload)).ok()) return 0;
  }
  int64_t total = 0;
  SegmentFilter all;
  all.limit = 100000;
  auto segments = service.Segments(map, all, &total);
  if (!segments.ok()) return 0;
  store::LabelRecord labels;
  labels.labels[kGraspable] = true;
  labels.by = "tester";
  labels.at = "2026-12-18T00:00:00.000Z";
  std::set<int64_t> scans;
  size_t labelled = 0;
  for (const SegmentSummary& segment : *segments) {
    if (segment.index_in_scan % 3 != 0) continue;  // a third of each scan's segments
    labels.labels[kLiftable] = segment.index_in_scan % 2 == 0;
    if (!service.PutLabels(map, segment.id, labels, false).ok()) return 0;
    scans.insert(segment.scan_id);
    ++labelled;
  }
  return scans.size() == 2 ? labelled : 0;
}

/// A request to train on the labelled segments of map "site", two folds.
TrainRequest SiteLabelsRequest() {
  TrainRequest request;
  request.maps = {"site"};
  request.use_labelled = true;
  request.folds = 2;
  return request;
}

/// Starts a training job and waits for its end; a record in state "refused", the status as its
/// message, when it does not start.
store::JobRecord TrainToTheEnd(AffmapService& service, const TrainRequest& request) {
  auto job_id = service.StartTraining(request);
  if (job_id.ok()) return WaitForJob(service, *job_id);
  store::JobRecord refused;
  refused.state = "refused";
  refused.message = job_id.status().ToString();
  return refused;
}

TEST_F(ServiceTest, GeneratedScenesTrainButTableTwoScoresTheLabelledScans) {
  auto service = Open();
  ASSERT_TRUE(service);
  const size_t labelled = UploadAndLabelAThird(*service, "site");
  ASSERT_GT(labelled, 0u);

  TrainRequest request = SiteLabelsRequest();
  request.synthetic_seeds = std::make_pair(uint64_t{1}, uint64_t{1});
  const store::JobRecord job = TrainToTheEnd(*service, request);
  ASSERT_EQ(job.state, "succeeded") << job.message << job.error_json;
  const auto result = nlohmann::json::parse(job.result_json);
  // Two labelled scans make the two folds; the generated scene's segments train them only.
  EXPECT_EQ(result["table2"]["segments"].get<size_t>(), labelled);
  EXPECT_NE(job.message.find("trained on"), std::string::npos);
  // The offsets of the job's model; NaN when it cannot be read.
  const auto offsets_of = [&](const nlohmann::json& job_result) {
    LogOddsOffsets offsets;
    offsets.fill(std::nan(""));
    auto record = service->GetModel(job_result["model_id"].get<int64_t>());
    if (!record.ok()) return offsets;
    auto file = ParseModelFile(record->model_json);
    return file.ok() ? file->log_odds_offsets : offsets;
  };
  EXPECT_EQ(offsets_of(result), LogOddsOffsets{});

  // "prior": "scored" shifts to the labelled scans' frequencies: every labelled segment is
  // graspable, against about a fifth of the generated scene's.
  request.prior = PriorSource::kScoredRows;
  const store::JobRecord shifted = TrainToTheEnd(*service, request);
  ASSERT_EQ(shifted.state, "succeeded") << shifted.message << shifted.error_json;
  EXPECT_GT(offsets_of(nlohmann::json::parse(shifted.result_json))[kGraspable], 0.3);
  request.options = {{"balance_classes", true}};
  EXPECT_EQ(service->StartTraining(request).status().code(), ErrorCode::kInvalidValue);
  request.options = nlohmann::json::object();
  request.prior = PriorSource::kTrainingRows;

  // With three folds the two scans are too few: the generated scene's views are scored too.
  request.folds = 3;
  const store::JobRecord mixed = TrainToTheEnd(*service, request);
  ASSERT_EQ(mixed.state, "succeeded") << mixed.message << mixed.error_json;
  const auto mixed_result = nlohmann::json::parse(mixed.result_json);
  EXPECT_GT(mixed_result["table2"]["segments"].get<size_t>(), labelled);
}

// member_seeds: one member per seed range, each trained on the labelled scans and its own
// generated scene; with fewer scans than folds the job fails, naming the field.
TEST_F(ServiceTest, MemberSeedsTrainAModelOfMembers) {
  auto service = Open();
  ASSERT_TRUE(service);
  const size_t labelled = UploadAndLabelAThird(*service, "site");
  ASSERT_GT(labelled, 0u);
  TrainRequest request = SiteLabelsRequest();
  request.member_seeds = {{1, 1}, {2, 2}};
  const store::JobRecord job = TrainToTheEnd(*service, request);
  ASSERT_EQ(job.state, "succeeded") << job.message << job.error_json;
  const auto result = nlohmann::json::parse(job.result_json);
  EXPECT_EQ(result["table2"]["segments"].get<size_t>(), labelled);
  auto record = service->GetModel(result["model_id"].get<int64_t>());
  ASSERT_TRUE(record.ok());
  auto file = ParseModelFile(record->model_json);
  ASSERT_TRUE(file.ok()) << file.status().ToString();
  EXPECT_EQ(job.message,
            "trained on " + std::to_string(file->training.segments) + " segments, 2 members");
  const auto params = nlohmann::json::parse(job.params_json);  // what the job was asked
  EXPECT_EQ(params["member_seeds"], nlohmann::json({"1", "2"}));
  EXPECT_TRUE(params["synthetic_seeds"].is_null());
  const auto job_folder = std::filesystem::path(config_.data_dir) / "jobs" / std::to_string(job.id);
  EXPECT_FALSE(std::filesystem::exists(job_folder)) << "the generated scenes were left behind";
  ASSERT_EQ(file->members.size(), 2u);
  EXPECT_NE(file->members[0], file->members[1]);  // each its own scene
  EXPECT_EQ(file->parameters, file->members[0]);
  ASSERT_EQ(file->training.scenes.size(), 3u);  // the scans, then each member's scene
  EXPECT_EQ(file->training.scenes[0], std::to_string(labelled) + " labelled segments");
  auto activated = service->ActivateModel(record->id);  // both members load and score
  ASSERT_TRUE(activated.ok()) << activated.status().ToString();
  EXPECT_GT(*activated, labelled);

  request.synthetic_seeds = std::make_pair(uint64_t{3}, uint64_t{3});
  EXPECT_EQ(service->StartTraining(request).status().code(), ErrorCode::kInvalidValue);
  request.synthetic_seeds.reset();
  request.folds = 3;
  const store::JobRecord few_scans = TrainToTheEnd(*service, request);
  EXPECT_EQ(few_scans.state, "failed");
  EXPECT_NE(few_scans.message.find("member_seeds: each member's generated scenes train only"),
            std::string::npos)
      << few_scans.message;
  EXPECT_NE(few_scans.message.find("(2 scans, 3 folds)"), std::string::npos) << few_scans.message;
}

// A job whose fit fails after its scenes are generated: it fails with the plugin's message and
// stores no model (its scenes were removed before the fit, as every job's are). Uses the test
// classifier of tests/plugins.
TEST_F(ServiceTest, AJobFailingAtItsFitAfterGeneratingScenesStoresNoModel) {
  config_.plugin_dirs = {std::string(AFFMAP_TEST_PLUGIN_DIR) + "/classifiers"};
  auto service = Open();
  ASSERT_TRUE(service);
  auto models_before = service->ListModels();
  ASSERT_TRUE(models_before.ok());
  const int64_t active_before = service->ActiveModelId();
  TrainRequest request;
  request.use_labelled = false;
  request.folds = 2;
  request.classifier = "fit_fails";
  request.synthetic_seeds = std::make_pair(uint64_t{1}, uint64_t{1});
  const store::JobRecord job = TrainToTheEnd(*service, request);
  ASSERT_EQ(job.state, "failed") << job.message;
  EXPECT_NE(job.message.find("test classifier refuses to fit"), std::string::npos) << job.message;
  EXPECT_GT(job.progress, 0.5) << "it failed at the fit, after the scenes: " << job.message;
  const auto job_folder = std::filesystem::path(config_.data_dir) / "jobs" / std::to_string(job.id);
  EXPECT_FALSE(std::filesystem::exists(job_folder)) << "the generated scenes were left behind";
  auto models_after = service->ListModels();
  ASSERT_TRUE(models_after.ok());
  EXPECT_EQ(models_after->size(), models_before->size());
  EXPECT_EQ(service->ActiveModelId(), active_before);
}

TEST_F(ServiceTest, BadUploadsAreRefusedWithTheirCauseAndStoreNothing) {
  auto service = Open();
  ASSERT_TRUE(service);
  UploadRequest garbage;
  garbage.map = "lab";
  garbage.cloud_bytes = "this is not a cloud";
  EXPECT_EQ(service->Upload(garbage).status().code(), ErrorCode::kUnsupported);

  UploadRequest bad_pose = SceneUploads(6, "lab")[0];
  bad_pose.meta["sensor_pose"]["q"] = {1.0, 1.0, 0.0, 0.0};
  auto refused = service->Upload(bad_pose);
  EXPECT_EQ(refused.status().code(), ErrorCode::kInvalidValue);
  EXPECT_NE(refused.status().message().find("sensor_pose"), std::string::npos);
  EXPECT_EQ(service->GetMap("lab").status().code(), ErrorCode::kNotFound);
}

}  // namespace
}  // namespace affmap
