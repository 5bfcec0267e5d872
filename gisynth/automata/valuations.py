"""The values of a parametric player's variables at each of its states.

Stage: made by ``automata.parametric``, carried by its ``Semiautomaton`` (``variables``) and read
by the guards of the interaction (``automata.guards``) and the reports (state names).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gisynth.spec.parametric import Variable


@dataclass(frozen=True, eq=False)
class Valuations:
    """The value of each variable at each state: ``values[name][q]`` (read-only arrays)."""

    variables: tuple[Variable, ...]
    values: dict[str, np.ndarray]

    @property
    def size(self) -> int:
        return len(self.values[self.variables[0].name])

    def env(self, rows: np.ndarray, names: frozenset[str] | None = None) -> dict[str, np.ndarray]:
        """name -> the values at states ``rows`` (only ``names`` when given)."""
        return {v.name: self.values[v.name][rows] for v in self.variables if names is None or v.name in names}

    def name(self, q: int) -> str:
        """A state's name: its values, ``x=3,y=5`` (booleans as true/false)."""
        return ",".join(f"{v.name}={_show(self.values[v.name][q])}" for v in self.variables)


def _show(value: np.generic) -> str:
    return ("true" if value else "false") if isinstance(value, np.bool_) else str(int(value))
