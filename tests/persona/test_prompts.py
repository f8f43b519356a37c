"""What the language model is told and asked, read from the requests a real server received."""

from __future__ import annotations

import json

from masquerade.persona.cache import AnswerCache
from masquerade.persona.infuser import InfuseOptions, infuse
from masquerade.persona.llm import OpenAIChat
from masquerade.persona.presets import preset

from .fake_llm import FakeLLMServer


def requests_of(server: FakeLLMServer, vocab, mode: str = "batched", persona: str = "scrooge"):
    llm = OpenAIChat(model="fake-model", base_url=server.url)
    result = infuse(persona, vocab, llm=llm, options=InfuseOptions(mode=mode), cache=AnswerCache(None))
    return result, server.bodies


def user_messages(bodies, schema: str) -> list[str]:
    return [
        b["messages"][1]["content"] for b in bodies if b["response_format"]["json_schema"]["name"] == schema
    ]


def test_every_call_carries_the_persona_once_and_asks_for_reasoning_first(server, vocab):
    result, bodies = requests_of(server, vocab)
    description = preset("scrooge").description
    assert len(bodies) == result.summary.calls
    for body in bodies:
        system = body["messages"][0]["content"]
        assert description in system and system.count("Scrooge") == description.count("Scrooge") == 1
        schema = body["response_format"]["json_schema"]["schema"]
        assert next(iter(schema["properties"])) == "reasoning" and "$ref" not in json.dumps(schema)
    assert set(result.reasoning) == {"motions", "faces", "initial state"} | {
        f"transitions of {s.name}" for s in result.database.states
    }


def test_states_show_motion_and_face_and_observations_are_in_plain_words_beside_their_keys(server, vocab):
    result, bodies = requests_of(server, vocab)
    motions = {m.name: m.description for m in vocab.motions}
    faces = {f.name: f.description for f in vocab.faces}
    asked = user_messages(bodies, "TransitionsChoice") + user_messages(bodies, "InitialChoice")
    assert len(asked) == len(result.database.states) + 1
    for text in asked:
        for state in result.database.states:
            assert (
                f"motion {state.motion} ({motions[state.motion]}) with the face {state.face} ({faces[state.face]})"
                in text
            )
    rows = user_messages(bodies, "TransitionsChoice")
    waving = "raised_hands=1;distance=far;gaze=gaze;hand_velocity=waving;approaching=static"
    line = (
        f"- `{waving}`: someone with one hand raised to head height, far away, looking at you,"
        " waving a raised hand, standing still"
    )
    assert all(line in text and "- `nobody`: nobody is there" in text for text in rows)


def test_impossible_observations_are_not_asked_and_their_rows_come_from_their_stand_ins(server, vocab):
    result, bodies = requests_of(server, vocab)
    impossible = vocab.stand_ins
    for body in bodies:
        text = body["messages"][1]["content"]
        assert not any(key in text for key in impossible)
    schema = next(
        b["response_format"]["json_schema"]["schema"]
        for b in bodies
        if "transitions" in b["response_format"]["json_schema"]["schema"]["properties"]
    )
    assert set(schema["properties"]["transitions"]["required"]) == set(vocab.possible_keys)
    for row in result.database.transitions.values():
        assert list(row) == list(vocab.observation_keys)
        assert all(row[key] == row[stand_in] for key, stand_in in impossible.items())


def test_the_paper_s_one_question_per_pair_names_the_observation_in_words_and_by_key(server, vocab):
    result, bodies = requests_of(server, vocab, mode="paper", persona="spock")
    pairs = user_messages(bodies, "NextStateChoice")
    assert len(pairs) == len(result.database.states) * len(vocab.possible_keys)
    leaving = "raised_hands=0;distance=close;gaze=no_gaze;hand_velocity=not_waving;approaching=leave"
    words = "someone with no hand raised, close to you, looking elsewhere, not waving, walking away"
    assert sum(f"you observe {words} (`{leaving}`)" in text for text in pairs) == len(result.database.states)
    motions = {m.name: m.description for m in vocab.motions}
    states = [s.motion for s in result.database.states]
    shown = [
        [m for m in states if f"- `{m}`: {motions[m]}" in text]
        for text in user_messages(bodies, "FaceChoice")
    ]
    assert sorted(shown) == sorted([m] for m in states)  # one face question per motion, described


def test_explain_prints_the_model_s_reasoning_step_by_step(server, run_cli, tmp_path):
    args = ["infuse", "sloth", "-o", str(tmp_path / "s.json"), "--base-url", server.url, "--model", "m"]
    code, _, err = run_cli([*args, "--no-cache", "--explain"])
    assert code == 0
    lines = err.splitlines()
    assert "motions: The character behaves as its persona says." in lines
    assert "initial state: The character behaves as its persona says." in lines
