# Closed and unimpressed: the forearms fold across the chest, left over right, the head turns aside.
format: masquerade.clip/1
name: cross_arms
robot: default
keyframes:
  - {t: 0.0}
  - {t: 1.4, head_pan: -0.25, head_tilt: -0.1, waist_pitch: -0.05, left_shoulder_pitch: 0.55, left_shoulder_roll: 0.15, left_shoulder_yaw: -1.05, left_elbow: 1.75, right_shoulder_pitch: 0.45, right_shoulder_roll: 0.22, right_shoulder_yaw: -1.15, right_elbow: 1.75}
  - {t: 3.4, head_pan: -0.3, head_tilt: -0.12}
  - {t: 4.0, head_pan: -0.25, head_tilt: -0.1}
