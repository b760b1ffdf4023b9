#include "mujoco_plant.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "mujoco_error.h"
#include "reference_marker.h"

namespace ppcbed {
namespace {

std::string Num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}

// Warnings that mean MuJoCo gave up on the state (it resets mjData when they fire).
bool IsFatal(int warning) {
  return warning == mjWARN_BADQPOS || warning == mjWARN_BADQVEL || warning == mjWARN_BADQACC;
}

}  // namespace

MujocoPlant::MujocoPlant(const mjModel* model, const std::string& model_label,
                         const MujocoPlantBinding& binding, const SignalSpec& disturbance,
                         const SignalSpec& reference, int steps_per_control)
    : model_(model), data_(MakeData(model)), disturbance_(disturbance), reference_(reference),
      steps_per_control_(steps_per_control) {
  if (steps_per_control < 1) {
    throw std::invalid_argument("steps per control update must be >= 1 (got " + std::to_string(steps_per_control) + ")");
  }
  const int joint = mj_name2id(model, mjOBJ_JOINT, binding.joint.c_str());
  if (joint < 0) {
    throw std::invalid_argument("model " + model_label + " has no joint named '" + binding.joint + "'");
  }
  if (model->jnt_type[joint] != mjJNT_SLIDE && model->jnt_type[joint] != mjJNT_HINGE) {
    throw std::invalid_argument("joint '" + binding.joint + "' of model " + model_label +
                                " must be a slide or hinge joint (one degree of freedom)");
  }
  // The plant is x = (q, q̇) of that one joint: other degrees of freedom would move unseen.
  if (model->nv != 1) {
    throw std::invalid_argument("model " + model_label + " has " + std::to_string(model->nv) +
                                " degrees of freedom; this plant binds one joint and needs exactly one (nv = 1)");
  }
  joint_ = joint;
  qpos_adr_ = model->jnt_qposadr[joint];
  dof_ = model->jnt_dofadr[joint];

  actuator_ = mj_name2id(model, mjOBJ_ACTUATOR, binding.actuator.c_str());
  if (actuator_ < 0) {
    throw std::invalid_argument("model " + model_label + " has no actuator named '" + binding.actuator + "'");
  }
  const int a = actuator_;
  if (model->actuator_trntype[a] != mjTRN_JOINT || model->actuator_trnid[2 * a] != joint) {
    throw std::invalid_argument("actuator '" + binding.actuator + "' must act on joint '" + binding.joint + "'");
  }
  if (!model->actuator_ctrllimited[a]) {
    throw std::invalid_argument("actuator '" + binding.actuator + "' of model " + model_label +
                                " has no ctrllimited=\"true\": the saturation ū must be in the model");
  }
  const double lo = model->actuator_ctrlrange[2 * a];
  const double hi = model->actuator_ctrlrange[2 * a + 1];
  if (!(hi > 0) || lo != -hi) {
    throw std::invalid_argument("actuator '" + binding.actuator + "' needs a symmetric ctrlrange -ū ū (got " +
                                Num(lo) + " " + Num(hi) + ")");
  }
  // u is the actuator's own force (ctrl, clamped); the joint feels gear·u, so a gear g ≠ 1 is
  // an input gain the scenario states (controller.input_gain = g/m for the MSD).
  const bool force_is_ctrl = model->actuator_gaintype[a] == mjGAIN_FIXED && model->actuator_gainprm[a * mjNGAIN] == 1.0 &&
                             model->actuator_biastype[a] == mjBIAS_NONE && model->actuator_gear[6 * a] > 0;
  const int dynamics = model->actuator_dyntype[a];
  if (!force_is_ctrl || (dynamics != mjDYN_NONE && dynamics != mjDYN_FILTER)) {
    throw std::invalid_argument("actuator '" + binding.actuator +
                                "' must be a <motor> with a positive gear (force = ctrl, torque on the joint = gear·ctrl) "
                                "or a <general dyntype=\"filter\"> with gain 1 and a positive gear (a first-order "
                                "actuator, x3 = its activation)");
  }
  u_max_ = hi;
  if (dynamics == mjDYN_FILTER) {
    // Activations belong to the last na actuators (MuJoCo 2.2 has no actuator_actadr).
    act_ = a - (model->nu - model->na);
    order_ = 3;
    if (model->actuator_forcelimited[a]) {
      throw std::invalid_argument("actuator '" + binding.actuator + "' has a forcerange: with a filter the force is "
                                  "x3, and ū must limit the command (its ctrlrange) only");
    }
    x_ = Eigen::VectorXd::Zero(3);
  }
  if (model->actuator_forcelimited[a]) {
    const double f_lo = model->actuator_forcerange[2 * a], f_hi = model->actuator_forcerange[2 * a + 1];
    if (!(f_hi > 0) || f_lo != -f_hi) {  // ū is one number: an asymmetric limit would apply more than it
      throw std::invalid_argument("actuator '" + binding.actuator + "' needs a symmetric forcerange -f f (got " +
                                  Num(f_lo) + " " + Num(f_hi) + ")");
    }
    u_max_ = std::min(u_max_, f_hi);
  }

  if (!binding.reference_body.empty()) {
    const int body = mj_name2id(model, mjOBJ_BODY, binding.reference_body.c_str());
    if (body >= 0) mocap_ = model->body_mocapid[body];
  }
}

