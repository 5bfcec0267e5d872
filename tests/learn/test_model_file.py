"""Model files as hostile input: wrong JSON types, nesting and sizes are one located error."""

import json

import pytest
from conftest import DOOR_SPECS

import gisynth
from gisynth.learn.experiment import prepare
from gisynth.learn.model_file import load_model, model_json


@pytest.fixture(scope="module")
def hypothesis():
    return prepare(gisynth.load_spec(DOOR_SPECS / "opposite.yaml")).hypothesis


@pytest.mark.parametrize("change, message", [
    (lambda d: d.__setitem__("switched_on", {"a": 1}), "switched_on must be a list"),
    (lambda d: d.__setitem__("switched_on", [[["x"], "y"]]), r"switched_on\[0\]: \[\['x'\], 'y'\] is not a \[state, action\]"),
    (lambda d: d.__setitem__("switched_on", [7]), r"switched_on\[0\]: 7 is not"),
    (lambda d: d.__setitem__("k", [1]), r"model is for class sl, k=\[1\]"),
    (lambda d: d.__setitem__("alphabet", {"a": []}), r"model is for class sl, k=.* over \{'a': \[\]\}"),
])
def test_fields_of_the_wrong_type_are_refused(tmp_path, hypothesis, change, message):
    document = json.loads(model_json(hypothesis, hypothesis.static_switching(), "door"))
    change(document)
    path = tmp_path / "model.json"
    path.write_text(json.dumps(document))
    with pytest.raises(gisynth.LearnError, match=message):
        load_model(path, hypothesis)


@pytest.mark.parametrize("content, message", [
    (b"[" * 5000 + b"]" * 5000, r"model.json:1:65: arrays and objects nested more than 64 deep"),
    (b'{"k": ' + b"9" * 5000 + b"}", r"model.json:1:7: integer of more than 18 digits"),
    (b'{"k": "\xc3"}', r"model.json:1:8: not UTF-8 text"),
])
def test_hostile_model_files_are_located(tmp_path, hypothesis, content, message):
    path = tmp_path / "model.json"
    path.write_bytes(content)
    with pytest.raises(gisynth.LearnError, match=message):
        load_model(path, hypothesis)
