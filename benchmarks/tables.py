"""What ``benchmarks.run`` prints: its tables, the ratios against oink and the verdicts against
the targets of issues 7, 11 and 17 (printed, never asserted)."""

from __future__ import annotations

GIB = 1024.0
SOLVE_TARGETS = {"grid": 60.0, "random": 250.0}  # solve ns per transition at 10^7 (issue 7)
COMPILE_TARGETS = {"1e7": 500.0, "1e8": 250.0}   # compile ns per transition (issues 7, 17)
PARAMETRIC_TARGET = 500.0  # compile ns per transition at 10^7 from the parametric form (issue 11)
OINK_COLD_TARGET = 0.8     # gisynth cold solve / oink cold, per transition (issue 17)
OINK_PEAK_TARGET = 1.2     # gisynth solve's peak RSS / oink's on the same game at 10^7 (issue 17)
E2E_TARGETS = {"1e7": (15.0, 1536.0), "1e8": (30.0, 3.5 * GIB)}  # (wall s, peak MiB) of gisynth solve


def _met(value: float, goal: float, below: bool = True) -> str:
    ok = value <= goal if below else value >= goal
    return "met" if ok else "MISSED"


def _ns(seconds: float, m: int) -> float:
    return seconds / m * 1e9


def _peak(row: dict) -> float:
    """gisynth's peak over its own work: compile and solve, or the solve alone for a game built
    directly (a random game's generator is the benchmark's, not gisynth's)."""
    if row["compile_s"] is None:
        return row["peaks"]["solve"]
    return max(row["peaks"]["compile"], row["peaks"]["solve"])


def print_parametric(rows: list[dict], repeat: int) -> None:
    print(f"\nparametric grid (vars + guarded moves + blocked_when) vs the same game in listed form, compile from a "
          f"validated spec, median of {repeat}:")
    for row in rows:
        p, q = row["parametric"], row["listed"]
        m = p["transitions"]
        ns_p, ns_l = _ns(p["compile_s"], m), _ns(q["compile_s"], m)
        print(f"  {row['tier']} (N={row['size']}, {p['states']:,} states, {m:,} transitions): parametric "
              f"{p['compile_s']:.2f} s = {ns_p:.0f} ns/tr, listed {q['compile_s']:.2f} s = {ns_l:.0f} ns/tr "
              f"(parametric / listed {ns_p / ns_l:.2f}x); same winning initial states: {p['winning_initial']}")
        if row["tier"] == "1e7":
            print(f"  compile parametric grid 10^7: {ns_p:.0f} ns/transition, target <= {PARAMETRIC_TARGET:.0f}: "
                  + _met(ns_p, PARAMETRIC_TARGET))


def _reference_cell(row: dict, key: str, ours: float) -> str:
    if key in row:
        return f"{row[key]:8.2f} s {row[key] / ours:7.0f}x"
    estimate = row[key + "_estimate"]
    return f"skipped (est. {estimate:.0f} s)" if estimate else "skipped (--budget 0)"


def print_table(rows: list[dict]) -> None:
    head = (f"{'family':<7}{'size':>5}{'params':>11}{'states':>12}{'transitions':>13}{'compile s':>10}"
            f"{'ns/tr':>7}{'solve s':>9}{'ns/tr':>7}{'warm':>6}{'numpy':>7}{'compile MiB':>12}{'solve MiB':>10}"
            f"{'networkx fixed point':>21}{'pure-Python counter':>21}")
    print(head)
    print("-" * len(head))
    for row in rows:
        m = row["transitions"]
        compile_s = row["compile_s"]
        compile_cells = (f"{compile_s:10.2f}{_ns(compile_s, m):7.0f}" if compile_s is not None
                         else f"{'(direct)':>10}{'-':>7}")
        params = "x".join(str(p) for p in row["params"])
        print(f"{row['family']:<7}{row['tier']:>5}{params:>11}{row['states']:>12,}{m:>13,}{compile_cells}"
              f"{row['solve_s']:9.3f}{_ns(row['solve_s'], m):7.0f}{_ns(row['warm_s'], m):6.0f}"
              f"{_ns(row['numpy_s'], m):7.0f}{row['peaks']['compile']:12.0f}{row['peaks']['solve']:10.0f}"
              f"{_reference_cell(row, 'networkx_s', row['solve_s']):>21}"
              f"{_reference_cell(row, 'counter_s', row['solve_s']):>21}")
    print(f"Medians of {rows[0]['repeat']} runs. ns/tr: nanoseconds per transition. solve: first (cold) "
          f"{rows[0]['backend']} solve, predecessor lists included; warm: again on the same game; numpy: the fallback "
          "backend.\nReference columns: seconds and (reference time / our cold solve). compile MiB, solve MiB: peak "
          "resident memory of the subprocess during that phase alone (VmHWM reset before it; Python + numpy + numba "
          f"with its kernels loaded: ~{min(r['peaks']['baseline'] for r in rows):.0f} MiB before any game).")


