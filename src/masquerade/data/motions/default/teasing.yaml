# Mocking: the hands go up beside the head like donkey ears and wiggle, the head bobs side to side.
format: masquerade.clip/1
name: teasing
robot: default
keyframes:
  - {t: 0.0}
  - {t: 1.0, left_shoulder_roll: 2.3, right_shoulder_roll: 2.3, left_shoulder_yaw: 1.5, right_shoulder_yaw: 1.5, left_elbow: 1.7, right_elbow: 1.7}
  - {t: 1.4, left_elbow: 1.3, right_elbow: 1.3, head_pan: 0.25}
  - {t: 1.8, left_elbow: 1.7, right_elbow: 1.7, head_pan: -0.25}
  - {t: 2.2, left_elbow: 1.3, right_elbow: 1.3, head_pan: 0.25}
  - {t: 2.6, left_elbow: 1.7, right_elbow: 1.7, head_pan: -0.25}
  - {t: 3.0, left_elbow: 1.3, right_elbow: 1.3, head_pan: 0.0}
  - {t: 4.2, left_shoulder_roll: 0.12, right_shoulder_roll: 0.12, left_shoulder_yaw: 0.0, right_shoulder_yaw: 0.0, left_elbow: 0.3, right_elbow: 0.3}
