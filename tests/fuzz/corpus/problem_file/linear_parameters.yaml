# The linear robot, whose dimensions are parameters: A, B and G as matrix parameters.
robot: linear
parameters:
  nx: 4
  nu: 2
  nw: 1
  nq: 2
  A: [[0, 0, 1, 0], [0, 0, 0, 1], [0, 0, 0, 0], [0, 0, 0, 0]]
  B: [[0, 0], [0, 0], [1, 0], [0, 1]]
  G: {diag: [0]}
method: dirtrel
integrator: rk4
knots: 11
time: {min: 1.0, max: 3.0}
x0: [0, 0, 0, 0]
goal: [1, -1, 0, 0]
constraints:
  initial_state: true
  terminal_state: true
  input_bounds: {lower: [-2, -2], upper: [2, .inf]}
  state_bounds: {lower: [-.inf, -2, -3, -3], upper: [2, .inf, 3, 3]}
  obstacles:
    - {center: [0.5, -0.5], radius: 0.2, states: [0, 1], knots: [1, -2]}
costs:
  minimum_time: 0.5
  running: {Q: {diag: [1, 1, 0, 0]}, R: [[0.1, 0], [0, 0.1]], x_ref: [1, -1, 0, 0], u_ref: [0, 0], time_weighted: true}
  terminal: {Q: {diag: [10, 10, 1, 1]}, x_ref: [1, -1, 0, 0]}
lqr: {Q: {diag: [10, 10, 1, 1]}, R: {diag: [0.1, 0.1]}, QN: {diag: [100, 100, 10, 10]}}
robust: {D: [[0.04]], E1: {diag: [0, 0, 0, 0]}, Ql: {diag: [1, 1, 1, 1]}, Rl: [[1, 0], [0, 1]], QNl: {diag: [1, 1, 1, 1]}, rule: support, weight: 1.0}
initial_guess: {duration: 2.0}
solver:
  tolerance: 1.0e-6
  max_outer_iterations: 20
  max_inner_iterations: 100
  threads: 1
  initial_rho: 10
  rho_growth: 10
  max_rho: 1.0e9
  inequality_method: barrier
  barrier_mu: 0.1
  barrier_delta: 0.01
  dirtrel_initial_rho: 100
  per_block_penalty: true
  analytic_lifted_jacobians: false
  dirtrel_inner_solver: projected
  formulation: lifted
simulation: {goal_tolerance: [0.1, 0.1, .inf, .inf], angle_states: [0]}
