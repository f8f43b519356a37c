format: masquerade.clip/1
name: sway
robot: pointer
loop: true
duration: 3.0
keyframes:
  - {t: 0.0}
  - {t: 1.5, turn: 0.4, nod: -0.2}
