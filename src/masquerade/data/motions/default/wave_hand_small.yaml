# A small polite wave: the right hand comes up in front of the chest and the forearm sways side to
# side twice, with a slight nod; the left arm stays down.
format: masquerade.clip/1
name: wave_hand_small
robot: default
source: hand-keyed
keyframes:
  - {t: 0.0}
  - {t: 1.1, right_shoulder_pitch: 0.25, right_shoulder_roll: 0.35, right_shoulder_yaw: 0.2, right_elbow: 2.0, head_tilt: 0.08}
  - {t: 1.6, right_shoulder_yaw: 0.85}
  - {t: 2.1, right_shoulder_yaw: 0.2}
  - {t: 2.6, right_shoulder_yaw: 0.85}
  - {t: 3.1, right_shoulder_yaw: 0.2, head_tilt: 0.0}
  - {t: 4.2, right_shoulder_pitch: 0.0, right_shoulder_roll: 0.12, right_shoulder_yaw: 0.0, right_elbow: 0.3}
