"""``gisynth learn``: repeated games of a learning, a non-learning and an all-knowing agent."""

from __future__ import annotations

from enum import Enum
from pathlib import Path
from typing import Annotated

import typer

from gisynth.cli.app import app, console, err_console, progress, quiet, read_spec, user_errors
from gisynth.cli.outputs import write_each
from gisynth.cli.solve import BackendChoice, BackendOption, explicit_only
from gisynth.errors import in_file
from gisynth.limits import DEFAULT_MAX_STATES, DEFAULT_MAX_TURNS_PER_GAME


# Spelled out for the type checker (an Enum built from a tuple has no members it can see); the
# values are learn.outcomes' AGENTS, ADVERSARIES and NO_LEARNING, which tests/cli checks they match.
class AgentChoice(str, Enum):
    learning = "learning"
    no_learning = "no-learning"
    full_knowledge = "full-knowledge"
    all = "all"


class AdversaryChoice(str, Enum):
    optimal = "optimal"
    counter = "counter"
    random = "random"
    static = "static"


class HypothesisChoice(str, Enum):
    static = "static"
    full = "full"


class ClassChoice(str, Enum):
    sl = "sl"
    sp = "sp"
    tsl = "tsl"


class NoLearningChoice(str, Enum):
    replan = "replan"
    blind = "blind"


