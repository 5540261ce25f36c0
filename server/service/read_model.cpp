#include "service/read_model.h"

#include <algorithm>
#include <mutex>
#include <unordered_map>

#include "grouping/candidates.h"
#include "service/push_directions.h"

namespace affmap {
namespace {

bool Inside(const store::Vec3& point, const std::array<float, 6>& box) {
  for (int axis = 0; axis < 3; ++axis) {
    if (point[axis] < box[axis] || point[axis] > box[axis + 3]) return false;
  }
  return true;
}

bool Passes(const SegmentSummary& segment, const SegmentFilter& filter) {
  if (filter.scan && segment.scan_id != *filter.scan) return false;
  if (filter.affordance &&
      segment.probabilities[*filter.affordance] < filter.min_probability) {
    return false;
  }
  return !filter.bbox || Inside(segment.centroid, *filter.bbox);
}

/// The item with this id in a vector sorted by id, or end().
template <typename Items>
auto FindById(Items& items, int64_t id) {
  auto it = std::lower_bound(items.begin(), items.end(), id,
                             [](const auto& item, int64_t key) { return item.id < key; });
  return it != items.end() && it->id == id ? it : items.end();
}

/// Probabilities of a segment as asked: re-oriented for the robot pose when one is given.
LabelProbabilities AskedProbabilities(const SegmentSummary& segment, const CandidateQuery& query) {
  if (!query.robot_pose) return segment.probabilities;
  return ReorientPushProbabilities(segment.probabilities, segment.scan_yaw_rad,
                                   query.robot_pose->yaw_rad);
}

}  // namespace

void MapReadModel::AddSegments(std::vector<SegmentSummary> segments) {
  std::unique_lock lock(mutex_);
  for (auto& segment : segments) segments_.push_back(std::move(segment));
  std::sort(segments_.begin(), segments_.end(),
            [](const SegmentSummary& a, const SegmentSummary& b) { return a.id < b.id; });
}

void MapReadModel::RemoveScan(int64_t scan_id) {
  std::unique_lock lock(mutex_);
  std::erase_if(segments_, [&](const SegmentSummary& s) { return s.scan_id == scan_id; });
}

SegmentSummary* MapReadModel::FindLocked(int64_t id) {
  auto it = FindById(segments_, id);
  return it == segments_.end() ? nullptr : &*it;
}

void MapReadModel::SetLabels(std::span<const int64_t> segment_ids,
                             const store::LabelRecord& labels) {
  std::unique_lock lock(mutex_);
  for (int64_t id : segment_ids) {
    if (SegmentSummary* segment = FindLocked(id)) segment->labels = labels;
  }
}

void MapReadModel::SetScores(std::span<const store::SegmentScore> scores) {
  std::unique_lock lock(mutex_);
  for (const auto& score : scores) {
    if (SegmentSummary* segment = FindLocked(score.segment_id)) {
      segment->probabilities = score.probabilities;
      segment->entropy = score.entropy;
    }
  }
}

void MapReadModel::SetObjects(std::vector<ObjectSummary> objects) {
  std::sort(objects.begin(), objects.end(),
            [](const ObjectSummary& a, const ObjectSummary& b) { return a.id < b.id; });
  std::unique_lock lock(mutex_);
  for (auto& segment : segments_) segment.object_id = 0;
  for (const auto& object : objects) {
    for (int64_t member : object.members) {
      if (SegmentSummary* segment = FindLocked(member)) segment->object_id = object.id;
    }
  }
  objects_ = std::move(objects);
}

std::vector<SegmentSummary> MapReadModel::Query(const SegmentFilter& filter,
                                                int64_t* total) const {
  std::shared_lock lock(mutex_);
  std::vector<SegmentSummary> page;
  int64_t passed = 0;
  for (const auto& segment : segments_) {
    if (!Passes(segment, filter)) continue;
    if (passed >= filter.offset && static_cast<int>(page.size()) < filter.limit) {
      page.push_back(segment);
    }
    ++passed;
  }
  if (total) *total = passed;
  return page;
}

std::optional<SegmentSummary> MapReadModel::Segment(int64_t id) const {
  std::shared_lock lock(mutex_);
  auto it = FindById(segments_, id);
  if (it == segments_.end()) return std::nullopt;
  return *it;
}

std::vector<SegmentSummary> MapReadModel::AllSegments() const {
  std::shared_lock lock(mutex_);
  return segments_;
}

std::vector<ObjectSummary> MapReadModel::Objects(int limit, int offset, int64_t* total) const {
  std::shared_lock lock(mutex_);
  if (total) *total = static_cast<int64_t>(objects_.size());
  std::vector<ObjectSummary> page;
  for (size_t i = offset; i < objects_.size() && static_cast<int>(page.size()) < limit; ++i) {
    page.push_back(objects_[i]);
  }
  return page;
}

std::optional<ObjectSummary> MapReadModel::Object(int64_t id) const {
  std::shared_lock lock(mutex_);
  auto it = FindById(objects_, id);
  if (it == objects_.end()) return std::nullopt;
  return *it;
}

size_t MapReadModel::NumSegments() const {
  std::shared_lock lock(mutex_);
  return segments_.size();
}

size_t MapReadModel::NumObjects() const {
  std::shared_lock lock(mutex_);
  return objects_.size();
}

Result<std::vector<CandidateAnswer>> MapReadModel::Candidates(const CandidateQuery& query) const {
  std::shared_lock lock(mutex_);
  std::vector<CandidateInput> inputs;
  std::unordered_map<int64_t, store::Vec3> centroids;
  if (!query.objects) {
    inputs.reserve(segments_.size());
    for (const auto& segment : segments_) {
      const LabelProbabilities asked = AskedProbabilities(segment, query);
      const double entropy =
          query.robot_pose ? LabelEntropy(asked, query.entropy_form) : segment.entropy;
      inputs.push_back({segment.id, asked, entropy});
    }
  } else {
    std::unordered_map<int64_t, const SegmentSummary*> by_id;
    for (const auto& segment : segments_) by_id[segment.id] = &segment;
    for (const auto& object : objects_) {
      LabelProbabilities asked = object.probabilities;
      if (query.robot_pose) {
        std::array<double, kNumLabels> sum{};
        double weight = 0;
        for (int64_t member : object.members) {
          auto it = by_id.find(member);
          if (it == by_id.end()) continue;
          const LabelProbabilities p = AskedProbabilities(*it->second, query);
          for (int l = 0; l < kNumLabels; ++l) sum[l] += p[l] * it->second->num_points;
          weight += it->second->num_points;
        }
        if (weight > 0) {
          for (int l = 0; l < kNumLabels; ++l) asked[l] = static_cast<float>(sum[l] / weight);
        }
      }
      inputs.push_back({object.id, asked, LabelEntropy(asked, query.entropy_form)});
      centroids[object.id] = object.centroid;
    }
  }
  CandidateOptions options;
  options.entropy_form = query.entropy_form;
  options.min_probability = query.min_probability;
  options.limit = static_cast<size_t>(query.limit);
  auto ranked = RankCandidates(inputs, query.affordance, options);
  if (!ranked.ok()) return ranked.status();
  std::vector<CandidateAnswer> answers;
  for (const Candidate& c : *ranked) {
    CandidateAnswer answer{c.id, c.probability, c.entropy, c.score, {}};
    if (query.objects) {
      answer.centroid = centroids[c.id];
    } else {
      answer.centroid = FindById(segments_, c.id)->centroid;
    }
    answers.push_back(answer);
  }
  return answers;
}

}  // namespace affmap
