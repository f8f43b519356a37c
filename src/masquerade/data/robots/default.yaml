# The default masquerade robot: what its URDF cannot say (radians, seconds).
format: masquerade.robot/1
name: default
urdf: default.urdf
# It turns toward a person with its waist.
heading: {by: waist, joint: waist_yaw}
head: head
torso: torso
face_screen: face_screen
hands: {left: left_hand, right: right_hand}
# The body-tracking camera, fixed on the base just above the face screen (as the paper's ZED 2i).
camera:
  position: [0.08, 0.0, 1.62]
# Velocity limits come from the URDF; acceleration and jerk limits are the robot's own.
joints:
  waist_yaw: {max_acceleration: 5.0, max_jerk: 50.0}
  waist_pitch: {max_acceleration: 4.0, max_jerk: 40.0}
  head_pan: {max_acceleration: 10.0, max_jerk: 150.0}
  head_tilt: {max_acceleration: 10.0, max_jerk: 150.0}
  left_shoulder_pitch: {max_acceleration: 15.0, max_jerk: 300.0}
  left_shoulder_roll: {max_acceleration: 15.0, max_jerk: 300.0}
  left_shoulder_yaw: {max_acceleration: 20.0, max_jerk: 400.0}
  left_elbow: {max_acceleration: 20.0, max_jerk: 400.0}
  right_shoulder_pitch: {max_acceleration: 15.0, max_jerk: 300.0}
  right_shoulder_roll: {max_acceleration: 15.0, max_jerk: 300.0}
  right_shoulder_yaw: {max_acceleration: 20.0, max_jerk: 400.0}
  right_elbow: {max_acceleration: 20.0, max_jerk: 400.0}
# Arms hang a little away from the body, elbows slightly bent; joints not named rest at 0.
rest_pose:
  left_shoulder_roll: 0.12
  right_shoulder_roll: 0.12
  left_elbow: 0.3
  right_elbow: 0.3
# Raising one of these joints moves every link below it away from the body: the collision repair.
repair_joints: {left_shoulder_roll: 1, right_shoulder_roll: 1}
collision_margin: 0.005
