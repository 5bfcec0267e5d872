"""Cells of a sweep: one learning session each, crossed from a plan, and how a worker runs one.

Stage: ``Plan`` -> ``Cell`` list (in the driver: globs expanded, specs read and checked, each
objective laid over each spec and validated) -> ``CellResult`` (on a worker). A cell carries its
spec's text, so a worker on another machine needs gisynth, not the plan's files (a spec's HOA
task file is still read from its path). A cell runs exactly what ``gisynth learn --agent A
--seed S`` runs for that agent: ``learn.experiment.Experiment`` on a ``LearningSetup``.

Each worker process keeps the setups it built (true game, attractor, G^(0)), keyed by the spec's
content hash and the options that change the games, so a spec is compiled once per worker.
"""

from __future__ import annotations

import glob
import hashlib
import json
import os
import threading
import time
from collections import OrderedDict
from dataclasses import dataclass, replace
from pathlib import Path
from typing import Any, TypeVar

from pydantic import ValidationError

from gisynth.automata.adversary import true_environment
from gisynth.automata.model import Model, build_model
from gisynth.errors import GisynthError, LearnError, Location, SpecError
from gisynth.game.true_game import compile_game
from gisynth.learn.experiment import Experiment, LearningSetup
from gisynth.learn.hypothesis import build_hypothesis
from gisynth.learn.learned_tier import tier_games_for
from gisynth.learn.objective import solve_truth
from gisynth.spec.input_files import read_input
from gisynth.spec.load import spec_from_data
from gisynth.spec.marks import SpecPath
from gisynth.spec.models import AdversarySpec, Spec
from gisynth.spec.source import SourceMap, parse_yaml
from gisynth.sweep.plan import Plan


@dataclass(frozen=True)
class SpecSource:
    """A spec file as the sweep read it: its path, the name shown in results, text and hash."""

    path: Path
    name: str
    text: str
    sha256: str


@dataclass(frozen=True)
class Cell:
    """One learning session. ``where`` locates, in the plan, the values this cell took from it
    (axis -> Location), so that a cell's error points at the line that asked for it."""

    index: int
    spec: SpecSource
    objective: str  # canonical JSON of the mapping laid over the spec's task
    language_class: str | None  # as the plan asks (None: the spec's)
    k: int | None
    effective_class: str | None  # what the session assumes (shown in results)
    effective_k: int | None
    initial_hypothesis: str
    adversary: str
    games: int
    max_turns_per_game: int
    max_turns: int | None
    seed: int
    agent: str
    max_states: int
    where: tuple[tuple[str, Location], ...] = ()

    def locate(self, axis: str) -> Location:
        return dict(self.where)[axis]


@dataclass(frozen=True)
class CellResult:
    """What a worker sends back: the session's counts (``AgentReport`` fields) or an error."""

    index: int
    counts: dict[str, int | None] | None
    error: str | None
    seconds: float


def _resolve(pattern: str, plan_dir: Path, where: Location) -> list[Path]:
    if glob.has_magic(pattern):
        found = sorted(Path(p) for p in glob.glob(os.path.join(plan_dir, pattern)) if os.path.isfile(p))
        if not found:
            raise SpecError(f"{pattern!r} matches no file", where)
        return found
    path = plan_dir / pattern
    if not os.path.isfile(path):  # os.path: a name too long for the file system is no file, not a crash
        raise SpecError(f"no such spec file: {pattern}", where)
    return [path]


def read_spec_sources(plan: Plan, source: SourceMap) -> list[tuple[SpecSource, Location]]:
    """The plan's spec files (globs expanded, sorted, each file once), relative to the plan."""
    plan_dir = (source.file or Path("plan.yaml")).resolve().parent
    seen: dict[Path, tuple[SpecSource, Location]] = {}
    for i, pattern in enumerate(plan.specs):
        where = source.locate(("specs", i))
        for path in _resolve(pattern, plan_dir, where):
            path = path.resolve()
            if path not in seen:
                text = read_input(path)
                name = Path(os.path.relpath(path, plan_dir)).as_posix()
                seen[path] = (SpecSource(path, name, text, hashlib.sha256(text.encode()).hexdigest()), where)
    return list(seen.values())


