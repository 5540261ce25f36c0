#include "grouping/entropy.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

namespace affmap {
namespace {

constexpr double kLn2 = std::numbers::ln2;

TEST(LabelEntropy, SixHalvesBernoulliIsSixLn2) {
  const LabelProbabilities halves = {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f};
  EXPECT_NEAR(LabelEntropy(halves, EntropyForm::kBernoulli), 6 * kLn2, 1e-12);
  EXPECT_NEAR(LabelEntropy(halves), 6 * kLn2, 1e-12);  // Bernoulli is the default
}

TEST(LabelEntropy, SixHalvesPaperIsThreeLn2) {
  const LabelProbabilities halves = {0.5f, 0.5f, 0.5f, 0.5f, 0.5f, 0.5f};
  EXPECT_NEAR(LabelEntropy(halves, EntropyForm::kPaper), 3 * kLn2, 1e-12);
}

TEST(LabelEntropy, CertainVectorIsZeroInBothForms) {
  const LabelProbabilities certain = {1.0f, 0.0f, 0.0f, 0.0f, 0.0f, 0.0f};
  EXPECT_EQ(LabelEntropy(certain, EntropyForm::kBernoulli), 0.0);
  EXPECT_EQ(LabelEntropy(certain, EntropyForm::kPaper), 0.0);
}

TEST(LabelEntropy, SingleLabelByHand) {
  const std::vector<float> p = {0.2f};
  const double q = 0.2f;  // the float value, as used inside
  EXPECT_NEAR(LabelEntropy(p, EntropyForm::kBernoulli),
              -(q * std::log(q) + (1 - q) * std::log(1 - q)), 1e-12);
  EXPECT_NEAR(LabelEntropy(p, EntropyForm::kBernoulli), 0.500402, 1e-6);
  EXPECT_NEAR(LabelEntropy(p, EntropyForm::kPaper), 0.321888, 1e-6);
}

TEST(LabelEntropy, BernoulliIsSymmetricAboutHalfPaperIsNot) {
  const std::vector<float> low = {0.1f};
  const std::vector<float> high = {0.9f};
  EXPECT_NEAR(LabelEntropy(low, EntropyForm::kBernoulli),
              LabelEntropy(high, EntropyForm::kBernoulli), 1e-7);
  EXPECT_NEAR(LabelEntropy(low, EntropyForm::kPaper), 0.230259, 1e-6);
  EXPECT_NEAR(LabelEntropy(high, EntropyForm::kPaper), 0.094825, 1e-6);
}

TEST(LabelEntropy, PaperFormPeaksAtOneOverE) {
  const float inv_e = static_cast<float>(1.0 / std::numbers::e);
  const std::vector<float> peak(6, inv_e);
  EXPECT_NEAR(LabelEntropy(peak, EntropyForm::kPaper), 6.0 / std::numbers::e, 1e-7);
  EXPECT_NEAR(MaxLabelEntropy(EntropyForm::kPaper), 6.0 / std::numbers::e, 1e-12);
  const std::vector<float> half(6, 0.5f);
  EXPECT_LT(LabelEntropy(half, EntropyForm::kPaper), LabelEntropy(peak, EntropyForm::kPaper));
}

TEST(LabelEntropy, MaxBernoulliIsSixLn2) {
  EXPECT_NEAR(MaxLabelEntropy(EntropyForm::kBernoulli), 6 * kLn2, 1e-12);
  EXPECT_NEAR(MaxLabelEntropy(EntropyForm::kBernoulli, 2), 2 * kLn2, 1e-12);
}

TEST(LabelEntropy, ClampsOutOfRangeValues) {
  const std::vector<float> outside = {1.5f, -0.3f};
  EXPECT_EQ(LabelEntropy(outside, EntropyForm::kBernoulli), 0.0);
  EXPECT_EQ(LabelEntropy(outside, EntropyForm::kPaper), 0.0);
}

TEST(LabelEntropy, EmptyIsZeroAndNanPropagates) {
  EXPECT_EQ(LabelEntropy(std::vector<float>{}), 0.0);
  EXPECT_TRUE(std::isnan(LabelEntropy(std::vector<float>{0.5f, std::nanf("")})));
}

TEST(EntropyFormNames, RoundTrip) {
  EXPECT_EQ(EntropyFormName(EntropyForm::kPaper), "paper");
  EXPECT_EQ(EntropyFormName(EntropyForm::kBernoulli), "bernoulli");
  for (const EntropyForm form : {EntropyForm::kPaper, EntropyForm::kBernoulli}) {
    const Result<EntropyForm> parsed = ParseEntropyForm(EntropyFormName(form));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, form);
  }
}

TEST(EntropyFormNames, UnknownNameIsInvalidArgument) {
  const Result<EntropyForm> parsed = ParseEntropyForm("shannon");
  ASSERT_FALSE(parsed.ok());
  EXPECT_EQ(parsed.status().code(), ErrorCode::kInvalidArgument);
  EXPECT_FALSE(ParseEntropyForm("Paper").ok());
}

}  // namespace
}  // namespace affmap
