"""``gisynth infer``: learn an SL-k, SP-k or TSL-k grammar from a word file and test words."""

from __future__ import annotations

from pathlib import Path
from typing import Annotated

import typer

from gisynth.cli.app import app, console, err_console, user_errors
from gisynth.cli.learn import ClassChoice
from gisynth.cli.outputs import write_each
from gisynth.errors import GisynthError


@app.command()
def infer(
    file: Annotated[Path, typer.Argument(help="Training words, one per line (symbols separated by spaces; "
                                              "'λ' alone is the empty word; '#' starts a comment line).")],
    grammar_class: Annotated[ClassChoice, typer.Option("--class", help="Class of the grammar to learn.")],
    k: Annotated[int, typer.Option("--k", help="Factor width k (at least 1).", min=1)],
    tier: Annotated[str | None, typer.Option(help="TSL tier symbols, separated by commas or spaces.")] = None,
    test: Annotated[Path | None, typer.Option(help="Words to test for membership, same format as FILE.")] = None,
    json_out: Annotated[Path | None, typer.Option("--json", help="Write grammar and membership as JSON ('-' for stdout).")] = None,
    dot: Annotated[Path | None, typer.Option(help="Write the grammar's automaton as Graphviz DOT ('-' for stdout).")] = None,
    chars: Annotated[bool, typer.Option("--chars", help="Every character is a symbol (aab instead of a a b).")] = False,
    lines: Annotated[bool, typer.Option("--lines", help="Print every --test line's verdict, not only the summary.")] = False,
) -> None:
    """Learn a string extension grammar from FILE (Gim_f of the paper) and decide the --test words."""
    from gisynth.files import write_atomic
    from gisynth.inference import infer_file
    from gisynth.inference.sample import parse_tier
    from gisynth.report.grammar import inference_dot, inference_json, render_inference

    with user_errors():
        if str(json_out) == "-" and str(dot) == "-":
            raise GisynthError("--json - and --dot - would both write to stdout: send one of them to a file")
        tier_symbols = parse_tier(tier, chars) if tier is not None else None
        result = infer_file(file, grammar_class.value, k, tier_symbols, test, chars)
    write_each([
        (json_out, lambda path: write_atomic(path, inference_json(result))),
        (dot, lambda path: write_atomic(path, inference_dot(result))),
    ])
    # keep stdout machine-readable when a report goes there
    to_stdout = "-" in (str(json_out), str(dot))
    render_inference(err_console if to_stdout else console, result, lines)
