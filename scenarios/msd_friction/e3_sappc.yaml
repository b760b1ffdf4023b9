# E3's task on the MSD with Coulomb friction (2 N) and an end stop at x1 = -0.7 m
# (models/msd_friction.xml), proposed controller (Table II, law (16)). The controllers' model is the paper's MSD
# (φ2 = [x1, x2], θ unknown): neither the friction nor the stop is of the form θᵀφ(x), and the
# reference engine has no twin of them — its `ode:` section is the frictionless MSD, so
# `--set engine=ode` shows the plant the controller believes in.
# Readings (defaults; docs/derivation.md §7): psi_form rate, nonlinear_damping off,
# adaptation_term projected, delta_update exponential, Table II with the compensator ξ.
engine: mujoco
model: ../../models/msd_friction.xml
ode:                                   # NOT a twin: the frictionless MSD the controllers assume (engine=ode runs it)
  theta: [-8, -2]                      # [-k/m, -c/m], unknown to the controller
  phi1: [[0, 0], [0, 0]]
  phi2: [[1, 0], [0, 1]]
  input_limit: 20                      # N, as the model's ctrlrange
initial: {x1: 0.6, x2: 0.0}            # m, m/s
duration: 5.0                          # s
control_period: 0.001                  # s (the paper does not state one)
reference: {type: sinusoid, a: -0.4, omega: 6.283185307179586, phi: 0.0, b: -0.2}     # y_d = −0.4 cos 2πt − 0.2 m
disturbance: {type: sinusoid, a: 1.0, omega: 12.566370614359172, phi: -1.5707963267948966}  # d = sin 4πt N
controller:
  name: sappc
  c: [20, 25]                          # c1, c2 [1/s]
  gamma: 1                             # Γ = I2
  psi_inf: 0.01                        # m
  lambda: 20                           # 1/s
  theta_max: 10                        # bound on ‖θ‖, θ = [−k/m, −c/m]
  theta_hat0: [0, 0]
  phi1: [[0, 0], [0, 0]]               # φ1 = 0
  phi2: [[1, 0], [0, 1]]               # φ2 = [x1, x2]
  rho1: 25
  rho2: 10
  eps0: 0
outputs:
  settling_band: 0.01                  # m = Ψ∞
