#include <gtest/gtest.h>

#include <random>

#include "core/fusion/PoseFilter.h"

using namespace ghostlab;

TEST(PoseFilter, PredictFollowsOdometryExactly) {
  PoseFilter f;
  f.reset({1, 2, 0.5}, Eigen::Matrix3d::Zero());
  f.predict({0, 0, 0}, {1, 0, M_PI / 2});
  EXPECT_NEAR(f.pose().x, 1 + std::cos(0.5), 1e-12);
  EXPECT_NEAR(f.pose().y, 2 + std::sin(0.5), 1e-12);
  EXPECT_NEAR(f.pose().theta, 0.5 + M_PI / 2, 1e-12);
  EXPECT_GT(f.covariance()(0, 0), 0);
}

TEST(PoseFilter, UpdateMovesHalfWayForEqualCovariances) {
  PoseFilter f;
  f.reset({0, 0, 0}, Eigen::Matrix3d::Identity());
  f.update({2, -2, 0.2}, Eigen::Matrix3d::Identity());
  EXPECT_NEAR(f.pose().x, 1, 1e-12);
  EXPECT_NEAR(f.pose().y, -1, 1e-12);
  EXPECT_NEAR(f.pose().theta, 0.1, 1e-12);
  EXPECT_NEAR(f.covariance()(0, 0), 0.5, 1e-12);
}

TEST(PoseFilter, UpdateWrapsHeadingInnovation) {
  PoseFilter f;
  f.reset({0, 0, M_PI - 0.05}, Eigen::Matrix3d::Identity());
  f.update({0, 0, -M_PI + 0.05}, Eigen::Matrix3d::Identity());
  EXPECT_NEAR(std::abs(f.pose().theta), M_PI, 1e-9);
}
