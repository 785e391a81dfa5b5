# The KUKA LBR iiwa 14 places a container on a shelf (paper section 6.4, Fig. 7; the example's
# numbers are in docs/examples.md, "KUKA iiwa arm").
#   build/bin/dirtrel_solve --problem=data/problems/iiwa_shelf.yaml --knots=40 \
#       --integrator=euler --out=out/iiwa40
#   build/bin/dirtrel_solve --problem=data/problems/iiwa_shelf.yaml \
#       --initial_guess=out/iiwa40/solution.json --out=out/iiwa_dirtran
# The arm starts at rest in the paper's pose, with the container (the 4 kg payload link
# weight_link) behind it at (-0.66, 0, 0.38) m, and ends with the container at the shelf target
# (0.4, 0, 1.03) m, between the shelf's two boards, gently: a terminal cost on its velocity.
# The full schema of problem files is in pendulum.yaml and docs/problem_files.md; the
# task-space keys (terminal_outputs, output_obstacles) are described there.
robot:
  plugin: urdf
  file: ../robots/iiwa14.urdf
  disturbance_frame: weight_link      # w: a world-frame force (N) on the container
parameters:
  payload_mass: 4.0                   # kg, the container (the trials vary it)
method: dirtran
integrator: midpoint
knots: 80
time: {min: 1.5, max: 4.5}
x0: [0, -0.683, 0, 1.77, 0, 0.88, -1.57, 0, 0, 0, 0, 0, 0, 0]
# A pose with the container at the target (found by inverse kinematics from x0's pose); only the
# default initial guess interpolates to it: the final state is free.
goal: [0, 0.7555, 0, 0.8065, 0, 1.8816, -1.57, 0, 0, 0, 0, 0, 0, 0]
constraints:
  initial_state: true
  terminal_state: false
  input_bounds:                       # N m, the URDF's effort limits
    lower: [-300, -300, -300, -300, -300, -300, -300]
    upper: [300, 300, 300, 300, 300, 300, 300]
  terminal_outputs:
    - {output: weight_link.position, value: [0.4, 0, 1.03]}   # m, on the lower board
  output_obstacles:
    # The shelf: two boards 0.5 m deep, 1 m wide, 0.1 m thick, 0.15 m apart, front edge at
    # x = 0.3 m. The container's centre must stay out of both; at the target it is 0.03 m
    # above the lower board's top (z = 1.0) and 0.12 m below the upper board (z = 1.15).
    - {output: weight_link.position, box: {lower: [0.3, -0.5, 0.9], upper: [0.8, 0.5, 1.0]}}
    - {output: weight_link.position, box: {lower: [0.3, -0.5, 1.15], upper: [0.8, 0.5, 1.25]}}
costs:
  running:                            # the torques: sum_i h u_i' R u_i
    Q: {diag: [0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0]}
    R: {diag: [0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01]}
  terminal_outputs:                   # gentle placement: 1/2 v' W v of the container
    - {output: weight_link.velocity, W: {diag: [100, 100, 100]}}
lqr:
  Q: {diag: [100, 100, 100, 100, 100, 100, 100, 10, 10, 10, 10, 10, 10, 10]}
  R: {diag: [0.01, 0.01, 0.01, 0.01, 0.01, 0.01, 0.01]}
  QN: {diag: [500, 500, 500, 500, 500, 500, 500, 50, 50, 50, 50, 50, 50, 50]}
robust:
  D: {diag: [9, 9, 100]}              # N^2: +-3 N in x and y, +-10 N in z on the container
  E1: {diag: [0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1, 0.1]}
  rule: paper
initial_guess:
  duration: 3.0                       # s, the middle of the time bounds
solver:
  threads: 2
  # The penalty's cap: at the default 1e9 the dynamics defects' penalty outgrows the torque
  # cost by orders of magnitude and each inner solve creeps along the constraints (measured in
  # docs/examples.md); at 1e4 the multipliers do the work.
  max_rho: 1.0e4
  max_outer_iterations: 80
simulation:
  goal_tolerance: [.inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf, .inf]
