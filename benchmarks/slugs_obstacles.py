"""Issue 28's obstacle family in slugs' input format (.slugsin), solved by slugs.

    python -m benchmarks.slugs_obstacles SLUGS N K TASK

writes the (N, k) instance with TASK (reach, patrol, gr1: ``gisynth.families.obstacles``) to a
temporary .slugsin file, runs the slugs binary on it (without options it checks realizability
only: this slugs has no ``--onlyRealizability``) and prints one JSON line: the verdict, read from
its ``RESULT:`` line, and slugs' own CPU seconds and peak MiB (its process alone, as a child:
not this wrapper's Python).

The game is the standard GR(1) form of ``benchmarks/tulip_obstacles.py`` (its docstring): a step
is the obstacles' move (inputs) and then the agent's (outputs), which sees the obstacles' next
cells; gisynth's first move, the agent's, is the system's initial condition. .slugsin has Boolean
variables only, in Polish notation: each coordinate is its own bits (``o1r0`` the least
significant bit of obstacle 1's row), declared most significant first, and ``x' = x + 1`` is a
ripple-carry increment over the bits, so the text stays linear in the bits.
"""

from __future__ import annotations

import json
import resource
import signal
import subprocess
import sys
import tempfile
from pathlib import Path
from typing import Any

from gisynth.families.obstacles import first_cells, starts


def _fold(op: str, terms: list[str], unit: str) -> str:
    """``op`` over ``terms`` in Polish notation (``unit`` for none)."""
    if not terms:
        return unit
    text = terms[-1]
    for term in reversed(terms[:-1]):
        text = f"{op} {term} {text}"
    return text


def conj(terms: list[str]) -> str:
    return _fold("&", terms, "1")


def disj(terms: list[str]) -> str:
    return _fold("|", terms, "0")


class Coordinate:
    """One integer 0..n-1 as bits ``name0`` (least significant) .. ``name{b-1}``; ``'`` for its next value."""

    def __init__(self, name: str, n: int) -> None:
        self.n, self.width = n, max(1, (n - 1).bit_length())
        self.bits = [f"{name}{i}" for i in range(self.width)]

    def now(self, i: int) -> str:
        return self.bits[i]

    def next(self, i: int) -> str:
        return self.bits[i] + "'"

    def declared(self) -> list[str]:
        return self.bits[::-1]

    def equals(self, value: int, primed: bool = False) -> str:
        bit = self.next if primed else self.now
        return conj([bit(i) if value >> i & 1 else f"! {bit(i)}" for i in range(self.width)])

    def in_domain(self, primed: bool = False) -> str:
        """``x < n`` (true when n is a power of two), most significant bit first."""
        bit, text = self.next if primed else self.now, "0"
        for i in range(self.width):
            text = f"| ! {bit(i)} {text}" if self.n >> i & 1 else f"& ! {bit(i)} {text}"
        return "1" if self.n == 1 << self.width else text


def same(a: Coordinate, a_next: bool, b: Coordinate, b_next: bool) -> str:
    """``a == b``, each side current or next."""
    return conj([f"! ^ {(a.next if a_next else a.now)(i)} {(b.next if b_next else b.now)(i)}" for i in range(a.width)])


def plus_one(low: list[str], high: list[str]) -> str:
    """``high == low + 1`` over bit names (least significant first), without overflow."""
    carry, terms = "1", []
    for lo, hi in zip(low, high):
        terms.append(f"! ^ {hi} ^ {lo} {carry}")
        carry = f"& {lo} {carry}"
    terms.append(f"! {carry}")
    return conj(terms)


def step_or_stay(row: Coordinate, col: Coordinate, stay: bool) -> str:
    """One cell N/E/S/W (``stay``: or none)."""
    moves = []
    for moved, kept in ((row, col), (col, row)):
        now, nxt = [moved.now(i) for i in range(moved.width)], [moved.next(i) for i in range(moved.width)]
        moves += [conj([plus_one(now, nxt), same(kept, True, kept, False)]), conj([plus_one(nxt, now), same(kept, True, kept, False)])]
    if stay:
        moves.append(conj([same(row, True, row, False), same(col, True, col, False)]))
    return disj(moves)


