// Physics checks of models/flexible_joint.xml (link and rotor coupled by a torsional spring,
// n = 4) through the plant adapter, against closed forms: the two-mass modes, and the state
// map x = (q1, q̇1, c·q2, c·q̇2) with c = k/I = 10.
#include <gtest/gtest.h>

#include <cmath>

#include "plant/mujoco_plant.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::MujocoTest;
using testing::SourcePath;

constexpr double kI = 1.0, kJ = 1.0, kMgl = 5.0, kSpring = 10.0, kScale = kSpring / kI;

class FlexibleJointModelTest : public MujocoTest {
 protected:
  FlexibleJointModelTest() : model_(LoadModelFromFile(SourcePath("models/flexible_joint.xml"))) {}
  MujocoPlant MakePlant() {
    MujocoPlantBinding binding;
    binding.joint = "link";
    binding.joint2 = "rotor";
    binding.joint2_scale = kScale;
    return MujocoPlant(model_.get(), "flexible_joint.xml", binding, SignalSpec{}, SignalSpec{}, 1);
  }
  // Runs the free plant (u = 0) for `seconds` at 1 ms.
  static void Coast(MujocoPlant& plant, double seconds) {
    const int steps = static_cast<int>(std::lround(seconds / 0.001));
    for (int k = 0; k < steps; ++k) plant.Advance(k * 0.001, 0.0);
  }
  ModelPtr model_;
};

TEST_F(FlexibleJointModelTest, InertiasAndTheStateMapAreWhatTheHeaderSays) {
  MujocoPlant plant = MakePlant();
  EXPECT_EQ(plant.order(), 4);
  EXPECT_EQ(plant.input_limit(), 10.0);
  plant.Reset(Eigen::Vector4d(0.1, 0.2, 3.0, -4.0));
  EXPECT_NEAR(plant.data()->qM[0], kI, 1e-9);
  EXPECT_NEAR(plant.data()->qM[plant.model()->dof_Madr[1]], kJ, 1e-12);
  EXPECT_EQ(plant.data()->qpos[1], 0.3) << "q2 = x3 / c";
  EXPECT_EQ(plant.state(), Eigen::Vector4d(0.1, 0.2, 3.0, -4.0));
}

// Without gravity the spring alone couples the two: the mean angle (q1 + q2)/2 keeps its
// rate, the twist q1 − q2 oscillates at √(k/I + k/J) = √20 rad/s.
TEST_F(FlexibleJointModelTest, WithoutGravityTheTwistOscillatesAtTheSpringMode) {
  model_->opt.gravity[2] = 0;
  MujocoPlant plant = MakePlant();
  plant.Reset(Eigen::Vector4d(0.02, 0.0, 0.0, 0.0));
  const double t = 2.0, w = std::sqrt(kSpring / kI + kSpring / kJ);
  Coast(plant, t);
  const double q1 = plant.state()[0], q2 = plant.state()[2] / kScale;
  EXPECT_NEAR(q1 + q2, 0.02, 1e-9);
  EXPECT_NEAR(q1 - q2, 0.02 * std::cos(w * t), 1e-9);
}

// Under gravity, linearised: M q'' + K q = 0 with K = [[k + MgL, −k], [−k, k]]. Started in
// one mode shape at 1 mrad, the arm stays in it and swings at that mode's frequency; the
// sin q ≈ q error at 1 mrad is below 1e-7 relative.
TEST_F(FlexibleJointModelTest, SmallSwingsFollowTheTwoMassModes) {
  const double trace = (kSpring + kMgl) / kI + kSpring / kJ;
  const double det = (kSpring + kMgl) * kSpring / (kI * kJ) - kSpring * kSpring / (kI * kJ);
  for (double sign : {-1.0, 1.0}) {
    const double lambda = (trace + sign * std::sqrt(trace * trace - 4 * det)) / 2;
    // Mode shape: (k + MgL − λI) q1 = k q2.
    const double ratio = (kSpring + kMgl - lambda * kI) / kSpring;  // q2 / q1
    const double a = 1e-3, t = 1.7, w = std::sqrt(lambda);
    MujocoPlant plant = MakePlant();
    plant.Reset(Eigen::Vector4d(a, 0.0, kScale * a * ratio, 0.0));
    Coast(plant, t);
    EXPECT_NEAR(plant.state()[0], a * std::cos(w * t), 1e-9) << "mode ω = " << w;
    EXPECT_NEAR(plant.state()[2] / kScale, a * ratio * std::cos(w * t), 1e-9) << "mode ω = " << w;
  }
}

// The strict-feedback form the controllers are told: ẋ2 = x3 − (MgL/I) sin x1 − (k/I) x1 and
// ẋ4 = (k/(I J)) u − (k/J) x3 + (k²/(I J)) x1, read off MuJoCo's accelerations.
TEST_F(FlexibleJointModelTest, AccelerationsAreTheStrictFeedbackForm) {
  MujocoPlant plant = MakePlant();
  const Eigen::Vector4d x(0.7, -0.3, 4.0, 1.0);
  plant.Reset(x);
  mjData* d = const_cast<mjData*>(plant.data());
  d->ctrl[plant.actuator()] = 2.5;
  mj_forward(plant.model(), d);
  EXPECT_NEAR(d->qacc[0], x[2] - kMgl / kI * std::sin(x[0]) - kSpring / kI * x[0], 1e-9);
  EXPECT_NEAR(kScale * d->qacc[1], kSpring / (kI * kJ) * 2.5 - kSpring / kJ * x[2] + kSpring * kSpring / (kI * kJ) * x[0],
              1e-8);
}

}  // namespace
}  // namespace ppcbed
