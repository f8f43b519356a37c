# Curious or bored: the head sweeps the room, the waist follows halfway, a glance up and down.
format: masquerade.clip/1
name: look_around
robot: default
loop: true
duration: 8.0
keyframes:
  - {t: 0.0}
  - {t: 2.0, head_pan: 0.9, waist_yaw: 0.3, head_tilt: -0.1}
  - {t: 3.0, head_pan: 0.9, waist_yaw: 0.3, head_tilt: 0.05}
  - {t: 5.2, head_pan: -0.9, waist_yaw: -0.3, head_tilt: -0.1}
  - {t: 6.2, head_pan: -0.9, waist_yaw: -0.3, head_tilt: 0.05}
