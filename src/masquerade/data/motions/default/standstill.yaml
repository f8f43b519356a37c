# Standing calm: only breathing, the chest rising and the arms following it a little.
format: masquerade.clip/1
name: standstill
robot: default
loop: true
duration: 4.0
keyframes:
  - {t: 0.0}
  - {t: 1.8, waist_pitch: -0.03, head_tilt: -0.03, left_shoulder_roll: 0.16, right_shoulder_roll: 0.16, left_elbow: 0.33, right_elbow: 0.33}
  - {t: 2.4, waist_pitch: -0.03, head_tilt: -0.03, left_shoulder_roll: 0.16, right_shoulder_roll: 0.16, left_elbow: 0.33, right_elbow: 0.33}
