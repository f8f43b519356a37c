from __future__ import annotations

import colorsys
import math
from dataclasses import replace

import numpy as np
import pytest
from viewer_synthetic import DATABASE, PASSING, WAVING, decision, frame, standing_person

from masquerade.viewer import model


def test_rate_limiter_lets_through_30_updates_a_second_of_event_time() -> None:
    limiter = model.RateLimiter(30.0)
    due = [t for t in np.arange(0.0, 1.0, 0.001) if limiter.due(float(t))]
    assert len(due) == 30
    assert np.allclose(np.diff(due), 1 / 30, atol=0.0011)


def test_rate_limiter_starts_over_when_the_clock_goes_back() -> None:
    limiter = model.RateLimiter(10.0)
    assert limiter.due(5.0)
    assert not limiter.due(5.05)
    assert limiter.due(0.0)


def test_rate_limiter_rejects_a_rate_that_is_not_positive() -> None:
    with pytest.raises(ValueError, match="rate"):
        model.RateLimiter(0.0)


def test_skeleton_draws_only_bones_whose_two_ends_are_present() -> None:
    keypoints = standing_person()
    assert model.skeleton_segments(keypoints).shape == (len(model.BONES), 2, 3)
    del keypoints["left_elbow"]
    segments = model.skeleton_segments(keypoints)
    assert segments.shape == (len(model.BONES) - 2, 2, 3)
    assert model.skeleton_segments({"nose": (1.0, 0.0, 1.6)}).shape == (0, 2, 3)


def test_head_is_the_middle_of_ears_and_eyes_else_the_nose() -> None:
    assert model.head_position({"nose": (1.0, 2.0, 3.0)}) == pytest.approx([1.0, 2.0, 3.0])
    ears = {"left_ear": (1.0, 0.1, 1.6), "right_ear": (1.0, -0.1, 1.6)}
    assert model.head_position({**ears, "nose": (0.9, 0.0, 1.6)}) == pytest.approx([1.0, 0.0, 1.6])
    assert model.head_position({"left_hip": (1.0, 0.0, 1.0)}) is None


def test_the_nose_tip_shows_where_the_person_looks() -> None:
    """A visitor at x = 1 facing the robot (towards −x), then turned towards +y."""
    ears = {"left_ear": (1.0, 0.1, 1.6), "right_ear": (1.0, -0.1, 1.6)}
    facing = {**ears, "nose": (0.9, 0.0, 1.6)}
    head = model.head_position(facing)
    assert model.nose_tip(facing, head) == pytest.approx([1.0 - model.HEAD_RADIUS, 0.0, 1.6])
    turned = {"left_ear": (0.9, 0.0, 1.6), "right_ear": (1.1, 0.0, 1.6), "nose": (1.0, 0.1, 1.6)}
    tip = model.nose_tip(turned, model.head_position(turned))
    assert tip[1] == pytest.approx(model.HEAD_RADIUS)
    assert model.nose_tip({"nose": (1.0, 0.0, 1.6)}, np.array([1.0, 0.0, 1.6])) is None


def test_label_goes_above_the_highest_keypoint() -> None:
    keypoints = standing_person(wave_phase=0.0)
    assert model.above_head(keypoints, 0.3) == pytest.approx([*keypoints["left_wrist"][:2], 1.75 + 0.3])


def test_people_keep_their_colour_and_get_distinct_ones() -> None:
    colours = model.PersonColours()
    first, second = colours("3"), colours("9")
    assert first != second
    assert colours("3") == first


def test_label_names_the_person_their_curiosity_and_observation() -> None:
    person = frame(1.0, waving=True).people[0]
    label = model.person_label(person, of_interest=True)
    assert label.startswith("★ 7")
    assert "0.80" in label and "0.72" in label
    assert "raised_hands 1 · close · gaze · waving · static" in label
    assert not model.person_label(person, of_interest=False).startswith("★")
    assert model.observation_text("nobody") == "nobody"