def overlay_task(data: Any, objective: dict[str, Any]) -> Any:
    """The spec data with ``objective`` laid over its task section (null removes a key)."""
    if not objective or not isinstance(data, dict):
        return data
    task = dict(data.get("task") or {})
    for key, value in objective.items():
        if value is None:
            task.pop(key, None)
        else:
            task[key] = value
    return {**data, "task": task}


def load_cell_spec(spec: SpecSource, objective: str) -> Spec:
    """The spec of a cell: the file's text with the cell's objective laid over its task."""
    data, source = parse_yaml(spec.text, spec.path)
    return spec_from_data(overlay_task(data, json.loads(objective)), source)


def canonical(value: Any) -> str:
    """JSON with sorted keys and no spaces: one spelling per value (cell keys, result columns)."""
    return json.dumps(value, sort_keys=True, separators=(",", ":"), ensure_ascii=False)


def expand(plan: Plan, source: SourceMap) -> list[Cell]:
    """Every cell of the plan, in a fixed order: spec, objective, class, k, initial hypothesis,
    adversary, games, turn limits, seed, agent (the last varies fastest).

    Raises
    ------
    SpecError
        For a spec pattern that matches nothing, a spec that does not load, or an objective
        that makes a spec invalid (located at the objective in the plan).
    """
    cells: list[Cell] = []
    loc = source.locate
    for spec, spec_where in read_spec_sources(plan, source):
        load_cell_spec(spec, "{}")  # the spec's own errors, located in the spec
        for i, objective in enumerate(plan.objectives):
            key = canonical(objective)
            try:
                loaded = load_cell_spec(spec, key)
            except SpecError as error:
                raise SpecError(f"laid over {spec.name}: {error.message}", loc(("objectives", i)), error.hint) from None
            adversary = loaded.adversary
            for c, language_class in enumerate(plan.classes):
                for j, k in enumerate(plan.k):
                    where = (("specs", spec_where), ("objectives", loc(("objectives", i))),
                             ("classes", loc(("classes", c))), ("k", loc(("k", j))))
                    cells.extend(_cross(plan, len(cells), spec, key, language_class, k, adversary, where))
    return cells


def _cross(plan: Plan, start: int, spec: SpecSource, objective: str, language_class: str | None, k: int | None,
           adversary: AdversarySpec | None, where: tuple[tuple[str, Location], ...]) -> list[Cell]:
    """The cells of one (spec, objective, class, k): the remaining axes crossed."""
    effective_class = language_class or (adversary.language_class if adversary else None)
    effective_k = k if k is not None else (adversary.k if adversary else None)
    out: list[Cell] = []
    for initial in plan.initial_hypotheses:
        for opponent in plan.adversaries:
            for games in plan.games:
                for per_game in plan.max_turns_per_game:
                    for total in plan.max_turns:
                        for seed in plan.seed_values:
                            for agent in plan.agents:
                                out.append(Cell(start + len(out), spec, objective, language_class, k,
                                                effective_class, effective_k, initial, opponent, games,
                                                per_game, total, seed, agent, plan.max_states, where))
    return out


class SetupCache:
    """The setups one worker process built, most recently used last (a few kept)."""

    def __init__(self, size: int = 8):
        self.size = size
        self.builds = 0  # how many true games were compiled (tests check: once per spec)
        self._models: OrderedDict[tuple[str, str, int], tuple[Model, Any, Any]] = OrderedDict()
        self._setups: OrderedDict[tuple[str, str, int, str | None, int | None], LearningSetup | GisynthError] = OrderedDict()
        self._lock = threading.Lock()  # a Dask worker may run several threads

    def setup(self, cell: Cell) -> LearningSetup:
        """The cell's setup, built on first use; an error building it is kept and raised again."""
        key = (cell.spec.sha256, cell.objective, cell.max_states, cell.language_class, cell.k)
        with self._lock:
            if key not in self._setups:
                try:
                    self._setups[key] = self._build(cell)
                except GisynthError as error:  # the same for every cell of this key
                    self._setups[key] = error
                _trim(self._setups, self.size)
            self._setups.move_to_end(key)
            found = self._setups[key]
        if isinstance(found, GisynthError):
            raise found
        return found

    def _build(self, cell: Cell) -> LearningSetup:
        game_key = (cell.spec.sha256, cell.objective, cell.max_states)
        if game_key not in self._models:
            model = build_model(load_cell_spec(cell.spec, cell.objective))
            game = compile_game(model, cell.max_states)
            self._models[game_key] = (model, game, solve_truth(game, model.task.condition(), model.spec.task.dead_ends))
            self.builds += 1
            _trim(self._models, self.size)
        model, game, (region, outcome) = self._models[game_key]
        truth = true_environment(model.spec, model.environment)  # the spec's rule, as learn's prepare reads it
        classed = _with_class(model, cell)
        hypothesis = build_hypothesis(classed, truth, k=cell.k, max_states=cell.max_states)
        return LearningSetup(model.spec, game, region, hypothesis, outcome,
                             tier_games_for(classed, truth, hypothesis, None, cell.max_states))


