"""CPU seconds: solve vs the strategy (agent) vs the counter-strategy, symbolic, obstacle family."""
import os, resource, sys, time
from gisynth.families import to_spec
from gisynth.families.obstacles import obstacle_spec
from gisynth.symbolic.game import compile_symbolic
from gisynth.symbolic.solution import solve_symbolic
from gisynth.symbolic.strategy import winning_strategy
from gisynth.symbolic.counter import counter_strategy

def cpu():
    r = resource.getrusage(resource.RUSAGE_SELF)
    return r.ru_utime + r.ru_stime

n, k, task = int(sys.argv[1]), int(sys.argv[2]), sys.argv[3]
data = obstacle_spec(n, k)
if task == "gr1":
    data["task"] = {"patrol": ["r == N - 1 and c == N - 1", "r == 0 and c == 0"], "assume": [f"o1_row == {n // 2} and o1_col == {n // 2}"]}
elif task == "patrol":
    data["task"] = {"patrol": ["r == N - 1 and c == N - 1", "r == 0 and c == 0"]}
data["agent"]["initial"] = "all"
spec = to_spec(data)
t = cpu(); game = compile_symbolic(spec); c = cpu() - t
t = cpu(); sol = solve_symbolic(spec, game); s = cpu() - t
t = cpu(); st = winning_strategy(game); w = cpu() - t
out = f"N={n} k={k} {task}: compile {c:.2f} solve {s:.2f} strategy {w:.2f}"
if task != "gr1":
    t = cpu(); ct = counter_strategy(game); x = cpu() - t
    out += f" counter {x:.2f}"
print(out, f"win {sol.n_winning_initial}/{sol.n_initial}", "load", os.getloadavg()[0])
