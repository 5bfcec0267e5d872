"""Grammatical inference: string extension learners for SL-k, SP-k and TSL-k, the TSL tier
learner, and the SL test.

Stage: inference (Sec. II-A and IV-C of the paper). Words are tuples of symbol names; grammars
are frozen ``Grammar`` values; automata are ``gisynth.automata.dfa.DFA`` tables.
"""

from gisynth.inference.infer import (
    InferenceResult,
    Membership,
    infer_file,
    make_learner,
)
from gisynth.inference.learner import (
    PAUSE,
    Grammar,
    StringExtensionLearner,
    factor_key,
    learn,
    learner_for,
)
from gisynth.inference.sample import Sample, SampleError, read_sample
from gisynth.inference.sl_class import (
    SLVerdict,
    is_sl_k,
    sl_class,
    sl_class_of_semiautomaton,
)
from gisynth.inference.strictly_local import StrictlyLocalLearner, sl_factors
from gisynth.inference.strictly_piecewise import (
    StrictlyPiecewiseLearner,
    sp_automaton,
    sp_factors,
)
from gisynth.inference.tier_learning import TierLearner
from gisynth.inference.tier_local import (
    TierStrictlyLocalLearner,
    project,
    tsl_automaton,
    tsl_factors,
)

__all__ = [
    "PAUSE",
    "Grammar",
    "InferenceResult",
    "Membership",
    "SLVerdict",
    "Sample",
    "SampleError",
    "StrictlyLocalLearner",
    "StrictlyPiecewiseLearner",
    "StringExtensionLearner",
    "TierLearner",
    "TierStrictlyLocalLearner",
    "factor_key",
    "infer_file",
    "is_sl_k",
    "learn",
    "learner_for",
    "make_learner",
    "project",
    "read_sample",
    "sl_class",
    "sl_class_of_semiautomaton",
    "sl_factors",
    "sp_automaton",
    "sp_factors",
    "tsl_automaton",
    "tsl_factors",
]
