"""The infuser's answers as pydantic models: one model gives the JSON Schema sent to the language
model and validates what comes back, so the two can never disagree.

The builders are cached (a build asks the same shape of question once per state). Every answer
starts with `reasoning`, a few sentences on how the character behaves, so that a model
writing its answer in order thinks before it chooses. Names are `Literal`s of the vocabulary (or of
the chosen states); keys that are not Python names (observation keys) are field aliases.
"""

from __future__ import annotations

from collections.abc import Sequence
from functools import lru_cache
from typing import Any, Literal

from pydantic import BaseModel, ConfigDict, Field, ValidationError, create_model, field_validator

from masquerade.persona.llm import parse_json_answer

STRICT = ConfigDict(extra="forbid", frozen=True)
REASONING = "First, in a few sentences, how this character behaves here and why; then the answer."


class InvalidAnswer(ValueError):
    """An answer that breaks the question's shape or names; its text goes back to the model."""


class Answer(BaseModel):
    model_config = STRICT
    reasoning: str = Field(description=REASONING)


def one_of(names: Sequence[str]) -> Any:
    """The type `Literal[names...]`, built at run time from the vocabulary."""
    return Literal.__getitem__(tuple(names))


def _distinct(cls: type, names: list[str]) -> list[str]:
    repeated = sorted({name for name in names if names.count(name) > 1})
    if repeated:
        raise ValueError(f"each name may be chosen only once ({', '.join(repeated)} twice)")
    return names


def keyed(title: str, keys: Sequence[str], value: Any) -> type[BaseModel]:
    """An object with exactly `keys` (any text, as aliases), each holding a `value`."""
    fields: dict[str, Any] = {f"k{index}": (value, Field(alias=key)) for index, key in enumerate(keys)}
    return create_model(title, __config__=STRICT, **fields)


@lru_cache(maxsize=64)
def motions_answer(motions: tuple[str, ...], lower: int, upper: int) -> type[Answer]:
    chosen: Any = list.__class_getitem__(one_of(motions))
    return create_model(
        "MotionChoice",
        __base__=Answer,
        __validators__={"distinct": field_validator("motions")(_distinct)},
        motions=(chosen, Field(min_length=lower, max_length=upper)),
    )


@lru_cache(maxsize=64)
def face_answer(faces: tuple[str, ...]) -> type[Answer]:
    return create_model("FaceChoice", __base__=Answer, face=(one_of(faces), ...))


@lru_cache(maxsize=64)
def faces_answer(motions: tuple[str, ...], faces: tuple[str, ...]) -> type[Answer]:
    return create_model("FacesChoice", __base__=Answer, faces=(keyed("Faces", motions, one_of(faces)), ...))


@lru_cache(maxsize=64)
def initial_answer(states: tuple[str, ...]) -> type[Answer]:
    return create_model("InitialChoice", __base__=Answer, initial_state=(one_of(states), ...))


@lru_cache(maxsize=64)
def next_state_answer(states: tuple[str, ...]) -> type[Answer]:
    return create_model("NextStateChoice", __base__=Answer, next_state=(one_of(states), ...))


@lru_cache(maxsize=64)
def transitions_answer(states: tuple[str, ...], observations: tuple[str, ...]) -> type[Answer]:
    rows = keyed("Transitions", observations, one_of(states))
    return create_model("TransitionsChoice", __base__=Answer, transitions=(rows, ...))


SKETCHES = {  # the answer's shape in a line, for prompts without structured output
    "MotionChoice": '{"reasoning": "...", "motions": ["motion", ...]}',
    "FaceChoice": '{"reasoning": "...", "face": "face"}',
    "FacesChoice": '{"reasoning": "...", "faces": {"motion": "face", ...}} with every motion',
    "InitialChoice": '{"reasoning": "...", "initial_state": "state"}',
    "NextStateChoice": '{"reasoning": "...", "next_state": "state"}',
    "TransitionsChoice": '{"reasoning": "...", "transitions": {"observation key": "state", ...}} with every key',
}


def sketch(model: type[Answer]) -> str:
    return SKETCHES[model.__name__]


@lru_cache(maxsize=64)
def json_schema(model: type[Answer]) -> dict[str, Any]:
    """The model's JSON Schema, compact and self-contained: `$defs` written in place (servers that
    turn a schema into a grammar, such as llama.cpp's, do not all follow `$ref`) and without the
    generated titles (a title per observation key doubled the schema). pydantic has no option for
    either; the answers are not recursive, so a walk does it."""
    schema = model.model_json_schema()
    definitions = schema.pop("$defs", {})

    def inline(node: Any) -> Any:
        if isinstance(node, list):
            return [inline(value) for value in node]
        if not isinstance(node, dict):
            return node
        if "$ref" in node:
            return inline(definitions[node["$ref"].rsplit("/", 1)[-1]])
        return {
            key: {name: inline(sub) for name, sub in value.items()} if key == "properties" else inline(value)
            for key, value in node.items()
            if key != "title"
        }

    return dict(inline(schema))  # callers must not change it: it is cached


def as_mapping(keyed_model: BaseModel) -> dict[str, str]:
    """A `keyed` answer as {key: value}."""
    return keyed_model.model_dump(by_alias=True)


def read_answer(model: type[Answer], text: str) -> Answer:
    """The answer in `text` (bare JSON, fenced, or with words around it), validated by `model`.

    A malformed or deeply nested answer is an `InvalidAnswer` with one line, never a traceback; the
    line goes back to the model to repair.
    """
    try:
        value = parse_json_answer(text)
    except ValueError as error:
        raise InvalidAnswer(str(error)) from None
    try:
        return model.model_validate(value)
    except ValidationError as error:
        raise InvalidAnswer(_describe(error.errors(include_url=False))) from None


def _describe(problems: Sequence[Any], shown: int = 3) -> str:
    """pydantic's errors as one line: `faces.read_book: Input should be 'smile' or ... (got 'dance')`."""
    parts = []
    for problem in problems[:shown]:
        where = ".".join(str(part) for part in problem["loc"]) or "the answer"
        got = f" (got {problem['input']!r})" if problem["type"] == "literal_error" else ""
        parts.append(f"{where}: {problem['msg']}{got}")
    more = len(problems) - shown
    return "; ".join(parts) + (f"; and {more} more" if more > 0 else "")
