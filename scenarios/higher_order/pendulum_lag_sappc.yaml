# Order n = 3 with nonlinear regressors (reference ODE engine): a damped pendulum driven
# through a first-order actuator, in strict-feedback form with x1 = angle [rad], x2 = rate
# [rad/s], x3 = actuator torque per inertia [rad/s²]:
#   x1' = x2,   x2' = x3 + θ1 sin(x1) + θ2 x2,   x3' = b u + θ3 x3,   |u| <= 15
# θ = [-g/l, -c/I, -1/T] = [-9.81, -0.5, -20] unknown to the controller (‖θ‖ <= θM = 25),
# b = 20 (the actuator's gain over its time constant, known). y_d = 0.5 sin(2t) rad.
# Controller: sappc, Table II (law (16), compensator ξ), n = 3: β''' needs δ'' (rate form),
# taken along the model with θ̂ for θ (delta_ddot: model). Readings: psi_form rate,
# nonlinear_damping off, adaptation_term projected, delta_update exponential.
engine: ode
ode:
  theta: [-9.81, -0.5, -20]
  phi1: ["0", "0", "0"]
  phi2: ["sin(x1)", "x2", "0"]
  phi3: ["0", "0", "x3"]
  input_gain: 20
  input_limit: 15
initial: {x1: 0.8, x2: 0.0, x3: 0.0}
duration: 6.0
control_period: 0.0005
reference: {type: sinusoid, a: 0.5, omega: 2, phi: -1.5707963267948966, b: 0}
controller:
  name: sappc
  c: [4, 6, 8]
  gamma: 1
  psi_inf: 0.02
  lambda: 10
  theta_max: 25
  phi1: ["0", "0", "0"]
  phi2: ["sin(x1)", "x2", "0"]
  phi3: ["0", "0", "x3"]
  input_gain: 20
  rho1: 5
  rho2: 10
outputs:
  settling_band: 0.02                  # = Psi_inf
