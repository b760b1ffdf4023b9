# E2 (paper Fig. 2): x1' = x2 + theta x1, x2' = u, theta = 1 (open-loop unstable), |u| <= 20,
# y_d = 0, x2(0) = 0, baseline with a constant delta = 0.05. The paper gives no x1(0):
# `ppcbed paper` scans it; 1.0 here.
# Readings used (defaults; docs/derivation.md §7): psi_form rate (the funnel only shrinks,
# never relaxes), nonlinear_damping off (kappa = 0), adaptation_term projected,
# Table II with the compensator xi (the paper gives xi to its own design; this baseline carries it too: compensator: false drops it).
engine: ode
ode:
  theta: [1]
  phi1: [[1, 0]]                       # phi1 = x1
  phi2: [[0, 0]]                       # phi2 = 0
  input_limit: 20
initial: {x1: 1.0, x2: 0.0}
duration: 10.0
control_period: 0.001
reference: {type: constant, value: 0.0}
controller:
  name: gppc
  c: [5, 10]
  gamma: 1
  psi_inf: 0.05
  lambda: 5
  theta_max: 2
  theta_hat0: [0]
  phi1: [[1, 0]]
  phi2: [[0, 0]]
  delta: 0.05
outputs:
  settling_band: 0.05                  # = Psi_inf
