// MergedObjectsToJson.
#include <nlohmann/json.hpp>

#include "grouping/multiview_merge.h"

namespace affmap {
namespace {

nlohmann::json ObjectToJson(const MergedObject& object) {
  nlohmann::json members = nlohmann::json::array();
  for (const SegmentKey& key : object.members) members.push_back({key.view_index, key.segment_id});
  nlohmann::json probabilities = nlohmann::json::object();
  for (int l = 0; l < kNumLabels; ++l) {
    probabilities[std::string(kLabelNames[l])] = object.probabilities[l];
  }
  return {{"id", object.id},
          {"members", std::move(members)},
          {"probabilities", std::move(probabilities)},
          {"entropy", object.entropy},
          {"num_points", object.num_points}};
}

}  // namespace

nlohmann::json MergedObjectsToJson(std::span<const MergedObject> objects) {
  nlohmann::json json = nlohmann::json::array();
  for (const MergedObject& object : objects) json.push_back(ObjectToJson(object));
  return json;
}

}  // namespace affmap
