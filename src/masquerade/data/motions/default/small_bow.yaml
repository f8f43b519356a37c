# A short polite bow: the body bends forward at the waist with the arms along it, the eyes drop to
# the floor, a breath at the bottom, then upright again.
format: masquerade.clip/1
name: small_bow
robot: default
source: hand-keyed
keyframes:
  - {t: 0.0}
  - {t: 1.0, waist_pitch: 0.5, head_tilt: 0.3}
  - {t: 1.6}
  - {t: 2.7, waist_pitch: 0.0, head_tilt: 0.0}
