format: masquerade.clip/1
name: point
robot: pointer
keyframes:
  - {t: 0.0}
  - {t: 0.3, arm_lift: 1.5, arm_bend: 0.0, turn: 1.4}
  - {t: 0.6, nod: 0.3}
  - {t: 2.6, nod: 0.0}
