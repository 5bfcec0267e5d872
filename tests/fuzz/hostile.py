"""Seeded generator of hostile command lines for the fuzz test: every file input of every command
(specs, HOA task files, worlds, word files, model files, play files), option values and special
files, each case mutated from a valid input or built to hurt (deep nesting, huge numbers,
control characters, alias bombs, FIFOs).

A ``Case`` is the argument list plus the files it needs; ``make_case(rng, seeds, folder)`` writes
them into ``folder``. Everything follows from the ``random.Random`` given, so a failing case is
reproduced from its seed and index.
"""

from __future__ import annotations

import copy
import json
import os
import random
from dataclasses import dataclass, field
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]

# Snippets that have broken parsers somewhere: nesting, sizes, characters, YAML and HOA syntax.
HOSTILE_SNIPPETS = [
    "\x00", "\x07", "\x1b", "\u2028", "\x85", "\x0b", "\x0c", "\ufeff", "\r", "\t", "λ", "⋊", "⋉", "\\ud800",
    '"\\ud800"', "9" * 5000, "-" + "9" * 30, "1e400", ".nan", ".inf", "~", "null", "yes", "0x7fffffffffffffff",
    "[" * 3000, "{a: " * 200, "- " * 500, "&a [*a, *a]", "*undefined", "!!python/object/apply:os.system ['true']",
    "<<: {}", "---\n", "...\n", "%YAML 1.1\n", "? ", ": ", "'", '"', "#", "@", "|", ">", "!", "&", "*",
    "/*", "*/", "/* /* */", "States: 2000000000", "State: 1999999999", "Start: 0 & 1", "AP: 99999",
    "(" * 3000, "!" * 3000, " & ".join(["0"] * 3000), "Alias: @x @x", "--BODY--", "--END--", "--ABORT--",
    "\n" * 50, "a" * 300, "é" * 50, "\U0001f600",
]
HOSTILE_VALUES = ["-1", "0", "inf", "-inf", "nan", "1e400", "99999999999999999999999", "", "abc", "-", "3.5", "1e-300"]
JSON_VALUES: list = [None, True, 0, -1, 10**30, 1.5, "", "x", "\ud800", [], {}, [[[[[]]]]], {"a": {"b": {}}}, ["1", "2"]]


@dataclass
class Case:
    """One command line and the files it was given (their names appear in located errors)."""

    args: list[str]
    files: list[Path] = field(default_factory=list)
    kind: str = ""
    usage_errors_allowed: bool = False   # click's usage errors are several lines (format: issue 13)
    subprocess: bool = False            # run under a memory rlimit (real files, real process)
    stdin: bytes = b""                  # what the command reads on stdin (control's request lines)


@dataclass(frozen=True)
class Seeds:
    """Valid inputs the cases mutate."""

    specs: tuple[str, ...]
    hoa: str
    words: tuple[str, ...]
    model: str
    play: str
    sweep_results: dict[str, bytes]     # the folder a finished sweep of hostile_runs.PLAN leaves


def load_seeds() -> Seeds:
    """Valid inputs of every kind, made with the library itself."""
    from hostile_runs import reference_folder

    import gisynth
    from gisynth.learn.experiment import prepare
    from gisynth.learn.model_file import model_json
    from gisynth.report.hoa import task_hoa
    from gisynth.report.solution import solution_json

    spec_files = sorted((ROOT / "specs").rglob("*.yaml")) + [ROOT / "tests" / "data" / "two_rooms.yaml"]
    opposite = ROOT / "specs" / "door_robot" / "opposite.yaml"
    model = gisynth.build_model(gisynth.load_spec(opposite))
    setup = prepare(model.spec)
    words = sorted((ROOT / "tests" / "inference" / "data").glob("*.txt"))
    return Seeds(
        specs=tuple(p.read_text(encoding="utf-8") for p in spec_files),
        hoa=task_hoa(model.task, model.agent.states, "task"),
        words=tuple(p.read_text(encoding="utf-8") for p in words),
        model=model_json(setup.hypothesis, setup.hypothesis.full_switching(), "door"),
        play=solution_json(gisynth.solve_spec(opposite)),
        sweep_results=reference_folder(),
    )


def mutate_text(rng: random.Random, text: str) -> str:
    """A few random edits: hostile snippets inserted, spans deleted or repeated, tokens replaced."""
    for _ in range(rng.randint(1, 4)):
        choice = rng.random()
        pos = rng.randint(0, len(text))
        if choice < 0.35:
            text = text[:pos] + rng.choice(HOSTILE_SNIPPETS) + text[pos:]
        elif choice < 0.5:
            end = min(len(text), pos + rng.randint(1, 80))
            text = text[:pos] + text[end:]
        elif choice < 0.6:
            lines = text.split("\n")
            k = rng.randrange(len(lines))
            lines[k:k] = [lines[k]] * rng.randint(1, 30)
            text = "\n".join(lines)
        elif choice < 0.8:
            words = text.split(" ")
            k = rng.randrange(len(words))
            words[k] = rng.choice(HOSTILE_SNIPPETS + HOSTILE_VALUES + words)
            text = " ".join(words)
        elif choice < 0.9:
            text = text[:pos]
        else:
            k = rng.randrange(max(1, len(text)))
            text = text[:k] + chr(rng.randrange(0x20, 0x3000)) + text[k + 1:]
    return text


