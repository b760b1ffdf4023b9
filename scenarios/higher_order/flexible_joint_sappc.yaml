# Order n = 4 with nonlinear regressors (reference ODE engine): Spong's flexible-joint arm
# (link I q1'' + MgL sin q1 + k (q1 - q2) = 0, motor J q2'' - k (q1 - q2) = u) in the
# strict-feedback coordinates x1 = q1 [rad], x2 = q1', x3 = q1'', x4 = q1''':
#   x1' = x2,   x2' = x3,   x3' = x4,
#   x4' = b u + θ1 (sin(x1) x2² - cos(x1) x3) + θ2 x3 + θ3 sin(x1),   |u| <= 10 N·m
# with I = J = 1 kg·m², MgL = 5 N·m, k = 10 N·m/rad: θ = [MgL/I, -(k/I + k/J), -k MgL/(I J)]
# = [5, -20, -50] unknown to the controller (θM = 60), b = k/(I J) = 10 known.
# y_d = 0.4 sin(t) rad. x3, x4 are link acceleration and jerk (a simulation example: a real
# rig measures q1, q1', q2, q2').
# Controller: sappc, Table II (law (16), compensator ξ), n = 4: β'''' needs δ''' (rate
# form), along the model with θ̂ for θ; here φ1 = φ2 = φ3 = 0, so that model is exact
# (docs/derivation.md §10). Readings: psi_form rate, nonlinear_damping off, adaptation_term
# projected, delta_update exponential.
engine: ode
ode:
  theta: [5, -20, -50]
  phi1: ["0", "0", "0"]
  phi2: ["0", "0", "0"]
  phi3: ["0", "0", "0"]
  phi4: ["sin(x1)*x2^2 - cos(x1)*x3", "x3", "sin(x1)"]
  input_gain: 10
  input_limit: 10
initial: {x1: 0.6, x2: 0.0, x3: 0.0, x4: 0.0}
duration: 8.0
control_period: 0.001
reference: {type: sinusoid, a: 0.4, omega: 1, phi: -1.5707963267948966, b: 0}
controller:
  name: sappc
  c: [2, 3, 4, 5]
  gamma: 1
  psi_inf: 0.05
  lambda: 10
  theta_max: 60
  phi1: ["0", "0", "0"]
  phi2: ["0", "0", "0"]
  phi3: ["0", "0", "0"]
  phi4: ["sin(x1)*x2^2 - cos(x1)*x3", "x3", "sin(x1)"]
  input_gain: 10
  rho1: 2
  rho2: 10
outputs:
  settling_band: 0.05                  # = Psi_inf
