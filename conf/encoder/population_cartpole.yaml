# encoder=population with CartPole-v1's ranges (task=gym's default environment): cart position,
# cart velocity, pole angle, pole angular velocity. CartPole ends at |x| > 2.4 m and
# |angle| > 0.21 rad; the velocities' ranges cover random play.
defaults:
  - population
  - _self_

low: [-2.4, -2.0, -0.21, -2.0]
high: [2.4, 2.0, 0.21, 2.0]
