"""The BEV: actors at known offsets land on the expected pixels, in their class colours."""

from __future__ import annotations

import math

import libsumo
import numpy as np
import pytest

from drivevlm_sumo.render.town_map import PALETTE, town_map


def place(vid: str, x: float, y: float, yaw: float, length: float) -> None:
    """Put a vehicle with its footprint centre at (x, y) (SUMO wants the front bumper)."""
    fx, fy = x + 0.5 * length * math.cos(yaw), y + 0.5 * length * math.sin(yaw)
    libsumo.vehicle.moveToXY(vid, "", -1, fx, fy, 90.0 - math.degrees(yaw), keepRoute=2)
    libsumo.vehicle.setSpeed(vid, 0.0)


@pytest.mark.parametrize(
    "bev", [None, {"size": 64, "pixels_per_m": 1.6, "forward_view": 0.75}], ids=["default", "cpu"]
)
def test_actors_at_known_offsets_appear_at_the_expected_pixels(make_env, bev):
    env = make_env(town="town02", density="empty", route=0, bev=bev)
    env.reset(seed=0)
    inner = env.unwrapped
    st = inner.ego.state
    ppm, centre = inner.cfg.bev.pixels_per_m, inner.cfg.bev.size / 2
    ego_row = inner.cfg.bev.size * inner.cfg.bev.forward_view  # 0.75: 3/4 of the view ahead
    fwd = np.array([math.cos(st.yaw), math.sin(st.yaw)])
    left = np.array([-fwd[1], fwd[0]])
    route = libsumo.vehicle.getRoute("ego")
    placed = {"c_ahead": (12.0, 0.0, "car", 4.5), "m_left": (6.0, 3.0, "motorcycle", 2.2)}
    for vid, (_, _, vtype, _) in placed.items():
        libsumo.route.add(f"r_{vid}", route[:1])
        libsumo.vehicle.add(vid, f"r_{vid}", typeID=vtype, departPos="random_free")
    for _ in range(3):  # insert, then pin them in place
        for vid, (ahead, side, _, length) in placed.items():
            x, y = st.xy + ahead * fwd + side * left
            if vid in libsumo.vehicle.getIDList():
                place(vid, x, y, st.yaw, length)
        obs, *_ = env.step(np.array([0.0, -1.0]))
    bev = obs["bev"]
    assert sorted(inner.snapshot.ids) == sorted(placed)
    for vid, (ahead, side, vtype, _) in placed.items():
        col = int(centre - side * ppm)  # left of the ego is left in the image
        row = int(ego_row - ahead * ppm)  # ahead is up
        colour = PALETTE["vehicle" if vtype == "car" else vtype]
        assert tuple(bev[row, col]) == colour, vid
    assert tuple(bev[int(ego_row), int(centre)]) == PALETTE["ego"]


def test_static_layers_are_drawn_once_per_town_and_reused(make_env):
    a = make_env(town="town02", density="empty")
    b = make_env(town="town02", density="empty")
    assert a.unwrapped.bev_renderer.town is b.unwrapped.bev_renderer.town
    assert town_map(a.unwrapped.files.net, 4.0) is a.unwrapped.bev_renderer.town


def test_a_standing_egos_frames_reuse_the_static_layer_and_still_show_the_traffic(make_env):
    """The ego brakes to a stop in regular traffic: while it stands, each BEV is the one a
    fresh renderer draws (the rotated static layer kept from the last pose, the actors
    moved on it), and the layer is rotated again once the ego moves."""
    from drivevlm_sumo.render.bev import BEVRenderer

    env = make_env(town="town02", density="regular", route=0)
    env.reset(seed=3)
    inner = env.unwrapped
    renderer = inner.bev_renderer
    fresh = BEVRenderer(
        renderer.town, renderer.cfg, (inner.cfg.ego.length_m, inner.cfg.ego.width_m)
    )
    reused, last, frames = 0, None, []
    for k in range(60):
        action = np.array([0.0, -1.0 if k < 40 else 1.0])  # stand, then drive off
        obs, *_ = env.step(action)
        st = inner.ego.state
        fresh._static = None
        ahead = inner.tracker.line[inner.tracker.index :][: inner.cfg.bev.route_points]
        again = fresh.render((st.x, st.y), st.yaw, inner.snapshot, ahead)
        assert np.array_equal(obs["bev"], again), k
        pose = (st.x, st.y, st.yaw)
        assert renderer._static is not None and renderer._static[0] == pose
        reused += pose == last
        last = pose
        frames.append(obs["bev"])
    assert reused >= 20  # standing frames drawn on the kept layer
    assert st.speed > 0.5 and not np.array_equal(frames[-1], frames[39])


def test_every_layer_has_its_own_colour():
    colours = list(PALETTE.values())
    assert len(set(colours)) == len(colours)


def test_bev_shows_road_sidewalk_route_and_respects_size(make_env):
    env = make_env(town="town02", density="empty", bev={"size": 128, "pixels_per_m": 3.0})
    obs, _ = env.reset(seed=0)
    bev = obs["bev"]
    assert bev.shape == (128, 128, 3) and bev.dtype == np.uint8
    seen = {tuple(p) for p in bev.reshape(-1, 3)}
    for layer in ("road", "sidewalk", "route", "ego", "offroad"):
        assert PALETTE[layer] in seen, layer
    # the route starts at the ego and leads up the image
    ahead = bev[: 64 - 10, 60:68]
    assert (ahead == PALETTE["route"]).all(axis=-1).any()


def test_traffic_light_state_is_drawn_at_the_stop_line(make_env):
    env = make_env(town="town02", density="empty")
    inner = env.unwrapped
    env.reset(seed=0)
    stop = inner.bev_renderer.town.stop_lines[0]
    # drive the ego (virtually) to 10 m before the stop line, facing it
    a, b = np.array(stop.a), np.array(stop.b)
    mid = (a + b) / 2
    normal = np.array([-(b - a)[1], (b - a)[0]]) / np.linalg.norm(b - a)
    for facing in (normal, -normal):
        pos = mid - 10 * facing
        bev = inner.bev_renderer.render(pos, math.atan2(facing[1], facing[0]), inner.snapshot, None)
        state = inner.snapshot.tls[stop.tls][stop.link].lower()
        key = {"r": "tl_red", "y": "tl_yellow", "g": "tl_green"}[state]
        centre = inner.cfg.bev.size // 2
        patch = bev[centre - 40 - 3 : centre - 40 + 4, centre - 8 : centre + 8]
        if (patch == PALETTE[key]).all(axis=-1).any():
            return
    raise AssertionError("stop line colour not found 10 m ahead")
