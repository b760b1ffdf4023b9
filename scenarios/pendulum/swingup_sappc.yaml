# Pendulum (models/pendulum.xml), a swing-up past the horizontal: y_d = 2.5 rad can be held
# (m g l sin 2.5 = 5.75 N m < 6) but not reached directly: passing 90° needs 9.61 N m, so the arm must swing. n = 2:
#   x1' = x2,   x2' = 2 u + θ1 sin(x1) + θ2 x2,   θ = [-mgl/I, -b/I] = [-19.2276, -0.2] (unknown)
# The controller knows φ2 = [sin x1, x2], the input gain 1/I = 2 and θM = 25, never θ.
# Controller: sappc, Table II (law (16), compensator ξ). Readings (defaults; docs/derivation.md
# §7): psi_form rate, nonlinear_damping off, adaptation_term projected, delta_update exponential.
model: ../../models/pendulum.xml
plant: {joint: hinge, actuator: motor, reference_body: reference}
ode:                                   # the same plant for the reference engine (engine=ode)
  theta: [-19.2276, -0.2]
  phi1: ["0", "0"]
  phi2: ["sin(x1)", "x2"]
  input_gain: 2
  input_limit: 6
initial: {x1: 0.0, x2: 0.0}
duration: 8.0
reference: {type: constant, value: 2.5}
controller:
  name: sappc
  c: [3, 5]
  gamma: 1
  psi_inf: 0.02
  lambda: 10
  theta_max: 25
  phi1: ["0", "0"]
  phi2: ["sin(x1)", "x2"]
  input_gain: 2
  rho1: 2
  rho2: 10
outputs:
  settling_band: 0.02                  # = Psi_inf [rad]
