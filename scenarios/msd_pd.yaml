# Saturated PD on the MuJoCo mass-spring-damper, tracking the paper's E3 reference from the
# paper's E3 initial state. The default scenario of `make demo` until the paper's exist.
engine: mujoco
model: ../models/msd.xml          # relative to this file
plant:
  joint: slide
  actuator: motor                 # its ctrlrange is the saturation ū = 20 N
initial:
  x1: 0.6                         # m
  x2: 0.0                         # m/s
duration: 5.0                     # s
control_period: 0.001             # s, a whole number of physics steps
reference:                        # y_d(t) = a cos(ω t + φ) + b  [m]
  type: sinusoid
  a: -0.4
  omega: 6.283185307179586        # 2π rad/s
  phi: 0.0
  b: -0.2
disturbance:                      # d(t) = sin(4πt) = cos(4πt − π/2)  [N]
  type: sinusoid
  a: 1.0
  omega: 12.566370614359172
  phi: -1.5707963267948966
  b: 0.0
controller:
  name: pid
  kp: 900.0                       # N/m
  kd: 60.0                        # N·s/m
  ki: 0.0                         # N/(m·s)
outputs:
  settling_band: 0.02             # m: |e| band for settling_time
