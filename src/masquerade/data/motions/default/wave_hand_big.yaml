format: masquerade.clip/1
name: wave_hand_big
robot: default
loop: false
source: retargeted from dataset-1_bye_happy_001.bvh
keyframes:
- {t: 0.0, waist_yaw: -0.0004, waist_pitch: 0.0002, head_pan: 0.001, head_tilt: -0.0008, left_shoulder_pitch: -0.0723, left_shoulder_roll: 0.242, left_shoulder_yaw: 0.0, left_elbow: 0.2782, right_shoulder_pitch: -0.1721,
  right_shoulder_roll: 0.2752, right_shoulder_yaw: 0.0001, right_elbow: 0.2083}
- {t: 0.2, waist_yaw: -0.0193, waist_pitch: 0.008, head_pan: -0.0198, head_tilt: -0.0177, left_shoulder_pitch: -0.1244, left_shoulder_roll: 0.214, left_shoulder_yaw: 0.0, left_elbow: 0.2784, right_shoulder_pitch: -0.2038,
  right_shoulder_roll: 0.2504, right_shoulder_yaw: 0.0006, right_elbow: 0.1761}
- {t: 0.4, waist_yaw: -0.0146, waist_pitch: -0.002, head_pan: -0.054, head_tilt: 0.0301, left_shoulder_pitch: -0.1305, left_shoulder_roll: 0.2196, left_shoulder_yaw: 0.0, left_elbow: 0.2673, right_shoulder_pitch: -0.1615,
  right_shoulder_roll: 0.275, right_shoulder_yaw: -0.0052, right_elbow: 0.233}
- {t: 0.6, waist_yaw: -0.0478, waist_pitch: 0.002, head_pan: 0.0764, head_tilt: 0.0376, left_shoulder_pitch: -0.125, left_shoulder_roll: 0.2711, left_shoulder_yaw: 0.0, left_elbow: 0.1954, right_shoulder_pitch: 0.0958,
  right_shoulder_roll: 0.551, right_shoulder_yaw: -0.0058, right_elbow: 0.8934}
- {t: 0.8, waist_yaw: -0.0384, waist_pitch: 0.0362, head_pan: 0.1102, head_tilt: -0.1297, left_shoulder_pitch: -0.1086, left_shoulder_roll: 0.3548, left_shoulder_yaw: 0.0, left_elbow: 0.1643, right_shoulder_pitch: 0.4691,
  right_shoulder_roll: 1.0061, right_shoulder_yaw: 0.1732, right_elbow: 1.7077}
- {t: 1.0, waist_yaw: -0.0143, waist_pitch: 0.0775, head_pan: -0.0387, head_tilt: -0.2098, left_shoulder_pitch: -0.1207, left_shoulder_roll: 0.3813, left_shoulder_yaw: 0.0, left_elbow: 0.1957, right_shoulder_pitch: 0.503,
  right_shoulder_roll: 1.126, right_shoulder_yaw: 0.6378, right_elbow: 2.055}
- {t: 1.2, waist_yaw: -0.0026, waist_pitch: 0.1257, head_pan: -0.1808, head_tilt: -0.0257, left_shoulder_pitch: -0.1187, left_shoulder_roll: 0.3075, left_shoulder_yaw: 0.0, left_elbow: 0.2331, right_shoulder_pitch: 0.3468,
  right_shoulder_roll: 0.7536, right_shoulder_yaw: 0.7236, right_elbow: 2.2372}
- {t: 1.4, waist_yaw: -0.0045, waist_pitch: 0.1605, head_pan: 0.0173, head_tilt: 0.0513, left_shoulder_pitch: -0.1409, left_shoulder_roll: 0.2176, left_shoulder_yaw: 0.0, left_elbow: 0.2146, right_shoulder_pitch: 0.2936,
  right_shoulder_roll: 0.6117, right_shoulder_yaw: 0.6187, right_elbow: 2.3206}
- {t: 1.6, waist_yaw: -0.008, waist_pitch: 0.1259, head_pan: 0.0113, head_tilt: -0.0504, left_shoulder_pitch: -0.1634, left_shoulder_roll: 0.2127, left_shoulder_yaw: 0.0, left_elbow: 0.1897, right_shoulder_pitch: 0.2318,
  right_shoulder_roll: 0.6665, right_shoulder_yaw: 0.6276, right_elbow: 2.3353}
