// Euler sequences: every sequence of three distinct axes decomposes exactly, at and near the
// singularity too; angles, smallest rotations.
#include <gtest/gtest.h>

#include <random>

#include "fba/body/rotation.h"

namespace fba::body {
namespace {

const std::array<std::array<Axis, 3>, 6> kSequences = {{{Axis::kX, Axis::kY, Axis::kZ}, {Axis::kX, Axis::kZ, Axis::kY},
                                                         {Axis::kY, Axis::kX, Axis::kZ}, {Axis::kY, Axis::kZ, Axis::kX},
                                                         {Axis::kZ, Axis::kX, Axis::kY}, {Axis::kZ, Axis::kY, Axis::kX}}};

TEST(Rotation, EverySequenceDecomposesWhatItComposes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> outer(-kPi + 1e-9, kPi), middle(-kPi / 2 + 1e-6, kPi / 2 - 1e-6);
  for (const auto& seq : kSequences)
    for (int i = 0; i < 2000; ++i) {
      const std::array<double, 3> t{outer(rng), middle(rng), outer(rng)};
      const Eigen::Matrix3d R = ComposeEuler(seq, t);
      const auto back = DecomposeEuler(R, seq);
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(back[k], t[k], 1e-7) << AxisLetter(seq[0]) << AxisLetter(seq[1]) << AxisLetter(seq[2]);
    }
}

TEST(Rotation, TheSingularityStillReproducesTheRotation) {
  for (const auto& seq : kSequences)
    for (double middle : {kPi / 2, -kPi / 2, kPi / 2 - 1e-13})
      for (double a : {-2.5, -0.3, 0.0, 1.1, 3.0}) {
        const std::array<double, 3> t{a, middle, 0.7};
        const Eigen::Matrix3d R = ComposeEuler(seq, t);
        const auto back = DecomposeEuler(R, seq);
        EXPECT_LT(AngleOf(R.transpose() * ComposeEuler(seq, back)), 1e-9);
      }
}

TEST(Rotation, OneAxisIsTheRightHandedTurn) {
  // Right-handed: +90 deg about z takes x to y; about x takes y to z; about y takes z to x.
  EXPECT_TRUE((AxisRotation(Axis::kZ, kPi / 2) * Eigen::Vector3d::UnitX()).isApprox(Eigen::Vector3d::UnitY()));
  EXPECT_TRUE((AxisRotation(Axis::kX, kPi / 2) * Eigen::Vector3d::UnitY()).isApprox(Eigen::Vector3d::UnitZ()));
  EXPECT_TRUE((AxisRotation(Axis::kY, kPi / 2) * Eigen::Vector3d::UnitZ()).isApprox(Eigen::Vector3d::UnitX()));
}

TEST(Rotation, AnglesAndSmallestRotations) {
  EXPECT_NEAR(AngleOf(AxisRotation(Axis::kY, 0.25)), 0.25, 1e-12);
  EXPECT_NEAR(AngleOf(AxisRotation(Axis::kX, -3.0)), 3.0, 1e-12);
  EXPECT_NEAR(AngleOf(AxisRotation(Axis::kZ, 1e-9)), 1e-9, 1e-15);  // no acos cancellation
  const Eigen::Vector3d a(0.2, -1, 0.1), b(1, 0.3, 0.4);
  const Eigen::Matrix3d S = RotationBetween(a, b);
  EXPECT_TRUE((S * a.normalized()).isApprox(b.normalized(), 1e-12));
  EXPECT_NEAR(AngleOf(S), std::acos(a.normalized().dot(b.normalized())), 1e-12);
  EXPECT_TRUE(RotationBetween(Eigen::Vector3d::Zero(), b).isIdentity());
  EXPECT_EQ(CompleteSequence(std::vector<Axis>{Axis::kZ}), (std::array<Axis, 3>{Axis::kZ, Axis::kX, Axis::kY}));
  EXPECT_EQ(CompleteSequence(std::vector<Axis>{Axis::kY, Axis::kX}), (std::array<Axis, 3>{Axis::kY, Axis::kX, Axis::kZ}));
}

}  // namespace
}  // namespace fba::body
