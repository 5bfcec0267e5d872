"""Save and load a learned switching function as JSON, by names, so knowledge carries over
between sessions (``gisynth learn --save-model / --load-model``)."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np

from gisynth.errors import LearnError, Location
from gisynth.files import write_atomic
from gisynth.learn.hypothesis import Hypothesis
from gisynth.spec.source import read_json

MODEL_VERSION = 1


def model_json(hypothesis: Hypothesis, switching: np.ndarray, spec_name: str | None) -> str:
    """The switched-on moves of A2^(i) as ``[state, action]`` pairs, in table order."""
    env = hypothesis.environment
    pairs = [[env.states[u], env.actions[b]] for u, b in zip(*np.nonzero(switching))]
    document = {"version": MODEL_VERSION, "spec": spec_name, "class": hypothesis.acceptor.language_class, "k": hypothesis.k,
                "alphabet": [a for i, a in enumerate(env.actions) if i != env.silent],
                "switched_on": pairs}
    return json.dumps(document, indent=2, ensure_ascii=False) + "\n"


def save_model(path: Path, hypothesis: Hypothesis, switching: np.ndarray, spec_name: str | None) -> None:
    write_atomic(path, model_json(hypothesis, switching, spec_name))


def load_model(path: Path, hypothesis: Hypothesis) -> np.ndarray:
    """The switching function saved at ``path``, checked against this hypothesis.

    Raises
    ------
    LearnError
        If the file is missing, not a model, or made for another k or alphabet.
    """
    where = Location(Path(path))
    document = read_json(path, "model file", LearnError)
    env = hypothesis.environment
    if not isinstance(document, dict) or document.get("version") != MODEL_VERSION:
        raise LearnError(f"not a gisynth model (version {MODEL_VERSION} expected)", where)
    alphabet = [a for i, a in enumerate(env.actions) if i != env.silent]
    language_class = hypothesis.acceptor.language_class
    if (document.get("class", "sl") != language_class or document.get("k") != hypothesis.k
            or document.get("alphabet") != alphabet):
        raise LearnError(f"model is for class {document.get('class', 'sl')}, k={document.get('k')!r} over "
                         f"{document.get('alphabet')!r}; this game needs class {language_class}, k={hypothesis.k} "
                         f"over {alphabet}", where)
    pairs = document.get("switched_on", [])
    if not isinstance(pairs, list):
        raise LearnError("switched_on must be a list of [state, action] pairs", where)
    switching = hypothesis.static_switching()
    state_index = {q: i for i, q in enumerate(env.states)}
    action_index = {a: i for i, a in enumerate(env.actions)}
    for n, pair in enumerate(pairs):
        if (not isinstance(pair, list) or len(pair) != 2 or not all(isinstance(x, str) for x in pair)
                or pair[0] not in state_index or pair[1] not in action_index):
            raise LearnError(f"switched_on[{n}]: {pair!r} is not a [state, action] of this hypothesis", where)
        switching[state_index[pair[0]], action_index[pair[1]]] = True
    return switching
