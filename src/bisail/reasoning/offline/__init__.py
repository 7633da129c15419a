"""The offline reasoning backend (no model endpoint, no network): ``OfflineReasoner`` in its steps,
and ``OfflineBackend`` behind the same protocol as the LLM backends."""

from bisail.reasoning.offline.backend import OfflineBackend
from bisail.reasoning.offline.lexicon import LEXICON, lexicon
from bisail.reasoning.offline.quantities import amount as _amount
from bisail.reasoning.offline.reasoner import OfflineReasoner, Reasoning
from bisail.reasoning.offline.text import ReasoningError, normalise

__all__ = ["LEXICON", "OfflineBackend", "OfflineReasoner", "Reasoning", "ReasoningError", "_amount", "lexicon",
           "normalise"]  # fmt: skip