- {t: 1.8, waist_yaw: 0.0199, waist_pitch: 0.0216, head_pan: -0.1401, head_tilt: -0.0273, left_shoulder_pitch: -0.1081, left_shoulder_roll: 0.2415, left_shoulder_yaw: 0.0, left_elbow: 0.2019, right_shoulder_pitch: 0.2464,
  right_shoulder_roll: 0.6813, right_shoulder_yaw: 0.6333, right_elbow: 2.3258}
- {t: 2.0, waist_yaw: 0.0283, waist_pitch: -0.032, head_pan: -0.0782, head_tilt: 0.038, left_shoulder_pitch: -0.0656, left_shoulder_roll: 0.2371, left_shoulder_yaw: 0.0, left_elbow: 0.2213, right_shoulder_pitch: 0.2777,
  right_shoulder_roll: 0.6765, right_shoulder_yaw: 0.5448, right_elbow: 2.3606}
- {t: 2.2, waist_yaw: 0.0209, waist_pitch: -0.0136, head_pan: -0.0638, head_tilt: 0.0393, left_shoulder_pitch: -0.0762, left_shoulder_roll: 0.217, left_shoulder_yaw: 0.0, left_elbow: 0.2063, right_shoulder_pitch: 0.2115,
  right_shoulder_roll: 0.6426, right_shoulder_yaw: 0.5511, right_elbow: 2.3726}
- {t: 2.4, waist_yaw: 0.0315, waist_pitch: 0.0065, head_pan: -0.1434, head_tilt: 0.0564, left_shoulder_pitch: -0.0985, left_shoulder_roll: 0.2015, left_shoulder_yaw: 0.0, left_elbow: 0.1874, right_shoulder_pitch: 0.1356,
  right_shoulder_roll: 0.6238, right_shoulder_yaw: 0.6034, right_elbow: 2.3526}
- {t: 2.6, waist_yaw: 0.0526, waist_pitch: 0.0173, head_pan: -0.152, head_tilt: 0.0501, left_shoulder_pitch: -0.0994, left_shoulder_roll: 0.1977, left_shoulder_yaw: 0.0, left_elbow: 0.1982, right_shoulder_pitch: 0.1443,
  right_shoulder_roll: 0.645, right_shoulder_yaw: 0.5898, right_elbow: 2.3423}
- {t: 2.8, waist_yaw: 0.0614, waist_pitch: 0.0317, head_pan: -0.1669, head_tilt: 0.0218, left_shoulder_pitch: -0.0911, left_shoulder_roll: 0.2004, left_shoulder_yaw: 0.0, left_elbow: 0.2135, right_shoulder_pitch: 0.1727,
  right_shoulder_roll: 0.6613, right_shoulder_yaw: 0.5545, right_elbow: 2.3346}
- {t: 3.0, waist_yaw: 0.0464, waist_pitch: 0.0456, head_pan: -0.157, head_tilt: 0.0075, left_shoulder_pitch: -0.0906, left_shoulder_roll: 0.2018, left_shoulder_yaw: 0.0, left_elbow: 0.2155, right_shoulder_pitch: 0.1928,
  right_shoulder_roll: 0.6378, right_shoulder_yaw: 0.5256, right_elbow: 2.3376}
- {t: 3.2, waist_yaw: 0.0279, waist_pitch: 0.0548, head_pan: -0.1157, head_tilt: 0.002, left_shoulder_pitch: -0.0881, left_shoulder_roll: 0.2034, left_shoulder_yaw: 0.0, left_elbow: 0.2173, right_shoulder_pitch: 0.195,
  right_shoulder_roll: 0.6221, right_shoulder_yaw: 0.51, right_elbow: 2.3528}
- {t: 3.4, waist_yaw: 0.0158, waist_pitch: 0.0546, head_pan: -0.073, head_tilt: 0.0064, left_shoulder_pitch: -0.0846, left_shoulder_roll: 0.2035, left_shoulder_yaw: 0.0, left_elbow: 0.2249, right_shoulder_pitch: 0.2062,
  right_shoulder_roll: 0.6069, right_shoulder_yaw: 0.4841, right_elbow: 2.3586}
- {t: 3.6, waist_yaw: 0.0142, waist_pitch: 0.0485, head_pan: -0.0432, head_tilt: 0.0225, left_shoulder_pitch: -0.0819, left_shoulder_roll: 0.1976, left_shoulder_yaw: 0.0, left_elbow: 0.2206, right_shoulder_pitch: 0.2224,
  right_shoulder_roll: 0.5889, right_shoulder_yaw: 0.4483, right_elbow: 2.3593}
