robot: pendulum
knots: 5
---
robot: cartpole
