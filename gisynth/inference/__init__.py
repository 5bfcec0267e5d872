"""Grammatical inference: string extension learners for SL-k, SP-k and TSL-k, and the SL test.

Stage: inference (Sec. II-A and IV-C of the paper). Words are tuples of symbol names; grammars
are frozen ``Grammar`` values; automata are ``gisynth.automata.dfa.DFA`` tables.
"""

from gisynth.inference.learner import (
    PAUSE,
    Grammar,
    StringExtensionLearner,
    factor_key,
    learn,
    learner_for,
)
from gisynth.inference.strictly_local import StrictlyLocalLearner, sl_factors
from gisynth.inference.strictly_piecewise import StrictlyPiecewiseLearner, sp_automaton, sp_factors
from gisynth.inference.tier_local import TierStrictlyLocalLearner, project, tsl_automaton, tsl_factors

__all__ = [
    "PAUSE",
    "Grammar",
    "StrictlyLocalLearner",
    "StrictlyPiecewiseLearner",
    "StringExtensionLearner",
    "TierStrictlyLocalLearner",
    "factor_key",
    "learn",
    "learner_for",
    "project",
    "sl_factors",
    "sp_automaton",
    "sp_factors",
    "tsl_automaton",
    "tsl_factors",
]
