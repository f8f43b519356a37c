"""Persona recognisability: the suite, traces, the behaviour and LLM observers, the trait check."""

from __future__ import annotations

import json
from pathlib import Path
from typing import Any

import numpy as np
import pytest

from masquerade.actions.library import load_library
from masquerade.evaluation.behavior_observer import NearestCentroid, behavior_observer, trace_features
from masquerade.evaluation.llm_observer import llm_observer, parse_guess, tell
from masquerade.evaluation.study import CHARACTERS
from masquerade.evaluation.traces import Case, Choice, Trace, run_suite, suite
from masquerade.evaluation.trait_check import engagement, trait_check
from masquerade.io import InputError
from masquerade.perception.sources.crowds import random_crowd
from masquerade.perception.sources.scenario import Scenario, SimSource
from masquerade.persona.llm import OpenAIChat
from masquerade.vocabulary import default_vocabulary
from persona.fake_llm import FakeLLMServer

VOCAB = default_vocabulary()
FAR_WAVING = "raised_hands=1;distance=far;gaze=gaze;hand_velocity=waving;approaching=static"
CLOSE_STILL = "raised_hands=0;distance=close;gaze=gaze;hand_velocity=not_waving;approaching=static"


@pytest.fixture(scope="module")
def library():
    return load_library("default", motion_names=VOCAB.motion_names)


def trace(
    persona: str,
    split: str = "test",
    choices: tuple[Choice, ...] = (),
    shown: dict[str, float] | None = None,
    seconds: float = 10.0,
    scenario: str = "greeting",
) -> Trace:
    return Trace(persona, Case(scenario, scenario, 1, split), choices, shown or {}, {}, seconds, 0.0)


def present_counts(scenario: Scenario) -> list[int]:
    source = SimSource(scenario)
    return [len(source.frame(i).skeletons) for i in range(0, int(scenario.end_time() * 30), 15)]


def test_random_crowd_is_seeded_and_never_exceeds_its_size():
    first = random_crowd(np.random.default_rng(3), name="c", duration=600.0, max_people=4)
    again = random_crowd(np.random.default_rng(3), name="c", duration=600.0, max_people=4)
    other = random_crowd(np.random.default_rng(4), name="c", duration=600.0, max_people=4)
    assert first == again and first != other
    counts = present_counts(first)
    assert max(counts) <= 4
    assert max(counts) >= 2 and 0 in counts  # busy and empty stretches
    assert any(v.timeline[-1].do == "leave" for v in first.visitors)


def test_suite_keeps_train_and_test_apart_in_scenarios_and_seeds(tmp_path: Path):
    cases = suite(["greeting", "two_people", "crowd"], 2, crowds=1)
    train = [c for c in cases if c.split == "train"]
    test = [c for c in cases if c.split == "test"]
    assert {c.name for c in train} == {"greeting", "crowd", "random-0"}
    assert {c.name for c in test} == {"two_people", "random-1"}
    assert {c.seed for c in train}.isdisjoint({c.seed for c in test})
    assert isinstance(next(c.scenario for c in cases if c.name == "random-1"), Scenario)
    with pytest.raises(InputError, match="seeds"):
        suite(["greeting"], 0)


def test_nearest_centroid_assigns_the_nearest_mean():
    features = np.array([[0.0, 0.0], [0.2, 0.0], [1.0, 1.0], [1.2, 1.0]])
    model = NearestCentroid.fit(features, ["a", "a", "b", "b"])
    assert model.labels == ("a", "b")
    assert model.predict(np.array([[0.1, 0.3], [0.9, 0.8]])) == ["a", "b"]


def test_features_separate_what_answers_which_observation():
    waving_hides = trace("x", choices=(Choice(1, FAR_WAVING, "p", "hide_away", "scared"),))
    waving_waves = trace("x", choices=(Choice(1, FAR_WAVING, "p", "wave_hand_big", "excited"),))
    a, b = trace_features(waving_hides, VOCAB), trace_features(waving_waves, VOCAB)
    assert a.shape == b.shape and np.all((a >= 0) & (a <= 1))
    assert np.abs(a - b).sum() > 0
    # a factor value never observed (distance=close, the 4th value) backs off to the overall distribution
    motions, block = len(VOCAB.motion_names), len(VOCAB.motion_names) + len(VOCAB.face_names)
    assert a[3 * block + VOCAB.motion_names.index("hide_away")] == 1.0
    assert a[3 * block : 3 * block + motions].sum() == pytest.approx(1.0)


