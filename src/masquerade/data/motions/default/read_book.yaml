# Absorbed in an imaginary book held in both hands: the eyes follow the lines, a page turns.
format: masquerade.clip/1
name: read_book
robot: default
loop: true
duration: 7.0
keyframes:
  - {t: 0.0, head_tilt: 0.45, head_pan: 0.15, left_shoulder_pitch: 0.75, right_shoulder_pitch: 0.75, left_shoulder_roll: 0.2, right_shoulder_roll: 0.2, left_shoulder_yaw: -0.3, right_shoulder_yaw: -0.3, left_elbow: 1.45, right_elbow: 1.45}
  - {t: 2.0, head_pan: -0.15}
  - {t: 2.6, head_pan: 0.15, head_tilt: 0.5}
  - {t: 4.6, head_pan: -0.15}
  - {t: 5.4, head_pan: 0.05, right_shoulder_roll: 0.45, right_shoulder_yaw: 0.2}
  - {t: 6.2, head_pan: 0.15, right_shoulder_roll: 0.2, right_shoulder_yaw: -0.3, head_tilt: 0.45}
