// MultiViewMerger: the incremental merge of section V.
#include "grouping/multiview_merge.h"

#include <algorithm>
#include <string>
#include <unordered_set>

namespace affmap {

MultiViewMerger::MultiViewMerger(MergeOptions options)
    : options_(options), grid_(options.proximity_m) {}

Status MultiViewMerger::AddView(int view_index, std::vector<ViewSegment> segments) {
  if (Status status = ValidateMergeOptions(options_); !status.ok()) return status;
  if (Status status = ValidateView(view_index, segments, views_); !status.ok()) return status;
  views_.insert(view_index);
  for (ViewSegment& segment : segments) {
    segments_.push_back(ToStoredSegment(view_index, std::move(segment), next_serial_++));
    LinkAndIndex(static_cast<int>(segments_.size()) - 1);
  }
  return Status::Ok();
}

Status MultiViewMerger::RemoveView(int view_index) {
  if (views_.erase(view_index) == 0) {
    return {ErrorCode::kNotFound, "view " + std::to_string(view_index) + " is not merged"};
  }
  std::erase_if(segments_,
                [&](const StoredSegment& segment) { return segment.key.view_index == view_index; });
  components_.Clear();
  grid_.Clear();
  for (std::size_t i = 0; i < segments_.size(); ++i) LinkAndIndex(static_cast<int>(i));
  return Status::Ok();
}

void MultiViewMerger::LinkAndIndex(int index) {
  components_.Add();
  const StoredSegment& segment = segments_[index];
  const auto is_candidate = [&](int other) {
    return components_.Find(other) != components_.Find(index) &&
           LabelsSimilar(segment.probabilities, segments_[other].probabilities,
                         options_.similarity);
  };
  const auto on_near = [&](int other) { components_.Union(index, other); };
  grid_.ForEachNearSegment(segment.points_m, is_candidate, on_near, &point_pair_checks_);
  grid_.Insert(index, segment.points_m);
}

std::vector<MergedObject> MultiViewMerger::Objects() const {
  std::vector<int> component_of(segments_.size());
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    component_of[i] = components_.Root(static_cast<int>(i));
  }
  return CollectObjects(segments_, component_of, options_.entropy_form);
}

std::vector<MergedObject> MultiViewMerger::ObjectsOfView(int view_index) const {
  std::vector<int> component_of(segments_.size());
  std::unordered_set<int> touched;
  for (std::size_t i = 0; i < segments_.size(); ++i) {
    component_of[i] = components_.Root(static_cast<int>(i));
    if (segments_[i].key.view_index == view_index) touched.insert(component_of[i]);
  }
  for (int& component : component_of) {
    if (!touched.contains(component)) component = -1;
  }
  return CollectObjects(segments_, component_of, options_.entropy_form);
}

std::vector<int> MultiViewMerger::Views() const { return {views_.begin(), views_.end()}; }

}  // namespace affmap
