from __future__ import annotations

import itertools

import numpy as np
from PIL import ImageColor

from masquerade.actions.face_svg import INK, draw_face
from masquerade.actions.faces import face_shape
from masquerade.viewer.face import BACKGROUND, HEIGHT, WIDTH, face_image
from masquerade.vocabulary import default_vocabulary


def ink_pixels(picture: np.ndarray) -> int:
    """Pixels of the face's strokes: the drawn face's ink colour, give or take anti-aliasing."""
    distance = np.abs(picture[..., :3].astype(int) - ImageColor.getrgb(INK)).sum(axis=-1)
    return int((distance < 40).sum())


def test_every_face_of_the_vocabulary_is_drawn_differently() -> None:
    faces = default_vocabulary().face_names
    pictures = {face: face_image(face_shape(face)) for face in faces}
    for face, picture in pictures.items():
        assert picture.shape == (HEIGHT, WIDTH, 4) and picture.dtype == np.uint8
        assert ink_pixels(picture) > 100, f"{face}: the face's strokes are on the screen"
        assert (picture[..., 3] == 255).all(), f"{face}: the screen is opaque"
    for a, b in itertools.combinations(faces, 2):
        assert not np.array_equal(pictures[a], pictures[b]), f"{a} and {b} look the same"


def test_the_picture_is_the_drawn_face_of_the_actions_on_the_screen_colour() -> None:
    picture = face_image(face_shape("smile"))
    # The square face fills the height; the sides are the bare screen.
    side = (WIDTH - HEIGHT) // 2
    assert (picture[:, : side - 1] == BACKGROUND).all() and (
        picture[:, WIDTH - side + 1 :] == BACKGROUND
    ).all()
    assert ink_pixels(picture[:, side:-side]) == ink_pixels(picture)
    assert "<svg" in draw_face(face_shape("smile"))


def test_a_blend_half_way_is_neither_face() -> None:
    smile, angry = face_image(face_shape("smile")), face_image(face_shape("angry"))
    half = face_image(face_shape("angry", previous="smile", blend=0.5))
    assert not np.array_equal(half, smile) and not np.array_equal(half, angry)
    assert np.array_equal(face_image(face_shape("angry", previous="smile", blend=1.0)), angry)
    assert np.array_equal(face_image(face_shape("angry", previous="smile", blend=0.0)), smile)


def test_the_picture_is_a_copy_the_caller_may_change() -> None:
    picture = face_image(face_shape("smile"))
    picture[:] = 0
    assert face_image(face_shape("smile")).any()
