"""The symbolic backend: games compiled straight from the spec to BDDs and solved as sets.

Stage: ``Spec`` -> ``SymbolicGame`` (``symbolic.game``) -> winning sets with ranks
(``symbolic.solve``) -> ``SymbolicSolution``. Nothing here enumerates the game's states: each
player is a few bit vectors, its moves a relation per action, the interaction and the task
constraints over those bits. docs/symbolic.md says when to use it and what it supports.
"""
