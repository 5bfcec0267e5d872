"""Benchmark: grammatical inference on random subregular languages (issue 25, item 3).

Run: ``.venv/bin/python benchmarks/inference.py [--languages 10] [--seed 0] [--cli-lines 100000]``.

For each class (SL-k, SP-k, TSL-k on a given tier, TSL-k with the tier learned), k in {2, 3} and
alphabets of 3 and 5 symbols, it draws random grammars, and for each language: training sets of
10, 100 and 1,000 positive words (random walks on the language's DFA) and a characteristic
sample (``gisynth.inference.characteristic``); test sets as the GI literature uses them: short
random words (length 1-10), long random words (20-50) and edit-distance-1 adversarial words
(one insertion, deletion or substitution in a word of the language, kept when it crosses the
language's border). Each row prints how many languages the learner identified (the learned
language equals the target, compared as minimal DFAs), the accuracy on each test set (labels
from the target DFA), and the learning and scoring time per symbol. Rows of a characteristic
sample must read 100 %; a row with fewer identified languages says where the data was
insufficient. Last, ``gisynth infer --test`` on ``--cli-lines`` lines, run as a subprocess.
"""

from __future__ import annotations

import argparse
import itertools
import os
import random
import resource
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

from gisynth.automata.dfa import DFA, equivalent, is_empty, minimize
from gisynth.automata.slk import LEFT, RIGHT
from gisynth.inference import (
    StrictlyLocalLearner,
    StrictlyPiecewiseLearner,
    TierLearner,
    TierStrictlyLocalLearner,
)
from gisynth.inference.characteristic import sp_sample, window_sample
from gisynth.inference.scoring import score
from gisynth.inference.strictly_piecewise import sp_automaton
from gisynth.inference.tier_local import tsl_automaton

CLASSES = ("sl", "sp", "tsl", "tsl-learned")
SIZES = (10, 100, 1000, "char")


def window_factors(tier: tuple[str, ...], k: int) -> list[tuple[str, ...]]:
    """Every factor an SL-k grammar over ``tier`` may hold."""
    short = [(LEFT, *w, RIGHT) for n in range(max(k - 1, 0)) for w in itertools.product(tier, repeat=n)]
    windows = [w for w in itertools.product((LEFT, *tier, RIGHT), repeat=k)
               if LEFT not in w[1:] and RIGHT not in w[:-1] and not (w[0] == LEFT and w[-1] == RIGHT)]
    return sorted({f for f in short + windows if len(f) <= k})


def random_language(cls: str, k: int, alphabet: tuple[str, ...], rng: np.random.Generator):
    """A random grammar of the class, its target DFA (minimal) and its tier (or None)."""
    while True:
        if cls == "sp":
            subsequences = [w for n in range(k + 1) for w in itertools.product(alphabet, repeat=n)]
            banned = {subsequences[i] for i in rng.choice(len(subsequences) - 1, size=2, replace=False) + 1}
            grammar = {s for s in subsequences if s not in banned}
            dfa, tier = minimize(sp_automaton(grammar, k, alphabet)), None
        else:
            size = int(rng.integers(1, len(alphabet)))
            tier = tuple(sorted(str(s) for s in rng.choice(alphabet, size=size, replace=False))) if cls != "sl" else alphabet
            factors = window_factors(tier, k)
            grammar = {f for f in factors if rng.random() < 0.75}
            dfa = minimize(tsl_automaton(grammar, k, tier, alphabet))
        if not is_empty(dfa):
            return dfa, tier


class Walker:
    """Random words of ``L(dfa)``: random walks that stop at a final state with probability 1/4."""

    def __init__(self, dfa: DFA, rng: random.Random, max_length: int = 30) -> None:
        self.dfa, self.rng, self.max_length = dfa, rng, max_length
        self.moves = [[(dfa.alphabet[a], int(dfa.next[q, a])) for a in np.flatnonzero(dfa.next[q] >= 0)]
                      for q in range(dfa.n_states)]

    def __call__(self) -> tuple[str, ...]:
        while True:
            q, word = self.dfa.initial, []
            for _ in range(self.max_length):
                if self.dfa.final[q] and self.rng.random() < 0.25:
                    return tuple(word)
                if not self.moves[q]:
                    break
                symbol, q = self.rng.choice(self.moves[q])
                word.append(symbol)
            if self.dfa.final[q]:
                return tuple(word)


def test_sets(dfa: DFA, walk: Walker, n: int = 200) -> dict[str, list[tuple[str, ...]]]:
    alphabet, rng = dfa.alphabet, walk.rng

    def random_words(lo: int, hi: int) -> list[tuple[str, ...]]:
        return [tuple(rng.choices(alphabet, k=rng.randint(lo, hi))) for _ in range(n)]

    adversarial = []
    for _ in range(20 * n):
        if len(adversarial) == n:
            break
        word = list(walk())
        edit = rng.randrange(3) if word else 0
        i = rng.randrange(len(word) + (edit == 0))
        if edit == 0:
            word.insert(i, rng.choice(alphabet))
        elif edit == 1:
            del word[i]
        else:
            word[i] = rng.choice(alphabet)
        if not dfa.accepts(tuple(word)):
            adversarial.append(tuple(word))
    positives = [walk() for _ in range(len(adversarial))]
    return {"short": random_words(1, 10), "long": random_words(20, 50), "adversarial": adversarial + positives}


def learner(cls: str, k: int, tier, alphabet):
    if cls == "sl":
        return StrictlyLocalLearner(k)
    if cls == "sp":
        return StrictlyPiecewiseLearner(k)
    if cls == "tsl":
        return TierStrictlyLocalLearner(k, tier)
    return TierLearner(k, alphabet)


