"""The answer models: the schema a model is sent and the validation of what it sends back are one."""

from __future__ import annotations

import json

import pytest

from masquerade.persona.answers import (
    InvalidAnswer,
    as_mapping,
    json_schema,
    motions_answer,
    read_answer,
    transitions_answer,
)

STATES = ("title", "read_book")  # a state may be called anything, even like a JSON Schema keyword
KEYS = ("distance=close;gaze=gaze", "nobody")


def test_the_schema_is_compact_self_contained_and_puts_the_reasoning_first():
    schema = json_schema(transitions_answer(STATES, KEYS))
    assert list(schema["properties"]) == ["reasoning", "transitions"] and schema["required"] == [
        "reasoning",
        "transitions",
    ]
    rows = schema["properties"]["transitions"]
    assert rows["required"] == list(KEYS) and rows["additionalProperties"] is False
    assert all(rows["properties"][key] == {"enum": list(STATES), "type": "string"} for key in KEYS)
    assert "$ref" not in json.dumps(schema) and '"title":' not in json.dumps(schema)
    named_title = json_schema(transitions_answer(STATES, ("title",)))["properties"]["transitions"]
    assert named_title["properties"] == {"title": {"enum": list(STATES), "type": "string"}}  # a key, kept
    choice = json_schema(motions_answer(("a", "b", "c"), 1, 2))["properties"]["motions"]
    assert choice == {
        "items": {"enum": ["a", "b", "c"], "type": "string"},
        "maxItems": 2,
        "minItems": 1,
        "type": "array",
    }


def test_a_valid_answer_is_read_bare_fenced_or_with_words_around_it():
    body = {"reasoning": "Shy.", "transitions": {KEYS[0]: "title", KEYS[1]: "read_book"}}
    for text in (json.dumps(body), f"```json\n{json.dumps(body)}\n```", f"Here: {json.dumps(body)} Done."):
        assert (
            as_mapping(read_answer(transitions_answer(STATES, KEYS), text).transitions) == body["transitions"]
        )  # type: ignore[attr-defined]


@pytest.mark.parametrize(
    ("text", "message"),
    [
        (
            '{"reasoning": "r", "transitions": {"nobody": "title"}}',
            "transitions.distance=close;gaze=gaze: Field required",
        ),
        (
            '{"reasoning": "r", "transitions": {"nobody": "dance", "distance=close;gaze=gaze": "title"}}',
            "(got 'dance')",
        ),
        ('{"transitions": {}}', "reasoning: Field required"),
        ("[" * 50_000 + "]" * 50_000, "the answer is not JSON (recursion limit exceeded"),
        ("<html><body>Bad gateway</body></html>", "the answer is not JSON (expected value"),
        ("  ", "the answer is empty"),
    ],
)
def test_an_invalid_answer_is_one_line_naming_what_is_wrong(text, message):
    with pytest.raises(InvalidAnswer) as raised:
        read_answer(transitions_answer(STATES, KEYS), text)
    assert message in str(raised.value) and "\n" not in str(raised.value) and len(str(raised.value)) < 400


def test_motions_are_distinct_and_within_the_bounds():
    model = motions_answer(("a", "b", "c"), 1, 2)
    with pytest.raises(InvalidAnswer, match=r"each name may be chosen only once \(a twice\)"):
        read_answer(model, '{"reasoning": "r", "motions": ["a", "a"]}')
    with pytest.raises(InvalidAnswer, match="at most 2 items"):
        read_answer(model, '{"reasoning": "r", "motions": ["a", "b", "c"]}')
