format: masquerade.robot/1
name: pointer
urdf: pointer.urdf
heading: {by: waist, joint: turn}
head: face
face_screen: face
hands: {right: tip}
joints:
  turn: {max_acceleration: 2.0, max_jerk: 10.0}
  nod: {max_acceleration: 3.0, max_jerk: 20.0}
  arm_lift: {max_acceleration: 5.0, max_jerk: 40.0}
  arm_bend: {max_acceleration: 5.0, max_jerk: 40.0, max_velocity: 1.5}
rest_pose: {arm_bend: 0.2}
motions: pointer_motions
