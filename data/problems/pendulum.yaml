# Pendulum swing-up in minimum time with an uncertain mass (paper section 6.1, Figs. 2-3;
# docs/examples.md). This file also documents the problem-file schema: every key that
# exists is either set here or shown in a comment with its default.
#
# Values from the paper's MATLAB code, which produced its figures. Where the paper's text says
# otherwise, the comment gives the one-line change.
#
# Expected: DIRTRAN finds a bang-bang swing-up at the torque limit (T about 1.5 s); DIRTREL one
# that stays clear of the limit (T about 2 s; the first input may still touch it, since E1 = 0
# gives it no spread).

robot: pendulum                # plugin dirtrel_robot_pendulum.so (robots/pendulum/)
# A plugin that reads a model file takes a map: the plugin's name, the file (relative to this
# file's directory) and its options as strings, e.g. (two_link_swing.yaml)
#   robot: {plugin: urdf, file: ../robots/two_link.urdf, disturbance_frame: tip}

# Robot parameters, applied in this order, overriding the plugin's defaults (here they restate
# them, so that the file alone says what was solved).
parameters:
  m: 1.0                       # kg, point mass
  lc: 0.5                      # m, pivot to mass. Code: 0.5. Paper text ("unit length"): lc: 1.0
  b: 0.1                       # N m s, viscous damping
  g: 9.81                      # m/s^2

method: dirtran                # dirtran | dirtrel (default dirtran); the CLI can override it
# Explicit midpoint x + h f(x + h/2 f(x, u), u). The paper's text assumes forward Euler
# (integrator: euler); Euler's error at h ~ 0.04 s spoils the closed loop
# (docs/design.md: convergence).
integrator: midpoint           # euler | midpoint | rk4 (default midpoint)
knots: 51                      # N: knots x_0..x_50, inputs u_0..u_49 (paper: N = 51)

# Duration T = (N - 1) h, a decision variable in [min, max] s. {fixed: T} fixes it.
time: {min: 1.0, max: 4.0}

# States [theta, thetadot]; theta = 0 hangs down. Numbers may be [-][k*]pi[/k].
x0: [0, 0]
goal: [pi, 0]

constraints:
  initial_state: true          # x_0 = x0 (default true)
  terminal_state: true         # x_{N-1} = goal (default true)
  input_bounds: {lower: [-3], upper: [3]}   # N m; either side may be omitted (-> -.inf / .inf)
  # state_bounds: {lower: [-.inf, -10], upper: [.inf, 10]}   # none by default
  # obstacles: circles |(x[i], x[j]) - center| >= radius on two state coordinates:
  #   - {center: [0.5, 0.2], radius: 0.3, states: [0, 1], knots: [1, -2]}
  #   knots [first, last] is optional (default all); negative counts from the end, -1 = last.

costs:
  minimum_time: 1.0            # weight on T (paper: "in minimum time"); the only cost term
  # running: {Q: <matrix>, R: <matrix>, x_ref: <default goal>, u_ref: <default zeros>,
  #           time_weighted: true}       # sum_i c_i (|x_i - x_ref|_Q^2 + |u_i - u_ref|_R^2)
  # terminal: {Q: <matrix>, x_ref: <default goal>}

# TVLQR weights (paper eq. 13, P_N = QN); paper and code agree. A matrix is a list of rows,
# [[10, 0], [0, 1]], or its diagonal, {diag: [10, 1]}.
lqr:
  Q: {diag: [10, 1]}
  R: [[0.1]]
  QN: {diag: [100, 100]}

# Used by method: dirtrel. Disturbance: added mass w with w' D^-1 w <= 1, i.e. |w| <= 0.2 kg
# (mass between 0.8 and 1.2, paper).
robust:
  D: [[0.04]]                  # (0.2)^2
  # E1: {diag: [0, 0]}         # initial deviation ellipsoid; default zeros(nx, nx) (paper: 0)
  # Ql, Rl, QNl: the robust cost's weights; default lqr Q, R, QN (paper: equal), e.g.
  # Ql: {diag: [10, 1]}
  rule: paper                  # paper: x_i +- col(E_i^1/2) samples | support: exact support fn
  weight: 1.0                  # multiplies l_W in the DIRTREL objective (default 1)

initial_guess:
  duration: 2.5                # s, the middle of the time bounds (0 or absent: the same)

# Solver settings, all at their defaults (solver/problem.h, SolverSettings).
solver:
  tolerance: 1.0e-6            # max constraint violation at convergence
  max_outer_iterations: 40     # augmented-Lagrangian iterations
  max_inner_iterations: 500    # Levenberg-Marquardt iterations per ceres::Solve
  threads: 2
  initial_rho: 10
  rho_growth: 10
  max_rho: 1.0e9
  inequality_method: penalty   # penalty | barrier
  barrier_mu: 1.0e-2           # initial barrier weight (barrier method)
  barrier_delta: 1.0           # barrier active where g < delta
  dirtrel_initial_rho: 100     # DIRTREL's starting penalty (it starts feasible)
  per_block_penalty: false     # grow rho on every constraint block (false) or only where violated
  analytic_lifted_jacobians: true   # DIRTREL's lifted blocks: hand-derived (true) or autodiff
  dirtrel_inner_solver: auto   # auto (ceres, switching on a stall) | ceres | projected | quasi_newton | interior_point
  formulation: auto            # auto (by the cost model) | reduced | lifted (docs/design.md)

# dirtrel_simulate's verdict on a closed-loop run (docs/problem_files.md, "Closed-loop
# verdict"): the final state within goal_tolerance[j] of goal[j], the angle_states modulo 2 pi
# (.inf: not judged); the path is checked against the constraints above on every substep.
# Without this section every state gets the default 0.1. Here the swing-up criterion of the
# paper's reproduction (docs/results.md): |wrap(theta - pi)| <= 0.1 rad, |thetadot| <= 1 rad/s.
simulation:
  goal_tolerance: [0.1, 1.0]   # rad, rad/s (default 0.1 each)
  angle_states: [0]            # theta, compared modulo 2 pi (default none)
