// Physics checks of models/msd_friction.xml (the MSD with Coulomb friction and an end stop)
// through the plant adapter: what the controllers' model lacks, against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "base/number_format.h"
#include "plant/mujoco_plant.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::MujocoTest;
using testing::SourcePath;

constexpr double kFriction = 2.0;    // N, frictionloss
constexpr double kStiffness = 8.0;   // N/m
constexpr double kStop = -0.7;       // m, lower end of the joint range

class MsdFrictionModelTest : public MujocoTest {
 protected:
  MsdFrictionModelTest() : model_(LoadModelFromFile(SourcePath("models/msd_friction.xml"))) {}
  MujocoPlant MakePlant() {
    return MujocoPlant(model_.get(), "msd_friction.xml", MujocoPlantBinding{}, SignalSpec{}, SignalSpec{}, 1);
  }
  ModelPtr model_;
};

TEST_F(MsdFrictionModelTest, ModelCarriesFrictionAndTheStop) {
  EXPECT_EQ(model_->dof_frictionloss[0], kFriction);
  EXPECT_TRUE(model_->jnt_limited[0]);
  EXPECT_EQ(model_->jnt_range[0], kStop);
  EXPECT_EQ(MakePlant().input_limit(), 20.0);
}

// At the spring's rest position a force below the friction level does not move the block
// (MuJoCo's friction is a soft constraint: it creeps, measured 0.63 mm over 2 s at 1.5 N); one
// above it does, with the acceleration (F − F_c)/m at first.
TEST_F(MsdFrictionModelTest, ForceBelowTheFrictionLevelLeavesTheBlockAtRest) {
  MujocoPlant plant = MakePlant();
  plant.Reset(Eigen::Vector2d::Zero());
  for (int k = 0; k < 2000; ++k) plant.Advance(k * 0.001, 1.5);
  RecordProperty("creep_m", FormatDouble(plant.state()[0]));
  EXPECT_LT(std::abs(plant.state()[0]), 1e-3);
  MujocoPlant moving = MakePlant();
  moving.Reset(Eigen::Vector2d::Zero());
  for (int k = 0; k < 20; ++k) moving.Advance(k * 0.001, 5.0);
  // x(t) ≈ ½ (F − F_c) t² for small t (spring and damper still negligible at 20 ms).
  EXPECT_NEAR(moving.state()[0], 0.5 * (5.0 - kFriction) * 0.02 * 0.02, 0.1 * 0.5 * 3 * 0.0004);
}

// Pushed into the stop with the full 20 N from 0.1 m away, the block stays at it (the soft
// limit, time constant 4 ms, lets it in by 2.3 mm, measured); pulled away, it leaves it.
TEST_F(MsdFrictionModelTest, TheEndStopHolds) {
  MujocoPlant plant = MakePlant();
  plant.Reset(Eigen::Vector2d(-0.6, 0.0));
  double lowest = 0;
  for (int k = 0; k < 3000; ++k) {
    plant.Advance(k * 0.001, -20.0);
    lowest = std::min(lowest, plant.state()[0]);
  }
  RecordProperty("lowest_m", FormatDouble(lowest));
  EXPECT_GT(lowest, kStop - 3e-3);
  EXPECT_LT(std::abs(plant.state()[0] - kStop), 3e-3) << "resting at the stop";
  for (int k = 3000; k < 3500; ++k) plant.Advance(k * 0.001, 20.0);
  EXPECT_GT(plant.state()[0], kStop + 0.1);
}

// Undamped, from 0.6 m at rest: Coulomb friction takes 2F_c/k = 0.5 m off each swing, so the
// first turning point is at −(0.6 − 0.5) = −0.1 m, inside the stick zone |x| ≤ F_c/k = 0.25 m,
// where it stops; the energy lost is F_c times the distance, ½k(0.6² − 0.1²) = 2·0.7 J.
TEST_F(MsdFrictionModelTest, FrictionDissipatesFcTimesTheDistance) {
  model_->dof_damping[0] = 0.0;
  MujocoPlant plant = MakePlant();
  plant.Reset(Eigen::Vector2d(0.6, 0.0));
  double turning = 1.0;
  for (int k = 0; k < 3000; ++k) {
    plant.Advance(k * 0.001, 0.0);
    turning = std::min(turning, plant.state()[0]);
  }
  RecordProperty("turning_point_m", FormatDouble(turning));
  EXPECT_NEAR(turning, -0.1, 0.005);  // the soft friction constraint slips a little
  EXPECT_NEAR(plant.state()[0], turning, 0.005) << "it sticks there";
  EXPECT_NEAR(0.5 * kStiffness * (0.36 - turning * turning), kFriction * (0.6 - turning), 0.05);
}

}  // namespace
}  // namespace ppcbed
