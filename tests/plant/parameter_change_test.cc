// A parameter changed during the run (parameter_change.h) on both engines: the MSD's mass
// stepped from 1 kg to 4 kg at t = 1 s, and θ1 = −k/m stepped on the reference engine, each
// against the closed-form free response before and after the change.
#include "plant/parameter_change.h"

#include <gtest/gtest.h>

#include <cmath>

#include "base/config_error.h"
#include "plant/mujoco_plant.h"
#include "plant/ode_plant.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::MujocoTest;
using testing::SourcePath;

// x'' + a x' + b x = 0 (underdamped) from (x0, v0): (x, v) after time t.
Eigen::Vector2d FreeResponse(double a, double b, const Eigen::Vector2d& start, double t) {
  const double sigma = a / 2, wd = std::sqrt(b - sigma * sigma);
  const double x0 = start[0], B = (start[1] + sigma * x0) / wd;
  const double c = std::cos(wd * t), s = std::sin(wd * t), decay = std::exp(-sigma * t);
  return {decay * (x0 * c + B * s), decay * (-sigma * (x0 * c + B * s) + wd * (-x0 * s + B * c))};
}

TEST(ParameterChangeTest, ScaleStepsOrDriftsToTheFactor) {
  ParameterChange change;
  change.field = "body_mass";
  change.factor = 3.0;
  change.at = 1.0;
  EXPECT_EQ(change.Scale(0.999), 1.0);
  EXPECT_EQ(change.Scale(1.0), 3.0);
  change.ramp = 2.0;
  EXPECT_EQ(change.Scale(1.0), 1.0);
  EXPECT_DOUBLE_EQ(change.Scale(2.0), 2.0);
  EXPECT_EQ(change.Scale(5.0), 3.0);
}

class MujocoParameterChangeTest : public MujocoTest {
 protected:
  MujocoParameterChangeTest() : model_(LoadModelFromFile(SourcePath("models/msd.xml"))) {}
  MujocoPlant MakePlant(const ParameterChange& change) {
    return MujocoPlant(model_.get(), "msd.xml", MujocoPlantBinding{}, SignalSpec{}, SignalSpec{}, 1, change);
  }
  ModelPtr model_;
};

// m = 1 → 4 kg at t = 1 s, k = 8 N/m, c = 2 N·s/m, no input: x'' + (c/m) x' + (k/m) x = 0 in
// each piece. RK4 at 1 ms is accurate to about 1e-11 here; the bound 1e-9 is far below the
// 10⁻² difference a missed change would leave.
TEST_F(MujocoParameterChangeTest, MassStepChangesTheFreeResponseAsTheClosedFormSays) {
  ParameterChange change;
  change.field = "body_mass";
  change.name = "mass";
  change.factor = 4.0;
  change.at = 1.0;
  MujocoPlant plant = MakePlant(change);
  const Eigen::Vector2d start(0.5, 0.0);
  plant.Reset(start);
  for (int k = 0; k < 1000; ++k) plant.Advance(k * 0.001, 0.0);
  const Eigen::Vector2d at_change = FreeResponse(2.0, 8.0, start, 1.0);
  EXPECT_LT((plant.state() - at_change).norm(), 1e-9);
  for (int k = 1000; k < 3000; ++k) plant.Advance(k * 0.001, 0.0);
  EXPECT_LT((plant.state() - FreeResponse(0.5, 2.0, at_change, 2.0)).norm(), 1e-9);
  EXPECT_EQ(plant.model()->body_mass[1], 4.0);
  EXPECT_EQ(model_->body_mass[1], 1.0) << "the shared model is never changed";
}

TEST_F(MujocoParameterChangeTest, DriftReachesItsMidpointHalfwayAndResetRestoresTheModelValue) {
  ParameterChange change;
  change.field = "dof_damping";
  change.name = "slide";
  change.factor = 3.0;
  change.at = 0.1;
  change.ramp = 0.2;
  MujocoPlant plant = MakePlant(change);
  plant.Reset(Eigen::Vector2d(0.1, 0.0));
  for (int k = 0; k <= 200; ++k) plant.Advance(k * 0.001, 0.0);  // the last physics step at t = 0.2
  EXPECT_NEAR(plant.model()->dof_damping[0], 2.0 * 2.0, 1e-12);
  plant.Reset(Eigen::Vector2d(0.1, 0.0));
  EXPECT_EQ(plant.model()->dof_damping[0], 2.0);
}

TEST_F(MujocoParameterChangeTest, ANameTheModelLacksIsRefusedByKey) {
  ParameterChange change;
  change.field = "body_mass";
  change.name = "payload";
  try {
    MakePlant(change);
    FAIL() << "accepted a body the model lacks";
  } catch (const ParameterError& error) {
    EXPECT_EQ(error.key(), "parameter_change.name");
    EXPECT_NE(std::string(error.what()).find("no body named 'payload'"), std::string::npos);
  }
}

// The reference engine: θ1 = −8 → −2 at t = 1 s in x'' = θ1 x + θ2 x' (θ2 = −2).
TEST(OdeParameterChangeTest, ThetaStepChangesTheFreeResponseAsTheClosedFormSays) {
  OdePlantSpec spec;
  spec.theta = Eigen::Vector2d(-8.0, -2.0);
  spec.phi = {Regressor::FromMatrix({{0, 0}, {0, 0}}), Regressor::FromMatrix({{1, 0}, {0, 1}})};
  spec.change.field = "theta";
  spec.change.index = 1;
  spec.change.factor = 0.25;
  spec.change.at = 1.0;
  OdePlant plant(spec);
  const Eigen::Vector2d start(0.5, 0.0);
  plant.Reset(start);
  for (int k = 0; k < 3000; ++k) plant.Advance(k * 0.001, 0.0);
  const Eigen::Vector2d at_change = FreeResponse(2.0, 8.0, start, 1.0);
  EXPECT_LT((plant.state() - FreeResponse(2.0, 2.0, at_change, 2.0)).norm(), 1e-8);
}

TEST(OdeParameterChangeTest, AFieldOfTheOtherEngineOrAnIndexBeyondThetaIsRefused) {
  OdePlantSpec spec;
  spec.theta = Eigen::Vector2d(-8.0, -2.0);
  spec.phi = {Regressor::FromMatrix({{0, 0}, {0, 0}}), Regressor::FromMatrix({{1, 0}, {0, 1}})};
  spec.change.field = "body_mass";
  EXPECT_THROW(OdePlant{spec}, ParameterError);
  spec.change.field = "theta";
  spec.change.index = 3;
  EXPECT_THROW(OdePlant{spec}, ParameterError);
}

}  // namespace
}  // namespace ppcbed
