#pragma once
// Small hand-made bodies for tests: a T-pose-ish 15-joint figure placed and turned.
#include <Eigen/Geometry>

#include "core/motion.h"
#include "core/skeleton.h"

// A figure of 15 joints standing at ground point base, facing heading (radians about +Y,
// 0 = +Z); its left is +X when it faces +Z.
inline void place_test_figure(reactgan::Motion& motion, int frame, const Eigen::Vector3f& base,
                              float heading) {
  using namespace reactgan::sbu;
  const Eigen::Vector3f local[kJointCount] = {
      {0, 1.65f, 0},         {0, 1.45f, 0},        {0, 1.15f, 0},       {0.18f, 1.42f, 0},
      {0.2f, 1.15f, 0},      {0.22f, 0.9f, 0.05f}, {-0.18f, 1.42f, 0},  {-0.2f, 1.15f, 0},
      {-0.22f, 0.9f, 0.05f}, {0.1f, 0.93f, 0},     {0.1f, 0.5f, 0.02f}, {0.1f, 0.05f, 0},
      {-0.1f, 0.93f, 0},     {-0.1f, 0.5f, 0.02f}, {-0.1f, 0.05f, 0}};
  const Eigen::Matrix3f turn =
      Eigen::AngleAxisf(heading, Eigen::Vector3f::UnitY()).toRotationMatrix();
  for (int j = 0; j < kJointCount; ++j) motion.at(frame, j) = base + turn * local[j];
}
