"""LLM backends behind one protocol: ``complete(messages, schema) -> reply text``.

``OpenAIBackend`` talks to any OpenAI-compatible chat endpoint (OpenAI, vLLM, Ollama, llama.cpp
server, LM Studio) through the ``openai`` package: base URL, model and key from arguments or the
environment (``BISAIL_LLM_BASE_URL``, ``BISAIL_LLM_MODEL``; the key from ``OPENAI_API_KEY`` for
OpenAI itself and from ``BISAIL_LLM_API_KEY`` for any other endpoint, so the OpenAI key never goes
to a third party), images as data URLs
in the messages, JSON-schema structured output with a fallback to plain text when the server refuses
``response_format`` (the reply parser then extracts the JSON), temperature 0.2, a timeout per request
and bounded retries with exponential backoff on timeouts, connection errors, 429 and 5xx. The key is
never logged, printed or written: it is not part of ``repr`` or of any error message.

``ask_objective`` sends a conversation, validates the reply into an Objective and, when the reply is
unusable, asks again with the validation error (bounded); then it fails with one line or hands over
to a fallback (``on_failure``), saying so.
"""

from __future__ import annotations

import base64
import os
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol

from bisail.core.errors import BisailError, ConfigError
from bisail.reasoning.reply import parse_reply

Message = dict[str, Any]


class BackendError(BisailError):
    """An LLM endpoint could not be reached or kept failing (after the bounded retries)."""


class LLMBackend(Protocol):
    name: str

    def complete(self, messages: list[Message], schema: dict[str, Any] | None = None) -> str: ...


def image_data_url(png: bytes) -> str:
    """A PNG as a ``data:`` URL for a chat message's ``image_url`` part."""
    return "data:image/png;base64," + base64.b64encode(png).decode("ascii")


@dataclass
class OpenAIBackend:
    """An OpenAI-compatible chat endpoint (see the module docstring)."""

    model: str
    base_url: str | None = None
    api_key: str = field(default="", repr=False)
    temperature: float = 0.2
    timeout: float = 60.0
    retries: int = 3
    backoff: float = 0.5  # seconds before the first retry, doubled each time
    structured: bool = True  # ask for JSON-schema output; switched off if the server refuses it
    name: str = "openai"
    log: list[str] = field(default_factory=list, repr=False)  # what happened per request (no secrets)

    @classmethod
    def from_env(
        cls, model: str | None = None, base_url: str | None = None, api_key: str | None = None, **kw: Any
    ) -> OpenAIBackend:
        model = model or os.environ.get("BISAIL_LLM_MODEL")
        base_url = base_url or os.environ.get("BISAIL_LLM_BASE_URL")
        if not model:
            raise ConfigError("openai backend: no model (pass --model or set BISAIL_LLM_MODEL)")
        # OPENAI_API_KEY goes to OpenAI only; another endpoint gets BISAIL_LLM_API_KEY (a local server: any)
        openai_host = base_url is None or "api.openai.com" in base_url
        key = (
            api_key
            or os.environ.get("BISAIL_LLM_API_KEY")
            or (os.environ.get("OPENAI_API_KEY", "") if openai_host else "none")
        )
        if not key:
            raise ConfigError("openai backend: no API key (set OPENAI_API_KEY; a local server takes any value)")
        return cls(model=model, base_url=base_url, api_key=key, **kw)

    def _client(self) -> Any:
        from openai import OpenAI

        return OpenAI(base_url=self.base_url, api_key=self.api_key, timeout=self.timeout, max_retries=0)

    def complete(self, messages: list[Message], schema: dict[str, Any] | None = None) -> str:
        import openai

        client = self._client()
        where = self.base_url or "api.openai.com"
        last, attempt, switched = "", 0, False
        while attempt <= self.retries:
            kwargs: dict[str, Any] = {"model": self.model, "messages": messages, "temperature": self.temperature}
            if schema is not None and self.structured:
                kwargs["response_format"] = {
                    "type": "json_schema",
                    "json_schema": {"name": "objective", "schema": schema},
                }
            try:
                response = client.chat.completions.create(**kwargs)
                content = response.choices[0].message.content
                if not isinstance(content, str):
                    raise TypeError("the reply has no text content")
                self.log.append(f"attempt {attempt + 1}: ok")
                return content
            except openai.BadRequestError as exc:
                if "response_format" in kwargs and "response_format" in str(exc) and not switched:
                    self.structured, switched = False, True  # no structured output here: plain text, then extract
                    self.log.append(f"attempt {attempt + 1}: response_format refused, asking again as text")
                    continue  # not counted as an attempt
                raise BackendError(f"{where}: request refused (HTTP 400)") from None
            except (openai.AuthenticationError, openai.PermissionDeniedError, openai.NotFoundError) as exc:
                raise BackendError(f"{where}: {type(exc).__name__} (HTTP {exc.status_code})") from None
            except openai.RateLimitError:
                last = "rate limited (HTTP 429)"
            except openai.APITimeoutError:
                last = f"timed out after {self.timeout:g} s"
            except openai.APIStatusError as exc:
                last = f"server error (HTTP {exc.status_code})"
            except openai.APIConnectionError:
                last = "connection failed"
            except (TypeError, AttributeError, IndexError, ValueError):
                last = "malformed response body"
            self.log.append(f"attempt {attempt + 1}: {last}")
            if attempt < self.retries:
                time.sleep(self.backoff * 2**attempt)
            attempt += 1
        raise BackendError(f"{where}: {last}; gave up after {self.retries + 1} attempts")


def ask_objective(
    backend: LLMBackend,
    messages: list[Message],
    scene: Any | None = None,
    schema: dict[str, Any] | None = None,
    attempts: int = 2,
    on_failure: Callable[[str], Any] | None = None,
) -> tuple[Any, list[str]]:
    """Ask until a reply validates (``attempts`` replies at most, each retry told what was wrong);
    returns the objective and a log. Without a valid reply: ``on_failure(reason)`` if given (the log
    says so), else the last reason as a ``BisailError``."""
    log: list[str] = []
    conversation = list(messages)
    reason = ""
    for k in range(attempts):
        try:
            reply = backend.complete(conversation, schema)
        except BackendError as exc:
            reason = str(exc)
            log.append(f"{backend.name}: {reason}")
            break
        try:
            result = parse_reply(reply, scene)
            log.append(f"{backend.name}: reply {k + 1} valid")
            return result, log
        except BisailError as exc:
            reason = str(exc)
            log.append(f"{backend.name}: reply {k + 1} refused: {reason}")
            conversation = [*conversation, {"role": "assistant", "content": reply[:20000]},
                            {"role": "user", "content": f"That reply was refused: {reason}. Answer again with "
                                                        "only the JSON object the schema describes."}]  # fmt: skip
    if on_failure is not None:
        log.append(f"falling back: {reason}")
        return on_failure(reason), log
    raise BackendError(f"{backend.name}: no usable objective ({reason})")
