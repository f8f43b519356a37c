format: masquerade.clip/1
name: wave_hand_small
robot: default
loop: false
source: retargeted from dataset-1_bye_normal_001.bvh
keyframes:
- {t: 0.0, waist_yaw: -0.0003, waist_pitch: -0.0003, head_pan: 0.0001, head_tilt: -0.0003, left_shoulder_pitch: -0.1213, left_shoulder_roll: 0.1978, left_shoulder_yaw: 0.0373, left_elbow: 0.328, right_shoulder_pitch: -0.1784,
  right_shoulder_roll: 0.1849, right_shoulder_yaw: 0.1134, right_elbow: 0.4326}
- {t: 0.2, waist_yaw: 0.0202, waist_pitch: 0.0164, head_pan: 0.0214, head_tilt: -0.0302, left_shoulder_pitch: -0.1094, left_shoulder_roll: 0.2031, left_shoulder_yaw: 0.0307, left_elbow: 0.3241, right_shoulder_pitch: -0.0934,
  right_shoulder_roll: 0.263, right_shoulder_yaw: 0.5942, right_elbow: 0.7638}
- {t: 0.4, waist_yaw: 0.0422, waist_pitch: 0.0396, head_pan: 0.0224, head_tilt: -0.0196, left_shoulder_pitch: -0.0939, left_shoulder_roll: 0.2084, left_shoulder_yaw: 0.0209, left_elbow: 0.3177, right_shoulder_pitch: 0.1148,
  right_shoulder_roll: 0.3557, right_shoulder_yaw: 0.9208, right_elbow: 1.4185}
- {t: 0.6, waist_yaw: 0.061, waist_pitch: 0.0621, head_pan: 0.0118, head_tilt: 0.0354, left_shoulder_pitch: -0.0835, left_shoulder_roll: 0.2083, left_shoulder_yaw: 0.0126, left_elbow: 0.3115, right_shoulder_pitch: 0.2172,
  right_shoulder_roll: 0.3689, right_shoulder_yaw: 0.7451, right_elbow: 1.9042}
- {t: 0.8, waist_yaw: 0.0627, waist_pitch: 0.0794, head_pan: -0.0008, head_tilt: 0.0949, left_shoulder_pitch: -0.0894, left_shoulder_roll: 0.2047, left_shoulder_yaw: 0.0077, left_elbow: 0.3073, right_shoulder_pitch: 0.225,
  right_shoulder_roll: 0.2738, right_shoulder_yaw: 0.6064, right_elbow: 2.0185}
- {t: 1.0, waist_yaw: 0.0556, waist_pitch: 0.0907, head_pan: -0.0118, head_tilt: 0.1243, left_shoulder_pitch: -0.0949, left_shoulder_roll: 0.202, left_shoulder_yaw: 0.0069, left_elbow: 0.3064, right_shoulder_pitch: 0.1849,
  right_shoulder_roll: 0.264, right_shoulder_yaw: 0.5624, right_elbow: 2.0491}
- {t: 1.2, waist_yaw: 0.0452, waist_pitch: 0.098, head_pan: -0.0117, head_tilt: 0.1282, left_shoulder_pitch: -0.0943, left_shoulder_roll: 0.199, left_shoulder_yaw: 0.0072, left_elbow: 0.3066, right_shoulder_pitch: 0.1768,
  right_shoulder_roll: 0.2759, right_shoulder_yaw: 0.526, right_elbow: 2.0689}
- {t: 1.4, waist_yaw: 0.0362, waist_pitch: 0.1023, head_pan: -0.0162, head_tilt: 0.1206, left_shoulder_pitch: -0.0972, left_shoulder_roll: 0.1956, left_shoulder_yaw: 0.0071, left_elbow: 0.3065, right_shoulder_pitch: 0.1926,
  right_shoulder_roll: 0.2722, right_shoulder_yaw: 0.5263, right_elbow: 2.0564}
- {t: 1.6, waist_yaw: 0.0345, waist_pitch: 0.1057, head_pan: -0.0265, head_tilt: 0.1044, left_shoulder_pitch: -0.0998, left_shoulder_roll: 0.1931, left_shoulder_yaw: 0.0071, left_elbow: 0.3064, right_shoulder_pitch: 0.1818,
  right_shoulder_roll: 0.2875, right_shoulder_yaw: 0.4833, right_elbow: 2.0358}
- {t: 1.8, waist_yaw: 0.036, waist_pitch: 0.1077, head_pan: -0.0268, head_tilt: 0.0991, left_shoulder_pitch: -0.1011, left_shoulder_roll: 0.1917, left_shoulder_yaw: 0.0068, left_elbow: 0.3061, right_shoulder_pitch: 0.1796,
  right_shoulder_roll: 0.3038, right_shoulder_yaw: 0.4387, right_elbow: 2.023}