void MujocoPlant::PlaceReference(double t) {
  PlaceReferenceMarker(model_, data_.get(), joint_, mocap_, reference_.Value(t));
}

void MujocoPlant::Reset(const Eigen::VectorXd& x0) {
  if (x0.size() != order_) {
    throw std::invalid_argument("MuJoCo plant needs " + std::to_string(order_) + " initial states (got " +
                                std::to_string(x0.size()) + ")");
  }
  mjData* d = data_.get();
  mj_resetData(model_, d);
  d->qpos[qpos_adr_] = x0[0];
  d->qvel[dof_] = x0[1];
  if (act_ >= 0) d->act[act_] = x0[2];
  d->qfrc_applied[dof_] = disturbance_.Value(0.0);
  PlaceReference(0.0);
  for (int i = 0; i < mjNWARNING; ++i) warning_counts_[i] = 0;
  fault_.reset();
  warnings_.clear();
  MujocoWarningRecorder recorder;
  mj_forward(model_, d);
  for (const auto& w : recorder.warnings()) warnings_.push_back("t=0: " + w);
  CheckWarnings(0.0);
  ReadState();
}

void MujocoPlant::Advance(double t0, double v) {
  mjData* d = data_.get();
  d->ctrl[actuator_] = v;
  MujocoWarningRecorder recorder;
  for (int j = 0; j < steps_per_control_ && !fault_; ++j) {
    // Physics time from the step index, not from MuJoCo's accumulated d->time.
    const double t = t0 + j * model_->opt.timestep;
    d->qfrc_applied[dof_] = disturbance_.Value(t);
    PlaceReference(t);
    mj_step(model_, d);
    if (!recorder.warnings().empty()) {
      for (const auto& w : recorder.warnings()) warnings_.push_back("t=" + Num(t) + ": " + w);
      recorder.Clear();
    }
    CheckWarnings(t);
  }
  ReadState();
}

void MujocoPlant::CheckWarnings(double t) {
  const mjData* d = data_.get();
  for (int i = 0; i < mjNWARNING; ++i) {
    if (d->warning[i].number == warning_counts_[i]) continue;
    warning_counts_[i] = d->warning[i].number;
    if (IsFatal(i) && !fault_) {
      fault_ = "MuJoCo rejected the state at t=" + Num(t) + " (" + mju_warningText(i, d->warning[i].lastinfo) +
               ") and reset the simulation";
    }
  }
}

void MujocoPlant::ReadState() {
  x_[0] = data_->qpos[qpos_adr_];
  x_[1] = data_->qvel[dof_];
  if (act_ >= 0) x_[2] = data_->act[act_];
}

// A motor applies its force; a filter's input is the command MuJoCo clamps to ctrlrange.
double MujocoPlant::applied_input() const {
  if (act_ < 0) return data_->actuator_force[actuator_];
  return std::clamp(data_->ctrl[actuator_], -u_max_, u_max_);
}

}  // namespace ppcbed
