// Object-context features: the evidence the labelling rules depend on, measured on object
// hypotheses (segments grouped by adjacency, split where one thing stands on another; see
// object_hypotheses.h) and copied to every segment of the object. Labels belong to objects, and
// so does what decides them: what rests on it, what stands next to it, how big the whole is.
// Features (base frame, metres): role_floor, role_wall (0/1); object_log_segments,
// object_log_cells; object_z_min, object_z_max, object_height; footprint_long, footprint_short
// (minimal rectangle of the cells above floor level, 3 % of them trimmed at each end of each
// axis); object_on_floor (z_min under floor_max_z_m); object_supporters, object_load (counts);
// lift_log_hits (cells of other objects over the object's points within lift_clearance);
// push_log_hits_<dir>, push_free_<dir> (free travel to the nearest blocker, measured between
// voxel means; clearance + voxel when free), push_log_hits_above_<dir>, slab_log_hits_<dir> (a
// horizontal surface of a blocker at most 0.04 m over the moved points: a table top is a slab
// whose edge meets a chair back under its visible surface), and prism_log_hits_<dir>,
// prism_free_<dir> (the same push with the object taken as a solid prism: its outline from above,
// from the floor when nothing supports it, up to its top), prism_unseen_<dir> (the share of the
// cells that prism sweeps into that lie behind what the sensor saw, or where it saw nothing) for
// front, left, back, right;
// foreign_log_hits_<dir> (push_log_hits without the blockers the learned grouping's pair model
// takes for likely pieces of the object: probability 0.5 or more with one of its segments);
// part_min_width, part_log_thin; and rule_<label>: the spec's six rules applied to this evidence
// (0/1).
// Config keys: threads and the lengths voxel_m, floor_max_z_m, wall_min_top_z_m,
// wall_min_span_z_m, wall_min_length_m, surface_under_surface_m, above_search_m (metres, see
// HypothesisConfig; HypothesisConfigFromJson checks their ranges); "grouping": "learned" (the
// default: the rules' hypotheses refined by the pair model, see segment_pairs.h) or "rules"; and
// "grouping_model_file": a model `affmap train-grouping` wrote, instead of the compiled-in one
// (a relative path is taken from the working directory). Any other key is refused by name.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <stdexcept>
#include <string>
#include <vector>

#include "feature_plugin.h"
#include "grouping_model.h"
#include "object_hypotheses.h"

namespace affmap::plugins {
namespace {

constexpr const char* kDirectionNames[] = {"front", "left", "back", "right"};
constexpr const char* kRuleNames[] = {"pushable_forward", "pushable_backward", "pushable_left",
                                      "pushable_right",   "liftable",          "graspable"};
// Evidence index per label: push directions are front, left, back, right in the evidence but
// forward, backward, left, right in the label order.
constexpr int kPushEvidenceOfLabel[] = {0, 2, 1, 3};

/// Throws std::invalid_argument naming the first key of config the plugin does not read (a
/// misspelt length would otherwise be left at its default without a word).
void RefuseUnknownKeys(const nlohmann::json& config) {
  if (!config.is_object()) throw std::invalid_argument("the config must be a JSON object");
  std::vector<std::string> known = HypothesisConfigKeys();
  known.insert(known.end(), {"grouping", "grouping_model_file"});
  for (const auto& [key, value] : config.items()) {
    if (std::find(known.begin(), known.end(), key) == known.end()) {
      throw std::invalid_argument("unknown features_context key '" + key + "'");
    }
  }
}

class ContextFeatures {
 public:
  explicit ContextFeatures(const std::string& config_json) {
    const auto j = nlohmann::json::parse(config_json);
    RefuseUnknownKeys(j);
    config_ = HypothesisConfigFromJson(j);
    const std::string grouping = j.value("grouping", std::string("learned"));
    if (grouping == "learned") {
      config_.grouping_model = LoadGroupingModel(j.value("grouping_model_file", std::string()));
    } else if (grouping != "rules") {
      throw std::invalid_argument("grouping must be \"learned\" or \"rules\", not \"" + grouping +
                                  "\"");
    }
    names_ = {"role_floor",      "role_wall",       "object_log_segments", "object_log_cells",
              "object_z_min",    "object_z_max",    "object_height",       "footprint_long",
              "footprint_short", "object_on_floor", "object_supporters",   "object_load",
              "lift_log_hits"};
    for (const char* d : kDirectionNames) names_.push_back(std::string("push_log_hits_") + d);
    for (const char* d : kDirectionNames) names_.push_back(std::string("push_free_") + d);
    for (const char* d : kDirectionNames) names_.push_back(std::string("push_log_hits_above_") + d);
    for (const char* d : kDirectionNames) names_.push_back(std::string("slab_log_hits_") + d);
    for (const char* d : kDirectionNames) names_.push_back(std::string("prism_log_hits_") + d);
    for (const char* d : kDirectionNames) names_.push_back(std::string("prism_free_") + d);
    for (const char* d : kDirectionNames) names_.push_back(std::string("prism_unseen_") + d);
    for (const char* d : kDirectionNames) names_.push_back(std::string("foreign_log_hits_") + d);
    names_.push_back("part_min_width");
    names_.push_back("part_log_thin");
    for (const char* r : kRuleNames) names_.push_back(std::string("rule_") + r);
  }

