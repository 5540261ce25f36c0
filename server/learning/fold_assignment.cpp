// Deterministic assignment of whole groups (scenes) to folds.
#include <algorithm>
#include <map>

#include "learning/cross_validation.h"

namespace affmap {
namespace {

struct GroupSize {
  int group = 0;
  size_t rows = 0;
};

/// Groups ordered by row count descending, then by group id ascending.
std::vector<GroupSize> GroupsLargestFirst(const std::vector<int>& group_of_row) {
  std::map<int, size_t> rows_per_group;
  for (int group : group_of_row) {
    if (group >= 0) ++rows_per_group[group];
  }
  std::vector<GroupSize> groups;
  for (const auto& [group, rows] : rows_per_group) groups.push_back({group, rows});
  std::stable_sort(groups.begin(), groups.end(),
                   [](const GroupSize& a, const GroupSize& b) { return a.rows > b.rows; });
  return groups;
}

}  // namespace

Result<std::vector<int>> AssignFoldsByGroup(const std::vector<int>& group_of_row, int num_folds) {
  if (num_folds < 2) {
    return Status(ErrorCode::kInvalidArgument, "cross-validation needs at least 2 folds");
  }
  const std::vector<GroupSize> groups = GroupsLargestFirst(group_of_row);
  if (groups.size() < static_cast<size_t>(num_folds)) {
    return Status(ErrorCode::kInvalidValue,
                  std::to_string(num_folds) +
                      " folds need at least as many scored groups (scenes), got " +
                      std::to_string(groups.size()));
  }
  std::vector<size_t> rows_per_fold(num_folds, 0);
  std::map<int, int> fold_of_group;
  for (const GroupSize& group : groups) {
    const auto smallest = std::min_element(rows_per_fold.begin(), rows_per_fold.end());
    fold_of_group[group.group] = static_cast<int>(smallest - rows_per_fold.begin());
    *smallest += group.rows;
  }
  std::vector<int> fold_of_row;
  fold_of_row.reserve(group_of_row.size());
  for (int group : group_of_row) {
    fold_of_row.push_back(group < 0 ? kTrainOnlyFold : fold_of_group.at(group));
  }
  return fold_of_row;
}

}  // namespace affmap