- {t: 3.8, waist_yaw: 0.0263, waist_pitch: 0.0434, head_pan: -0.0611, head_tilt: 0.031, left_shoulder_pitch: -0.0804, left_shoulder_roll: 0.1931, left_shoulder_yaw: 0.0, left_elbow: 0.2119, right_shoulder_pitch: 0.2097,
  right_shoulder_roll: 0.5795, right_shoulder_yaw: 0.4497, right_elbow: 2.3569}
- {t: 4.0, waist_yaw: 0.0395, waist_pitch: 0.0383, head_pan: -0.1129, head_tilt: 0.0235, left_shoulder_pitch: -0.0786, left_shoulder_roll: 0.1927, left_shoulder_yaw: 0.0, left_elbow: 0.209, right_shoulder_pitch: 0.194,
  right_shoulder_roll: 0.5831, right_shoulder_yaw: 0.4676, right_elbow: 2.3524}
- {t: 4.2, waist_yaw: 0.0479, waist_pitch: 0.0329, head_pan: -0.1522, head_tilt: 0.0097, left_shoulder_pitch: -0.0713, left_shoulder_roll: 0.1929, left_shoulder_yaw: 0.0, left_elbow: 0.2082, right_shoulder_pitch: 0.1697,
  right_shoulder_roll: 0.5785, right_shoulder_yaw: 0.487, right_elbow: 2.3434}
- {t: 4.4, waist_yaw: 0.0484, waist_pitch: 0.0217, head_pan: -0.1551, head_tilt: 0.0182, left_shoulder_pitch: -0.0687, left_shoulder_roll: 0.1994, left_shoulder_yaw: 0.0, left_elbow: 0.2069, right_shoulder_pitch: 0.1566,
  right_shoulder_roll: 0.5743, right_shoulder_yaw: 0.4741, right_elbow: 2.3425}
- {t: 4.6, waist_yaw: 0.0428, waist_pitch: 0.0061, head_pan: -0.1283, head_tilt: 0.0457, left_shoulder_pitch: -0.0692, left_shoulder_roll: 0.2027, left_shoulder_yaw: 0.0, left_elbow: 0.2026, right_shoulder_pitch: 0.1594,
  right_shoulder_roll: 0.5719, right_shoulder_yaw: 0.4465, right_elbow: 2.3497}
- {t: 4.8, waist_yaw: 0.0351, waist_pitch: -0.0027, head_pan: -0.101, head_tilt: 0.0697, left_shoulder_pitch: -0.0682, left_shoulder_roll: 0.2033, left_shoulder_yaw: 0.0, left_elbow: 0.1979, right_shoulder_pitch: 0.1645,
  right_shoulder_roll: 0.5752, right_shoulder_yaw: 0.4366, right_elbow: 2.3493}
- {t: 5.0, waist_yaw: 0.0271, waist_pitch: -0.0048, head_pan: -0.0702, head_tilt: 0.0805, left_shoulder_pitch: -0.0676, left_shoulder_roll: 0.2102, left_shoulder_yaw: 0.0, left_elbow: 0.1949, right_shoulder_pitch: 0.1857,
  right_shoulder_roll: 0.5763, right_shoulder_yaw: 0.4333, right_elbow: 2.3471}
- {t: 5.2, waist_yaw: 0.0215, waist_pitch: -0.0005, head_pan: -0.0618, head_tilt: 0.0636, left_shoulder_pitch: -0.0673, left_shoulder_roll: 0.2198, left_shoulder_yaw: 0.0, left_elbow: 0.1953, right_shoulder_pitch: 0.2062,
  right_shoulder_roll: 0.5825, right_shoulder_yaw: 0.4387, right_elbow: 2.3494}
- {t: 5.4, waist_yaw: 0.0225, waist_pitch: 0.0035, head_pan: -0.0737, head_tilt: 0.0479, left_shoulder_pitch: -0.0691, left_shoulder_roll: 0.2251, left_shoulder_yaw: 0.0, left_elbow: 0.2007, right_shoulder_pitch: 0.205,
  right_shoulder_roll: 0.5938, right_shoulder_yaw: 0.4482, right_elbow: 2.3556}
