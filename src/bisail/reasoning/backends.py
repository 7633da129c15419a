"""LLM backends behind one protocol: ``complete(messages, schema) -> reply text``.

``OpenAIBackend`` talks to any OpenAI-compatible chat endpoint (OpenAI, vLLM, Ollama, llama.cpp
server, LM Studio) through the ``openai`` package: base URL, model and key from arguments or the
environment (``BISAIL_LLM_BASE_URL``, ``BISAIL_LLM_MODEL``; the key from ``OPENAI_API_KEY`` for
OpenAI itself and from ``BISAIL_LLM_API_KEY`` for any other endpoint, so the OpenAI key never goes
to a third party), images as data URLs
in the messages, JSON-schema structured output with a fallback to plain text when the server refuses
``response_format`` (the reply parser then extracts the JSON), temperature 0.2, and bounded retries
with exponential backoff on timeouts, connection errors, 429 and 5xx. Time is bounded whole: each
request by ``timeout`` from its first byte sent to its last byte read (a server that streams one byte
every few seconds does not hold it longer), and a whole ``complete`` by ``deadline``, its retries and
waits included; a ``Retry-After`` is honoured up to ``max_retry_after`` and a longer one ends the
retries at once. The key is never logged, printed or written: it is not part of ``repr`` or of any
error message.

``ask_objective`` sends a conversation, validates the reply into an Objective and, when the reply is
unusable, asks again with the validation error (bounded); then it fails with one line or hands over
to a fallback (``on_failure``), saying so.
"""

from __future__ import annotations

import base64
import email.utils
import os
import threading
import time
from collections.abc import Callable
from dataclasses import dataclass, field
from typing import Any, Protocol

from bisail.core.errors import BisailError, ConfigError
from bisail.core.scene import Scene
from bisail.reasoning.reply import parse_reply

Message = dict[str, Any]


class BackendError(BisailError):
    """An LLM backend gave no usable answer."""


class EndpointError(BackendError):
    """The LLM endpoint could not be reached, refused the request or kept failing (after the bounded
    retries): no other request to it would fare better, so a benchmark stops here."""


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
    timeout: float = 60.0  # one request, whole: connect, send, and every byte of the reply
    retries: int = 3
    backoff: float = 0.5  # seconds before the first retry, doubled each time
    deadline: float = 180.0  # one complete(): every attempt and every wait between them
    max_retry_after: float = 30.0  # a server asking to wait longer than this ends the retries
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

    def _request(self, kwargs: dict[str, Any], limit: float) -> Any:
        """One chat completion, abandoned after ``limit`` seconds whatever the server does (the
        client's own timeout is per read, so a slowly streaming server would pass it)."""
        client, box = self._client(), {}

        def call() -> None:
            try:
                box["response"] = client.chat.completions.create(**kwargs)
            except BaseException as exc:  # handed to the caller's thread
                box["error"] = exc

        worker = threading.Thread(target=call, name="bisail-llm-request", daemon=True)
        worker.start()
        worker.join(limit)
        if worker.is_alive():
            client.close()  # the worker's next read fails, or its per-read timeout ends it
            raise _Deadline
        client.close()
        if "error" in box:
            raise box["error"]
        return box["response"]

    def complete(self, messages: list[Message], schema: dict[str, Any] | None = None) -> str:
        import openai

        where = self.base_url or "api.openai.com"
        end = time.monotonic() + self.deadline
        last, attempt, switched = "", 0, False
        while attempt <= self.retries:
            limit = min(self.timeout, end - time.monotonic())
            if limit <= 0:
                raise EndpointError(f"{where}: {last or 'no reply'}; gave up at the {self.deadline:g} s deadline")
            wait = self.backoff * 2**attempt
            kwargs: dict[str, Any] = {"model": self.model, "messages": messages, "temperature": self.temperature}
            if schema is not None and self.structured:
                kwargs["response_format"] = {
                    "type": "json_schema",
                    "json_schema": {"name": "objective", "schema": schema},
                }
            try:
                response = self._request(kwargs, limit)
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
                raise BackendError(f"{where}: request refused (HTTP 400)") from None  # this request, not the endpoint
            except (openai.AuthenticationError, openai.PermissionDeniedError, openai.NotFoundError) as exc:
                raise EndpointError(f"{where}: {type(exc).__name__} (HTTP {exc.status_code})") from None
            except openai.RateLimitError as exc:
                last = "rate limited (HTTP 429)"
                wait = self._retry_after(exc, wait, where, last)
            except (openai.APITimeoutError, _Deadline):
                last = f"timed out after {limit:g} s"
            except openai.APIStatusError as exc:
                last = f"server error (HTTP {exc.status_code})"
                wait = self._retry_after(exc, wait, where, last)
            except openai.APIConnectionError:
                last = "connection failed"
            except (TypeError, AttributeError, IndexError, ValueError):
                last = "malformed response body"
            self.log.append(f"attempt {attempt + 1}: {last}")
            if attempt < self.retries:
                if time.monotonic() + wait >= end:
                    raise EndpointError(f"{where}: {last}; gave up at the {self.deadline:g} s deadline")
                time.sleep(wait)
            attempt += 1
        # a body without text (a model that declines this one prompt) is about the request, not the endpoint
        error = BackendError if last == "malformed response body" else EndpointError
        raise error(f"{where}: {last}; gave up after {self.retries + 1} attempts")

    def _retry_after(self, exc: Any, wait: float, where: str, last: str) -> float:
        """The wait before the next attempt: the backoff, or the server's ``Retry-After`` when it asks
        for longer; one asking for more than ``max_retry_after`` ends the retries now."""
        asked = retry_after_seconds(getattr(getattr(exc, "response", None), "headers", None) or {})
        if asked is None:
            return wait
        if asked > self.max_retry_after:
            raise EndpointError(
                f"{where}: {last}; the server asks to retry after {asked:g} s, more than the "
                f"{self.max_retry_after:g} s this client waits"
            ) from None
        return max(wait, asked)


class _Deadline(Exception):
    """A request ran past its whole-request time limit."""


def retry_after_seconds(headers: Any) -> float | None:
    """Seconds a response's ``Retry-After`` (seconds or an HTTP date) or ``retry-after-ms`` asks
    for, or None when it asks nothing readable."""
    try:
        if headers.get("retry-after-ms") is not None:
            return max(float(headers["retry-after-ms"]) / 1000, 0.0)
        value = headers.get("retry-after")
        if value is None:
            return None
        try:
            seconds = float(value)
        except ValueError:
            seconds = email.utils.parsedate_to_datetime(value).timestamp() - time.time()
    except (TypeError, ValueError, OverflowError):
        return None
    return max(seconds, 0.0) if seconds == seconds else None  # NaN asks nothing


def ask_objective(
    backend: LLMBackend,
    messages: list[Message],
    scene: Scene | None = None,
    schema: dict[str, Any] | None = None,
    attempts: int = 2,
    on_failure: Callable[[str], Any] | None = None,
) -> tuple[Any, list[str]]:
    """Ask until a reply validates (``attempts`` replies at most, each retry told what was wrong);
    returns the objective and a log. Without a valid reply: ``on_failure(reason)`` if given (the log
    says so), else the last reason as a ``BisailError``."""
    log: list[str] = []
    conversation = list(messages)
    reason, unreachable = "", False
    for k in range(attempts):
        try:
            reply = backend.complete(conversation, schema)
        except BackendError as exc:
            reason, unreachable = str(exc), isinstance(exc, EndpointError)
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
    raise (EndpointError if unreachable else BackendError)(f"{backend.name}: no usable objective ({reason})")
