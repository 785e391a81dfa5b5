# The robot nan_dynamics (tests/plugins/) returns NaN for x > 0.5. The initial guess (0 to 0.4)
# is fine, but the running cost pulls every knot towards x = 2, so the solver's trial steps
# enter the NaN region: the failed evaluations must be counted and the last one named
# (tests/failed_evaluations_test.cc).
robot: nan_dynamics
knots: 21
time: {fixed: 1.0}
x0: [0]
goal: [0.4]
constraints:
  terminal_state: false
costs:
  running: {Q: [[1]], R: [[0.01]], x_ref: [2.0]}
lqr: {Q: [[1]], R: [[1]], QN: [[1]]}
