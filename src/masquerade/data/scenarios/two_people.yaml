# Two people compete for attention: one waves from afar, the other walks up close and looks.
name: two_people
description: two visitors compete for the robot's attention
noise: {sigma: 0.005, dropout: 0.01}
visitors:
  - id: ben
    timeline:
      - {at: 0, do: enter, side: left, distance: 2.5, heading: 0.4363, duration: 3}
      - {at: 3, do: look}
      - {at: 4, do: wave, hand: both, duration: 3}
      - {at: 9, do: wave, hand: right, duration: 2}
      - {at: 16, do: leave, side: left, duration: 3}
  - id: cleo
    timeline:
      - {at: 1, do: enter, side: right, distance: 2.0, heading: -0.3491, duration: 3}
      - {at: 5, do: walk_to, distance: 1.0, heading: -0.1745, duration: 2}
      - {at: 7.5, do: look}
      - {at: 8, do: raise_hand, hand: left, duration: 3}
      - {at: 13, do: turn_away, angle: -1.5708}
      - {at: 15, do: leave, side: right, duration: 3}
