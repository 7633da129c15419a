"""The offline reasoner behind the LLM backends' protocol (``complete(messages, schema) -> reply``), so
``ask_objective`` and everything built on a backend can run it: it reads the person's words from the
last user turn (``[task] words``, as ``esa_cot.messages`` writes it) and answers with the ESA-CoT JSON
object an LLM would give. A refusal is a ``BackendError`` carrying the reasoner's one line."""

from __future__ import annotations

import json
import re
from typing import Any

from bisail.core.scene import Scene
from bisail.reasoning.backends import BackendError, Message
from bisail.reasoning.offline.reasoner import OfflineReasoner
from bisail.reasoning.offline.text import ReasoningError


class OfflineBackend:
    """An ``LLMBackend`` that answers from ``scene`` with the offline reasoner."""

    name = "offline"

    def __init__(self, scene: Scene, reasoner: OfflineReasoner | None = None) -> None:
        self.scene = scene
        self.reasoner = reasoner or OfflineReasoner()

    def complete(self, messages: list[Message], schema: dict[str, Any] | None = None) -> str:
        user = next((m for m in reversed(messages) if m.get("role") == "user"), None)
        if user is None:
            raise BackendError("offline backend: no user turn in the conversation")
        content = user["content"]
        if isinstance(content, list):  # text and image parts: the text is the words
            content = " ".join(p.get("text", "") for p in content if isinstance(p, dict) and p.get("type") == "text")
        words = re.sub(rf"^\[{re.escape(self.scene.task)}\]\s*", "", str(content))
        try:
            result = self.reasoner.reason(words, self.scene)
        except ReasoningError as exc:
            raise BackendError(str(exc)) from None
        steps = {k: result.steps[k] for k in ("intent", "context", "augmentation")}
        return json.dumps({**steps, "objective": json.loads(result.objective.model_dump_json())})
