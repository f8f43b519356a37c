# One visitor walks up, looks at the robot, waves hello, lingers with a raised hand and leaves.
name: greeting
description: a single visitor greets the robot
noise: {sigma: 0.005, dropout: 0.01}
visitors:
  - id: ana
    timeline:
      - {at: 0.5, do: enter, side: left, distance: 1.2, heading: 0, duration: 3}
      - {at: 3.5, do: look}
      - {at: 4.5, do: wave, hand: right, duration: 2.5}
      - {at: 8, do: raise_hand, hand: both, duration: 2.5}
      - {at: 11.5, do: turn_away, angle: 1.5708}
      - {at: 13, do: leave, side: right, duration: 3}