def test_engagement_and_trait_check_need_strictly_more():
    def personality(name: str, addressing: float, welcoming_motion: float) -> Trace:
        shown = {
            "motion:wave_hand_small": welcoming_motion,
            "motion:push_away": addressing - welcoming_motion,
        }
        return trace(name, shown=shown, seconds=10.0)

    traces = [
        personality("extroverted-cooperative", 8.0, 6.0),
        personality("introverted-cooperative", 3.0, 3.0),
        personality("extroverted-uncooperative", 5.0, 0.0),
        personality("introverted-uncooperative", 5.0, 0.0),  # as addressing as its extroverted twin
    ]
    assert engagement(traces[0]) == {"addressing": pytest.approx(0.8), "welcoming": pytest.approx(0.3)}
    check = trait_check(traces)
    results = {(c["more"], c["measure"]): c["passed"] for c in check.comparisons}
    assert results[("extroverted-cooperative", "addressing")]
    assert not results[("extroverted-uncooperative", "addressing")]  # a tie is not "more"
    assert results[("extroverted-cooperative", "welcoming")]
    assert results[("introverted-cooperative", "welcoming")]
    assert not check.passed and check.to_dict()["passed_comparisons"] == 3


def test_the_story_tells_changes_with_the_vocabulary_words():
    choices = (
        Choice(0.0, "nobody", None, "read_book", "reading_book"),
        Choice(2.0, FAR_WAVING, "p", "hide_away", "scared"),
        Choice(2.5, FAR_WAVING, "p", "hide_away", "scared"),  # the same again: not told twice
    )
    story = tell(trace("cowardly-lion", choices=choices), VOCAB)
    assert "nobody is in view" in story
    assert "far from the robot, looking at the robot, one hand raised, waving" in story
    assert story.count("cover the face with the arms") == 1
    assert "hide_away" not in story  # words, not identifiers


def test_parse_guess_accepts_the_study_names_only():
    assert parse_guess('{"character": "captain america from The Avengers", "fit": 80}') == (
        "Captain America",
        80.0,
    )
    with pytest.raises(ValueError, match="not one of"):
        parse_guess('{"character": "Batman", "fit": 80}')
    with pytest.raises(ValueError, match="outside"):
        parse_guess('{"character": "Spock", "fit": 120}')


class KeywordJudge(FakeLLMServer):
    """The persona tests' server, answering like a hasty viewer: hiding is the lion, pushing Scrooge."""

    def answer(self, body: dict[str, Any]) -> tuple[int, dict[str, str], Any]:
        with self._lock:
            self.requests += 1
            self.bodies.append(body)
        story = body["messages"][-1]["content"]
        if "never changed" in story:
            content = "I cannot tell."
        elif "cover the face" in story:
            content = json.dumps({"character": "Cowardly Lion", "fit": 90})
        elif "palms pushed forward" in story:
            content = json.dumps({"character": "Scrooge", "fit": 40})
        else:
            content = json.dumps({"character": "Minion", "fit": 60})
        message = {"role": "assistant", "content": content}
        return (
            200,
            {},
            {
                "id": "x",
                "object": "chat.completion",
                "created": 0,
                "model": body["model"],
                "choices": [{"index": 0, "message": message, "finish_reason": "stop"}],
            },
        )


def test_llm_observer_asks_about_each_test_run_and_weights_by_fit(server_judge: KeywordJudge):
    def run(persona: str, motion: str, split: str = "test") -> Trace:
        return trace(persona, split, (Choice(1.0, FAR_WAVING, "p", motion, "neutral"),))

    traces = [
        run("cowardly-lion", "hide_away"),
        run("scrooge", "push_away"),
        run("minion", "push_away"),  # mistaken for Scrooge, fit 40
        run("minion", "teasing"),  # recognised, fit 60
        run("spock", "teasing", split="train"),  # training runs are not shown to the observer
    ]
    result = llm_observer(traces, VOCAB, OpenAIChat(model="judge", base_url=server_judge.url))
    assert server_judge.requests == 4
    assert sorted((a.shown, a.chosen, a.fit) for a in result.answers) == [
        ("Cowardly Lion", "Cowardly Lion", 90.0),
        ("Minion", "Minion", 60.0),
        ("Minion", "Scrooge", 40.0),
        ("Scrooge", "Scrooge", 40.0),
    ]
    assert result.confusion.labels == CHARACTERS
    assert result.confusion.accuracy == pytest.approx(3 / 4)
    scrooge, minion = CHARACTERS.index("Scrooge"), CHARACTERS.index("Minion")
    assert result.confusion.matrix[minion][minion] == pytest.approx(0.6)  # weighted by the fits
    assert result.confusion.matrix[scrooge][minion] == pytest.approx(0.4)
    assert any("palms pushed forward" in body["messages"][-1]["content"] for body in server_judge.bodies)