def mutate_json(rng: random.Random, text: str) -> str:
    """Replace random values of a JSON document by values of other types, or mutate its text."""
    if rng.random() < 0.3:
        return mutate_text(rng, text)
    document = json.loads(text)
    for _ in range(rng.randint(1, 3)):
        node, target = document, None
        for _ in range(rng.randint(1, 4)):
            children = list(node.items()) if isinstance(node, dict) else list(enumerate(node)) if isinstance(node, list) else []
            if not children:
                break
            key, child = rng.choice(children)
            target = (node, key)
            if not isinstance(child, (dict, list)) or rng.random() < 0.3:
                break
            node = child
        if target is not None:
            parent, key = target
            parent[key] = copy.deepcopy(rng.choice(JSON_VALUES))  # a shared [] could end up inside itself
    return json.dumps(document, ensure_ascii=rng.random() < 0.5)


def write(folder: Path, name: str, text: str, rng: random.Random) -> Path:
    """Write ``text``, sometimes with bytes that are not UTF-8."""
    path = folder / name
    data = text.encode("utf-8", "surrogatepass")
    if rng.random() < 0.05:
        k = rng.randint(0, len(data))
        data = data[:k] + rng.choice([b"\xff", b"\xc3", b"\xed\xa0\x80", b"\x00"]) + data[k:]
    path.write_bytes(data)
    return path


def special_file(rng: random.Random, folder: Path) -> Path:
    """A path that is not a regular file, or not there, or not allowed."""
    kind = rng.choice(["folder", "fifo", "devnull", "missing", "long", "loop"])
    if kind == "folder":
        (folder / "a-folder").mkdir(exist_ok=True)
        return folder / "a-folder"
    if kind == "fifo":
        fifo = folder / "a-fifo"
        if not fifo.exists():
            os.mkfifo(fifo)
        return fifo
    if kind == "devnull":
        return Path("/dev/null")
    if kind == "long":
        return folder / ("x" * 300)
    if kind == "loop":
        loop = folder / "a-loop"
        if not loop.is_symlink():
            loop.symlink_to(loop)
        return loop
    return folder / "missing.yaml"


def spec_command(rng: random.Random, spec: Path) -> list[str]:
    return rng.choice([
        ["check", str(spec), "--max-states", "20000"],
        ["solve", str(spec), "--max-states", "20000"],
        ["export", "json", str(spec), "--max-states", "20000"],
        ["export", "pgsolver", str(spec), "--max-states", "20000"],
        ["export", "dot", str(spec), "--what", rng.choice(["agent", "environment", "task", "game", "strategy"]),
         "--max-states", "300"],
        ["export", "hoa", str(spec)],
        ["export", "strategy", str(spec), "--format", rng.choice(["json", "python", "mealy"]), "--max-states", "20000"],
        ["learn", str(spec), "--games", "2", "--max-states", "20000"],
        ["simulate", str(spec), "--time-limit", "2"],
        ["view", str(spec), "--max-states", "20000", "-o", str(spec.with_suffix(".html"))],
        ["solve", str(spec), "--explain", "--repairs", "2", "--max-states", "20000"],
        ["export", "counterstrategy", str(spec), "--format", rng.choice(["json", "python", "mealy", "dot"]),
         "--max-states", "20000"],
    ])


