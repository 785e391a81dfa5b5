# The robot wrong_derivative (tests/plugins/) with jacobian_error -2: its Jacobian() reports
# d f[velocity] / d u[force] as (1 + position^2 / 10) - 2, the wrong sign near position 0. The
# solver follows that Jacobian, so no step reduces the dynamics defects and the solve stalls
# (status infeasible, "check x0, the goal, the bounds"). The check at the stalled iterate must
# name the wrong entry (tests/stall_derivative_check_test.cc).
robot: wrong_derivative
parameters: {jacobian_error: -2.0}
knots: 21
time: {fixed: 2.0}
x0: [0, 0]
goal: [1, 0]
constraints:
  input_bounds: {lower: [-5], upper: [5]}
costs:
  running: {Q: {diag: [0, 0]}, R: [[1]]}
lqr: {Q: {diag: [1, 1]}, R: [[1]], QN: {diag: [1, 1]}}
