import json
from pathlib import Path

import pytest

from masquerade.cli import main
from masquerade.io import InputError
from masquerade.vocabulary import NOBODY, Observation, default_vocabulary, load_vocabulary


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
