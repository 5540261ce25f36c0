#include "grouping/candidates.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace affmap {
namespace {

constexpr double kMaxBernoulli = 6 * std::numbers::ln2;

/// An item whose liftable probability is p and whose entropy is a fraction of the maximum.
CandidateInput Item(int64_t id, float liftable, double entropy_fraction) {
  CandidateInput item;
  item.id = id;
  item.probabilities[kLiftable] = liftable;
  item.entropy = entropy_fraction * kMaxBernoulli;
  return item;
}

std::vector<int64_t> Ids(const std::vector<Candidate>& ranked) {
  std::vector<int64_t> ids;
  for (const Candidate& candidate : ranked) ids.push_back(candidate.id);
  return ids;
}

TEST(CandidateScore, ProbabilityTimesOneMinusNormalisedEntropy) {
  EXPECT_NEAR(CandidateScore(0.8f, kMaxBernoulli / 4, EntropyForm::kBernoulli), 0.6, 1e-7);
  EXPECT_NEAR(CandidateScore(1.0f, 3.0 / std::numbers::e, EntropyForm::kPaper), 0.5, 1e-12);
  EXPECT_EQ(CandidateScore(1.0f, 2 * kMaxBernoulli, EntropyForm::kBernoulli), 0.0);
  EXPECT_NEAR(CandidateScore(1.0f, -1.0, EntropyForm::kBernoulli), 1.0, 1e-12);
}

TEST(RankCandidates, OrdersByScoreThenEntropyThenId) {
  const std::vector<CandidateInput> items = {
      Item(1, 0.9f, 0.5),   // 0.45, higher entropy
      Item(2, 0.6f, 0.0),   // 0.6
      Item(3, 0.9f, 0.0),   // 0.9
      Item(5, 0.45f, 0.0),  // 0.45, lower entropy, larger id
      Item(4, 0.45f, 0.0),  // 0.45, lower entropy, smaller id
      Item(6, 0.0f, 0.0),   // 0
  };
  const Result<std::vector<Candidate>> ranked = RankCandidates(items, kLiftable, {});
  ASSERT_TRUE(ranked.ok());
  EXPECT_EQ(Ids(*ranked), (std::vector<int64_t>{3, 2, 4, 5, 1, 6}));
  EXPECT_NEAR((*ranked)[0].score, 0.9, 1e-6);
  EXPECT_FLOAT_EQ((*ranked)[0].probability, 0.9f);
}

TEST(RankCandidates, MinProbabilityAndLimit) {
  const std::vector<CandidateInput> items = {Item(1, 0.9f, 0.5), Item(2, 0.6f, 0.0),
                                             Item(3, 0.9f, 0.0), Item(4, 0.3f, 0.0)};
  CandidateOptions options;
  options.min_probability = 0.5f;
  EXPECT_EQ(Ids(*RankCandidates(items, kLiftable, options)), (std::vector<int64_t>{3, 2, 1}));
  options.limit = 2;
  EXPECT_EQ(Ids(*RankCandidates(items, kLiftable, options)), (std::vector<int64_t>{3, 2}));
}

TEST(RankCandidates, UsesTheRequestedAffordance) {
  CandidateInput push = Item(7, 0.1f, 0.0);
  push.probabilities[kPushableLeft] = 0.95f;
  const std::vector<CandidateInput> items = {Item(8, 0.9f, 0.0), push};
  EXPECT_EQ(Ids(*RankCandidates(items, kPushableLeft, {})), (std::vector<int64_t>{7, 8}));
}

TEST(RankCandidates, PaperFormNormalisesBySixOverE) {
  CandidateInput item = Item(1, 1.0f, 0.0);
  item.entropy = 3.0 / std::numbers::e;
  CandidateOptions options;
  options.entropy_form = EntropyForm::kPaper;
  EXPECT_NEAR((*RankCandidates(std::vector{item}, kLiftable, options))[0].score, 0.5, 1e-12);
}

TEST(RankCandidates, DropsNanAndRejectsBadAffordance) {
  CandidateInput nan_entropy = Item(1, 0.9f, 0.0);
  nan_entropy.entropy = std::nan("");
  const std::vector<CandidateInput> items = {nan_entropy, Item(2, std::nanf(""), 0.0),
                                             Item(3, 0.5f, 0.0)};
  EXPECT_EQ(Ids(*RankCandidates(items, kLiftable, {})), (std::vector<int64_t>{3}));
  EXPECT_EQ(RankCandidates(items, kNumLabels, {}).status().code(), ErrorCode::kInvalidArgument);
  EXPECT_EQ(RankCandidates(items, -1, {}).status().code(), ErrorCode::kInvalidArgument);
}

}  // namespace
}  // namespace affmap
