#include "grouping/merge_segments.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>
#include <unordered_set>

namespace affmap {
namespace {

std::string Describe(int view_index, int64_t segment_id) {
  return "view " + std::to_string(view_index) + " segment " + std::to_string(segment_id);
}

bool AllFinite(const ViewSegment& segment) {
  for (const float p : segment.probabilities) {
    if (!std::isfinite(p)) return false;
  }
  return std::all_of(segment.points_m.begin(), segment.points_m.end(),
                     [](const Eigen::Vector3f& point) { return point.allFinite(); });
}

Status ValidateSegment(int view_index, const ViewSegment& segment) {
  const std::string name = Describe(view_index, segment.segment_id);
  if (segment.points_m.empty()) return {ErrorCode::kInvalidArgument, name + " has no points"};
  if (segment.point_count < 0) {
    return {ErrorCode::kInvalidValue, name + " has a negative point_count"};
  }
  if (!AllFinite(segment)) return {ErrorCode::kInvalidValue, name + " has non-finite values"};
  return Status::Ok();
}

/// The mean label vector of the members, weighted by their point counts, summed in key order.
LabelProbabilities WeightedMean(std::span<const StoredSegment> segments,
                                const std::vector<int>& members, int64_t total_weight) {
  std::array<double, kNumLabels> sums{};
  for (const int index : members) {
    const StoredSegment& segment = segments[index];
    for (int l = 0; l < kNumLabels; ++l) {
      sums[l] += static_cast<double>(segment.weight) * segment.probabilities[l];
    }
  }
  LabelProbabilities mean;
  for (int l = 0; l < kNumLabels; ++l) {
    mean[l] = static_cast<float>(sums[l] / static_cast<double>(total_weight));
  }
  return mean;
}

MergedObject MakeObject(std::span<const StoredSegment> segments, std::vector<int> members,
                        EntropyForm form) {
  std::sort(members.begin(), members.end(),
            [&](int a, int b) { return segments[a].key < segments[b].key; });
  MergedObject object;
  object.id = segments[members.front()].serial;
  for (const int index : members) {
    object.members.push_back(segments[index].key);
    object.num_points += segments[index].weight;
  }
  object.probabilities = WeightedMean(segments, members, object.num_points);
  object.entropy = LabelEntropy(object.probabilities, form);
  return object;
}

}  // namespace

Status ValidateMergeOptions(const MergeOptions& options) {
  if (!(options.proximity_m > 0.0f) || !std::isfinite(options.proximity_m)) {
    return {ErrorCode::kInvalidValue, "proximity_m must be finite and > 0"};
  }
  if (!(options.similarity >= 0.0f) || !std::isfinite(options.similarity)) {
    return {ErrorCode::kInvalidValue, "similarity must be finite and >= 0"};
  }
  return Status::Ok();
}

Status ValidateView(int view_index, std::span<const ViewSegment> segments,
                    const std::set<int>& present_views) {
  if (present_views.count(view_index) > 0) {
    return {ErrorCode::kConflict, "view " + std::to_string(view_index) + " is already merged"};
  }
  std::unordered_set<int64_t> ids;
  for (const ViewSegment& segment : segments) {
    if (!ids.insert(segment.segment_id).second) {
      return {ErrorCode::kInvalidArgument,
              Describe(view_index, segment.segment_id) + " appears more than once"};
    }
    if (Status status = ValidateSegment(view_index, segment); !status.ok()) return status;
  }
  return Status::Ok();
}

StoredSegment ToStoredSegment(int view_index, ViewSegment segment, int64_t serial) {
  StoredSegment stored;
  stored.key = {view_index, segment.segment_id};
  stored.weight =
      segment.point_count > 0 ? segment.point_count : static_cast<int64_t>(segment.points_m.size());
  stored.points_m = std::move(segment.points_m);
  stored.probabilities = segment.probabilities;
  stored.serial = serial;
  return stored;
}

bool LabelsSimilar(const LabelProbabilities& a, const LabelProbabilities& b, float similarity) {
  double squared = 0.0;
  for (int l = 0; l < kNumLabels; ++l) {
    const double difference = static_cast<double>(a[l]) - b[l];
    squared += difference * difference;
  }
  const double limit = similarity;
  return squared <= limit * limit;
}

bool PointsWithin(const Eigen::Vector3f& a, const Eigen::Vector3f& b, double proximity_squared_m2) {
  const double dx = static_cast<double>(a.x()) - b.x();
  const double dy = static_cast<double>(a.y()) - b.y();
  const double dz = static_cast<double>(a.z()) - b.z();
  return dx * dx + dy * dy + dz * dz <= proximity_squared_m2;
}

bool AnyPointsWithin(std::span<const Eigen::Vector3f> a, std::span<const Eigen::Vector3f> b,
                     double proximity_squared_m2, int64_t* checks) {
  for (const Eigen::Vector3f& p : a) {
    for (const Eigen::Vector3f& q : b) {
      ++*checks;
      if (PointsWithin(p, q, proximity_squared_m2)) return true;
    }
  }
  return false;
}

std::vector<MergedObject> CollectObjects(std::span<const StoredSegment> segments,
                                         std::span<const int> component_of, EntropyForm form) {
  std::map<int, std::vector<int>> members_by_component;
  for (std::size_t i = 0; i < segments.size(); ++i) {
    if (component_of[i] >= 0) members_by_component[component_of[i]].push_back(static_cast<int>(i));
  }
  std::vector<MergedObject> objects;
  for (auto& [component, members] : members_by_component) {
    objects.push_back(MakeObject(segments, std::move(members), form));
  }
  std::sort(objects.begin(), objects.end(), [](const MergedObject& a, const MergedObject& b) {
    return a.members.front() < b.members.front();
  });
  return objects;
}

}  // namespace affmap
