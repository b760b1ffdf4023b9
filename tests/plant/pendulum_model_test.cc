// Physics checks of models/pendulum.xml through the plant adapter, each against a closed form.
#include <gtest/gtest.h>

#include <cmath>

#include "base/number_format.h"
#include "plant/mujoco_plant.h"
#include "test_support.h"

namespace ppcbed {
namespace {

using testing::MujocoTest;
using testing::SourcePath;

constexpr double kInertia = 0.5;                 // kg·m² about the hinge: 0.01 + 1.96·0.5²
constexpr double kMgl = 1.96 * 9.81 * 0.5;       // N·m
constexpr double kDamping = 0.1;                 // N·m·s

class PendulumModelTest : public MujocoTest {
 protected:
  PendulumModelTest() : model_(LoadModelFromFile(SourcePath("models/pendulum.xml"))) {}
  MujocoPlant MakePlant(const SignalSpec& reference = SignalSpec{}, int steps = 1) {
    MujocoPlantBinding binding;
    binding.joint = "hinge";
    return MujocoPlant(model_.get(), "pendulum.xml", binding, SignalSpec{}, reference, steps);
  }
  void SetDamping(double b) { model_->dof_damping[0] = b; }
  double Energy(const MujocoPlant& p) const {
    const double q = p.state()[0], w = p.state()[1];
    return 0.5 * kInertia * w * w + kMgl * (1 - std::cos(q));
  }
  ModelPtr model_;
};

TEST_F(PendulumModelTest, ModelCarriesItsStatedParameters) {
  MujocoPlant plant = MakePlant();
  plant.Reset(Eigen::Vector2d(0.3, 0.0));
  EXPECT_NEAR(plant.data()->qM[0], kInertia, 1e-12) << "I = I_c + m l²";
  EXPECT_EQ(model_->dof_damping[0], kDamping);
  EXPECT_EQ(plant.input_limit(), 6.0);
  EXPECT_LT(plant.input_limit(), kMgl) << "the arm cannot be held horizontal";
  // Gravity's torque at 0.3 rad is −mgl sin(0.3): qfrc_bias holds its negative.
  EXPECT_NEAR(plant.data()->qfrc_bias[0], kMgl * std::sin(0.3), 1e-12);
}

// Undamped, from 0.01 rad: the period is 2π√(I/mgl)·(1 + θ0²/16 + 11θ0⁴/3072 + …), measured
// between the first and the 10th downward zero crossing (linear interpolation at 1 ms).
TEST_F(PendulumModelTest, SmallAnglePeriodMatchesTheClosedForm) {
  SetDamping(0.0);
  MujocoPlant plant = MakePlant();
  const double q0 = 0.01;
  plant.Reset(Eigen::Vector2d(q0, 0.0));
  const double dt = model_->opt.timestep;
  std::vector<double> crossings;
  double prev = q0;
  for (long k = 1; crossings.size() < 10 && k < 100000; ++k) {
    plant.Advance((k - 1) * dt, 0.0);
    const double q = plant.state()[0];
    if (prev > 0 && q <= 0) crossings.push_back((k - 1) * dt + dt * prev / (prev - q));
    prev = q;
  }
  ASSERT_EQ(crossings.size(), 10u);
  const double period = (crossings.back() - crossings.front()) / 9;
  const double expected = 2 * M_PI * std::sqrt(kInertia / kMgl) * (1 + q0 * q0 / 16 + 11 * std::pow(q0, 4) / 3072);
  EXPECT_NEAR(period, expected, 1e-7 * expected);  // interpolation error of a zero crossing ~ (ω dt)²/8·dt
  RecordProperty("period_s", FormatDouble(period));
}

// Undamped, from 2 rad (a large swing): RK4 at 1 ms keeps E = ½Iω² + mgl(1 − cos q) to 1e-8
// of itself over 10 s; with the model's damping E only falls.
TEST_F(PendulumModelTest, EnergyIsConservedWithoutDampingAndDissipatedWithIt) {
  SetDamping(0.0);
  MujocoPlant plant = MakePlant();
  plant.Reset(Eigen::Vector2d(2.0, 0.0));
  const double e0 = Energy(plant);
  double drift = 0;
  for (int k = 0; k < 10000; ++k) {
    plant.Advance(k * 0.001, 0.0);
    drift = std::max(drift, std::abs(Energy(plant) - e0) / e0);
  }
  EXPECT_LT(drift, 1e-8);
  RecordProperty("max_relative_energy_drift", FormatDouble(drift));
  SetDamping(kDamping);
  MujocoPlant damped = MakePlant();
  damped.Reset(Eigen::Vector2d(2.0, 0.0));
  double last = Energy(damped);
  for (int k = 0; k < 5000; ++k) {
    damped.Advance(k * 0.001, 0.0);
    ASSERT_LE(Energy(damped), last + 1e-9 * e0) << "t = " << k * 0.001;
    last = Energy(damped);
  }
  EXPECT_LT(last, 0.8 * e0);
}

// A constant torque τ < mgl holds the arm at asin(τ/mgl); heavier damping (2 N·m·s) settles it.
TEST_F(PendulumModelTest, ConstantTorqueBalancesGravityAtAsinTauOverMgl) {
  SetDamping(2.0);
  MujocoPlant plant = MakePlant(SignalSpec{}, 1000);
  plant.Reset(Eigen::Vector2d::Zero());
  const double torque = 3.0;
  for (int s = 0; s < 40; ++s) plant.Advance(s, torque);
  EXPECT_NEAR(plant.state()[0], std::asin(torque / kMgl), 1e-9);
  EXPECT_NEAR(plant.state()[1], 0.0, 1e-9);
  plant.Advance(40, 100.0);
  EXPECT_EQ(plant.applied_input(), 6.0) << "the motor saturates at ū";
}

// The model's marker is only drawn (the plant leaves it, mujoco_plant_test): made to collide,
// the plant turns it about the hinge axis.
TEST_F(PendulumModelTest, ReferenceMarkerTurnsToTheReferenceAngle) {
  SignalSpec reference;
  reference.type = "constant";
  reference.value = 0.7;
  model_->geom_contype[mj_name2id(model_.get(), mjOBJ_GEOM, "reference_marker")] = 1;
  MujocoPlant plant = MakePlant(reference);
  plant.Reset(Eigen::Vector2d::Zero());
  plant.Advance(0.0, 0.0);
  const int mocap = model_->body_mocapid[mj_name2id(model_.get(), mjOBJ_BODY, "reference")];
  const double* quat = plant.data()->mocap_quat + 4 * mocap;
  EXPECT_NEAR(quat[0], std::cos(0.35), 1e-15);
  EXPECT_NEAR(quat[2], std::sin(0.35), 1e-15) << "about the hinge axis y";
  EXPECT_EQ(quat[1], 0.0);
  EXPECT_EQ(quat[3], 0.0);
}

}  // namespace
}  // namespace ppcbed
