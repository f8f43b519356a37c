# A café for the demo, about two minutes: guests come and go, greet, linger, walk up, leave.
name: cafe
description: a café scene; several visitors arriving, greeting and leaving (the runtime loops it)
duration: 120
noise: {sigma: 0.006, dropout: 0.01}
visitors:
  - id: emma
    timeline:
      - {at: 1, do: enter, side: left, distance: 2.2, heading: 0.3491, duration: 4}
      - {at: 5, do: look}
      - {at: 6, do: wave, hand: right, duration: 2.5}
      - {at: 12, do: walk_to, distance: 1.0, heading: 0.0873, duration: 2.5}
      - {at: 15, do: look}
      - {at: 20, do: raise_hand, hand: both, duration: 2}
      - {at: 26, do: turn_away, angle: 2.0944}
      - {at: 38, do: leave, side: left, duration: 4}
  - id: farid
    timeline:
      - {at: 8, do: enter, side: right, distance: 3.0, heading: -0.4363, duration: 4}
      - {at: 14, do: turn_away, angle: -1.5708}
      - {at: 24, do: look}
      - {at: 25, do: wave, hand: left, duration: 2}
      - {at: 34, do: walk_to, distance: 1.3, heading: -0.0873, duration: 3}
      - {at: 37.5, do: look}
      - {at: 40, do: raise_hand, hand: right, duration: 2}
      - {at: 50, do: leave, side: right, duration: 4}
  - id: gus
    height: 1.25
    timeline:
      - {at: 35, do: enter, side: right, distance: 1.6, heading: 0.5236, duration: 3}
      - {at: 38, do: look}
      - {at: 39, do: wave, hand: both, duration: 3}
      - {at: 45, do: walk_to, distance: 0.9, heading: 0.2618, duration: 2}
      - {at: 48, do: wave, hand: right, duration: 2}
      - {at: 58, do: leave, side: left, duration: 3}
  - id: hana
    timeline:
      - {at: 55, do: enter, side: left, distance: 2.8, heading: -0.1745, duration: 4}
      - {at: 60, do: turn_away, angle: 1.5708}
      - {at: 68, do: look}
      - {at: 69, do: wave, hand: right, duration: 3}
      - {at: 74, do: walk_to, distance: 1.2, heading: 0, duration: 3}
      - {at: 77.5, do: look}
      - {at: 85, do: turn_away, angle: -1.5708}
      - {at: 88, do: leave, side: right, duration: 4}
  - id: ivo
    timeline:
      - {at: 70, do: enter, side: left, distance: 3.5, heading: 0.6109, duration: 4}
      - {at: 75, do: turn_away, angle: 2.618}
      - {at: 92, do: look}
      - {at: 93, do: raise_hand, hand: left, duration: 2}
      - {at: 97, do: walk_to, distance: 1.5, heading: 0.1745, duration: 3}
      - {at: 100.5, do: look}
      - {at: 101, do: wave, hand: both, duration: 3}
      - {at: 110, do: leave, side: left, duration: 4}
  - id: jun
    timeline:
      - {at: 98, do: enter, side: right, distance: 2.5, heading: -0.5236, duration: 4}
      - {at: 102.5, do: look}
      - {at: 106, do: wave, hand: left, duration: 2}
      - {at: 112, do: leave, side: right, duration: 4}
