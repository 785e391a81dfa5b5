# The robot as a map (plugin and options), a fixed duration and multiples of pi.
robot: {plugin: pendulum}
parameters: {m: 1.0, lc: 0.5, b: 0.1, g: 9.81}
knots: 21
time: {fixed: 2.5}
x0: [-pi/2, 0]
goal: [3 * pi / 4, -.5e-1]
lqr: {Q: [[10, 0], [0, 1]], R: [[0.1]], QN: [[100, 0], [0, 100]]}