  ContextFeatures(const ContextFeatures&) = delete;  // config_ points into own_grouping_model_
  ContextFeatures& operator=(const ContextFeatures&) = delete;

  const std::vector<std::string>& names() const { return names_; }

  void Compute(const affmap_segmented_view& view, float* out) const {
    const auto stats = ComputeSegmentStats(view);
    const ViewHypotheses hypotheses =
        BuildHypotheses(view, stats, ProfileLimitsFromJson(view.robot_profile_json), config_);
    for (size_t s = 0; s < view.num_segments; ++s) {
      WriteRow(hypotheses, s, out + s * names_.size());
    }
  }

 private:
  void WriteRow(const ViewHypotheses& h, size_t s, float* row) const {
    const ObjectHypothesis& o = h.objects[h.segment_object[s]];
    std::vector<float> values = {h.roles[s] == SegmentRole::kFloor ? 1.f : 0.f,
                                 h.roles[s] == SegmentRole::kWall ? 1.f : 0.f,
                                 std::log1p(static_cast<float>(o.segments.size())),
                                 std::log1p(static_cast<float>(o.num_cells)),
                                 o.z_min_m,
                                 o.z_max_m,
                                 o.z_max_m - o.z_min_m,
                                 o.footprint_long_m,
                                 o.footprint_short_m,
                                 o.z_min_m < config_.floor_max_z_m ? 1.f : 0.f,
                                 static_cast<float>(o.num_supporters),
                                 static_cast<float>(o.num_load),
                                 std::log1p(static_cast<float>(o.lift_hits))};
    for (int d = 0; d < 4; ++d) values.push_back(std::log1p(static_cast<float>(o.push_hits[d])));
    for (int d = 0; d < 4; ++d) values.push_back(o.push_free_m[d]);
    for (int d = 0; d < 4; ++d)
      values.push_back(std::log1p(static_cast<float>(o.push_hits_above[d])));
    for (int d = 0; d < 4; ++d) values.push_back(std::log1p(static_cast<float>(o.slab_hits[d])));
    for (int d = 0; d < 4; ++d) values.push_back(std::log1p(static_cast<float>(o.prism_hits[d])));
    for (int d = 0; d < 4; ++d) values.push_back(o.prism_free_m[d]);
    for (int d = 0; d < 4; ++d) values.push_back(o.prism_unseen[d]);
    for (int d = 0; d < 4; ++d) {
      values.push_back(std::log1p(static_cast<float>(o.foreign_push_hits[d])));
    }
    values.push_back(o.min_part_width_m);
    values.push_back(std::log1p(static_cast<float>(o.thin_parts)));
    for (int label = 0; label < 6; ++label) {
      const bool rule = label < 4 ? o.rule[kPushEvidenceOfLabel[label]] : o.rule[label];
      values.push_back(!o.is_static && rule ? 1.f : 0.f);
    }
    std::copy(values.begin(), values.end(), row);
  }

  /// The embedded grouping model, or the one in path (a file `affmap train-grouping` wrote).
  const GroupingModel* LoadGroupingModel(const std::string& path) {
    std::string error;
    if (path.empty()) {
      const GroupingModel* embedded = GroupingModel::Embedded(&error);
      if (embedded == nullptr) throw std::invalid_argument("grouping \"learned\": " + error);
      return embedded;
    }
    std::ifstream in(path);
    const auto file = nlohmann::json::parse(in, nullptr, /*allow_exceptions=*/false);
    if (!in.is_open() || file.is_discarded()) {
      throw std::invalid_argument("grouping_model_file " + path + " cannot be read as JSON");
    }
    if (!own_grouping_model_.Load(file, &error)) {
      throw std::invalid_argument("grouping_model_file " + path + ": " + error);
    }
    return &own_grouping_model_;
  }

  HypothesisConfig config_;
  GroupingModel own_grouping_model_;
  std::vector<std::string> names_;
};

}  // namespace
}  // namespace affmap::plugins

AFFMAP_DEFINE_FEATURE_PLUGIN(features_context, "1.0.0", affmap::plugins::ContextFeatures)
