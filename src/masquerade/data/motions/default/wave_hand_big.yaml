# A big eager wave: the right arm shoots up high over the head and swings wide from the elbow, back
# and forth, the head up and the body swaying along; the left arm stays down.
format: masquerade.clip/1
name: wave_hand_big
robot: default
source: hand-keyed
keyframes:
  - {t: 0.0}
  - {t: 1.4, right_shoulder_pitch: -0.15, right_shoulder_roll: 2.25, right_shoulder_yaw: 1.4, right_elbow: 0.45, left_shoulder_roll: 0.2, head_tilt: -0.12, waist_pitch: -0.05}
  - {t: 1.9, right_shoulder_roll: 2.6, right_elbow: 1.2, waist_yaw: 0.04}
  - {t: 2.4, right_shoulder_roll: 2.25, right_elbow: 0.45, waist_yaw: -0.04}
  - {t: 2.9, right_shoulder_roll: 2.6, right_elbow: 1.2, waist_yaw: 0.04}
  - {t: 3.4, right_shoulder_roll: 2.25, right_elbow: 0.45, waist_yaw: -0.04}
  - {t: 3.9, right_shoulder_roll: 2.6, right_elbow: 1.2, waist_yaw: 0.0}
  - {t: 5.95, right_shoulder_pitch: 0.0, right_shoulder_roll: 0.12, right_shoulder_yaw: 0.0, right_elbow: 0.3, left_shoulder_roll: 0.12, head_tilt: 0.0, waist_pitch: 0.0}
