# Beckoning: the right hand reaches toward the person and curls back twice, come here.
format: masquerade.clip/1
name: attract_closer
robot: default
keyframes:
  - {t: 0.0}
  - {t: 1.0, right_shoulder_pitch: 1.2, right_shoulder_roll: 0.25, right_shoulder_yaw: 0.3, right_elbow: 0.6, head_tilt: -0.05, waist_pitch: 0.05}
  - {t: 1.6, right_elbow: 1.8, right_shoulder_pitch: 1.05}
  - {t: 2.2, right_elbow: 0.6, right_shoulder_pitch: 1.2}
  - {t: 2.8, right_elbow: 1.8, right_shoulder_pitch: 1.05}
  - {t: 3.4, right_elbow: 0.6, right_shoulder_pitch: 1.2}
  - {t: 4.6, right_shoulder_pitch: 0.0, right_shoulder_roll: 0.12, right_shoulder_yaw: 0.0, right_elbow: 0.3, head_tilt: 0.0, waist_pitch: 0.0}
