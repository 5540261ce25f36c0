#include "core/pose.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

namespace affmap {
namespace {

TEST(PoseTest, ReadsAndAppliesRotationAndTranslation) {
  // 90 degrees about +z: x goes to y.
  const double h = std::sqrt(0.5);
  auto pose = PoseFromJson(nlohmann::json::parse(R"({"t": [1, 2, 3], "q": [)" +
                                                 std::to_string(h) + ", 0, 0, " +
                                                 std::to_string(h) + "]}"));
  ASSERT_TRUE(pose.ok()) << pose.status().ToString();
  Eigen::Vector3d p = pose->ToIsometry() * Eigen::Vector3d(1, 0, 0);
  EXPECT_NEAR(p.x(), 1.0, 1e-6);
  EXPECT_NEAR(p.y(), 3.0, 1e-6);
  EXPECT_NEAR(p.z(), 3.0, 1e-6);
}

TEST(PoseTest, RefusesNonUnitQuaternion) {
  auto pose = PoseFromJson(nlohmann::json::parse(R"({"t": [0, 0, 0], "q": [2, 0, 0, 0]})"));
  ASSERT_FALSE(pose.ok());
  EXPECT_EQ(pose.status().code(), ErrorCode::kInvalidValue);
  EXPECT_NE(pose.status().message().find("unit quaternion"), std::string::npos);
}

TEST(PoseTest, RefusesWrongShapes) {
  EXPECT_FALSE(PoseFromJson(nlohmann::json::parse(R"({"t": [0, 0], "q": [1, 0, 0, 0]})")).ok());
  EXPECT_FALSE(PoseFromJson(nlohmann::json::parse(R"({"q": [1, 0, 0, 0]})")).ok());
  EXPECT_FALSE(PoseFromJson(nlohmann::json::parse(R"({"t": [0, "a", 0], "q": [1, 0, 0, 0]})")).ok());
  EXPECT_FALSE(PoseFromJson(nlohmann::json::parse("[1, 2]")).ok());
}

TEST(PoseTest, ComposeAppliesRightOperandFirst) {
  Pose shift;
  shift.t_m = {1, 0, 0};
  Pose turn;
  turn.q = Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()));
  Eigen::Vector3d p = turn.Compose(shift).ToIsometry() * Eigen::Vector3d::Zero();
  EXPECT_NEAR(p.x(), 0.0, 1e-9);
  EXPECT_NEAR(p.y(), 1.0, 1e-9);
}

}  // namespace
}  // namespace affmap
