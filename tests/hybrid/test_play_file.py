"""Play files as hostile input: the one reader, nesting, encoding, unknown players."""

import json

import pytest
from test_hybrid_play import WORLD, opposite_report

from gisynth.hybrid.play import PlayError, load_play, plan_from_report


@pytest.mark.parametrize("content, message", [
    (b"[" * 10000 + b"]" * 10000, r"play.json:1:65: arrays and objects nested more than 64 deep"),
    (b'{"start": \xff}', r"play.json:1:11: not UTF-8 text"),
    (b'{"start": 1' + b"0" * 5000 + b"}", r"play.json:1:11: integer of more than 18 digits"),
    (b'{"start":\n  }', r"play.json:2:3: not valid JSON"),
])
def test_bad_play_files_are_one_located_error(tmp_path, content, message):
    path = tmp_path / "play.json"
    path.write_bytes(content)
    with pytest.raises(PlayError, match=message):
        load_play(path, WORLD)


def test_a_step_of_an_unknown_player_is_refused_not_skipped():
    report = opposite_report()
    report["play"][2]["player"] = 3
    with pytest.raises(PlayError, match=r"^play\[2\]\.player: unknown player 3 \(1 is the agent, 2 the environment\)$"):
        plan_from_report(report, WORLD)


def test_a_play_file_that_is_a_folder(tmp_path):
    with pytest.raises(PlayError, match="is a folder"):
        load_play(tmp_path, WORLD)
    (tmp_path / "ok.json").write_text(json.dumps(opposite_report()))
    assert load_play(tmp_path / "ok.json", WORLD).moves == ("4", "2", "1", "3")
