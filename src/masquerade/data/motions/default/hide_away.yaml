# Hiding: lean back, turn the head away and cover the face with both forearms, peek once.
format: masquerade.clip/1
name: hide_away
robot: default
keyframes:
  - {t: 0.0}
  - {t: 1.0, waist_pitch: -0.18, head_pan: 0.45, head_tilt: 0.25, left_shoulder_pitch: 1.3, right_shoulder_pitch: 1.3, left_shoulder_roll: 0.3, right_shoulder_roll: 0.3, left_shoulder_yaw: -0.6, right_shoulder_yaw: -0.6, left_elbow: 2.0, right_elbow: 2.0}
  - {t: 2.4, waist_pitch: -0.18}
  - {t: 3.0, head_pan: 0.2, right_shoulder_roll: 0.6, right_elbow: 1.6}
  - {t: 3.8, head_pan: 0.45, right_shoulder_roll: 0.3, right_elbow: 2.0}
  - {t: 4.6, head_pan: 0.45}
  - {t: 5.8, waist_pitch: 0.0, head_pan: 0.0, head_tilt: 0.0, left_shoulder_pitch: 0.0, right_shoulder_pitch: 0.0, left_shoulder_roll: 0.12, right_shoulder_roll: 0.12, left_shoulder_yaw: 0.0, right_shoulder_yaw: 0.0, left_elbow: 0.3, right_elbow: 0.3}
