"""ROS 2 without a ROS installation: message types, DDS set-up and the loopback configuration.

A neutral package below the stages: the ros2 driver publishes through it and the ros2 and rosbag
pose sources read through it, so data still flows one way. Importing it needs no cyclonedds.
"""
