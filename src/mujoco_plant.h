// Plant adapter over a 1-DoF MuJoCo model (models/msd.xml, pendulum.xml, msd_lag.xml):
// x1 = qpos of the named slide/hinge joint, x2 = its qvel, and for a first-order actuator
// (<general dyntype="filter">) x3 = its activation; u = the named actuator's input, saturated
// by the model's ctrlrange (a motor's force, or the command a filter follows); d(t) added to
// qfrc_applied of the joint's DoF. The reference marker (a mocap body) follows y_d along a slide, or turns to it
// about a hinge.
#pragma once

#include <string>

#include "mujoco_handles.h"
#include "plant.h"
#include "signals.h"

namespace ppcbed {

struct MujocoPlantBinding {
  std::string joint = "slide";
  std::string actuator = "motor";
  std::string reference_body = "reference";  // mocap marker for y_d; "" or absent: none
};

class MujocoPlant final : public Plant {
 public:
  // `model` is shared (not owned) and must outlive the plant; each plant owns its mjData.
  // `model_label` names the model in errors. Throws std::invalid_argument naming the joint
  // or actuator when the model lacks it, or when the actuator is not a symmetric,
  // ctrl-limited motor with unit gear.
  MujocoPlant(const mjModel* model, const std::string& model_label, const MujocoPlantBinding& binding,
              const SignalSpec& disturbance, const SignalSpec& reference, int steps_per_control);

  int order() const override { return order_; }
  double input_limit() const override { return u_max_; }
  void Reset(const Eigen::VectorXd& x0) override;
  void Advance(double t0, double v) override;
  const Eigen::VectorXd& state() const override { return x_; }
  double applied_input() const override;
  std::optional<std::string> fault() const override { return fault_; }
  const std::vector<std::string>& warnings() const override { return warnings_; }

  const mjModel* model() const { return model_; }
  const mjData* data() const { return data_.get(); }
  int dof() const { return dof_; }
  int actuator() const { return actuator_; }

 private:
  void ReadState();
  void PlaceReference(double t);
  void CheckWarnings(double t);

  const mjModel* model_;
  DataPtr data_;
  Signal disturbance_;
  Signal reference_;
  int steps_per_control_;
  int joint_ = -1;
  int order_ = 2;
  int act_ = -1;  // index in mjData::act of a filter actuator's activation (x3)
  int qpos_adr_ = -1;
  int dof_ = -1;
  int actuator_ = -1;
  int mocap_ = -1;
  double u_max_ = 0.0;
  Eigen::VectorXd x_ = Eigen::VectorXd::Zero(2);
  std::optional<std::string> fault_;
  std::vector<std::string> warnings_;
  int warning_counts_[mjNWARNING] = {};
};

}  // namespace ppcbed
