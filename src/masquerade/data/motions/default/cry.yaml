# Sobbing: both hands come up to the face, the head drops and the shoulders shake.
format: masquerade.clip/1
name: cry
robot: default
keyframes:
  - {t: 0.0}
  - {t: 1.2, waist_pitch: 0.12, head_tilt: 0.3, left_shoulder_pitch: 0.7, right_shoulder_pitch: 0.7, left_shoulder_roll: 0.15, right_shoulder_roll: 0.15, left_shoulder_yaw: -0.45, right_shoulder_yaw: -0.45, left_elbow: 2.2, right_elbow: 2.2}
  - {t: 1.6, waist_pitch: 0.16, left_shoulder_pitch: 0.78, right_shoulder_pitch: 0.78}
  - {t: 2.0, waist_pitch: 0.1, left_shoulder_pitch: 0.68, right_shoulder_pitch: 0.68}
  - {t: 2.4, waist_pitch: 0.16, left_shoulder_pitch: 0.78, right_shoulder_pitch: 0.78}
  - {t: 2.8, waist_pitch: 0.1, left_shoulder_pitch: 0.68, right_shoulder_pitch: 0.68}
  - {t: 3.2, waist_pitch: 0.16, left_shoulder_pitch: 0.78, right_shoulder_pitch: 0.78}
  - {t: 3.6, waist_pitch: 0.12, left_shoulder_pitch: 0.7, right_shoulder_pitch: 0.7}
  - {t: 5.0, waist_pitch: 0.0, head_tilt: 0.0, left_shoulder_pitch: 0.0, right_shoulder_pitch: 0.0, left_shoulder_roll: 0.12, right_shoulder_roll: 0.12, left_shoulder_yaw: 0.0, right_shoulder_yaw: 0.0, left_elbow: 0.3, right_elbow: 0.3}
