"""Refinement onto hybrid dynamics (Sec. V, VI-A): a unicycle robot executes the agent's moves.

Stage: hybrid, after solve. ``spec.world`` checks the apartment (rooms, doors), ``unicycle`` and
``fields`` are the hybrid agent's continuous dynamics (feedback linearization, flow-through and
convergent fields, velocity loop), ``play`` turns a solver report into moves with closed doors,
``execution`` integrates a play and checks that every discrete transition is realized.
"""

from gisynth.hybrid.execution import (
    DEFAULT_DT,
    DEFAULT_TIME_LIMIT,
    Execution,
    Trajectory,
    Transition,
    Violation,
    random_start_pose,
    simulate_plan,
    simulate_play,
)
from gisynth.hybrid.fields import (
    Convergent,
    FlowThrough,
    MoveController,
    move_controller,
)
from gisynth.hybrid.play import (
    Plan,
    PlayError,
    check_play,
    letters_as_doors,
    load_play,
    plan_from_report,
)
from gisynth.hybrid.unicycle import Pose
from gisynth.spec.world import Door, Room, Wall, World, check_moves, compile_world
from gisynth.spec.world_file import default_door_world, load_world, world_spec_from_data
from gisynth.spec.world_spec import DoorSpec, RobotSpec, RoomSpec, WorldSpec

__all__ = [
    "DEFAULT_DT", "DEFAULT_TIME_LIMIT", "Convergent", "Door", "DoorSpec", "Execution", "FlowThrough",
    "MoveController", "Plan", "PlayError", "Pose", "RobotSpec", "Room", "RoomSpec", "Trajectory", "Transition",
    "Violation", "Wall", "World", "WorldSpec", "check_moves", "check_play", "compile_world", "default_door_world",
    "letters_as_doors", "load_play", "load_world", "move_controller", "plan_from_report", "random_start_pose",
    "simulate_plan", "simulate_play", "world_spec_from_data",
]