@app.command()
def learn(
    spec: Annotated[Path | None, typer.Argument(help="Game spec (YAML, '-' for stdin) with an adversary class; default: the built-in door-robot Opposite game.")] = None,
    games: Annotated[int, typer.Option(help="Games per agent (and per seed).", min=1)] = 300,
    seed: Annotated[int, typer.Option(help="Seed of the random choices (starts and ties).", min=0)] = 0,
    repeat: Annotated[int, typer.Option(help="Run seeds SEED .. SEED+REPEAT-1 and report medians.", min=1)] = 1,
    agent: Annotated[AgentChoice, typer.Option(help="Which agent plays.")] = AgentChoice("all"),
    adversary: Annotated[AdversaryChoice, typer.Option(help="How the adversary plays the true game: optimal (delays, as in the paper), counter (the counter-strategy of export counterstrategy where it wins), random or static.")] = AdversaryChoice("optimal"),
    initial_hypothesis: Annotated[HypothesisChoice, typer.Option(help="The learner's first hypothesis: static (only epsilon, as in the paper) or full (everything switched on).")] = HypothesisChoice("static"),
    max_turns_per_game: Annotated[int, typer.Option(help="Cut a game after this many turns (both players).", min=1)] = DEFAULT_MAX_TURNS_PER_GAME,
    max_turns: Annotated[int | None, typer.Option(help="Stop an agent's session after this many turns in all.", min=1)] = None,
    json_out: Annotated[Path | None, typer.Option("--json", help="Write the report as JSON ('-' for stdout).")] = None,
    csv_out: Annotated[Path | None, typer.Option("--csv", help="Write one row per game as CSV.")] = None,
    plot: Annotated[Path | None, typer.Option(help="Draw the convergence curve (PNG, SVG or PDF, as the extension says).")] = None,
    html_out: Annotated[Path | None, typer.Option("--html", help="Write the session as a page (gisynth view's, with the wins and the factors learned).")] = None,
    save_model: Annotated[Path | None, typer.Option(help="Write the learned switching function (JSON; needs the learning agent).")] = None,
    load_model: Annotated[Path | None, typer.Option(help="Start the learner from a saved switching function.")] = None,
    max_states: Annotated[int, typer.Option(help="Refuse games with more reachable states.", min=1)] = DEFAULT_MAX_STATES,
    language_class: Annotated[ClassChoice | None, typer.Option("--class", help="The class the agent assumes (overrides adversary.class).")] = None,
    k: Annotated[int | None, typer.Option("--k", help="The k the agent assumes (overrides adversary.k).", min=1, max=12)] = None,
    tier: Annotated[str | None, typer.Option(help="The tier of a tsl class, comma-separated (overrides adversary.tier).")] = None,
    no_learning: Annotated[NoLearningChoice, typer.Option(help="The non-learning agent: replan (tracks the adversary, replans on the static model) or blind (keeps its initial plan).")] = NoLearningChoice("replan"),
    backend: BackendOption = BackendChoice.auto,
) -> None:
    """Play repeated games and compare how often each agent wins (the paper's Sec. VI-B)."""
    from gisynth.errors import LearnError, Location
    from gisynth.files import write_atomic
    from gisynth.learn.experiment import Experiment, assumption_warnings, check_policy, prepare
    from gisynth.learn.learned_tier import needs_tier
    from gisynth.learn.model_file import load_model as read_model
    from gisynth.learn.model_file import save_model as write_model
    from gisynth.learn.outcomes import AGENTS
    from gisynth.report.figures import plot_format
    from gisynth.report.learning import (
        learning_csv,
        learning_json,
        plot_convergence,
        show_learning,
    )
    from gisynth.view.learning import FactorLog, learning_data, trace
    from gisynth.view.page import spec_page

    agents = AGENTS if agent.value == "all" else (agent.value,)
    with user_errors():
        explicit_only("learn", backend)
        if save_model is not None and "learning" not in agents:
            raise LearnError(f"--agent {agent.value} learns nothing to save (use --agent learning or all)",
                             Location(path="--save-model"))
        if plot is not None:
            plot_format(plot)
        loaded = read_spec(spec)
    with user_errors(), in_file(loaded.source.file):
        tiers = tuple(t.strip() for t in tier.split(",") if t.strip()) if tier is not None else None
        setup = prepare(loaded, max_states, language_class.value if language_class else None, k, tiers)
        check_policy(loaded, setup, adversary.value, no_learning.value if agent.value in ("no-learning", "all") else "replan")
        for warning in assumption_warnings(loaded, language_class.value if language_class else None, k, tiers):
            err_console.print(warning, markup=False, emoji=False)
        hypothesis = setup.hypothesis
        given = next((name for name, used in (("--load-model", load_model is not None), ("--save-model", save_model is not None),
                                              ("--initial-hypothesis full", initial_hypothesis.value == "full")) if used), None)
        if setup.tier_games is not None and given is not None:
            raise needs_tier(loaded, given)
        if load_model is not None:
            initial = read_model(load_model, hypothesis)
        elif initial_hypothesis.value == "full":
            initial = hypothesis.full_switching()
        else:
            initial = None
    experiments: list[Experiment] = []
    logs: list[FactorLog] = []
    silent = quiet() or (json_out is not None and str(json_out) == "-")
    try:
        with progress("playing", total=games * len(agents) * repeat) as advance:
            for offset in range(repeat):
                experiment = Experiment(setup, agents, seed + offset, adversary.value, max_turns_per_game, initial,
                                        no_learning.value)
                experiments.append(experiment)
                logs.append(trace(experiment))
                experiment.run(games, max_turns,
                               on_game=lambda who, n, outcome: advance(1, f"seed {seed + offset}: {who}"))
    except KeyboardInterrupt:
        experiments[-1].interrupted = True
    reports = [e.report() for e in experiments]
    learned = experiments[-1].learned

    def write_learned(path: Path) -> None:
        assert learned is not None  # save_model is dropped when nothing was learned
        write_model(path, hypothesis, learned, loaded.name)

    write_each([
        (save_model if learned is not None else None, write_learned),
        (csv_out, lambda path: write_atomic(path, learning_csv(reports))),
        (plot, lambda path: plot_convergence(reports, path)),
        (json_out, lambda path: write_atomic(path, learning_json(reports, loaded.name))),
        (html_out, lambda path: write_atomic(path, spec_page(loaded, learning=learning_data(list(zip(experiments, logs))),
                                                             max_states=max_states))),
    ])
    if not silent:
        show_learning(console, reports)
    if reports[-1].interrupted:
        raise typer.Exit(130)