- {t: 2.0, waist_yaw: 0.0428, waist_pitch: 0.1069, head_pan: -0.0257, head_tilt: 0.102, left_shoulder_pitch: -0.1023, left_shoulder_roll: 0.1932, left_shoulder_yaw: 0.0057, left_elbow: 0.3051, right_shoulder_pitch: 0.1778,
  right_shoulder_roll: 0.3024, right_shoulder_yaw: 0.4401, right_elbow: 2.0118}
- {t: 2.2, waist_yaw: 0.0538, waist_pitch: 0.1018, head_pan: -0.0272, head_tilt: 0.1079, left_shoulder_pitch: -0.1031, left_shoulder_roll: 0.1958, left_shoulder_yaw: 0.004, left_elbow: 0.3035, right_shoulder_pitch: 0.1766,
  right_shoulder_roll: 0.2919, right_shoulder_yaw: 0.4364, right_elbow: 2.0012}
- {t: 2.4, waist_yaw: 0.0622, waist_pitch: 0.096, head_pan: -0.0409, head_tilt: 0.1026, left_shoulder_pitch: -0.105, left_shoulder_roll: 0.1962, left_shoulder_yaw: 0.0043, left_elbow: 0.3037, right_shoulder_pitch: 0.1784,
  right_shoulder_roll: 0.2887, right_shoulder_yaw: 0.4317, right_elbow: 2.0}
- {t: 2.6, waist_yaw: 0.0579, waist_pitch: 0.0933, head_pan: -0.0695, head_tilt: 0.0443, left_shoulder_pitch: -0.1127, left_shoulder_roll: 0.1928, left_shoulder_yaw: 0.0085, left_elbow: 0.307, right_shoulder_pitch: 0.1688,
  right_shoulder_roll: 0.2995, right_shoulder_yaw: 0.4447, right_elbow: 2.0233}
- {t: 2.8, waist_yaw: 0.0403, waist_pitch: 0.0874, head_pan: -0.0786, head_tilt: -0.0568, left_shoulder_pitch: -0.1184, left_shoulder_roll: 0.1863, left_shoulder_yaw: 0.0221, left_elbow: 0.3172, right_shoulder_pitch: 0.1011,
  right_shoulder_roll: 0.2883, right_shoulder_yaw: 0.5467, right_elbow: 2.0416}
- {t: 3.0, waist_yaw: 0.0137, waist_pitch: 0.07, head_pan: -0.0636, head_tilt: -0.1118, left_shoulder_pitch: -0.1122, left_shoulder_roll: 0.1914, left_shoulder_yaw: 0.0344, left_elbow: 0.3257, right_shoulder_pitch: -0.0639,
  right_shoulder_roll: 0.2224, right_shoulder_yaw: 0.6827, right_elbow: 1.7916}
- {t: 3.2, waist_yaw: -0.0111, waist_pitch: 0.037, head_pan: -0.0381, head_tilt: -0.0834, left_shoulder_pitch: -0.1036, left_shoulder_roll: 0.2063, left_shoulder_yaw: 0.0213, left_elbow: 0.3156, right_shoulder_pitch: -0.1597,
  right_shoulder_roll: 0.1699, right_shoulder_yaw: 0.7181, right_elbow: 1.1732}
- {t: 3.4, waist_yaw: -0.0173, waist_pitch: 0.009, head_pan: -0.0097, head_tilt: -0.0335, left_shoulder_pitch: -0.1061, left_shoulder_roll: 0.2082, left_shoulder_yaw: 0.0164, left_elbow: 0.3119, right_shoulder_pitch: -0.1808,
  right_shoulder_roll: 0.1603, right_shoulder_yaw: 0.5077, right_elbow: 0.6913}
- {t: 3.6, waist_yaw: -0.0052, waist_pitch: 0.0, head_pan: -0.0001, head_tilt: -0.0043, left_shoulder_pitch: -0.1148, left_shoulder_roll: 0.1982, left_shoulder_yaw: 0.0329, left_elbow: 0.3239, right_shoulder_pitch: -0.17,
  right_shoulder_roll: 0.1553, right_shoulder_yaw: 0.2104, right_elbow: 0.4771}
- {t: 3.6667, waist_yaw: 0.0002, waist_pitch: -0.0, head_pan: 0.0003, head_tilt: 0.0009, left_shoulder_pitch: -0.1181, left_shoulder_roll: 0.1949, left_shoulder_yaw: 0.0388, left_elbow: 0.3281, right_shoulder_pitch: -0.1637,
  right_shoulder_roll: 0.1561, right_shoulder_yaw: 0.141, right_elbow: 0.431}
