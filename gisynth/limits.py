"""The limits gisynth puts on its inputs, in one table (docs/spec.md, "Errors").

Every reader and builder checks its limit before it takes the memory or time the input asks
for, so that a small hostile file (``States: 2000000000``, ``/dev/zero``, an alias bomb) is one
located error instead of a hang or an out-of-memory kill. ``--max-states`` (solve, check, learn,
export) bounds the game; the limits here bound everything read or built before the game. The
defaults of the options that bound a run live here too, so that a command's ``--help`` shows them
without importing the module that enforces them (numpy, pydantic: ``tests/cli/test_cli_startup.py``).
"""

from __future__ import annotations

#: Bytes read from any one input file (spec, world, HOA, word, model or play file).
MAX_INPUT_BYTES = 8 * 1024 * 1024
#: YAML nodes a spec may expand to once aliases are followed (the "billion laughs" budget).
MAX_SPEC_NODES = 2_000_000
#: Nesting depth of YAML collections, JSON arrays and objects, and HOA label expressions.
MAX_NESTING = 64
#: Decimal digits of an integer in a spec, HOA, model or play file.
MAX_INTEGER_DIGITS = 18
#: Nodes of all HOA label expressions once aliases (``@name``) are expanded.
MAX_HOA_LABEL_NODES = 250_000
#: States of a HOA automaton (``States:`` and the state numbers used).
MAX_HOA_STATES = 1_000_000
#: Cells of a player's transition table (states x actions).
MAX_PLAYER_CELLS = 1 << 24
#: Cells of a task table (task states x symbols), for every kind of task.
MAX_TASK_CELLS = 1 << 24
#: States of a player written with ``moves: complete`` or ``swap-one`` (n states make up to
#: n(n-1) moves, generated before any game is built).
MAX_MOVES_STATES = 1_000
#: Vertices of one room polygon (a room that is not convex is checked edge against edge).
MAX_ROOM_VERTICES = 100
#: Rooms of one world.
MAX_WORLD_ROOMS = 4096
#: Integration steps per move in ``simulate`` (``--time-limit`` / ``--dt``).
MAX_STEPS_PER_MOVE = 1_000_000
#: Largest world coordinate or robot size, in metres, either sign.
MAX_COORDINATE = 1e6

#: Reachable states of a game (``--max-states``' default).
DEFAULT_MAX_STATES = 20_000_000
#: Turns of one learning game, both players' (``--max-turns-per-game``' default).
DEFAULT_MAX_TURNS_PER_GAME = 60
#: Bytes of one ``control`` request line (``--max-line-bytes``' default), and its ceiling: a line
#: is held in memory whole.
DEFAULT_MAX_LINE_BYTES = 65536
MAX_LINE_BYTES = 1 << 30
#: TCP clients ``control --listen`` serves at a time, and the requests a second of each: far above
#: a robot's, far below a flood's.
DEFAULT_MAX_CLIENTS = 8
DEFAULT_MAX_RATE = 1000
