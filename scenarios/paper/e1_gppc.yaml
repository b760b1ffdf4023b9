# E1 (paper Fig. 1): first-order plant x1' = u + theta x1, theta = 1, no saturation, y_d = 0,
# baseline with a constant delta = 0.01. The paper gives no initial errors: `ppcbed paper`
# runs x1(0) = e(0) in {0.5, 1, 2, 5, 10} (10 to 200 times Psi_inf; the plant is odd-symmetric,
# so negative errors mirror these).
# Readings used (defaults; docs/derivation.md §7): psi_form rate (the funnel only shrinks,
# never relaxes), nonlinear_damping off (kappa = 0), adaptation_term projected.
engine: ode
ode:
  theta: [1]
  phi1: [[1]]                          # phi1 = x1
  input_limit: .inf                    # no saturation
initial: {x1: 2.0}
duration: 10.0
control_period: 0.001
reference: {type: constant, value: 0.0}
controller:
  name: gppc
  saturation: false                    # Table I, law (11)
  c: [5]
  gamma: 1
  psi_inf: 0.05
  theta_max: 2
  theta_hat0: [0]
  phi1: [[1]]
  delta: 0.01
outputs:
  settling_band: 0.05                  # = Psi_inf
