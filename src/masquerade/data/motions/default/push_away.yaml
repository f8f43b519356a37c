# Keep away: the body leans back and both palms push forward, twice, then the arms drop.
format: masquerade.clip/1
name: push_away
robot: default
keyframes:
  - {t: 0.0}
  - {t: 0.8, waist_pitch: -0.1, left_shoulder_pitch: 1.1, right_shoulder_pitch: 1.1, left_shoulder_roll: 0.25, right_shoulder_roll: 0.25, left_elbow: 1.7, right_elbow: 1.7}
  - {t: 1.3, waist_pitch: -0.15, left_shoulder_pitch: 1.45, right_shoulder_pitch: 1.45, left_elbow: 0.25, right_elbow: 0.25}
  - {t: 1.9, left_shoulder_pitch: 1.2, right_shoulder_pitch: 1.2, left_elbow: 1.3, right_elbow: 1.3}
  - {t: 2.4, left_shoulder_pitch: 1.45, right_shoulder_pitch: 1.45, left_elbow: 0.25, right_elbow: 0.25}
  - {t: 3.2, left_shoulder_pitch: 1.45, right_shoulder_pitch: 1.45, left_elbow: 0.25, right_elbow: 0.25}
  - {t: 4.4, waist_pitch: 0.0, left_shoulder_pitch: 0.0, right_shoulder_pitch: 0.0, left_shoulder_roll: 0.12, right_shoulder_roll: 0.12, left_elbow: 0.3, right_elbow: 0.3}
