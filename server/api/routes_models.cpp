// Models and training jobs.
#include <charconv>
#include <utility>

// Eigen (through the service) must come before httplib.h, whose <resolv.h> defines _res.
#include "api/api_server.h"
#include "api/json_views.h"
#include "api/query_params.h"
#include "api/route_helpers.h"
#include "learning/model_file.h"

namespace affmap::api {
namespace {

/// The most seeds one range of a training request generates scenes for.
constexpr uint64_t kMaxSeedsPerRange = 200;
/// The most seeds of every range together that one training request generates scenes for.
constexpr uint64_t kMaxSeedsPerRequest = 400;

/// "first-last" or "n" as a seed range; errors name the request's key.
Result<std::pair<uint64_t, uint64_t>> SeedRange(const std::string& text, const std::string& key) {
  const size_t dash = text.find('-');
  const std::string first = text.substr(0, dash);
  const std::string last = dash == std::string::npos ? first : text.substr(dash + 1);
  uint64_t a = 0, b = 0;
  auto [pa, ea] = std::from_chars(first.data(), first.data() + first.size(), a);
  auto [pb, eb] = std::from_chars(last.data(), last.data() + last.size(), b);
  if (first.empty() || last.empty() || ea != std::errc() || eb != std::errc() ||
      pa != first.data() + first.size() || pb != last.data() + last.size() || a < 1 || b < a ||
      b - a >= kMaxSeedsPerRange) {
    return Status(ErrorCode::kInvalidValue,
                  key + " must be 'first-last' with 1 <= first <= last, at most " +
                      std::to_string(kMaxSeedsPerRange) + " seeds");
  }
  return std::make_pair(a, b);
}

/// The members' seed ranges of "member_seeds" (2 to 8 of them, as the request schema checks):
/// disjoint, and only with "maps" (the members share the labelled segments). The service refuses
/// them with "synthetic_seeds".
Result<std::vector<std::pair<uint64_t, uint64_t>>> MemberSeeds(const nlohmann::json& body) {
  const auto& texts = body["member_seeds"];
  if (!body.contains("maps")) {
    return Status(ErrorCode::kInvalidValue,
                  "member_seeds needs 'maps': every member trains on their labelled segments");
  }
  std::vector<std::pair<uint64_t, uint64_t>> ranges;
  uint64_t total_seeds = 0;
  for (const auto& text : texts) {
    auto range = SeedRange(text.get<std::string>(), "member_seeds");
    if (!range.ok()) return range.status();
    for (const auto& [first, last] : ranges) {
      if (range->first <= last && first <= range->second) {
        return Status(ErrorCode::kInvalidValue, "member_seeds: range " + text.get<std::string>() +
                                                    " overlaps another: each member's scenes "
                                                    "are its own");
      }
    }
    ranges.push_back(*range);
    total_seeds += range->second - range->first + 1;
  }
  if (total_seeds > kMaxSeedsPerRequest) {
    return Status(ErrorCode::kInvalidValue, "member_seeds: " + std::to_string(total_seeds) +
                                                " seeds in all, at most " +
                                                std::to_string(kMaxSeedsPerRequest));
  }
  return ranges;
}

Result<TrainRequest> TrainRequestOf(const nlohmann::json& body) {
  TrainRequest request;
  request.name = body.value("name", std::string());
  if (body.contains("maps")) {
    request.use_labelled = true;
    request.maps = body["maps"].get<std::vector<std::string>>();
  }
  if (body.contains("synthetic_seeds")) {
    auto seeds = SeedRange(body["synthetic_seeds"].get<std::string>(), "synthetic_seeds");
    if (!seeds.ok()) return seeds.status();
    request.synthetic_seeds = *seeds;
  }
  if (body.contains("member_seeds")) {
    auto members = MemberSeeds(body);
    if (!members.ok()) return members.status();
    request.member_seeds = std::move(*members);
  }
  if (!request.use_labelled && !request.synthetic_seeds) {
    return Status(ErrorCode::kInvalidValue,
                  "give 'maps' (labelled segments), 'synthetic_seeds' or both");
  }
  request.folds = body.value("folds", 4);
  request.options = body.value("options", nlohmann::json::object());
  if (body.contains("l2")) {
    request.options["l2"] = body["l2"];  // as --l2 on top of --options
  } else if (!request.options.contains("l2")) {
    request.options["l2"] = 1.0;  // the API's default
  }
  request.classifier = body.value("classifier", request.classifier);
  if (body.contains("prior")) {
    const auto prior = PriorSourceFromName(body["prior"].get<std::string>());
    if (!prior.ok()) return prior.status();
    request.prior = *prior;
  }
  request.activate = body.value("activate", false);
  return request;
}

nlohmann::json FullModelJson(const store::ModelRecord& record, const AffmapService& service) {
  nlohmann::json json = ModelJson(record, record.id == service.ActiveModelId());
  json["feature_names"] = nlohmann::json::array();
  json["training_options"] = nullptr;
  json["pipeline_differences"] = nlohmann::json::array();
  json["log_odds_offsets"] = LogOddsOffsets{};
  if (auto file = ParseModelFile(record.model_json); file.ok()) {
    json["feature_names"] = file->feature_names;
    json["log_odds_offsets"] = file->log_odds_offsets;
    json["pipeline_differences"] = service.PipelineDifferencesOf(*file);
    // Both built-in classifiers record their options there; another plugin may not.
    const auto options = file->parameters.find("options");
    json["training_options"] = options != file->parameters.end() && options->is_object()
                                   ? *options
                                   : nlohmann::json(nullptr);
  }
  return json;
}

}  // namespace

void ApiServer::RegisterModelRoutes() {
  Route("POST", "/v1/models", "models", Role::kAdmin, [this](const auto& req, auto& res) {
    if (Failed(res, CheckParams(req, {}))) return;
    auto body = ReadJsonBody(req, "model_post.schema.json");
    if (Failed(res, body.status())) return;
    auto request = TrainRequestOf(*body);
    if (Failed(res, request.status())) return;
    auto job_id = service_.StartTraining(std::move(*request));
    if (Failed(res, job_id.status())) return;
    auto job = service_.GetJob(*job_id);
    if (Failed(res, job.status())) return;
    res.set_header("Location", "/v1/jobs/" + std::to_string(*job_id));
    WriteJson(res, 202, nlohmann::json{{"job", JobJson(*job)}}.dump());
  });
  Route("GET", "/v1/models", "models", Role::kRead, [this](const auto& req, auto& res) {
    if (Failed(res, CheckParams(req, {}))) return;
    auto models = service_.ListModels();
    if (Failed(res, models.status())) return;
    const int64_t active = service_.ActiveModelId();
    nlohmann::json items = nlohmann::json::array();
    for (const auto& listed : *models) {
      auto full = service_.GetModel(listed.id);
      items.push_back(ModelJson(full.ok() ? *full : listed, listed.id == active));
    }
    WriteJson(res, 200, nlohmann::json{{"models", items}, {"active", active}}.dump());
  });
  Route("GET", "/v1/models/([^/]+)", "model", Role::kRead, [this](const auto& req, auto& res) {
    if (Failed(res, CheckParams(req, {}))) return;
    auto id = PathId(req.matches[1], "model");
    if (Failed(res, id.status())) return;
    auto model = service_.GetModel(*id);
    if (Failed(res, model.status())) return;
    WriteJson(res, 200, FullModelJson(*model, service_).dump());
  });
  Route("POST", "/v1/models/([^/]+)/activate", "model_activate", Role::kAdmin,
        [this](const auto& req, auto& res) {
          if (Failed(res, CheckParams(req, {}))) return;
          auto id = PathId(req.matches[1], "model");
          if (Failed(res, id.status())) return;
          auto rescored = service_.ActivateModel(*id);
          if (Failed(res, rescored.status())) return;
          auto model = service_.GetModel(*id);
          if (Failed(res, model.status())) return;
          WriteJson(
              res, 200,
              nlohmann::json{{"model", ModelJson(*model, true)}, {"rescored_segments", *rescored}}
                  .dump());
        });
  Route("GET", "/v1/jobs/([^/]+)", "job", Role::kAdmin, [this](const auto& req, auto& res) {
    if (Failed(res, CheckParams(req, {}))) return;
    auto id = PathId(req.matches[1], "job");
    if (Failed(res, id.status())) return;
    auto job = service_.GetJob(*id);
    if (Failed(res, job.status())) return;
    WriteJson(res, 200, JobJson(*job).dump());
  });
}

}  // namespace affmap::api
