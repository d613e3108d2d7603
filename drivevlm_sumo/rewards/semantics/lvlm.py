"""The dynamic-pathway describer as a client of an OpenAI-compatible chat server
(vLLM serving Qwen3-VL-4B-Instruct in the paper, Appendix F).

One request carries the K+1 camera frames and the detections; the structured prompt lists
the ten reference descriptions and asks for ``REASONING:`` then ``SELECTION:``. The answer
is matched exactly (the SELECTION field against the vocabulary), then by a scan of the
whole text, else it falls back to the clear-road description. Requests have a timeout and
retries; a batch of requests runs with bounded concurrency.

A server that fails says so (docs/rewards.md#semantic-back-ends): the API key comes from
the environment variable ``api_key_env`` (``OPENAI_API_KEY``; ``--lvlm-api-key`` sets it
for the command), never from a config or run folder; a refused key (401, 403) stops the
run at once, naming the server; any other failed request (after the client's retries)
falls back to the clear road and is counted (the ``describer_failures`` reward term), and
once more than ``max_failure_share`` of the last ``failure_window`` requests failed the
run stops, naming the server.
"""

from __future__ import annotations

import base64
import os
import re
import threading
from collections import deque
from collections.abc import Sequence
from concurrent.futures import ThreadPoolExecutor
from typing import Any

import cv2
import numpy as np

from drivevlm_sumo.errors import ConfigError, SemanticBackendError
from drivevlm_sumo.rewards.vocabulary import CLEAR_ROAD, REFERENCE_DESCRIPTIONS

PROMPT = """You are the safety monitor of an autonomous car. The images are the last {n} \
front-camera frames, oldest first. Objects detected in the newest frame:
{detections}

Choose the ONE description below that best matches the main risk ahead of the car. If \
every object is farther than 50 meters or nothing endangers the car, choose the last one.
Available descriptions:
{vocabulary}

Answer exactly in this format:
REASONING: [brief explanation]
SELECTION: [copy exactly one description from the list]"""


def _norm(text: str) -> str:
    return re.sub(r"[^a-z ]", "", text.lower()).strip()


def parse_selection(answer: str | None) -> str:
    """The reference description an LVLM answer selects (Appendix F matching)."""
    if not answer:
        return CLEAR_ROAD
    vocab = {_norm(d): d for d in REFERENCE_DESCRIPTIONS}
    m = re.search(r"SELECTION\s*:\s*(.+)", answer, flags=re.IGNORECASE)
    if m:
        selected = _norm(m.group(1).strip().splitlines()[0])
        if selected in vocab:  # exact match of the field
            return vocab[selected]
        for key, desc in vocab.items():  # the field holds one description among other words
            if key in selected:
                return desc
    text = _norm(answer)
    hits = [(text.find(key), desc) for key, desc in vocab.items() if key in text]
    if hits:  # full-text scan: the first description mentioned
        return min(hits)[1]
    return CLEAR_ROAD


def format_detections(detections: Sequence[dict[str, Any]]) -> str:
    if not detections:
        return "- none"
    return "\n".join(
        f"- {d['cls']} at {d['distance_m']:.0f} m, box {tuple(d['bbox'])}" for d in detections
    )


def image_url(frame: np.ndarray) -> str:
    ok, png = cv2.imencode(".png", frame[:, :, ::-1])
    if not ok:  # pragma: no cover
        raise ValueError("could not encode a camera frame")
    return "data:image/png;base64," + base64.b64encode(png.tobytes()).decode()


def build_messages(frames: Sequence[np.ndarray], detections) -> list[dict[str, Any]]:
    vocabulary = "\n".join(f"{i}. {d}" for i, d in enumerate(REFERENCE_DESCRIPTIONS, 1))
    text = PROMPT.format(
        n=len(frames), detections=format_detections(detections), vocabulary=vocabulary
    )
    content: list[dict[str, Any]] = [
        {"type": "image_url", "image_url": {"url": image_url(f)}} for f in frames
    ]
    content.append({"type": "text", "text": text})
    return [{"role": "user", "content": content}]


class LVLMDescriber:
    """Describer (Eq. 5) backed by an OpenAI-compatible chat-completions server."""

    name = "openai-lvlm"
    needs_images = True

    def __init__(
        self,
        base_url: str,
        model: str,
        timeout_s: float = 30.0,
        retries: int = 2,
        concurrency: int = 4,
        max_tokens: int = 256,
        api_key_env: str = "OPENAI_API_KEY",
        failure_window: int = 20,
        max_failure_share: float = 0.5,
    ):
        try:
            import openai
        except ImportError as exc:  # pragma: no cover - depends on the install
            raise ConfigError(
                f"the openai-lvlm back end needs `pip install openai` ({exc})"
            ) from None
        key = os.environ.get(api_key_env) or "EMPTY"  # vLLM without --api-key takes any
        self.client = openai.OpenAI(
            base_url=base_url, api_key=key, timeout=timeout_s, max_retries=retries
        )
        self.base_url, self.api_key_env = base_url, api_key_env
        self.model = model
        self.concurrency = concurrency
        self.max_tokens = max_tokens
        self.failures = 0  # requests that failed after all retries (fell back to clear road)
        self.recent: deque[bool] = deque(maxlen=failure_window)  # True: that request failed
        self.max_failure_share = max_failure_share
        self._lock = threading.Lock()
        self.last_answer: str | None = None

    def ask(self, frames: Sequence[np.ndarray], detections) -> str:
        """One request; the selected description (clear road if the request failed)."""
        import openai

        messages: Any = build_messages(frames, detections)
        try:
            resp = self.client.chat.completions.create(
                model=self.model,
                messages=messages,
                max_tokens=self.max_tokens,
                temperature=0.0,
            )
            answer = resp.choices[0].message.content
            failed = None
        except (openai.AuthenticationError, openai.PermissionDeniedError) as exc:
            raise SemanticBackendError(
                f"the LVLM server {self.base_url} refused the request ({exc.status_code}): "
                f"set its API key in ${self.api_key_env} or with --lvlm-api-key"
            ) from None
        except openai.OpenAIError as exc:
            answer, failed = None, f"{type(exc).__name__}: {exc}"
        self._count(failed)
        self.last_answer = answer
        return parse_selection(answer)

    def _count(self, failed: str | None) -> None:
        """Record one request; stop the run when too many of the last ones failed."""
        with self._lock:
            self.recent.append(failed is not None)
            if failed is None:
                return
            self.failures += 1
            n, bad = len(self.recent), sum(self.recent)
            if n == self.recent.maxlen and bad > self.max_failure_share * n:
                raise SemanticBackendError(
                    f"{bad} of the last {n} requests to the LVLM server {self.base_url} "
                    f"failed (more than {self.max_failure_share:.0%}; last: {failed})"
                )

    def describe(self, ctx, detections) -> str:
        frames = ctx.camera_window or [ctx.scene.camera()]
        return self.ask(frames, detections)

    def describe_many(self, requests: Sequence[tuple[Sequence[np.ndarray], Any]]) -> list[str]:
        """Several (frames, detections) requests, at most ``concurrency`` at a time."""
        with ThreadPoolExecutor(max_workers=self.concurrency) as pool:
            return list(pool.map(lambda r: self.ask(*r), requests))
