# E3's tracking task on the MSD with a first-order actuator (models/msd_lag.xml), order n = 3:
#   x1' = x2,   x2' = x3 + θ1 x1 + θ2 x2,   x3' = 20 u + θ3 x3,   |u| <= 20 N,
# θ = [-k/m, -c/m, -1/τ] = [-8, -2, -20] unknown (θM = 30); the input gain 1/τ = 20 is known.
# y_d = -0.4 cos(2πt) - 0.2 m from x1(0) = 0.6 m, x3(0) = 0; no disturbance (MuJoCo applies d(t)
# to the joint, the reference engine to x_n: the twin would differ).
# Controller: gppc ([zhao2021]: constant δ = 3, with the compensator ξ), Table II; β''' is
# exact (δ constant). Readings: nonlinear_damping off, adaptation_term projected.
model: ../../models/msd_lag.xml
ode:                                   # the same plant for the reference engine (engine=ode)
  theta: [-8, -2, -20]
  phi1: ["0", "0", "0"]
  phi2: ["x1", "x2", "0"]
  phi3: ["0", "0", "x3"]
  input_gain: 20
  input_limit: 20
initial: {x1: 0.6, x2: 0.0, x3: 0.0}
duration: 5.0
reference: {type: sinusoid, a: -0.4, omega: 6.283185307179586, b: -0.2}
controller:
  name: gppc
  c: [10, 15, 20]
  gamma: 0.1                           # Γ = 1 drives θ̂ onto ‖θ̂‖ = θM within 20 ms, where the projection toggles with the last ulp
  psi_inf: 0.02
  lambda: 20
  theta_max: 30
  phi1: ["0", "0", "0"]
  phi2: ["x1", "x2", "0"]
  phi3: ["0", "0", "x3"]
  input_gain: 20
  delta: 3
outputs:
  settling_band: 0.02                  # = Psi_inf
