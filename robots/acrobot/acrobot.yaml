# Acrobot swing-up with DIRTRAN: from hanging down at rest to upright at rest, with the elbow
# torque bounded. The worked example of docs/robot_plugins.md; the schema is documented key by
# key in data/problems/pendulum.yaml.
#
#   dirtrel_solve --problem=robots/acrobot/acrobot.yaml \
#                 --robot_path=build-acrobot/dirtrel_robot_acrobot.so --out=out/acrobot

robot: acrobot                 # plugin dirtrel_robot_acrobot.so (robots/acrobot/, out of tree)

parameters:                    # the plugin's defaults, restated (Drake's acrobot)
  m1: 1.0                      # kg
  m2: 1.0                      # kg
  l1: 1.0                      # m
  l2: 2.0                      # m
  lc1: 0.5                     # m
  lc2: 1.0                     # m
  I1: 0.333                    # kg m^2, about the shoulder
  I2: 1.33                     # kg m^2, about the elbow
  b1: 0.1                      # N m s
  b2: 0.1                      # N m s
  g: 9.81                      # m/s^2

method: dirtran
integrator: midpoint
knots: 51
time: {fixed: 4.0}             # s. Also converges with --knots=41..61, --integrator=euler

# States [theta1, theta2, theta1dot, theta2dot]; [0, 0] hangs down, [pi, 0] is upright.
x0: [0, 0, 0, 0]
goal: [pi, 0, 0, 0]

constraints:
  initial_state: true
  terminal_state: true
  input_bounds: {lower: [-8], upper: [8]}   # N m at the elbow

costs:
  running: {Q: {diag: [0, 0, 0, 0]}, R: [[0.1]], time_weighted: true}

lqr:
  Q: {diag: [10, 10, 1, 1]}
  R: [[0.1]]
  QN: {diag: [100, 100, 100, 100]}

# A disturbance torque on the elbow, w' D^-1 w <= 1, i.e. |w| <= 0.2 N m. DIRTRAN reports the
# l_W of its trajectory for this set; --method=dirtrel designs against it (docs/robot_plugins.md,
# "Worked example: an acrobot, out of tree", has the run, and why D is not larger).
robust:
  D: [[0.04]]
