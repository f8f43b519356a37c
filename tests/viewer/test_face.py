from __future__ import annotations

import itertools

import numpy as np

from masquerade.viewer.face import HEIGHT, INK, SCREEN, WIDTH, face_image
from masquerade.vocabulary import default_vocabulary


def test_every_face_of_the_vocabulary_is_drawn_differently() -> None:
    faces = default_vocabulary().face_names
    pictures = {face: face_image(face) for face in faces}
    for picture in pictures.values():
        assert picture.shape == (HEIGHT, WIDTH, 4) and picture.dtype == np.uint8
        assert (picture[..., :3] == INK[:3]).all(axis=-1).sum() > 100, "the face's strokes are on the screen"
    for a, b in itertools.combinations(faces, 2):
        assert not np.array_equal(pictures[a], pictures[b]), f"{a} and {b} look the same"


def test_a_face_the_drawing_does_not_know_shows_its_name() -> None:
    unknown = face_image("smirk")
    assert not np.array_equal(unknown, face_image("neutral"))
    assert (unknown[:20, :60, :3] != SCREEN[:3]).any(axis=-1).sum() > 10


def test_the_picture_is_a_copy_the_caller_may_change() -> None:
    picture = face_image("smile")
    picture[:] = 0
    assert face_image("smile").any()