def verdicts(rows: list[dict]) -> list[str]:
    out = []
    for row in rows:
        m, tier, family = row["transitions"], row["tier"], row["family"]
        if tier == "1e7" and family in SOLVE_TARGETS:
            ns, goal = _ns(row["solve_s"], m), SOLVE_TARGETS[family]
            out.append(f"solve {family} 10^7: {ns:.0f} ns/transition, target <= {goal:.0f}: {_met(ns, goal)}")
        if tier in COMPILE_TARGETS and row["compile_s"] is not None:
            ns, goal = _ns(row["compile_s"], m), COMPILE_TARGETS[tier]
            out.append(f"compile {family} 10^{tier[-1]}: {ns:.0f} ns/transition, target <= {goal:.0f}: {_met(ns, goal)}")
        if tier == "1e6" and "networkx_s" in row:
            ratio = row["networkx_s"] / row["solve_s"]
            out.append(f"vs networkx fixed point, {family} 10^6: {ratio:.0f}x faster, target >= 100x: "
                       + _met(ratio, 100, below=False))
    return out


def _ratio(ours: float, theirs: float, width: int = 7) -> str:
    """``ours / theirs``, or '-' when oink's figure is below its log's resolution."""
    return f"{ours / theirs:{width}.2f}" if theirs > 0 else f"{'-':>{width}}"


def print_oink(rows: list[dict], oink: str) -> None:
    """gisynth beside oink on the same games, as ratios (gisynth / oink: below 1, gisynth is ahead)."""
    rows = [r for r in rows if "oink" in r]
    if not rows:
        return
    print(f"\ngisynth against oink ({oink}) on the same games, medians of {rows[0]['oink']['runs']} runs each; "
          "ratios gisynth / oink (below 1: gisynth is faster or smaller):")
    head = (f"{'family':<7}{'size':>5}{'transitions':>13}{'gisynth cold':>13}{'oink cold':>10}{'ratio':>7}"
            f"{'gisynth warm':>13}{'oink_pre':>9}{'ratio':>7}{'oink parse s':>13}{'gisynth MiB':>12}{'oink MiB':>9}{'ratio':>7}")
    print(head)
    print("-" * len(head))
    for row in rows:
        m, o = row["transitions"], row["oink"]
        cold, warm = _ns(row["solve_s"], m), _ns(row["warm_s"], m)
        o_cold, o_pre = _ns(o["cold_s"], m), _ns(o["pre_s"], m)
        print(f"{row['family']:<7}{row['tier']:>5}{m:>13,}{cold:13.1f}{o_cold:10.1f}{_ratio(cold, o_cold)}"
              f"{warm:13.1f}{o_pre:9.1f}{_ratio(warm, o_pre)}{o['parse_s']:13.2f}{_peak(row):12.0f}{o['peak_mib']:9.0f}"
              f"{_ratio(_peak(row), o['peak_mib'])}")
    print("ns per transition. gisynth cold: first solve, predecessor lists included; oink cold: end of parsing to end "
          "of solving by its log stamps (10 ms resolution); gisynth warm: structures cached; oink_pre: its "
          "\"preprocessing took\" (the counter attractor, which solves grid and random reach games alone; rooms leaves "
          "a rest to its default solver). MiB: peak resident memory, gisynth's "
          "over its compile and solve (spec families: from a validated spec; random: the solve alone, the game being "
          "built directly by the benchmark), "
          "oink's over its whole process (reading the PGSolver file included).")
    for row in rows:
        if row["tier"] in ("1e7", "1e8") and row["family"] in ("grid", "random") and row["oink"]["cold_s"] > 0:
            ratio = row["solve_s"] / row["oink"]["cold_s"]
            print(f"attractor cold vs oink cold, {row['family']} 10^{row['tier'][-1]}: {ratio:.2f}x, "
                  f"target <= {OINK_COLD_TARGET}: {_met(ratio, OINK_COLD_TARGET)}")


def print_e2e(e2e: dict, tier: str, oink_peak: float | None) -> None:
    wall_goal, peak_goal = E2E_TARGETS[tier]
    mib = e2e["peak_mib"]
    print(f"\ngisynth solve end to end on grid_spec({e2e['size']}) as YAML, median of {e2e['runs']}: {e2e['summary']}")
    print(f"wall {e2e['wall_s']:.1f} s (target < {wall_goal:.0f} s: {_met(e2e['wall_s'], wall_goal)}), "
          f"peak RSS {mib:.0f} MiB = {mib / GIB:.2f} GiB (target <= {peak_goal:.0f} MiB: {_met(mib, peak_goal)}), "
          f"exit status {e2e['status']}")
    if tier == "1e7" and oink_peak:
        ratio = mib / oink_peak
        print(f"peak RSS of gisynth solve / oink's on the same game (grid 1e7, {oink_peak:.0f} MiB): {ratio:.2f}x, "
              f"target <= {OINK_PEAK_TARGET}: {_met(ratio, OINK_PEAK_TARGET)}")
