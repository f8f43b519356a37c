format: masquerade.clip/1
name: small_bow
robot: default
loop: false
source: retargeted from dataset-1_bow_normal_001.bvh
keyframes:
- {t: 0.0, waist_yaw: -0.0002, waist_pitch: -0.0, head_pan: 0.0001, head_tilt: -0.0006, left_shoulder_pitch: -0.1205, left_shoulder_roll: 0.1906, left_shoulder_yaw: 0.0506, left_elbow: 0.3208, right_shoulder_pitch: -0.1844,
  right_shoulder_roll: 0.1801, right_shoulder_yaw: 0.1259, right_elbow: 0.4343}
- {t: 0.2, waist_yaw: -0.0094, waist_pitch: 0.0527, head_pan: -0.0022, head_tilt: -0.1355, left_shoulder_pitch: -0.0962, left_shoulder_roll: 0.184, left_shoulder_yaw: 0.1657, left_elbow: 0.9511, right_shoulder_pitch: -0.0607,
  right_shoulder_roll: 0.4124, right_shoulder_yaw: -0.2296, right_elbow: 0.8679}
- {t: 0.4, waist_yaw: -0.0086, waist_pitch: 0.0712, head_pan: -0.0064, head_tilt: -0.1407, left_shoulder_pitch: -0.0018, left_shoulder_roll: 0.5206, left_shoulder_yaw: -0.6235, left_elbow: 1.6106, right_shoulder_pitch: 0.2228,
  right_shoulder_roll: 0.6266, right_shoulder_yaw: -1.0599, right_elbow: 1.4992}
- {t: 0.6, waist_yaw: 0.0083, waist_pitch: 0.0622, head_pan: -0.0311, head_tilt: -0.0672, left_shoulder_pitch: 0.2158, left_shoulder_roll: 0.7627, left_shoulder_yaw: -1.2781, left_elbow: 1.7091, right_shoulder_pitch: 0.4222,
  right_shoulder_roll: 0.7234, right_shoulder_yaw: -1.4993, right_elbow: 1.6814}
- {t: 0.8, waist_yaw: 0.0137, waist_pitch: 0.074, head_pan: -0.0402, head_tilt: -0.0411, left_shoulder_pitch: 0.2789, left_shoulder_roll: 0.7709, left_shoulder_yaw: -1.4148, left_elbow: 1.6473, right_shoulder_pitch: 0.4426,
  right_shoulder_roll: 0.7423, right_shoulder_yaw: -1.55, right_elbow: 1.6554}
- {t: 1.0, waist_yaw: 0.0159, waist_pitch: 0.1241, head_pan: -0.0339, head_tilt: -0.038, left_shoulder_pitch: 0.2762, left_shoulder_roll: 0.7701, left_shoulder_yaw: -1.4118, left_elbow: 1.6527, right_shoulder_pitch: 0.4331,
  right_shoulder_roll: 0.7514, right_shoulder_yaw: -1.55, right_elbow: 1.6663}
- {t: 1.2, waist_yaw: 0.0213, waist_pitch: 0.2424, head_pan: -0.0453, head_tilt: 0.0218, left_shoulder_pitch: 0.1687, left_shoulder_roll: 0.7699, left_shoulder_yaw: -1.2634, left_elbow: 1.6944, right_shoulder_pitch: 0.389,
  right_shoulder_roll: 0.762, right_shoulder_yaw: -1.4902, right_elbow: 1.7068}
- {t: 1.4, waist_yaw: 0.0091, waist_pitch: 0.4489, head_pan: -0.096, head_tilt: 0.1989, left_shoulder_pitch: 0.0627, left_shoulder_roll: 0.7761, left_shoulder_yaw: -1.1249, left_elbow: 1.7659, right_shoulder_pitch: 0.346,
  right_shoulder_roll: 0.7799, right_shoulder_yaw: -1.4353, right_elbow: 1.7697}
- {t: 1.6, waist_yaw: -0.0357, waist_pitch: 0.55, head_pan: -0.1372, head_tilt: 0.3778, left_shoulder_pitch: -0.0106, left_shoulder_roll: 0.7891, left_shoulder_yaw: -1.0419, left_elbow: 1.8399, right_shoulder_pitch: 0.3091,
  right_shoulder_roll: 0.7916, right_shoulder_yaw: -1.3923, right_elbow: 1.8273}
- {t: 1.8, waist_yaw: -0.0563, waist_pitch: 0.55, head_pan: -0.1425, head_tilt: 0.4541, left_shoulder_pitch: -0.0463, left_shoulder_roll: 0.7942, left_shoulder_yaw: -1.0035, left_elbow: 1.876, right_shoulder_pitch: 0.2726,
  right_shoulder_roll: 0.7944, right_shoulder_yaw: -1.3488, right_elbow: 1.8565}
- {t: 2.0, waist_yaw: -0.0458, waist_pitch: 0.55, head_pan: -0.1419, head_tilt: 0.4513, left_shoulder_pitch: -0.0503, left_shoulder_roll: 0.7905, left_shoulder_yaw: -0.9966, left_elbow: 1.8775, right_shoulder_pitch: 0.2623,
  right_shoulder_roll: 0.7966, right_shoulder_yaw: -1.3366, right_elbow: 1.8623}
- {t: 2.2, waist_yaw: -0.0388, waist_pitch: 0.55, head_pan: -0.1498, head_tilt: 0.435, left_shoulder_pitch: -0.0479, left_shoulder_roll: 0.7862, left_shoulder_yaw: -0.9965, left_elbow: 1.8707, right_shoulder_pitch: 0.2598,
  right_shoulder_roll: 0.796, right_shoulder_yaw: -1.333, right_elbow: 1.8582}
