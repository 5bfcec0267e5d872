"""Scalable game families for benchmarks and tests: grid worlds, door games, random games,
TuLiP's gridworld.

Stage: parameters -> spec data (a plain mapping in the spec language, turned into YAML text or a
validated ``Spec``) or, for random games, a ``Game`` built directly. Every generator is
deterministic: the same parameters (and seed) give the same spec text and the same arrays.
"""

from gisynth.families.grid import grid_spec
from gisynth.families.parametric_grid import parametric_grid_spec
from gisynth.families.random_game import random_game
from gisynth.families.rooms import rooms_spec
from gisynth.families.text import to_spec, to_yaml
from gisynth.families.tulip import tulip_map, tulip_map_spec

__all__ = ["grid_spec", "parametric_grid_spec", "random_game", "rooms_spec", "to_spec", "to_yaml", "tulip_map", "tulip_map_spec"]
