#include "service/read_model.h"

#include <algorithm>
#include <unordered_map>

#include "grouping/candidates.h"
#include "service/push_directions.h"

namespace affmap {

/// Rankings of one snapshot, filled on first use.
struct RankingCache {
  std::mutex mutex;
  EntropyForm form = EntropyForm::kBernoulli;
  /// [level * kNumLabels + affordance]: every item ranked, no filter, no limit.
  std::array<std::shared_ptr<const std::vector<CandidateAnswer>>, 2 * kNumLabels> rankings;
};

struct MapReadModel::Snapshot {
  std::vector<SegmentSummary> segments;  ///< id ascending
  std::vector<ObjectSummary> objects;    ///< id ascending
  std::shared_ptr<RankingCache> cache = std::make_shared<RankingCache>();
};

namespace {

bool Inside(const store::Vec3& point, const std::array<float, 6>& box) {
  for (int axis = 0; axis < 3; ++axis) {
    if (point[axis] < box[axis] || point[axis] > box[axis + 3]) return false;
  }
  return true;
}

bool Passes(const SegmentSummary& segment, const SegmentFilter& filter) {
  if (filter.scan && segment.scan_id != *filter.scan) return false;
  if (filter.affordance && segment.probabilities[*filter.affordance] < filter.min_probability) {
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

/// An object's probabilities as asked: its members' re-oriented vectors, point-weighted.
LabelProbabilities AskedObjectProbabilities(
    const ObjectSummary& object, const CandidateQuery& query,
    const std::unordered_map<int64_t, const SegmentSummary*>& by_id) {
  if (!query.robot_pose) return object.probabilities;
  std::array<double, kNumLabels> sum{};
  double weight = 0;
  for (int64_t member : object.members) {
    auto it = by_id.find(member);
    if (it == by_id.end()) continue;
    const LabelProbabilities p = AskedProbabilities(*it->second, query);
    for (int l = 0; l < kNumLabels; ++l)
      sum[l] += p[l] * static_cast<double>(it->second->num_points);
    weight += it->second->num_points;
  }
  LabelProbabilities asked = object.probabilities;
  if (weight > 0) {
    for (int l = 0; l < kNumLabels; ++l) asked[l] = static_cast<float>(sum[l] / weight);
  }
  return asked;
}

}  // namespace

MapReadModel::MapReadModel() : data_(std::make_shared<Snapshot>()) {}

std::shared_ptr<const MapReadModel::Snapshot> MapReadModel::Current() const {
  std::lock_guard lock(pointer_mutex_);
  return data_;
}

void MapReadModel::Modify(const std::function<void(Snapshot&)>& change) {
  std::lock_guard writer(writer_mutex_);
  auto copy = std::make_shared<Snapshot>();
  {
    const std::shared_ptr<const Snapshot> current = Current();
    copy->segments = current->segments;
    copy->objects = current->objects;
  }
  change(*copy);
  std::lock_guard lock(pointer_mutex_);
  data_ = std::move(copy);
}

void MapReadModel::AddSegments(std::vector<SegmentSummary> segments) {
  const auto by_id = [](const SegmentSummary& a, const SegmentSummary& b) { return a.id < b.id; };
  std::sort(segments.begin(), segments.end(), by_id);
  Modify([&](Snapshot& data) {
    const auto held = static_cast<std::ptrdiff_t>(data.segments.size());
    for (auto& segment : segments) data.segments.push_back(std::move(segment));
    // Linear when the new ids are above the held ones (every upload).
    std::inplace_merge(data.segments.begin(), data.segments.begin() + held, data.segments.end(),
                       by_id);
  });
}

void MapReadModel::RemoveScan(int64_t scan_id) {
  Modify([&](Snapshot& data) {
    std::erase_if(data.segments, [&](const SegmentSummary& s) { return s.scan_id == scan_id; });
  });
}

void MapReadModel::SetLabels(std::span<const int64_t> segment_ids,
                             const store::LabelRecord& labels) {
  Modify([&](Snapshot& data) {
    for (int64_t id : segment_ids) {
      if (auto it = FindById(data.segments, id); it != data.segments.end()) it->labels = labels;
    }
  });
}

void MapReadModel::SetScores(std::span<const store::SegmentScore> scores) {
  Modify([&](Snapshot& data) {
    for (const auto& score : scores) {
      if (auto it = FindById(data.segments, score.segment_id); it != data.segments.end()) {
        it->probabilities = score.probabilities;
        it->entropy = score.entropy;
      }
    }
  });
}

void MapReadModel::SetObjects(std::vector<ObjectSummary> objects) {
  std::sort(objects.begin(), objects.end(),
            [](const ObjectSummary& a, const ObjectSummary& b) { return a.id < b.id; });
  Modify([&](Snapshot& data) {
    for (auto& segment : data.segments) segment.object_id = 0;
    for (const auto& object : objects) {
      for (int64_t member : object.members) {
        if (auto it = FindById(data.segments, member); it != data.segments.end()) {
          it->object_id = object.id;
        }
      }
    }
    data.objects = std::move(objects);
  });
}

void MapReadModel::ReplaceObjects(std::span<const int64_t> removed_ids,
                                  std::vector<ObjectSummary> upserted) {
  Modify([&](Snapshot& data) {
    const auto drop_object = [&](int64_t object_id) {
      auto object = FindById(data.objects, object_id);
      if (object == data.objects.end()) return;
      for (int64_t member : object->members) {
        auto segment = FindById(data.segments, member);
        if (segment != data.segments.end() && segment->object_id == object_id)
          segment->object_id = 0;
      }
      data.objects.erase(object);
    };
    for (int64_t id : removed_ids) drop_object(id);
    for (const ObjectSummary& object : upserted) drop_object(object.id);
    for (ObjectSummary& object : upserted) {
      for (int64_t member : object.members) {
        auto segment = FindById(data.segments, member);
        if (segment != data.segments.end()) segment->object_id = object.id;
      }
      auto at = std::lower_bound(data.objects.begin(), data.objects.end(), object.id,
                                 [](const ObjectSummary& o, int64_t id) { return o.id < id; });
      data.objects.insert(at, std::move(object));
    }
  });
}

std::vector<SegmentSummary> MapReadModel::Query(const SegmentFilter& filter, int64_t* total) const {
  const auto data = Current();
  std::vector<SegmentSummary> page;
  int64_t passed = 0;
  for (const auto& segment : data->segments) {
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
  const auto data = Current();
  auto it = FindById(data->segments, id);
  if (it == data->segments.end()) return std::nullopt;
  return *it;
}

std::vector<SegmentSummary> MapReadModel::AllSegments() const { return Current()->segments; }

std::vector<SegmentSummary> MapReadModel::Segments(std::span<const int64_t> ids) const {
  const auto data = Current();
  std::vector<SegmentSummary> found;
  for (int64_t id : ids) {
    if (auto it = FindById(data->segments, id); it != data->segments.end()) found.push_back(*it);
  }
  std::sort(found.begin(), found.end(),
            [](const SegmentSummary& a, const SegmentSummary& b) { return a.id < b.id; });
  return found;
}

std::vector<ObjectSummary> MapReadModel::Objects(int limit, int offset, int64_t* total) const {
  const auto data = Current();
  if (total) *total = static_cast<int64_t>(data->objects.size());
  std::vector<ObjectSummary> page;
  for (size_t i = offset; i < data->objects.size() && static_cast<int>(page.size()) < limit; ++i) {
    page.push_back(data->objects[i]);
  }
  return page;
}

std::optional<ObjectSummary> MapReadModel::Object(int64_t id) const {
  const auto data = Current();
  auto it = FindById(data->objects, id);
  if (it == data->objects.end()) return std::nullopt;
  return *it;
}

size_t MapReadModel::NumSegments() const { return Current()->segments.size(); }

size_t MapReadModel::NumObjects() const { return Current()->objects.size(); }

namespace {

/// Every item of a snapshot ranked for the query's affordance and level (its filters ignored).
Result<std::vector<CandidateAnswer>> RankAll(const std::vector<SegmentSummary>& segments,
                                             const std::vector<ObjectSummary>& objects,
                                             const CandidateQuery& query, float min_probability,
                                             size_t limit) {
  std::vector<CandidateInput> inputs;
  std::unordered_map<int64_t, store::Vec3> centroids;
  if (!query.objects) {
    inputs.reserve(segments.size());
    for (const auto& segment : segments) {
      const LabelProbabilities asked = AskedProbabilities(segment, query);
      const double entropy =
          query.robot_pose ? LabelEntropy(asked, query.entropy_form) : segment.entropy;
      inputs.push_back({segment.id, asked, entropy});
      centroids[segment.id] = segment.centroid;
    }
  } else {
    std::unordered_map<int64_t, const SegmentSummary*> by_id;
    if (query.robot_pose) {
      for (const auto& segment : segments) by_id[segment.id] = &segment;
    }
    for (const auto& object : objects) {
      const LabelProbabilities asked = AskedObjectProbabilities(object, query, by_id);
      inputs.push_back({object.id, asked, LabelEntropy(asked, query.entropy_form)});
      centroids[object.id] = object.centroid;
    }
  }
  CandidateOptions options;
  options.entropy_form = query.entropy_form;
  options.min_probability = min_probability;
  options.limit = limit;
  auto ranked = RankCandidates(inputs, query.affordance, options);
  if (!ranked.ok()) return ranked.status();
  std::vector<CandidateAnswer> answers;
  answers.reserve(ranked->size());
  for (const Candidate& c : *ranked) {
    answers.push_back({c.id, c.probability, c.entropy, c.score, centroids[c.id]});
  }
  return answers;
}

}  // namespace

Result<std::vector<CandidateAnswer>> MapReadModel::Candidates(const CandidateQuery& query) const {
  if (query.affordance < 0 || query.affordance >= kNumLabels) {
    return Status(ErrorCode::kInvalidArgument, "affordance index out of range");
  }
  const auto data = Current();
  if (query.robot_pose) {
    return RankAll(data->segments, data->objects, query, query.min_probability,
                   static_cast<size_t>(query.limit));
  }
  std::shared_ptr<const std::vector<CandidateAnswer>> ranking;
  {
    RankingCache& cache = *data->cache;
    std::lock_guard lock(cache.mutex);
    auto& slot = cache.rankings[(query.objects ? kNumLabels : 0) + query.affordance];
    if (!slot || cache.form != query.entropy_form) {
      auto all = RankAll(data->segments, data->objects, query, 0.0f, 0);
      if (!all.ok()) return all.status();
      if (cache.form != query.entropy_form) cache.rankings = {};
      cache.form = query.entropy_form;
      slot = std::make_shared<const std::vector<CandidateAnswer>>(std::move(all).value());
    }
    ranking = slot;
  }
  std::vector<CandidateAnswer> answers;
  for (const CandidateAnswer& candidate : *ranking) {
    if (static_cast<int>(answers.size()) >= query.limit) break;
    if (candidate.probability >= query.min_probability) answers.push_back(candidate);
  }
  return answers;
}

}  // namespace affmap
