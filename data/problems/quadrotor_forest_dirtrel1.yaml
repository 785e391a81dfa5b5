# Quadrotor through a forest of six trees (paper section 6.3, Fig. 6, Tables 1-2), planned with
# DIRTREL-1: the gust set is |wx|, |wy| <= 0.2 N, |wz| <= 0.05 N, D = diag(0.04, 0.04, 0.0025).
# Everything else is quadrotor_forest.yaml (the DIRTRAN plan), which explains the task; the
# schema is documented key by key in pendulum.yaml.
#
# Robust obstacle constraints: with method dirtrel every tree is also enforced on the funnel,
# at x_i +- col(E_i^1/2) (rule: paper) or on the ellipsoid's exact support (rule: support).
# This file uses the support rule: the 24 paper points of a 12-state funnel can all clear a
# tree while the ellipsoid overlaps it (docs/quadrotor.md, "Which robust rule").
# Without --initial_guess the run first solves DIRTRAN on this file in the same run;
# --initial_guess=<the DIRTRAN solution.json> starts from a plan solved before.

robot: quadrotor

parameters:                    # the plugin's defaults, restated (Mellinger, Michael and Kumar)
  m: 0.5                       # kg
  Ixx: 0.0023                  # kg m^2
  Iyy: 0.0023                  # kg m^2
  Izz: 0.004                   # kg m^2
  L: 0.175                     # m, centre to rotor axis
  g: 9.81                      # m/s^2
  kF: 1.0                      # N per unit input: the inputs are thrusts in N
  kM: 0.0245                   # N m of yaw moment per unit input

method: dirtrel
integrator: midpoint
knots: 61                      # the paper's code: N = 61 (its warm start), then N = 121
time: {fixed: 3.0}             # s

# [x y z roll pitch yaw, xd yd zd, rolld pitchd yawd]
x0:   [0.5, -1.5, 0.5, 0, 0, 0, 0, 4.1666666666666667, 0, 0, 0, 0]
goal: [0.5, 11.0, 0.5, 0, 0, 0, 0, 4.1666666666666667, 0, 0, 0, 0]

constraints:
  initial_state: true
  terminal_state: true
  input_bounds: {lower: [0, 0, 0, 0], upper: [10, 10, 10, 10]}   # N per rotor; hover 1.226
  obstacles:                   # trees: centre (x, y) m, radius m; not at the fixed end knots
    - {center: [0.495, 2.3], radius: 0.83, states: [0, 1], knots: [1, -2]}
    - {center: [2.2, 4.5], radius: 1.01, states: [0, 1], knots: [1, -2]}
    - {center: [-1.85, 5.2], radius: 1.03, states: [0, 1], knots: [1, -2]}
    - {center: [0.0, 5.8], radius: 0.85, states: [0, 1], knots: [1, -2]}
    - {center: [0.25, 7.5], radius: 0.91, states: [0, 1], knots: [1, -2]}
    - {center: [-1.35, 8.5], radius: 0.99, states: [0, 1], knots: [1, -2]}

# The paper's code: sum_i h 0.5 (|u_i|^2 + 0.3 |x_i - goal|^2). The paper's text (its eq. 44)
# uses the LQR weights below instead: Q: {diag: [10, 10, 10, 10, 10, 10, 1, 1, 1, 1, 1, 1]},
# R: {diag: [0.1, 0.1, 0.1, 0.1]}.
costs:
  running:
    Q: {diag: [0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15, 0.15]}
    R: {diag: [0.5, 0.5, 0.5, 0.5]}
    time_weighted: true

# TVLQR weights, also the robust cost's (paper and code agree).
lqr:
  Q: {diag: [10, 10, 10, 10, 10, 10, 1, 1, 1, 1, 1, 1]}
  R: {diag: [0.1, 0.1, 0.1, 0.1]}
  QN: {diag: [10, 10, 10, 10, 10, 10, 1, 1, 1, 1, 1, 1]}

# Gusts: a world-frame force, |wx|, |wy| <= 0.2 N and |wz| <= 0.05 N. E1 = 1e-4 I: a small initial
# deviation, as in the paper's code.
robust:
  D: {diag: [0.04, 0.04, 0.0025]}
  E1: {diag: [1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4, 1.0e-4,
              1.0e-4, 1.0e-4]}
  rule: support

# DIRTREL's solver: the reduced formulation (DIRTRAN's variables only) with the quasi-Newton
# step, the fastest DIRTREL here (docs/quadrotor.md, "What converges").
solver:
  formulation: reduced
  dirtrel_inner_solver: quasi_newton
