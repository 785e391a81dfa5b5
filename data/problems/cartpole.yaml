# Cart-pole swing-up with unmodelled Coulomb friction (paper section 6.2, Fig. 5;
# docs/examples.md). The schema is documented key by key in pendulum.yaml.
#
# Values from the paper's MATLAB code, which produced its figures. Where the paper's text says
# otherwise, the comment gives the change.
#
# Expected: with friction mu in simulation, DIRTRAN's closed loop succeeds up to mu ~ 0.064,
# DIRTREL's up to ~ 0.295; the DIRTREL trajectory takes one more swing and avoids saturation.

robot: cartpole                # plugin dirtrel_robot_cartpole.so (robots/cartpole/)

parameters:
  mc: 1.0                      # kg, cart
  mp: 0.2                      # kg, point mass at the pole tip
  l: 0.5                       # m, pole length
  g: 9.81                      # m/s^2
  mu: 0.0                      # Coulomb friction: 0 while planning (simulation sweeps it)

method: dirtran
integrator: midpoint           # explicit midpoint (the code's defect was an implicit midpoint)
knots: 101                     # N (code)
time: {fixed: 5.0}             # s (code: total time fixed at 5 s)

# States [x, theta, xdot, thetadot]; theta = 0 hangs down.
x0: [0, 0, 0, 0]
goal: [0, pi, 0, 0]

constraints:
  initial_state: true
  terminal_state: true         # paper: x_N = [0, pi, 0, 0]
  input_bounds: {lower: [-10], upper: [10]}   # N

costs:
  # Code: h (0.5 |x - x_N|^2 + 0.05 u^2), i.e. Q = 0.5 I, R = 0.05, x_ref = goal, weighted by h.
  # Paper text: g = x'x + 0.1 u^2, unweighted; replace the line below by
  #   running: {Q: {diag: [1, 1, 1, 1]}, R: [[0.1]], x_ref: [0, 0, 0, 0], time_weighted: false}
  running: {Q: {diag: [0.5, 0.5, 0.5, 0.5]}, R: [[0.05]], x_ref: [0, pi, 0, 0], time_weighted: true}

lqr:
  Q: {diag: [10, 10, 1, 1]}    # paper and code
  R: [[0.1]]                   # code; paper: R: [[1]]
  QN: {diag: [100, 100, 100, 100]}

# Disturbance: a force w on the cart, |w| <= 2 N (paper: D = 4).
robust:
  D: [[4]]
  E1: {diag: [0, 0, 0, 0]}     # no initial deviation (the default, written out)
  Ql: {diag: [10, 10, 1, 1]}   # = lqr.Q (paper and code)
  Rl: [[1]]                    # code and paper: 1 (the code's LQR used 0.1, see lqr.R)
  QNl: {diag: [100, 100, 100, 100]}
  rule: paper
  weight: 1.0

# dirtrel_simulate's verdict (docs/problem_files.md, "Closed-loop verdict"): the swing-up
# criterion of the paper's reproduction (docs/results.md), the pole's angle and rate only; the
# cart's position and speed are not judged (.inf). The default would judge all four within 0.1.
simulation:
  goal_tolerance: [.inf, 0.1, .inf, 1.0]   # m, rad, m/s, rad/s
  angle_states: [1]                        # theta, compared modulo 2 pi
