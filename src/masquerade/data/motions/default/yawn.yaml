# Bored and sleepy: both arms stretch high overhead, the head tips back for the yawn, then sag.
format: masquerade.clip/1
name: yawn
robot: default
keyframes:
  - {t: 0.0}
  - {t: 1.6, waist_pitch: -0.15, head_tilt: -0.3, left_shoulder_pitch: 2.7, right_shoulder_pitch: 2.7, left_shoulder_roll: 0.35, right_shoulder_roll: 0.35, left_elbow: 0.35, right_elbow: 0.35}
  - {t: 2.8}
  - {t: 4.4, waist_pitch: 0.05, head_tilt: 0.15, left_shoulder_pitch: 0.0, right_shoulder_pitch: 0.0, left_shoulder_roll: 0.12, right_shoulder_roll: 0.12, left_elbow: 0.3, right_elbow: 0.3}
  - {t: 5.2, waist_pitch: 0.0, head_tilt: 0.0}