def test_curiosity_history_keeps_the_window_and_marks_absence_with_nan() -> None:
    history = model.CuriosityHistory(window=10.0)
    history.add(0.0, frame(0.0, waving=False, person="a").people)
    history.add(5.0, (*frame(5.0, waving=True, person="a").people, *frame(5.0, False, person="b").people))
    history.add(12.0, frame(12.0, waving=False, person="b").people)
    times, values = history.series()
    assert times.tolist() == [5.0, 12.0]
    assert list(values) == ["a", "b"]
    assert values["a"][0] == pytest.approx(0.72) and math.isnan(values["a"][1])
    assert values["b"].tolist() == pytest.approx([0.18, 0.18])


def test_curiosity_history_starts_over_when_time_goes_back() -> None:
    history = model.CuriosityHistory()
    history.add(30.0, frame(30.0, waving=False).people)
    history.add(1.0, frame(1.0, waving=False).people)
    assert history.series()[0].tolist() == [1.0]


def test_next_states_are_counted_over_observations_with_stochastic_rows() -> None:
    greet = DATABASE["transitions"]["greet"]
    assert model.next_state_counts(greet) == {"read_book": 2, "grumble": 1, "greet": 1}
    assert model.next_state_counts({WAVING: {"a": 1.0, "b": 0.0}, PASSING: "a"}) == {"a": 2}


def test_graph_highlights_the_current_state_and_the_edge_taken() -> None:
    table = model.graph_markdown(DATABASE, current="greet", previous="read_book")
    rows = {line.split("|")[2].strip(): line for line in table.splitlines()[2:]}
    assert rows["**greet** ← from read_book"].startswith("| ▶ |")
    assert "read_book (initial)" in rows
    assert sum(line.startswith("| ▶") for line in table.splitlines()) == 1
    assert "greet (1)" in rows["read_book (initial)"]


def test_decision_text_gives_the_transition_and_its_reason() -> None:
    text = model.decision_markdown(decision(4.0, "read_book", "greet", "wave_hand_big", "smile"))
    assert "read_book → greet" in text
    assert "person 7 waves from close by" in text
    assert "wave_hand_big" in text
    assert model.decision_markdown(None) == "*No decision yet.*"


def test_a_rest_face_after_the_decision_is_the_last_face_the_text_names() -> None:
    event = decision(4.0, "read_book", "greet", "wave_hand_big", "smile")
    text = model.decision_markdown(event, (9.5, "neutral"))
    assert text.startswith(model.decision_markdown(event))
    assert text.endswith("**At 9.5 s** the robot went to rest, face `neutral` (no decision).")


def test_status_shows_each_alert_only_when_there_is_one() -> None:
    quiet = model.status_markdown(model.Status("Scrooge", "sim:cafe", "read_book", "`read_book`", 1.0))
    assert "⚠" not in quiet and "**State** `read_book`" in quiet
    alerts = ("3.0 s: watchdog lost", "3.6 s: watchdog resumed")
    loud = model.status_markdown(model.Status("Scrooge", "sim:cafe", "idle", None, 4.0, alerts))
    assert loud.count("⚠") == 2 and "⚠ 3.0 s: watchdog lost" in loud


def test_plot_axis_tops_at_one_or_the_largest_value_rounded_up() -> None:
    assert model.plot_top([np.array([0.2, math.nan]), np.array([math.nan])]) == 1.0
    assert model.plot_top([np.array([0.2, 1.3]), np.array([math.nan, 0.1])]) == 1.5
    assert model.plot_top([]) == 1.0


def test_no_two_people_colours_look_alike() -> None:
    hues = [colorsys.rgb_to_hsv(*(c / 255 for c in colour))[0] * 360 for colour in model.PALETTE]
    apart = [min(abs(a - b), 360 - abs(a - b)) for i, a in enumerate(hues) for b in hues[i + 1 :]]
    assert min(apart) >= 30


def test_the_reason_wraps_its_observation_as_words() -> None:
    event = decision(4.0, "read_book", "greet", "wave_hand_big", "smile")
    event = replace(event, reason=f"observation changed: person 7, {event.observation} → greet")
    text = model.decision_markdown(event)
    assert event.observation not in text and "raised_hands 1 · close · gaze · waving · static → greet" in text


def test_a_looping_source_explains_its_round_prefix() -> None:
    looping = model.status_markdown(model.Status("Minion", "loop:sim:cafe"))
    assert "`1.gus` is gus on its second pass" in looping
    assert "second pass" not in model.status_markdown(model.Status("Minion", "sim:cafe"))