def training(cls: str, size, k: int, dfa: DFA, walk: Walker) -> list[tuple[str, ...]]:
    if size != "char":
        return [walk() for _ in range(size)]
    if cls == "sp":
        return sorted(sp_sample(dfa, k))
    alphabet = dfa.alphabet
    tiers = [tuple(c) for n in range(len(alphabet) + 1) for c in itertools.combinations(alphabet, n)]
    return sorted(window_sample(dfa, (k, k + 1), tiers))


def row(cls: str, k: int, n_symbols: int, size, languages: int, seed: int) -> tuple[str, int]:
    """One row of the table, and how many of its languages were identified."""
    alphabet = tuple("abcdefgh"[:n_symbols])
    rng = np.random.default_rng([seed, CLASSES.index(cls), k, n_symbols])
    identified, correct, total = 0, {"short": 0, "long": 0, "adversarial": 0}, {"short": 0, "long": 0, "adversarial": 0}
    learn_time = score_time = 0.0
    learn_symbols = score_symbols = 0
    for _ in range(languages):
        dfa, tier = random_language(cls, k, alphabet, rng)
        walk = Walker(dfa, random.Random(int(rng.integers(2**32))))
        words = training(cls, size, k, dfa, walk)
        gim = learner(cls, k, tier, alphabet)
        t0 = time.perf_counter()
        if isinstance(gim, TierLearner):
            gim.extend(words)
        else:
            for w in words:
                gim.observe(w)
        learn_time += time.perf_counter() - t0
        learn_symbols += sum(len(w) for w in words)
        identified += equivalent(minimize(gim.automaton(alphabet)), dfa)
        grammar = gim.grammar
        for name, tests in test_sets(dfa, walk).items():
            t0 = time.perf_counter()
            verdicts = score(grammar, alphabet, tests)
            score_time += time.perf_counter() - t0
            score_symbols += sum(len(w) for w in tests)
            correct[name] += int(sum(v == dfa.accepts(w) for v, w in zip(verdicts, tests)))
            total[name] += len(tests)
    accuracy = "".join(f"{100 * correct[n] / max(total[n], 1):>12.1f}" for n in correct)
    return (f"{cls:<12}{k:>3}{n_symbols:>4}{size!s:>7}{identified:>6}/{languages:<4}{accuracy}"
            f"{1e6 * learn_time / max(learn_symbols, 1):>14.2f}{1e6 * score_time / max(score_symbols, 1):>14.3f}",
            identified)


def cli_run(lines: int, seed: int) -> str:
    """``gisynth infer --test`` on ``lines`` random lines: wall and CPU seconds of the subprocess."""
    rng = np.random.default_rng(seed)
    with tempfile.TemporaryDirectory() as folder:
        train, test = Path(folder) / "train.txt", Path(folder) / "test.txt"
        train.write_text("".join(" ".join(rng.choice(list("abcd"), size=int(rng.integers(0, 12)))) + " a\n"
                                 for _ in range(300)), encoding="utf-8")
        test.write_text("".join(" ".join(rng.choice(list("abcd"), size=int(rng.integers(1, 21)))) + "\n"
                                for _ in range(lines)), encoding="utf-8")
        symbols = sum(len(line.split()) for line in test.read_text(encoding="utf-8").splitlines())
        before = resource.getrusage(resource.RUSAGE_CHILDREN)
        t0 = time.perf_counter()
        subprocess.run([sys.executable, "-m", "gisynth", "infer", str(train), "--class", "sl", "--k", "3",
                        "--test", str(test), "--json", str(Path(folder) / "out.json")],
                       check=True, stdout=subprocess.DEVNULL, env={**os.environ, "PYTHONPATH": os.getcwd()})
        wall = time.perf_counter() - t0
        after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = after.ru_utime - before.ru_utime + after.ru_stime - before.ru_stime
    return (f"gisynth infer --test: {lines} lines, {symbols} symbols: {wall:.2f} s wall, {cpu:.2f} s CPU "
            f"({1e6 * cpu / symbols:.2f} µs of CPU per symbol, start-up included)")


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--languages", type=int, default=10, help="random languages per row")
    parser.add_argument("--seed", type=int, default=0)
    parser.add_argument("--cli-lines", type=int, default=100_000, help="0: skip the infer run")
    args = parser.parse_args()
    print(f"{'class':<12}{'k':>3}{'|Σ|':>4}{'train':>7}{'ident.':>11}{'short %':>12}{'long %':>12}"
          f"{'adv. %':>12}{'learn µs/sym':>14}{'score µs/sym':>14}")
    short: list[str] = []  # rows where the data did not identify every language
    for cls, k, n_symbols, size in itertools.product(CLASSES, (2, 3), (3, 5), SIZES):
        text, identified = row(cls, k, n_symbols, size, args.languages, args.seed)
        print(text, flush=True)
        if identified < args.languages:
            short.append(f"{cls} k={k} |Σ|={n_symbols} {'characteristic sample' if size == 'char' else f'{size} words'}"
                         f" ({identified}/{args.languages})")
    failed = [r for r in short if "characteristic" in r]
    print("characteristic samples: " + (f"NOT identified: {'; '.join(failed)}" if failed
                                        else "every language identified, 100 % on every test set"))
    print(f"data insufficient in {len(short) - len(failed)} rows: " + "; ".join(r for r in short if r not in failed))
    if args.cli_lines:
        print(cli_run(args.cli_lines, args.seed))


if __name__ == "__main__":
    main()
