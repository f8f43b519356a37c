# Nobody for a minute, then one shy visitor: stays far, glances, a small raised hand, backs off.
name: shy_visitor
description: an empty room for a minute, then a shy visitor
duration: 90
noise: {sigma: 0.005}
visitors:
  - id: dee
    timeline:
      - {at: 60, do: enter, side: right, distance: 3.0, heading: -0.5236, duration: 4}
      - {at: 64, do: turn_away, angle: -1.0472}
      - {at: 67, do: look}
      - {at: 69, do: raise_hand, hand: right, duration: 1.5}
      - {at: 71, do: turn_away, angle: -1.7453}
      - {at: 74, do: walk_to, distance: 3.8, heading: -0.6981, duration: 2}
      - {at: 80, do: leave, side: right, duration: 3}
