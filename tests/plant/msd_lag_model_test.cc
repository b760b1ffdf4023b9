// Physics checks of models/msd_lag.xml (the MSD behind a first-order actuator, n = 3) through
// the plant adapter, against closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "base/number_format.h"
#include "plant/mujoco_plant.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::MujocoTest;
using testing::SourcePath;

constexpr double kTau = 0.05;  // s

class MsdLagModelTest : public MujocoTest {
 protected:
  MsdLagModelTest() : model_(LoadModelFromFile(SourcePath("models/msd_lag.xml"))) {}
  MujocoPlant MakePlant(int steps = 1) {
    return MujocoPlant(model_.get(), "msd_lag.xml", MujocoPlantBinding{}, SignalSpec{}, SignalSpec{}, steps);
  }
  ModelPtr model_;
};

TEST_F(MsdLagModelTest, TheActivationIsTheThirdState) {
  MujocoPlant plant = MakePlant();
  EXPECT_EQ(plant.order(), 3);
  EXPECT_EQ(plant.input_limit(), 20.0);
  plant.Reset(Eigen::Vector3d(0.1, -0.2, 3.0));
  EXPECT_EQ(plant.state()[2], 3.0);
  EXPECT_NEAR(plant.data()->actuator_force[0], 3.0, 1e-15) << "force = activation (gain 1)";
}

// A step of the command to 10 N (< ū) from rest, the block held (no motion: measure the
// actuator alone by its activation): x3(t) = 10(1 − e^{−t/τ}).
TEST_F(MsdLagModelTest, ActuatorStepResponseHasItsTimeConstant) {
  MujocoPlant plant = MakePlant();
  plant.Reset(Eigen::Vector3d::Zero());
  double worst = 0;
  for (int k = 1; k <= 300; ++k) {
    plant.Advance((k - 1) * 0.001, 10.0);
    worst = std::max(worst, std::abs(plant.state()[2] - 10.0 * (1 - std::exp(-k * 0.001 / kTau))));
  }
  RecordProperty("max_error_N", FormatDouble(worst));
  EXPECT_LT(worst, 1e-6);
}

// A command beyond ū: the activation follows the clamped command, 20 N, not the command.
TEST_F(MsdLagModelTest, SaturationActsOnTheCommand) {
  MujocoPlant plant = MakePlant(1000);
  plant.Reset(Eigen::Vector3d::Zero());
  plant.Advance(0.0, 500.0);
  EXPECT_NEAR(plant.state()[2], 20.0, 1e-6);
  EXPECT_EQ(plant.applied_input(), 20.0);
}

}  // namespace
}  // namespace ppcbed