- {t: 5.6, waist_yaw: 0.03, waist_pitch: 0.0004, head_pan: -0.0975, head_tilt: 0.0443, left_shoulder_pitch: -0.0711, left_shoulder_roll: 0.2185, left_shoulder_yaw: 0.0, left_elbow: 0.216, right_shoulder_pitch: 0.1763,
  right_shoulder_roll: 0.5961, right_shoulder_yaw: 0.4564, right_elbow: 2.3586}
- {t: 5.8, waist_yaw: 0.0343, waist_pitch: -0.0011, head_pan: -0.1164, head_tilt: 0.0286, left_shoulder_pitch: -0.0659, left_shoulder_roll: 0.2112, left_shoulder_yaw: 0.0, left_elbow: 0.2175, right_shoulder_pitch: 0.1532,
  right_shoulder_roll: 0.5763, right_shoulder_yaw: 0.4592, right_elbow: 2.3538}
- {t: 6.0, waist_yaw: 0.0326, waist_pitch: -0.0041, head_pan: -0.1125, head_tilt: 0.0283, left_shoulder_pitch: -0.0671, left_shoulder_roll: 0.2124, left_shoulder_yaw: 0.0, left_elbow: 0.2087, right_shoulder_pitch: 0.1548,
  right_shoulder_roll: 0.5664, right_shoulder_yaw: 0.4663, right_elbow: 2.3456}
- {t: 6.2, waist_yaw: 0.0326, waist_pitch: -0.012, head_pan: -0.0785, head_tilt: 0.0536, left_shoulder_pitch: -0.0715, left_shoulder_roll: 0.2173, left_shoulder_yaw: 0.0, left_elbow: 0.2017, right_shoulder_pitch: 0.1635,
  right_shoulder_roll: 0.5781, right_shoulder_yaw: 0.4797, right_elbow: 2.3441}
- {t: 6.4, waist_yaw: 0.0231, waist_pitch: -0.0122, head_pan: -0.0334, head_tilt: 0.0612, left_shoulder_pitch: -0.079, left_shoulder_roll: 0.2313, left_shoulder_yaw: 0.0, left_elbow: 0.1995, right_shoulder_pitch: 0.1629,
  right_shoulder_roll: 0.5804, right_shoulder_yaw: 0.5941, right_elbow: 2.2465}
- {t: 6.6, waist_yaw: 0.0071, waist_pitch: 0.0114, head_pan: -0.0211, head_tilt: -0.0063, left_shoulder_pitch: -0.0902, left_shoulder_roll: 0.2603, left_shoulder_yaw: 0.0, left_elbow: 0.2065, right_shoulder_pitch: 0.057,
  right_shoulder_roll: 0.5706, right_shoulder_yaw: 0.771, right_elbow: 1.6431}
- {t: 6.8, waist_yaw: 0.0034, waist_pitch: 0.0421, head_pan: -0.0294, head_tilt: -0.0904, left_shoulder_pitch: -0.095, left_shoulder_roll: 0.2748, left_shoulder_yaw: 0.0, left_elbow: 0.2086, right_shoulder_pitch: -0.0566,
  right_shoulder_roll: 0.4872, right_shoulder_yaw: 0.5657, right_elbow: 0.7796}
- {t: 7.0, waist_yaw: 0.0021, waist_pitch: 0.0525, head_pan: -0.0288, head_tilt: -0.1104, left_shoulder_pitch: -0.0946, left_shoulder_roll: 0.256, left_shoulder_yaw: 0.0, left_elbow: 0.2071, right_shoulder_pitch: -0.09,
  right_shoulder_roll: 0.3546, right_shoulder_yaw: 0.081, right_elbow: 0.2708}
- {t: 7.2, waist_yaw: -0.0035, waist_pitch: 0.0515, head_pan: -0.0419, head_tilt: -0.0913, left_shoulder_pitch: -0.0894, left_shoulder_roll: 0.2222, left_shoulder_yaw: 0.0, left_elbow: 0.2032, right_shoulder_pitch: -0.0539,
  right_shoulder_roll: 0.2867, right_shoulder_yaw: -0.0178, right_elbow: 0.05}
- {t: 7.4, waist_yaw: -0.0124, waist_pitch: 0.0572, head_pan: -0.0624, head_tilt: -0.0831, left_shoulder_pitch: -0.0821, left_shoulder_roll: 0.1963, left_shoulder_yaw: 0.0, left_elbow: 0.1978, right_shoulder_pitch: 0.0048,
  right_shoulder_roll: 0.2902, right_shoulder_yaw: -0.0008, right_elbow: 0.05}
