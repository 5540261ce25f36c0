// Monotone constraints by name resolved against a feature layout (learning/monotone_constraints.h).
#include "learning/monotone_constraints.h"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace affmap {
namespace {

using nlohmann::json;

const std::vector<std::string> kLayout = {"scatter", "push_log_hits_front", "push_free_left",
                                          "rule_pushable_forward", "lift_log_hits"};

TEST(MonotoneConstraintsTest, NamesBecomeOneSignPerFeatureAndLabel) {
  const auto resolved = ResolveMonotoneNames(
      json::parse(R"({"seed": 3, "monotone": {"pushable_left": {"push_free_left": 1},
                                             "liftable": {"lift_log_hits": -1}}})"),
      kLayout);
  ASSERT_TRUE(resolved.ok()) << resolved.status().message();
  EXPECT_EQ((*resolved)["seed"], 3);
  const json& signs = (*resolved)["monotone"];
  ASSERT_EQ(signs.size(), 6u);
  EXPECT_EQ(signs[0], json({0, 0, 0, 0, 0}));
  EXPECT_EQ(signs[2], json({0, 0, 1, 0, 0}));
  EXPECT_EQ(signs[4], json({0, 0, 0, 0, -1}));
}

TEST(MonotoneConstraintsTest, ThePhysicalSetTakesTheFeaturesTheLayoutHas) {
  const auto resolved = ResolveMonotoneNames(json::parse(R"({"monotone": "physical"})"), kLayout);
  ASSERT_TRUE(resolved.ok()) << resolved.status().message();
  const json& signs = (*resolved)["monotone"];
  EXPECT_EQ(signs[0], json({0, -1, 0, 1, 0}));  // hits in front fall, its rule rises
  EXPECT_EQ(signs[2], json({0, 0, 1, 0, 0}));   // free travel to the left rises
  EXPECT_EQ(signs[4], json({0, 0, 0, 0, -1}));
  EXPECT_EQ(signs[5], json({0, 0, 0, 0, 0}));  // graspable is free
  const json physical = PhysicalMonotoneConstraints();
  EXPECT_EQ(physical["pushable_backward"]["prism_log_hits_back"], -1);
  EXPECT_EQ(physical["pushable_right"]["push_free_right"], 1);
  EXPECT_EQ(physical["pushable_left"]["occupancy_level_left"], -1);
  EXPECT_EQ(physical["pushable_left"]["occupancy_above_left"], -1);
  EXPECT_FALSE(physical["pushable_left"].contains("occupancy_below_left"));  // a supporter
}

TEST(MonotoneConstraintsTest, NoneArraysAndOtherOptionsPass) {
  const auto none =
      ResolveMonotoneNames(json::parse(R"({"monotone": "none", "bags": 2})"), kLayout);
  ASSERT_TRUE(none.ok());
  EXPECT_EQ(*none, json::parse(R"({"bags": 2})"));
  const json positional = json::parse(R"({"monotone": [[1]]})");
  EXPECT_EQ(*ResolveMonotoneNames(positional, kLayout), positional);
  EXPECT_EQ(*ResolveMonotoneNames(json::object(), kLayout), json::object());
}

TEST(MonotoneConstraintsTest, UnknownNamesAndBadSignsAreNamed) {
  const auto message = [](const char* options) {
    const auto resolved = ResolveMonotoneNames(json::parse(options), kLayout);
    return resolved.ok() ? std::string("accepted") : resolved.status().message();
  };
  EXPECT_EQ(message(R"({"monotone": {"flyable": {}}})"), "monotone: unknown label 'flyable'");
  EXPECT_EQ(message(R"({"monotone": {"liftable": {"weight": 1}}})"),
            "monotone.liftable: no feature named 'weight'");
  EXPECT_EQ(message(R"({"monotone": {"liftable": {"lift_log_hits": 0}}})"),
            "monotone.liftable.lift_log_hits must be 1 or -1");
  EXPECT_NE(message(R"({"monotone": "physics"})").find("\"physical\""), std::string::npos);
}

}  // namespace
}  // namespace affmap
