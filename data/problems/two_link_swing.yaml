# Two-link arm swing-up with the urdf robot: both joints actuated, from hanging straight down to
# pointing straight up in minimum time, torques within the URDF's effort limits of 20 N m.
#   build/bin/dirtrel_solve --problem=data/problems/two_link_swing.yaml
# DIRTRAN finds T = 0.950 s in about 20 s here, with both torques bang-bang at 20 N m (the
# problem has other local minima: from time bounds [1, 5] it stops at T = 1.50 s).
# The full schema of problem files is documented in pendulum.yaml and cartpole.yaml; only what
# this problem sets is here. The arm's parameters are the acrobot's (two_link.urdf).
robot:
  plugin: urdf                        # plugin dirtrel_robot_urdf.so (robots/urdf/)
  file: ../robots/two_link.urdf       # relative to this file's directory
  disturbance_frame: tip              # w: a world-frame force (N) at the end of link 2
parameters:
  payload_mass: 0.0                   # kg at the tip (the payload link is the disturbance frame)
method: dirtran
integrator: midpoint
knots: 31
time: {min: 0.5, max: 3.0}
x0: [0, 0, 0, 0]                      # [shoulder, elbow, rates]: hanging down
goal: [pi, 0, 0, 0]                   # upright
constraints:
  # The URDF's <limit effort>: the robot ABI has no input bounds, so they are written here.
  input_bounds: {lower: [-20, -20], upper: [20, 20]}
costs:
  minimum_time: 1.0                   # the only cost term
lqr:
  Q: {diag: [10, 10, 1, 1]}
  R: {diag: [0.1, 0.1]}
  QN: {diag: [100, 100, 100, 100]}
robust:
  D: {diag: [1, 1, 1]}                # N^2, the disturbance force's covariance (DIRTREL only)
initial_guess:
  duration: 1.75                      # s, the middle of the time bounds
solver:
  threads: 2
simulation:                           # dirtrel_simulate's verdict: the final state near the goal
  goal_tolerance: [0.1, 0.1, 1.0, 1.0]  # rad, rad, rad/s, rad/s
  angle_states: [0, 1]                # compared modulo 2 pi
