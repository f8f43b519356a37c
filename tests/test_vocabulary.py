import json
from pathlib import Path

import pytest

from masquerade.cli import main
from masquerade.io import InputError
from masquerade.vocabulary import (
    NOBODY,
    Cue,
    Factor,
    Observation,
    Vocabulary,
    default_vocabulary,
    load_vocabulary,
)


def test_default_vocabulary_is_the_papers():
    vocab = default_vocabulary()
    assert len(vocab.motion_names) == 13
    assert len(vocab.face_names) == 12
    assert len(vocab.observations) == 72
    assert vocab.observation_keys[-1] == "nobody"
    assert "cross_arms" in vocab.motion_names and "nod_head" in vocab.face_names
    assert vocab.factor_values["raised_hands"] == ("0", "1", "2")


def test_observation_key_round_trip():
    vocab = default_vocabulary()
    obs = vocab.observation(
        raised_hands=2, distance="close", gaze="gaze", hand_velocity="waving", approaching="leave"
    )
    assert obs.key == "raised_hands=2;distance=close;gaze=gaze;hand_velocity=waving;approaching=leave"
    assert Observation.parse(obs.key) == obs
    assert obs.get("distance") == "close"
    assert Observation.parse("nobody") is NOBODY and NOBODY.is_nobody
    assert all(Observation.parse(o.key) == o for o in vocab.observations)


def test_observation_rejects_values_outside_the_vocabulary():
    vocab = default_vocabulary()
    with pytest.raises(ValueError, match="distance='near' is not one of: close, far"):
        vocab.observation(
            raised_hands=0, distance="near", gaze="gaze", hand_velocity="waving", approaching="static"
        )
    with pytest.raises(ValueError, match="missing"):
        vocab.observation(raised_hands=0)
    with pytest.raises(ValueError, match="not name=value"):
        Observation.parse("raised_hands")


def test_vocabulary_json_command(capsys):
    with pytest.raises(SystemExit) as exit_info:
        main(["vocabulary", "--json"])
    assert exit_info.value.code == 0
    summary = json.loads(capsys.readouterr().out)
    assert len(summary["motions"]) == 13 and len(summary["faces"]) == 12
    assert len(summary["observations"]) == 73 and summary["observations"][-1] == "nobody"
    assert summary["factors"]["approaching"] == ["approach", "static", "leave"]


def test_user_vocabulary(tmp_path: Path):
    path = tmp_path / "tiny.yaml"
    path.write_text(
        "name: tiny\nmotions: [{name: nod, description: nod}]\nfaces: [{name: happy, description: happy}]\n"
        "factors: [{name: near, description: near or not, values: [yes_near, no_near]}]\n"
    )
    vocab = load_vocabulary(path)
    assert vocab.observation_keys == ("near=yes_near", "near=no_near", "nobody")
    assert vocab.sha256 != default_vocabulary().sha256


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("name: x\nmotions: []\nfaces: [{name: a, description: a}]\nfactors: []\n", "motions"),
        (
            "name: x\nmotions: [{name: a, description: a}, {name: a, description: b}]\n"
            "faces: [{name: a, description: a}]\nfactors: [{name: f, description: f, values: [p, q]}]\n",
            "motion 'a' appears twice",
        ),
        (
            "name: x\nmotions: [{name: a, description: a}]\nfaces: [{name: a, description: a}]\n"
            "factors: [{name: f, description: f, values: [p]}]\n",
            "factors.0.values",
        ),
        ("name: x\nmotions: [{name: 'bad name', description: a}]\n", "motions.0.name"),
        ("name: [unclosed\n", "invalid YAML"),
    ],
)
def test_bad_vocabulary_names_the_field(tmp_path: Path, text: str, message: str):
    path = tmp_path / "bad.yaml"
    path.write_text(text)
    with pytest.raises(InputError, match=message) as error:
        load_vocabulary(path)
    assert str(path) in str(error.value)


def test_bad_vocabulary_from_the_cli_exits_1_with_one_message(tmp_path: Path, capsys):
    path = tmp_path / "bad.yaml"
    path.write_text("name: x\n")
    with pytest.raises(SystemExit) as exit_info:
        main(["vocabulary", "--file", str(path)])
    assert exit_info.value.code == 1
    err = capsys.readouterr().err
    assert "bad.yaml: motions: Field required" in err and "Traceback" not in err


def test_waving_without_a_raised_hand_is_impossible_and_reads_as_not_waving():
    vocab = default_vocabulary()
    impossible = vocab.stand_ins
    assert len(impossible) == 12 and len(vocab.possible_keys) == 61 and vocab.possible_keys[-1] == "nobody"
    for key, stand_in in impossible.items():
        observation = Observation.parse(key)
        assert observation.get("raised_hands") == "0" and observation.get("hand_velocity") == "waving"
        assert stand_in == key.replace("hand_velocity=waving", "hand_velocity=not_waving")
        assert "raised hand" in (vocab.impossible_reason(key) or "")
    assert vocab.impossible_reason(impossible[next(iter(impossible))]) is None
    waving_one_hand = "raised_hands=1;distance=far;gaze=gaze;hand_velocity=waving;approaching=static"
    assert waving_one_hand in vocab.possible_keys
    assert vocab.describe(waving_one_hand) == (
        "someone with one hand raised to head height, far away, looking at you, waving a raised hand,"
        " standing still"
    )
    assert vocab.describe("nobody") == "nobody is there"


@pytest.mark.parametrize(
    ("impossible", "message"),
    [
        ("[{when: {near: maybe}, reason: r, read_as: {near: no_near}}]", "near=maybe is not in the factors"),
        ("[{when: {near: yes_near}, reason: r, read_as: {near: yes_near}}]", "which is impossible as well"),
    ],
)
def test_impossible_rules_are_checked(tmp_path: Path, impossible: str, message: str):
    path = tmp_path / "tiny.yaml"
    path.write_text(
        "name: tiny\nmotions: [{name: nod, description: nod}]\nfaces: [{name: happy, description: happy}]\n"
        "factors: [{name: near, description: near or not, values: [yes_near, no_near]}]\n"
        f"impossible: {impossible}\n"
    )
    with pytest.raises(InputError, match=message):
        load_vocabulary(path)


def test_a_value_without_wording_reads_as_its_factor():
    vocab = Vocabulary(
        name="tiny",
        motions=[Cue(name="nod", description="nod")],
        faces=[Cue(name="happy", description="happy")],
        factors=[Factor(name="near", description="how near", values=("yes", "no"), wording={"yes": "near"})],
    )
    assert vocab.describe("near=yes") == "someone near"
    assert vocab.describe("near=no") == "someone how near: no"


def test_a_row_over_the_possible_observations_is_completed_by_the_stand_ins():
    vocab = default_vocabulary()
    row = vocab.complete_row({key: index for index, key in enumerate(vocab.possible_keys)})
    assert list(row) == list(vocab.observation_keys)
    assert all(row[key] == row[stand_in] for key, stand_in in vocab.stand_ins.items())
