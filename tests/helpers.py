"""Helpers shared by the tests: scenes (real SUMO actors placed by libsumo), a local
OpenAI-compatible chat server, and the processes below a process (from /proc)."""

from __future__ import annotations

import json
import math
import os
import threading
import time
from http.server import BaseHTTPRequestHandler, ThreadingHTTPServer

import libsumo
import numpy as np

from drivevlm_sumo.nets.geometry import RoadNetwork
from drivevlm_sumo.nets.registry import town_files
from drivevlm_sumo.sim.snapshot import Snapshot

# a SAC small enough to train and select in seconds (test_select, test_trust)
SMALL_SAC = {
    "learning_starts": 32,
    "batch_size": 16,
    "buffer_size": 2000,
    "train_freq": 16,
    "gradient_steps": 1,
    "net_arch": [16, 16],
}


def snapshot(rows: list[tuple], ids: list[str] | None = None, time_s: float = 0.0) -> Snapshot:
    """A hand-made snapshot: rows of (x, y, z, yaw, speed, class), ids a0, a1, ..."""
    data = np.array(rows, dtype=float).reshape(-1, 6)
    return Snapshot(
        time_s,
        ids if ids is not None else [f"a{i}" for i in range(len(rows))],
        data[:, 5].astype(np.int8),
        data[:, :2],
        data[:, 2],
        data[:, 3],
        data[:, 4],
        {},
        rows,
    )


def straight_start(town: str = "town02", room: float = 60.0) -> int:
    """A test route whose first edge is straight for ``room`` m ahead of the ego."""
    files = town_files(town)
    net = RoadNetwork(files.net)
    points = files.load_points()
    for i, r in enumerate(files.load_routes()):
        p = points[r.start]
        if net.net.getLane(p.lane).getLength() - p.pos > room and p.angle % 90 == 0:
            return i
    raise AssertionError("no straight start")


def standing_person(env, pid: str, ahead_m: float) -> tuple[np.ndarray, float]:
    """Add a waiting person; returns the spot ``ahead_m`` ahead of the ego and an angle
    facing along the ego, for ``libsumo.person.moveToXY(pid, "", *spot, angle, 2)``."""
    st = env.unwrapped.ego.state
    spot = st.xy + ahead_m * np.array([math.cos(st.yaw), math.sin(st.yaw)])
    walkway = env.unwrapped.network.walkable_edges()[0].getID()
    libsumo.person.add(pid, walkway, 0.0)
    libsumo.person.appendWaitingStage(pid, 1000)
    return spot, 90.0 - math.degrees(st.yaw)


def person_ahead(gap_m: float, ego_speed: float, seen: bool = True):
    """A recorded scene: the ego (4.6 m long) heading east at ``ego_speed`` m/s and a
    pedestrian standing in its lane ``gap_m`` beyond its front bumper, detected."""
    from drivevlm_sumo.config import EgoConfig
    from drivevlm_sumo.rewards.context import RewardContext, Scene
    from drivevlm_sumo.sim.ego import EgoState
    from drivevlm_sumo.sim.snapshot import PEDESTRIAN

    x = 2.3 + 0.15 + gap_m  # ego half length + pedestrian half length (0.3 m deep)
    rows = [(x, 0.0, 0.0, 0.0, 0.0, PEDESTRIAN)]
    snap = snapshot(rows, ["p0"], time_s=12.5)
    det = {
        "cls": "person",
        "bbox": (100, 60, 120, 160),
        "distance_m": x,
        "actor_id": "p0",
        "visible_fraction": 1.0,
    }
    info = {"lateral_deviation_m": 0.0, "heading_error_rad": 0.0, "collision": None}
    return RewardContext(
        1,
        0.1,
        info,
        (0.0, 0.0),
        (0.0, 0.0),
        ego_speed * 3.6,
        ego_speed * 3.6,
        0.0,
        Scene(
            snap,
            EgoState(0.0, 0.0, 0.0, ego_speed),
            EgoConfig().length_m,
            EgoConfig().width_m,
            detections=[det] if seen else [],
        ),
    )


class ChatServer:
    """A minimal OpenAI-compatible /v1/chat/completions endpoint on localhost."""

    def __init__(
        self,
        answer: str,
        delay_s: float = 0.0,
        fail_first: int = 0,
        status: int = 200,
        api_key: str | None = None,
    ):
        """``status``: what every request is answered with (500: a broken server);
        ``api_key``: requests without ``Authorization: Bearer <api_key>`` get a 401."""
        self.answer, self.delay_s, self.fail_first = answer, delay_s, fail_first
        self.status, self.api_key = status, api_key
        self.requests: list[dict] = []
        self.keys: list[str | None] = []
        outer = self

        class Handler(BaseHTTPRequestHandler):
            def log_message(self, *args):
                pass

            def do_POST(self):
                body = json.loads(self.rfile.read(int(self.headers["Content-Length"])))
                outer.requests.append(body)
                outer.keys.append(self.headers.get("Authorization"))
                refused = outer.api_key is not None and (
                    self.headers.get("Authorization") != f"Bearer {outer.api_key}"
                )
                if len(outer.requests) <= outer.fail_first:
                    self.send_response(500)
                    self.end_headers()
                    return
                if refused or outer.status != 200:
                    error = json.dumps({"error": {"message": "no", "type": "x"}}).encode()
                    self.send_response(401 if refused else outer.status)
                    self.send_header("Content-Type", "application/json")
                    self.send_header("Content-Length", str(len(error)))
                    self.end_headers()
                    self.wfile.write(error)
                    return
                time.sleep(outer.delay_s)
                payload = {
                    "id": "x",
                    "object": "chat.completion",
                    "created": 0,
                    "model": body["model"],
                    "choices": [
                        {
                            "index": 0,
                            "finish_reason": "stop",
                            "message": {"role": "assistant", "content": outer.answer},
                        }
                    ],
                    "usage": {"prompt_tokens": 1, "completion_tokens": 1, "total_tokens": 2},
                }
                data = json.dumps(payload).encode()
                self.send_response(200)
                self.send_header("Content-Type", "application/json")
                self.send_header("Content-Length", str(len(data)))
                self.end_headers()
                self.wfile.write(data)

        self.httpd = ThreadingHTTPServer(("127.0.0.1", 0), Handler)
        self.url = f"http://127.0.0.1:{self.httpd.server_address[1]}/v1"
        threading.Thread(target=self.httpd.serve_forever, daemon=True).start()

    def close(self):
        self.httpd.shutdown()


def descendants(pid: int) -> list[int]:
    """Every process below ``pid``, from /proc (children first, then theirs)."""
    parents: dict[int, int] = {}
    for entry in os.listdir("/proc"):
        if entry.isdigit():
            try:
                with open(f"/proc/{entry}/stat") as f:
                    parents[int(entry)] = int(f.read().rsplit(")", 1)[1].split()[1])
            except (FileNotFoundError, ProcessLookupError, IndexError, ValueError):
                continue
    found, frontier = [], [pid]
    while frontier:
        below = [p for p, parent in parents.items() if parent in frontier]
        found += below
        frontier = below
    return found


def cmdline(pid: int) -> bytes:
    try:
        with open(f"/proc/{pid}/cmdline", "rb") as f:
            return f.read()
    except (FileNotFoundError, ProcessLookupError):
        return b""


def alive(pid: int) -> bool:
    try:
        with open(f"/proc/{pid}/status") as f:
            return "\nState:\tZ" not in f.read()  # a zombie has ended
    except FileNotFoundError:
        return False