- {t: 2.4, waist_yaw: -0.0327, waist_pitch: 0.55, head_pan: -0.1564, head_tilt: 0.4267, left_shoulder_pitch: -0.0422, left_shoulder_roll: 0.784, left_shoulder_yaw: -1.0016, left_elbow: 1.8637, right_shoulder_pitch: 0.2569,
  right_shoulder_roll: 0.7951, right_shoulder_yaw: -1.3285, right_elbow: 1.8547}
- {t: 2.6, waist_yaw: -0.0249, waist_pitch: 0.55, head_pan: -0.1588, head_tilt: 0.4118, left_shoulder_pitch: -0.0361, left_shoulder_roll: 0.778, left_shoulder_yaw: -1.0048, left_elbow: 1.8506, right_shoulder_pitch: 0.2541,
  right_shoulder_roll: 0.7934, right_shoulder_yaw: -1.3232, right_elbow: 1.8474}
- {t: 2.8, waist_yaw: -0.0139, waist_pitch: 0.55, head_pan: -0.1433, head_tilt: 0.3361, left_shoulder_pitch: -0.0214, left_shoulder_roll: 0.7672, left_shoulder_yaw: -1.0145, left_elbow: 1.8243, right_shoulder_pitch: 0.2633,
  right_shoulder_roll: 0.7902, right_shoulder_yaw: -1.3314, right_elbow: 1.8251}
- {t: 3.0, waist_yaw: 0.001, waist_pitch: 0.5396, head_pan: -0.1109, head_tilt: 0.1798, left_shoulder_pitch: -0.0011, left_shoulder_roll: 0.7489, left_shoulder_yaw: -1.0261, left_elbow: 1.7806, right_shoulder_pitch: 0.2785,
  right_shoulder_roll: 0.7823, right_shoulder_yaw: -1.3454, right_elbow: 1.7844}
- {t: 3.2, waist_yaw: 0.0238, waist_pitch: 0.3805, head_pan: -0.1016, head_tilt: 0.0505, left_shoulder_pitch: 0.0075, left_shoulder_roll: 0.7175, left_shoulder_yaw: -1.0165, left_elbow: 1.7236, right_shoulder_pitch: 0.2965,
  right_shoulder_roll: 0.7739, right_shoulder_yaw: -1.3649, right_elbow: 1.7361}
- {t: 3.4, waist_yaw: 0.0427, waist_pitch: 0.239, head_pan: -0.102, head_tilt: -0.0148, left_shoulder_pitch: -0.0231, left_shoulder_roll: 0.671, left_shoulder_yaw: -0.957, left_elbow: 1.6819, right_shoulder_pitch: 0.3041,
  right_shoulder_roll: 0.7677, right_shoulder_yaw: -1.3779, right_elbow: 1.6983}
- {t: 3.6, waist_yaw: 0.0381, waist_pitch: 0.1454, head_pan: -0.0914, head_tilt: -0.032, left_shoulder_pitch: -0.1441, left_shoulder_roll: 0.5389, left_shoulder_yaw: -0.7079, left_elbow: 1.6904, right_shoulder_pitch: 0.213,
  right_shoulder_roll: 0.7417, right_shoulder_yaw: -1.2365, right_elbow: 1.6971}
- {t: 3.8, waist_yaw: 0.0163, waist_pitch: 0.0898, head_pan: -0.0728, head_tilt: -0.019, left_shoulder_pitch: -0.2487, left_shoulder_roll: 0.2695, left_shoulder_yaw: -0.1958, left_elbow: 1.6688, right_shoulder_pitch: -0.0081,
  right_shoulder_roll: 0.6303, right_shoulder_yaw: -0.7837, right_elbow: 1.6961}
- {t: 4.0, waist_yaw: -0.0052, waist_pitch: 0.044, head_pan: -0.0546, head_tilt: 0.0447, left_shoulder_pitch: -0.2026, left_shoulder_roll: 0.1014, left_shoulder_yaw: 0.3164, left_elbow: 1.2771, right_shoulder_pitch: -0.2153,
  right_shoulder_roll: 0.4385, right_shoulder_yaw: -0.138, right_elbow: 1.4209}
- {t: 4.2, waist_yaw: -0.0188, waist_pitch: 0.0089, head_pan: -0.0425, head_tilt: 0.1188, left_shoulder_pitch: -0.114, left_shoulder_roll: 0.1548, left_shoulder_yaw: 0.3233, left_elbow: 0.6079, right_shoulder_pitch: -0.241,
  right_shoulder_roll: 0.3522, right_shoulder_yaw: 0.2413, right_elbow: 0.8505}
- {t: 4.4, waist_yaw: -0.0159, waist_pitch: -0.0038, head_pan: -0.0455, head_tilt: 0.1542, left_shoulder_pitch: -0.1104, left_shoulder_roll: 0.1974, left_shoulder_yaw: 0.0836, left_elbow: 0.3445, right_shoulder_pitch: -0.2011,
  right_shoulder_roll: 0.1891, right_shoulder_yaw: 0.2126, right_elbow: 0.5351}
- {t: 4.5667, waist_yaw: -0.0005, waist_pitch: -0.0036, head_pan: -0.0565, head_tilt: 0.1621, left_shoulder_pitch: -0.1188, left_shoulder_roll: 0.2004, left_shoulder_yaw: 0.027, left_elbow: 0.319, right_shoulder_pitch: -0.1795,
  right_shoulder_roll: 0.1816, right_shoulder_yaw: 0.1172, right_elbow: 0.4357}
