"""Reports of a learned grammar: rich tables, deterministic JSON, and DOT of its automaton.

Stage: report. Consumes an ``InferenceResult`` (``gisynth.inference.infer``); produces rich
renderables and text. Factors and states are named as in the paper: symbols run together when
each is one character (``⋊aa``), else separated by spaces (``⋊ door1 door2``); ``λ`` is the empty
string.
"""

from __future__ import annotations

import json
from collections.abc import Mapping

from rich.console import Console, Group, RenderableType
from rich.table import Table
from rich.text import Text

from gisynth.automata.slk import state_name
from gisynth.inference.infer import InferenceResult
from gisynth.report.dot import automaton_dot

CLASS_NAMES = {"sl": "SL", "sp": "SP", "tsl": "TSL"}


def factor_name(factor: tuple[str, ...]) -> str:
    """Display a factor or word compactly (``⋊aa``, ``a1 b``, ``λ``).

    >>> factor_name(("⋊", "a", "a")), factor_name(("a1", "b")), factor_name(())
    ('⋊aa', 'a1 b', 'λ')
    """
    return state_name(factor)


def title(result: InferenceResult) -> str:
    """``SL-3 grammar from words.txt: 6 factors, 3 words``."""
    grammar = result.grammar
    tier = f" on tier {{{', '.join(grammar.tier)}}}" if grammar.tier is not None else ""
    if result.tier_identified is not None:
        tier = tier.replace("on tier", "on learned tier") + \
            (" (identified by the data)" if result.tier_identified else " (not yet identified by the data)")
    return (f"{CLASS_NAMES.get(grammar.family, grammar.family)}-{grammar.k} grammar{tier} from "
            f"{result.sample.path}: {len(grammar):,} factors, {result.n_words:,} words")


def grammar_table(result: InferenceResult) -> Table:
    """The factors of the grammar, one per row, in ``factor_key`` order."""
    table = Table()
    table.add_column("#", justify="right", style="dim")
    table.add_column("factor")
    for i, factor in enumerate(result.grammar.sorted(), start=1):
        table.add_row(str(i), Text(factor_name(factor)))
    return table


def membership_table(result: InferenceResult) -> Table:
    """One row per test line: the line as written and whether its word is in the language."""
    table = Table()
    table.add_column("line", justify="right", style="dim")
    table.add_column("word")
    table.add_column("in L(G)")
    for m in result.membership:
        verdict = Text("yes", style="green") if m.accepted else Text("no", style="red")
        table.add_row(str(m.line), Text(m.text), verdict)
    return table


def summary_table(result: InferenceResult) -> Table:
    """Counts of the test lines: accepted, rejected and, when lines carry labels, the accuracy."""
    table = Table(show_header=False)
    table.add_column("what")
    table.add_column("lines", justify="right")
    table.add_row("in L(G)", str(result.n_accepted))
    table.add_row("not in L(G)", str(result.n_tests - result.n_accepted))
    labeled, agree = result.labeled()
    if labeled:
        table.add_row("labeled", str(labeled))
        table.add_row("accuracy", f"{agree / labeled:.2%} ({agree:,} of {labeled:,})")
    return table


def rejections_table(result: InferenceResult, limit: int) -> Table:
    """The first rejected test lines, each with the first factor (in report order) not in G."""
    table = Table()
    table.add_column("line", justify="right", style="dim")
    table.add_column("word")
    table.add_column("factor not in G")
    for r in result.rejections(limit):
        table.add_row(str(r.line), Text(r.text), Text(factor_name(r.factor)))
    return table


def render_inference(console: Console, result: InferenceResult, lines: bool = False,
                     rejections: int = 10) -> None:
    """Print the grammar and, if there was a test file, the summary of its lines, the first
    ``rejections`` rejected lines with their factors and, with ``lines``, every line's verdict;
    each under a one-line heading (a table title would wrap at the width of a narrow table)."""
    parts: list[RenderableType] = [Text(title(result), style="bold"), grammar_table(result)]
    if result.test_path is not None:
        n = result.n_tests
        heading = f"membership of {result.test_path}: {result.n_accepted:,} of {n:,} in L(G)"
        parts += [Text(heading, style="bold"), summary_table(result)]
        if result.n_accepted < n:
            parts += [Text(f"first rejections (of {n - result.n_accepted})", style="bold"),
                      rejections_table(result, rejections)]
        if lines:
            parts.append(membership_table(result))
    console.print(Group(*parts), soft_wrap=True)


def inference_json(result: InferenceResult) -> str:
    """The result as JSON with sorted keys and factors in ``factor_key`` order.

    Keys: ``class``, ``k``, ``tier`` (a sorted list or null), ``alphabet``, ``words`` (how many
    training words), ``grammar`` (a list of factors, each a list of symbols) and ``membership``
    (test line as written, stripped -> bool); for a learned tier also ``tier_identified``. Equal
    inputs give byte-identical text.
    """
    grammar = result.grammar
    document = {
        "class": grammar.family,
        "k": grammar.k,
        "tier": list(grammar.tier) if grammar.tier is not None else None,
        "alphabet": list(result.alphabet),
        "words": result.n_words,
        "grammar": [list(f) for f in grammar.sorted()],
        **({"tier_identified": result.tier_identified} if result.tier_identified is not None else {}),
        "membership": result.verdicts(),
    }
    return _dumps(document)


def _dumps(document: Mapping[str, object]) -> str:
    """JSON with sorted keys, one top-level entry per line and one factor or test per line."""
    def dump(value: object) -> str:
        return json.dumps(value, ensure_ascii=False, sort_keys=True)

    lines = []
    for key in sorted(document):
        value = document[key]
        if isinstance(value, list) and value and isinstance(value[0], list):
            body = ",\n".join(f"    {dump(item)}" for item in value)
            text = f"[\n{body}\n  ]"
        elif isinstance(value, dict) and value:
            # one json.dumps call for a dict of scalars (membership of 10^5 test lines)
            inner = json.dumps(value, ensure_ascii=False, sort_keys=True, separators=(",\n    ", ": "))
            text = f"{{\n    {inner[1:-1]}\n  }}"
        else:
            text = dump(value)
        lines.append(f"  {dump(key)}: {text}")
    return "{\n" + ",\n".join(lines) + "\n}\n"


def inference_dot(result: InferenceResult) -> str:
    """DOT of the grammar's automaton (its useful states), named as in the paper."""
    fsa = result.automaton()
    names = [fsa.name(q) for q in range(fsa.n_states)]
    grammar = result.grammar
    name = f"{CLASS_NAMES.get(grammar.family, grammar.family)}-{grammar.k} grammar of {result.sample.path.name}"
    return automaton_dot(name, names, fsa.alphabet, fsa.next, [fsa.initial], fsa.final)