_Key = TypeVar("_Key")
_Value = TypeVar("_Value")


def _trim(cache: OrderedDict[_Key, _Value], size: int) -> None:
    while len(cache) > size:
        cache.popitem(last=False)


class _PlanOverrides(SourceMap):
    """A spec's source map that places the adversary values a plan overrode at the plan's lines."""

    overrides: dict[SpecPath, Location]

    def __init__(self, spec_source: SourceMap, overrides: dict[SpecPath, Location]):
        super().__init__(spec_source.file, spec_source.text)
        object.__setattr__(self, "overrides", overrides)

    def locate(self, loc: tuple[str | int, ...]) -> Location:
        return self.overrides.get(tuple(loc)) or super().locate(loc)


def _with_class(model: Model, cell: Cell) -> Model:
    """The model whose spec declares the plan's class (the learner reads the class from the spec)."""
    language_class, k = cell.language_class, cell.k
    if language_class is None:
        return model
    spec = model.spec
    data = spec.adversary.model_dump(by_alias=True, exclude_none=True) if spec.adversary else {}
    data["class"] = language_class
    if k is not None:
        data["k"] = k
    if "k" not in data:
        raise LearnError(f"class {language_class} needs a k: give the plan's k or the spec's adversary.k",
                         cell.locate("classes"))
    try:
        adversary = AdversarySpec.model_validate(data)
    except ValidationError as exc:
        message = exc.errors()[0]["msg"].removeprefix("Value error, ")
        raise LearnError(f"class {language_class} on {cell.spec.name}: {message}", cell.locate("classes")) from None
    overridden = spec.model_copy(update={"adversary": adversary})
    overridden._source = _PlanOverrides(spec.source, {("adversary", "class"): cell.locate("classes"),
                                                      ("adversary", "k"): cell.locate("k")})
    return replace(model, spec=overridden)


_CACHE = SetupCache()
COUNTS = ("games", "wins", "resigned", "timeouts", "turns", "winning_starts", "wins_from_winning_starts",
          "identified_at_turn", "identified_at_game", "solves", "over_general")


def run_cell(cell: Cell, cache: SetupCache | None = None) -> CellResult:
    """Run one cell as ``gisynth learn`` runs that agent; a ``GisynthError`` becomes the cell's
    error, located in the plan when the error itself has no place."""
    cache = cache or _CACHE
    started = time.perf_counter()
    try:
        setup = cache.setup(cell)
        initial = setup.hypothesis.full_switching() if cell.initial_hypothesis == "full" else None
        experiment = Experiment(setup, agents=(cell.agent,), seed=cell.seed, adversary=cell.adversary,
                                max_turns_per_game=cell.max_turns_per_game, initial_switching=initial)
        report = experiment.run(cell.games, cell.max_turns).agents[cell.agent]
    except GisynthError as error:
        if error.location.file is None:
            error = type(error)(error.message, _fallback_location(cell), error.hint)
        return CellResult(cell.index, None, error.diagnostic(), time.perf_counter() - started)
    counts = {name: getattr(report, name) for name in COUNTS}
    return CellResult(cell.index, counts, None, time.perf_counter() - started)


def _fallback_location(cell: Cell) -> Location:
    """The plan value most likely to blame: k, then class, then the objective, if the plan set
    them; else the spec entry."""
    if cell.k is not None:
        return cell.locate("k")
    if cell.language_class is not None:
        return cell.locate("classes")
    if cell.objective != "{}":
        return cell.locate("objectives")
    return cell.locate("specs")
