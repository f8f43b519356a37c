# Five people at once, without track ids (the tracker must tell them apart), one brief camera gap.
name: crowd
description: five visitors at once; ids come from the tracker; a half-second gap in the frames
report_ids: false
noise: {sigma: 0.01, dropout: 0.03}
gaps: [{start: 9, end: 9.5}]
visitors:
  - timeline:
      - {at: 0, do: enter, side: left, distance: 2.0, heading: 0.6981, duration: 3}
      - {at: 4, do: wave, hand: right, duration: 3}
      - {at: 15, do: leave, side: left, duration: 3}
  - timeline:
      - {at: 0.5, do: enter, side: left, distance: 3.0, heading: 0.2618, duration: 3}
      - {at: 5, do: turn_away, angle: 1.5708}
      - {at: 12, do: leave, side: left, duration: 3}
  - height: 1.2
    timeline:
      - {at: 1, do: enter, side: right, distance: 1.2, heading: 0, duration: 3}
      - {at: 4, do: raise_hand, hand: both, duration: 4}
      - {at: 10, do: wave, hand: left, duration: 2}
      - {at: 16, do: leave, side: right, duration: 3}
  - timeline:
      - {at: 1.5, do: enter, side: right, distance: 2.5, heading: -0.3491, duration: 3}
      - {at: 7, do: walk_to, distance: 1.5, heading: -0.5236, duration: 2}
      - {at: 14, do: leave, side: right, duration: 3}
  - height: 1.85
    timeline:
      - {at: 2, do: enter, side: right, distance: 3.5, heading: -0.6981, duration: 3}
      - {at: 6, do: turn_away, angle: 3.14159}
      - {at: 11, do: look}
      - {at: 13, do: leave, side: right, duration: 3}
