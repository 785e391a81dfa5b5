# YAML anchors and aliases: one matrix written once and used twice, a merged map.
robot: pendulum
knots: 11
time: &time {min: 1.0, max: 4.0}
x0: &zero [0, 0]
goal: [pi, 0]
constraints:
  input_bounds: {lower: [-3], upper: [3]}
  state_bounds: {lower: [-.inf, -.inf], upper: [.inf, .inf]}
lqr:
  Q: &weights {diag: [10, 1]}
  R: [[0.1]]
  QN: *weights
costs:
  running: {Q: *weights, R: [[0.1]], x_ref: *zero}
