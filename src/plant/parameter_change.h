// A plant parameter that changes during the run — a payload picked up, a joint wearing in: the
// parameter p becomes p0·(1 + (f − 1)·s(t)), with s = 0 before `at`, then a step to 1 (ramp 0)
// or a linear drift s = (t − at)/ramp up to 1 over [at, at + ramp]. p0 is the model's value.
// The MuJoCo plant changes its own copy of the model at each physics step; the reference
// engine changes θ_i or b inside its right-hand side.
#pragma once

#include <algorithm>
#include <string>

namespace ppcbed {

struct ParameterChange {
  // "" (none); engine mujoco: body_mass, body_inertia (all three principal moments),
  // dof_damping, jnt_stiffness, actuator_gear; engine ode: theta, input_gain.
  std::string field;
  std::string name;     // the body, joint or actuator it changes (engine mujoco)
  int index = 1;        // θ_index, 1-based (field theta)
  double factor = 1.0;  // f: the parameter's final value over its model value
  double at = 0.0;      // s
  double ramp = 0.0;    // s

  bool Active() const { return !field.empty(); }
  // p(t)/p0.
  double Scale(double t) const {
    if (t < at) return 1.0;
    const double s = ramp > 0 ? std::min((t - at) / ramp, 1.0) : 1.0;
    return 1.0 + (factor - 1.0) * s;
  }
};

}  // namespace ppcbed