def test_llm_observer_reports_unusable_answers(server_judge: KeywordJudge):
    told = trace("minion", choices=(Choice(1.0, "nobody", None, "teasing", "neutral"),))
    silent = trace("spock")  # no decision at all: "the robot never changed what it did"
    result = llm_observer([told, silent], VOCAB, OpenAIChat(model="judge", base_url=server_judge.url))
    assert [a.shown for a in result.answers] == ["Minion"]
    assert len(result.errors) == 1 and result.errors[0].startswith("spock@greeting#1: the answer is not JSON")
    with pytest.raises(InputError, match="no usable answer"):
        llm_observer([silent], VOCAB, OpenAIChat(model="judge", base_url=server_judge.url))


@pytest.fixture
def server_judge():
    with KeywordJudge() as running:
        yield running


@pytest.mark.slow
def test_behavior_observer_tells_distinct_presets_apart(tmp_path: Path, library):
    cases = suite(["greeting", "two_people"], 1, crowds=0)
    traces = run_suite(["cowardly-lion", "minion", "scrooge"], cases, library, VOCAB)
    result = behavior_observer(traces, VOCAB)
    assert (result.train_runs, result.test_runs) == (3, 3)
    assert result.confusion.labels == CHARACTERS
    # three presets with different states and faces are told apart from a second scenario
    assert result.confusion.accuracy == 1.0
    assert {a.participant for a in result.answers} == {
        f"{p}@two_people#1" for p in ("cowardly-lion", "minion", "scrooge")
    }


@pytest.mark.slow
def test_evaluate_command_prints_json_and_writes_the_png(run_cli, tmp_path: Path):
    png = tmp_path / "confusion.png"
    argv = [
        "evaluate",
        "--personas",
        "scrooge,minion",
        "--scenarios",
        "greeting,two_people",
        "--seeds",
        "1",
        "--crowds",
        "0",
        "--json",
        "--png",
        str(png),
    ]
    code, out, err = run_cli(argv)
    assert code == 0, err
    result = json.loads(out)
    recognition = result["recognition"]
    assert recognition["observer"] == "behavior" and recognition["test_runs"] == 2
    assert len(recognition["matrix"]) == 6 and recognition["labels"] == list(CHARACTERS)
    assert result["traits"]["comparisons"] and {c["scenario"] for c in result["traits"]["comparisons"]} == {
        "greeting",
        "two_people",
    }
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_evaluate_command_rejects_unknown_personas_and_a_missing_model(run_cli):
    code, _, err = run_cli(["evaluate", "--personas", "batman"])
    assert code == 1 and "unknown persona 'batman'" in err
    code, _, err = run_cli(["evaluate", "--observer", "llm"])
    assert code == 1 and "--model" in err
    code, _, err = run_cli(["evaluate", "--observer", "people"])
    assert code == 1 and "unknown observer" in err


@pytest.mark.slow
def test_evaluate_command_with_the_llm_observer(run_cli, server_judge: KeywordJudge):
    argv = [
        "evaluate",
        "--observer",
        "llm",
        "--base-url",
        server_judge.url,
        "--model",
        "judge",
        "--personas",
        "cowardly-lion,scrooge",
        "--scenarios",
        "greeting,two_people",
        "--seeds",
        "1",
        "--crowds",
        "0",
        "--no-traits",
        "--json",
    ]
    code, out, err = run_cli(argv)
    assert code == 0, err
    recognition = json.loads(out)["recognition"]
    assert recognition["observer"] == "llm" and server_judge.requests == 2  # the two test runs only
    assert {a["shown"]: a["chosen"] for a in recognition["answers"]}["Cowardly Lion"] == "Cowardly Lion"
    assert all(a["fit"] in (40.0, 60.0, 90.0) for a in recognition["answers"])
