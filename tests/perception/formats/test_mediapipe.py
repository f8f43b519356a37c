from __future__ import annotations

import json
import math
from pathlib import Path

import numpy as np
import pytest

from masquerade.perception.formats.camera import CameraPose, Intrinsics
from masquerade.perception.formats.mediapipe import LANDMARKS, from_image_landmarks, from_world_landmarks

# The photos' sizes (the JSON keeps only landmarks): scikit-image's astronaut and OpenCV's messi5.
SIZES = {"astronaut.png": (512, 512), "messi5.jpg": (548, 342)}


@pytest.fixture(scope="module")
def outputs(shared_data: Path) -> dict[str, dict[str, list[dict[str, float]]]]:
    data = json.loads((shared_data / "mediapipe" / "pose_outputs_mp0.10.14.json").read_text())
    return data["images"]


def intrinsics(name: str) -> Intrinsics:
    return Intrinsics.from_fov(*SIZES[name], math.radians(60))


def test_full_body_is_an_upright_person_facing_the_camera(outputs: dict) -> None:
    person = outputs["messi5.jpg"]
    kp = from_world_landmarks(
        person["world_landmarks_m"], person["image_landmarks"], intrinsics("messi5.jpg")
    ).keypoints
    assert {"nose", "left_shoulder", "right_shoulder", "left_hip", "right_hip", "pelvis", "neck"} <= set(kp)
    assert kp["nose"][2] > kp["neck"][2] > kp["pelvis"][2]
    assert 0.35 < kp["nose"][2] - kp["pelvis"][2] < 0.8  # nose to hips of an adult
    assert 0.2 < math.dist(kp["left_shoulder"], kp["right_shoulder"]) < 0.55
    # Depth from body size puts a full-body photo a few metres ahead; the camera is at 1.2 m.
    assert 1.0 < kp["pelvis"][0] < 6.0
    # Facing the camera, their left is the robot's right (negative y in REP-103).
    assert kp["left_shoulder"][1] < kp["right_shoulder"][1]


def test_portrait_has_head_above_shoulders_and_a_close_depth(outputs: dict) -> None:
    person = outputs["astronaut.png"]
    kp = from_world_landmarks(
        person["world_landmarks_m"], person["image_landmarks"], intrinsics("astronaut.png")
    ).keypoints
    assert "pelvis" not in kp  # the hips are outside the portrait: low visibility, left out
    assert kp["nose"][2] > kp["left_shoulder"][2] and kp["nose"][2] > kp["right_shoulder"][2]
    assert 0.3 < kp["nose"][0] < 2.0


def test_given_depth_places_the_hips_there(outputs: dict) -> None:
    person = outputs["messi5.jpg"]
    camera = CameraPose(position=(0.1, 0.0, 1.0))
    kp = from_world_landmarks(
        person["world_landmarks_m"],
        person["image_landmarks"],
        intrinsics("messi5.jpg"),
        camera=camera,
        depth=3.0,
    ).keypoints
    assert kp["pelvis"][0] == pytest.approx(3.1, abs=0.05)


def test_image_landmarks_with_a_depth_image(outputs: dict) -> None:
    person = outputs["messi5.jpg"]
    k = intrinsics("messi5.jpg")
    depth = np.full((k.height, k.width), 2500, dtype=np.uint16)  # millimetres, a flat wall at 2.5 m
    depth[:, : k.width // 10] = 0  # no depth on the left edge
    kp = from_image_landmarks(person["image_landmarks"], depth, k).keypoints
    for point in kp.values():
        assert point[0] == pytest.approx(2.5)
        assert all(math.isfinite(v) for v in point)
    assert kp["nose"][2] > kp["pelvis"][2]


def test_landmark_order_is_mediapipes() -> None:
    assert len(LANDMARKS) == 33
    assert LANDMARKS[0] == "nose" and LANDMARKS[11] == "left_shoulder" and LANDMARKS[24] == "right_hip"
    assert LANDMARKS[32] == "right_foot_index"
