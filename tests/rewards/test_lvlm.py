"""The openai-lvlm describer: the Appendix F parser, and a real HTTP round trip against a
small chat-completions server the test starts."""

from __future__ import annotations

import time

import numpy as np
import pytest
from helpers import ChatServer

from drivevlm_sumo.rewards.semantics.lvlm import LVLMDescriber, parse_selection
from drivevlm_sumo.rewards.vocabulary import CLEAR_ROAD, REFERENCE_DESCRIPTIONS

PED = "A pedestrian is crossing the road ahead"


@pytest.mark.parametrize(
    "answer, expected",
    [
        (f"REASONING: someone steps off the kerb.\nSELECTION: {PED}", PED),
        ("REASONING: x\nSELECTION: a pedestrian is crossing the road ahead.", PED),  # case, dot
        ('SELECTION: "A cyclist is directly ahead on the road"', REFERENCE_DESCRIPTIONS[0]),
        (
            "SELECTION: I pick: A motorcycle is crossing the road ahead, clearly",
            REFERENCE_DESCRIPTIONS[5],
        ),
        ("The scene shows that an animal is on the road near the car.", "An animal is on the road"),
        ("REASONING: all objects are beyond 50 meters.\nSELECTION: none of them", CLEAR_ROAD),
        ("garbled ???", CLEAR_ROAD),
        ("", CLEAR_ROAD),
        (None, CLEAR_ROAD),
    ],
)
def test_parser_on_well_formed_malformed_and_empty_answers(answer, expected):
    assert parse_selection(answer) == expected


FRAMES = [np.full((224, 224, 3), k * 40, np.uint8) for k in range(4)]
DETS = [{"cls": "person", "bbox": (10, 20, 30, 80), "distance_m": 12.0, "actor_id": "p1"}]


def test_one_request_carries_the_four_frames_the_detections_and_the_vocabulary():
    server = ChatServer(f"REASONING: a person walks across.\nSELECTION: {PED}")
    try:
        d = LVLMDescriber(server.url, "qwen3-vl", timeout_s=5, retries=0)
        assert d.ask(FRAMES, DETS) == PED
        (req,) = server.requests
        content = req["messages"][0]["content"]
        images = [c for c in content if c["type"] == "image_url"]
        text = next(c["text"] for c in content if c["type"] == "text")
        assert len(images) == 4 and images[0]["image_url"]["url"].startswith("data:image/png")
        assert "person at 12 m" in text and "REASONING:" in text and "SELECTION:" in text
        assert all(desc in text for desc in REFERENCE_DESCRIPTIONS)
        assert req["model"] == "qwen3-vl"
    finally:
        server.close()


def test_retries_after_a_server_error_and_falls_back_after_a_timeout():
    server = ChatServer(f"SELECTION: {PED}", fail_first=1)
    try:
        d = LVLMDescriber(server.url, "m", timeout_s=5, retries=2)
        assert d.ask(FRAMES, DETS) == PED
        assert len(server.requests) == 2 and d.failures == 0
    finally:
        server.close()
    slow = ChatServer(f"SELECTION: {PED}", delay_s=1.5)
    try:
        d = LVLMDescriber(slow.url, "m", timeout_s=0.3, retries=0)
        assert d.ask(FRAMES, DETS) == CLEAR_ROAD and d.failures == 1
    finally:
        slow.close()


def test_the_api_key_comes_from_the_environment_and_a_refused_one_stops_at_once(monkeypatch):
    from drivevlm_sumo.errors import SemanticBackendError

    server = ChatServer(f"SELECTION: {PED}", api_key="s3cret")
    try:
        monkeypatch.delenv("OPENAI_API_KEY", raising=False)
        d = LVLMDescriber(server.url, "m", timeout_s=5, retries=0)
        with pytest.raises(SemanticBackendError, match=rf"{server.url} refused.*401.*API key"):
            d.ask(FRAMES, DETS)
        monkeypatch.setenv("OPENAI_API_KEY", "s3cret")
        assert LVLMDescriber(server.url, "m", timeout_s=5, retries=0).ask(FRAMES, DETS) == PED
        monkeypatch.setenv("MY_KEY", "s3cret")
        monkeypatch.delenv("OPENAI_API_KEY")
        other = LVLMDescriber(server.url, "m", timeout_s=5, retries=0, api_key_env="MY_KEY")
        assert other.ask(FRAMES, DETS) == PED
        assert server.keys[-2:] == ["Bearer s3cret"] * 2
    finally:
        server.close()


def test_a_failing_server_is_counted_and_stops_the_run_past_the_stated_share():
    from drivevlm_sumo.errors import SemanticBackendError

    server = ChatServer(f"SELECTION: {PED}", status=500)
    try:
        d = LVLMDescriber(
            server.url, "m", timeout_s=5, retries=0, failure_window=4, max_failure_share=0.5
        )
        for n in (1, 2, 3):  # counted, clear road, while the window is not yet full
            assert d.ask(FRAMES, DETS) == CLEAR_ROAD and d.failures == n
        with pytest.raises(SemanticBackendError, match=rf"4 of the last 4 .*{server.url}"):
            d.ask(FRAMES, DETS)
    finally:
        server.close()


def test_batches_run_with_bounded_concurrency():
    server = ChatServer(f"SELECTION: {PED}", delay_s=0.3)
    try:
        d = LVLMDescriber(server.url, "m", timeout_s=5, retries=0, concurrency=4)
        t0 = time.perf_counter()
        out = d.describe_many([(FRAMES[:1], DETS)] * 8)
        elapsed = time.perf_counter() - t0
        assert out == [PED] * 8
        assert 0.55 < elapsed < 1.5  # two waves of four, not eight in a row nor all at once
    finally:
        server.close()


def test_yolo_needs_a_local_weights_file():
    from drivevlm_sumo.errors import ConfigError
    from drivevlm_sumo.rewards.semantics.yolo import YoloDetector

    with pytest.raises(ConfigError, match="local weights file; '/nowhere/y.pt' does not exist"):
        YoloDetector("/nowhere/y.pt")


def test_reward_config_settings_reach_the_lvlm_client():
    from drivevlm_sumo.rewards import make_reward

    reward = make_reward(
        "drivevlm",
        {
            "semantics": {
                "describer": "openai-lvlm",
                "lvlm_base_url": "http://127.0.0.1:9/v1",
                "lvlm_model": "qwen-test",
                "lvlm_timeout_s": 1.5,
                "lvlm_retries": 3,
                "lvlm_concurrency": 7,
            }
        },
    )
    d = reward.semantics.describer
    assert isinstance(d, LVLMDescriber)
    assert (d.model, d.concurrency) == ("qwen-test", 7)
    assert d.client.timeout == 1.5 and d.client.max_retries == 3
    assert str(d.client.base_url).startswith("http://127.0.0.1:9/v1")