def slugsin(n: int, k: int, task: str) -> str:
    """The instance's .slugsin text (module docstring)."""
    r, c = Coordinate("r", n), Coordinate("c", n)
    obstacles = [(Coordinate(f"o{i + 1}r", n), Coordinate(f"o{i + 1}c", n)) for i in range(k)]
    docks = starts(n, k)

    def at(row: Coordinate, col: Coordinate, cell: tuple[int, int], primed: bool = False) -> str:
        return conj([row.equals(cell[0], primed), col.equals(cell[1], primed)])

    def on(a: tuple[Coordinate, Coordinate], b: tuple[Coordinate, Coordinate], b_next: bool) -> str:
        return conj([same(a[0], True, b[0], b_next), same(a[1], True, b[1], b_next)])

    corner = (n - 1, n - 1)
    env_trans = []
    for o in obstacles:
        env_trans += [step_or_stay(*o, stay=True), f"! {on(o, (r, c), False)}", f"! {at(*o, corner, primed=True)}",
                      o[0].in_domain(True), o[1].in_domain(True)]
    env_trans += [f"! {on(a, b, True)}" for i, a in enumerate(obstacles) for b in obstacles[i + 1:]]
    sys_trans = [f"! {on((r, c), o, True)}" for o in obstacles] + [r.in_domain(True), c.in_domain(True)]
    if task == "reach":
        goal = at(r, c, corner)
        sys_trans += [f"| ! {goal} {step_or_stay(r, c, stay=True)}", f"| {goal} {step_or_stay(r, c, stay=False)}"]
        sys_live, env_live = [goal], []
    else:
        sys_trans.append(step_or_stay(r, c, stay=True))
        sys_live = [at(r, c, (0, 0)), at(r, c, corner)]
        env_live = [at(*o, dock) for o, dock in zip(obstacles, docks)] if task == "gr1" else []
    sections = {
        "INPUT": [bit for o in obstacles for v in o for bit in v.declared()],
        "OUTPUT": r.declared() + c.declared(),
        "ENV_INIT": [at(*o, cell) for o, cell in zip(obstacles, docks)],
        "SYS_INIT": [disj([at(r, c, cell) for cell in first_cells(n, k, task)])],
        "ENV_TRANS": [t for t in env_trans if t != "1"],
        "SYS_TRANS": [t for t in sys_trans if t != "1"],
        "ENV_LIVENESS": env_live,
        "SYS_LIVENESS": sys_live,
    }
    return "".join(f"[{name}]\n" + "".join(line + "\n" for line in lines) + "\n" for name, lines in sections.items())


def solve(slugs: str, n: int, k: int, task: str) -> dict[str, Any]:
    """Run slugs on the instance: its verdict and its process's CPU seconds and peak MiB."""
    figures: dict[str, Any] = {"backend": "slugs", "n": n, "k": k, "task": task}
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / f"obstacles-{n}-{k}-{task}.slugsin"
        path.write_text(slugsin(n, k, task))
        done = subprocess.run([slugs, str(path)], capture_output=True, text=True)
    usage = resource.getrusage(resource.RUSAGE_CHILDREN)
    verdicts = {"RESULT: Specification is realizable.": "1/1", "RESULT: Specification is unrealizable.": "0/1"}
    won = [verdicts[line.strip()] for line in done.stderr.splitlines() if line.strip() in verdicts]
    if done.returncode == -signal.SIGXCPU:
        figures["stopped"] = "cpu"
    elif done.returncode != 0 or not won:
        figures["stopped"] = (done.stderr.strip().splitlines() or [f"slugs exited {done.returncode}"])[-1][:120]
    else:
        figures.update(won=won[0], cpu=round(usage.ru_utime + usage.ru_stime, 2), peak_mib=round(usage.ru_maxrss / 1024))
    return figures


if __name__ == "__main__":
    print(json.dumps(solve(sys.argv[1], int(sys.argv[2]), int(sys.argv[3]), sys.argv[4])))
