"""Faces: every vocabulary face has an emoji and a drawn face, and blends lie between the two faces."""

from __future__ import annotations

import unicodedata
import xml.etree.ElementTree as ET
from dataclasses import fields

import pytest

from masquerade.actions.face_svg import face_svg
from masquerade.actions.faces import (
    FACES,
    FaceTransition,
    blend_weight,
    emoji,
    face_command,
    face_shape,
    get_face,
)
from masquerade.vocabulary import default_vocabulary

SVG = "{http://www.w3.org/2000/svg}"
FACE_NAMES = default_vocabulary().face_names


def test_the_default_vocabulary_has_its_twelve_faces_drawn() -> None:
    assert len(FACE_NAMES) == 12
    assert set(FACE_NAMES) == set(FACES)


@pytest.mark.parametrize("name", FACE_NAMES)
def test_every_face_has_an_emoji(name: str) -> None:
    symbol = emoji(name)
    assert symbol
    assert any(unicodedata.category(ch) == "So" for ch in symbol), f"{name}: {symbol!r} is no pictograph"


def test_faces_have_distinct_emojis_and_shapes() -> None:
    assert len({f.emoji for f in FACES.values()}) == len(FACES)
    assert len({f.shape for f in FACES.values()}) == len(FACES)


@pytest.mark.parametrize("name", FACE_NAMES)
def test_every_face_is_a_valid_svg_document(name: str) -> None:
    root = ET.fromstring(face_svg(name))
    assert root.tag == f"{SVG}svg"
    assert root.get("viewBox") == "0 0 200 200"
    assert root.findtext(f"{SVG}title") == name
    paths = root.findall(f".//{SVG}path")
    assert len(paths) >= 3  # two eyes and a mouth at least
    for element in root.iter():
        for value in element.attrib.values():
            assert "nan" not in value.lower() and "inf" not in value.lower()


def test_faces_draw_differently() -> None:
    drawings = {face_svg(name) for name in FACE_NAMES}
    assert len(drawings) == len(FACE_NAMES)


def test_a_blend_lies_between_the_two_faces() -> None:
    smile, angry = get_face("smile").shape, get_face("angry").shape
    half = face_shape("angry", previous="smile", blend=0.5)
    changed = 0
    for field in fields(half):
        a, b, mid = getattr(smile, field.name), getattr(angry, field.name), getattr(half, field.name)
        assert min(a, b) - 1e-12 <= mid <= max(a, b) + 1e-12, field.name
        if a != b:
            changed += 1
            assert mid != a and mid != b
    assert changed >= 4
    assert face_shape("angry", previous="smile", blend=0.0) == smile
    assert face_shape("angry", previous="smile", blend=1.0) == angry
    assert face_svg("angry", previous="smile", blend=1.0) == face_svg("angry")
    ET.fromstring(face_svg("angry", previous="smile", blend=0.5))
    assert face_svg("angry", previous="smile", blend=0.5) not in (face_svg("angry"), face_svg("smile"))


def test_a_face_transition_eases_in_over_its_duration() -> None:
    change = FaceTransition(previous="neutral", face="excited", start=10.0, duration=0.3)
    weights = [change.weight(10.0 + k * 0.05) for k in range(8)]
    assert weights[0] == 0.0 and weights[-1] == 1.0
    assert weights == sorted(weights)
    assert not change.done(10.1) and change.done(10.3)
    assert change.shape(9.0) == get_face("neutral").shape
    assert change.shape(11.0) == get_face("excited").shape
    assert FaceTransition(previous=None, face="cry", start=0.0).weight(0.0) == 1.0
    assert blend_weight(0.15, 0.3) == pytest.approx(0.5)
    assert blend_weight(1.0, 0.0) == 1.0


def test_faces_of_a_users_vocabulary_fall_back_sensibly() -> None:
    assert get_face("very_happy").shape == get_face("smile").shape
    assert get_face("sleepy-eyes").emoji == emoji("yawn")
    assert get_face("big_smile").shape == get_face("smile").shape
    unknown = get_face("zorblax")
    assert unknown.name == "zorblax"
    assert unknown.shape == get_face("neutral").shape
    assert ET.fromstring(face_svg("zorblax")).findtext(f"{SVG}title") == "zorblax"
    assert ET.fromstring(face_svg("<&>")).findtext(f"{SVG}title") == "<&>"


def test_face_command_carries_name_and_emoji() -> None:
    command = face_command(2.5, "cry")
    assert (command.t, command.face, command.emoji) == (2.5, "cry", "😢")
    assert face_command(0.0, "my_own_face").emoji == emoji("neutral")