def make_case(rng: random.Random, seeds: Seeds, folder: Path) -> Case:
    """One hostile case, its files written into ``folder``."""
    from hostile_runs import control_case, sweep_case

    kind = rng.choice(["spec", "spec", "spec", "hoa", "world", "words", "model", "play", "option", "special", "output",
                       "control", "control", "sweep"])
    opposite = seeds.specs[[i for i, s in enumerate(seeds.specs) if "door-robot-opposite" in s][0]]
    if kind == "control":
        return control_case(rng, seeds.model, folder)
    if kind == "sweep":
        return sweep_case(rng, seeds.sweep_results, folder)
    if kind == "spec":
        spec = write(folder, "spec.yaml", mutate_text(rng, rng.choice(seeds.specs)), rng)
        return Case(spec_command(rng, spec), [spec], kind)
    if kind == "hoa":
        hoa = write(folder, "task.hoa", mutate_text(rng, seeds.hoa), rng)
        spec = write(folder, "spec.yaml", opposite.replace("  visit_all: [1, 2, 3, 4]", "  hoa: task.hoa"), rng)
        return Case(rng.choice([["solve", str(spec)], ["check", str(spec)], ["export", "hoa", str(spec)]]), [hoa, spec], kind)
    if kind == "world":
        world = (ROOT / "gisynth" / "data" / "door_world.yaml").read_text(encoding="utf-8")
        spec = write(folder, "spec.yaml", opposite + mutate_text(rng, world), rng)
        return Case(rng.choice([["simulate", str(spec), "--time-limit", "2"], ["check", str(spec)], ["solve", str(spec)]]),
                    [spec], kind)
    if kind == "words":
        words = write(folder, "words.txt", mutate_text(rng, rng.choice(seeds.words)), rng)
        test = write(folder, "test.txt", mutate_text(rng, rng.choice(seeds.words)), rng)
        args = ["infer", str(words), "--class", rng.choice(["sl", "sp", "tsl"]), "--k", str(rng.randint(1, 4))]
        if "tsl" in args:
            args += ["--tier", rng.choice(["a", "s,S", "x", "λ", ","])]
        if rng.random() < 0.5:
            args += ["--test", str(test)]
        if rng.random() < 0.3:
            args.append("--chars")
        return Case(args, [words, test], kind)
    if kind == "model":
        model = write(folder, "model.json", mutate_json(rng, seeds.model), rng)
        spec = write(folder, "spec.yaml", opposite, rng)
        return Case(["learn", str(spec), "--games", "2", "--agent", "learning", "--load-model", str(model)], [model, spec], kind)
    if kind == "play":
        play = write(folder, "play.json", mutate_json(rng, seeds.play), rng)
        return Case(["simulate", "--play", str(play), "--time-limit", "2"], [play], kind)
    if kind == "option":
        value = rng.choice(HOSTILE_VALUES)
        args = rng.choice([
            ["learn", "--games", value], ["learn", "--seed", value, "--games", "1"], ["learn", "--repeat", value, "--games", "1"],
            ["simulate", "--seed", value], ["simulate", "--dt", value], ["simulate", "--time-limit", value],
            ["solve", "--max-states", value], ["solve", "--from", value], ["check", "--max-states", value, str(ROOT / "specs")],
            ["simulate", "--moves", value, "--start", "1"], ["simulate", "--moves", "4,2", "--start", value],
            ["simulate", "--moves", "4,2", "--start", "1", "--closed", value],
            ["export", "dot", "--max-states", value], ["learn", "--max-turns-per-game", value, "--games", "1"],
            ["export", "strategy", "--max-states", value], ["export", "strategy", "--format", value],
            ["control", "--listen", value], ["control", "--max-line-bytes", value], ["control", "--max-rate", value],
            ["control", "--max-clients", value, "--listen", "0.0.0.0:0"], ["control", "--k", value],
            ["sweep", "--workers", value, "no-such-plan.yaml"],
            ["view", "--from", value, "-o", "/dev/null"], ["view", "--learn", value, "-o", "/dev/null"],
            ["view", "--seed", value, "--learn", "1", "-o", "/dev/null"],
            ["solve", "--explain", "--from", value], ["solve", "--explain", "--repairs", value],
            ["export", "counterstrategy", "--format", value], ["export", "counterstrategy", "--max-states", value],
        ])
        if args[0] == "learn" and value.isdigit() and int(value) > 3:
            args[2] = "3"  # asking for 10^22 games is a long run, not a bug
        if args[:2] == ["view", "--learn"] and value.isdigit() and int(value) > 3:
            args[2] = "3"
        return Case(args, [], kind, usage_errors_allowed=True)
    if kind == "special":
        path = special_file(rng, folder)
        args = rng.choice([
            ["check", str(path)], ["solve", str(path)], ["export", "hoa", str(path)],
            ["infer", str(path), "--class", "sl", "--k", "2"], ["simulate", "--play", str(path)],
            ["learn", "--games", "1", "--load-model", str(path)], ["export", "strategy", str(path)],
            ["control", str(path)], ["sweep", str(path), "-o", str(folder / "out")],
            ["view", str(path), "-o", str(folder / "page.html")], ["export", "counterstrategy", str(path)],
        ])
        return Case(args, [path], kind, subprocess=path.name == "a-fifo" or rng.random() < 0.3)
    out = special_file(rng, folder) if rng.random() < 0.7 else folder / "missing" / "out.json"
    args = rng.choice([
        ["solve", "--json", str(out)], ["export", "json", "-o", str(out)], ["learn", "--games", "1", "--csv", str(out)],
        ["infer", str(ROOT / "tests" / "inference" / "data" / "paper_sl3.txt"), "--class", "sl", "--k", "3", "--dot", str(out)],
        ["schema", "-o", str(out)], ["export", "strategy", "--format", "python", "-o", str(out)],
        ["view", "-o", str(out)], ["learn", "--games", "1", "--html", str(out)],
    ])
    return Case(args, [out], kind)


def make_dev_zero_case() -> Case:
    """``/dev/zero`` as every input: only a subprocess under an rlimit shows that reading stops."""
    return Case(["solve", "/dev/zero"], [Path("/dev/zero")], "special", subprocess=True)
