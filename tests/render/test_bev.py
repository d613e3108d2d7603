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


MASKS_BEV = {"size": 64, "pixels_per_m": 1.6, "forward_view": 0.75, "mode": "masks"}


def test_masks_bev_puts_each_actor_in_its_class_channel_only(make_env):
    """The same scene as the RGB test in the masks mode: a car 12 m ahead and a motorcycle
    6 m ahead, 3 m to the left, each 255 in its own class channel and 0 in the others; the
    ego in its channel, on the road channel; the route leading up the image."""
    from drivevlm_sumo.render.bev import MASK_LAYERS, bev_rgb

    env = make_env(town="town02", density="empty", route=0, bev=MASKS_BEV)
    env.reset(seed=0)
    inner = env.unwrapped
    assert env.observation_space["bev"].shape == (64, 64, len(MASK_LAYERS))
    st = inner.ego.state
    fwd = np.array([math.cos(st.yaw), math.sin(st.yaw)])
    left = np.array([-fwd[1], fwd[0]])
    route = libsumo.vehicle.getRoute("ego")
    placed = {"c_ahead": (12.0, 0.0, "car", 4.5), "m_left": (6.0, 3.0, "motorcycle", 2.2)}
    for vid, _ in placed.items():
        libsumo.route.add(f"r_{vid}", route[:1])
        libsumo.vehicle.add(vid, f"r_{vid}", typeID=placed[vid][2], departPos="random_free")
    for _ in range(3):
        for vid, (ahead, side, _, length) in placed.items():
            if vid in libsumo.vehicle.getIDList():
                place(vid, *(st.xy + ahead * fwd + side * left), st.yaw, length)
        obs, *_ = env.step(np.array([0.0, -1.0]))
    bev = obs["bev"]
    assert bev.shape == (64, 64, len(MASK_LAYERS)) and set(np.unique(bev)) <= {0, 255}
    layer = {name: i for i, name in enumerate(MASK_LAYERS)}
    classes = ["vehicle", "motorcycle", "bicycle", "pedestrian", "animal"]
    for vid, (ahead, side, vtype, _) in placed.items():
        row, col = int(48 - ahead * 1.6), int(32 - side * 1.6)
        own = "vehicle" if vtype == "car" else vtype
        assert bev[row, col, layer[own]] == 255, vid
        assert all(bev[row, col, layer[k]] == 0 for k in classes if k != own), vid
        assert bev[:, :, layer[own]].sum() > 0
    assert bev[48, 32, layer["ego"]] == 255 and bev[48, 32, layer["road"]] == 255
    assert bev[:40, 28:36, layer["route"]].any()
    assert bev[:, :, layer["bicycle"]].sum() == bev[:, :, layer["pedestrian"]].sum() == 0
    # the picture paints each layer in the RGB mode's colour
    rgb = bev_rgb(bev)
    assert tuple(rgb[int(48 - 12 * 1.6), 32]) == PALETTE["vehicle"]
    assert tuple(rgb[48, 32]) == PALETTE["ego"]


def test_masks_and_rgb_bevs_show_the_same_town(make_env):
    """At one pose the masks' road, sidewalk and crosswalk channels are where the RGB BEV
    has those colours (lane markings, stop lines and the ego are drawn over them)."""
    from drivevlm_sumo.config import BEVConfig
    from drivevlm_sumo.render.bev import MASK_LAYERS, BEVRenderer

    env = make_env(town="town02", density="empty", route=0)
    env.reset(seed=0)
    inner = env.unwrapped
    st = inner.ego.state
    kw = {"size": 200, "pixels_per_m": 2.0}  # 100 m around the ego: crosswalks in view
    town = town_map(inner.files.net, 2.0)
    ego = (inner.cfg.ego.length_m, inner.cfg.ego.width_m)
    rgb = BEVRenderer(town, BEVConfig(**kw), ego).render(st.xy, st.yaw, inner.snapshot, None)
    masks = BEVRenderer(town, BEVConfig(mode="masks", **kw), ego).render(
        st.xy, st.yaw, inner.snapshot, None
    )
    drawn_over = masks[..., MASK_LAYERS.index("lane_marking")] > 0
    drawn_over |= masks[..., MASK_LAYERS.index("ego")] > 0
    for light in ("tl_red", "tl_yellow", "tl_green"):
        drawn_over |= (rgb == PALETTE[light]).all(axis=-1)
    for name in ("road", "sidewalk", "crosswalk"):
        in_rgb = (rgb == PALETTE[name]).all(axis=-1)
        in_masks = masks[..., MASK_LAYERS.index(name)] > 0
        assert in_rgb.any()
        assert np.array_equal(in_rgb & ~drawn_over, in_masks & ~drawn_over), name


def test_min_actor_size_draws_a_pedestrian_larger(make_env):
    """A pedestrian (0.3 m x 0.5 m) 5 m ahead is drawn as a square of min_actor_m a side:
    at 4 px/m 3.2 px with the default 0.8 m, 5 px with 1.25 m (plus the filled edge)."""
    from helpers import snapshot

    from drivevlm_sumo.config import BEVConfig
    from drivevlm_sumo.render.bev import MASK_LAYERS, BEVRenderer
    from drivevlm_sumo.sim.snapshot import PEDESTRIAN

    env = make_env(town="town02", density="empty", route=0)
    env.reset(seed=0)
    inner = env.unwrapped
    town = town_map(inner.files.net, 4.0)
    ego = (inner.cfg.ego.length_m, inner.cfg.ego.width_m)
    snap = snapshot([(5.0, 0.0, 0.0, 0.0, 0.0, PEDESTRIAN)], ["p0"])
    counts = {}
    for side in (0.8, 1.25):
        cfg = BEVConfig(size=64, pixels_per_m=4.0, mode="masks", min_actor_m=side)
        bev = BEVRenderer(town, cfg, ego).render(np.array([0.0, 0.0]), 0.0, snap, None)
        drawn = bev[..., MASK_LAYERS.index("pedestrian")] > 0
        rows, cols = np.nonzero(drawn)
        assert 32 - 5 * 4 in rows and 32 in cols  # centred 20 px above the ego
        for covered in (np.ptp(rows) + 1, np.ptp(cols) + 1):
            assert round(side * 4) <= covered <= round(side * 4) + 2, (side, covered)
        counts[side] = int(drawn.sum())
    assert counts[1.25] > counts[0.8]


def test_masks_bev_stops_at_red_and_yellow_lights_only(make_env):
    from drivevlm_sumo.config import BEVConfig
    from drivevlm_sumo.render.bev import MASK_LAYERS, BEVRenderer

    env = make_env(town="town02", density="empty")
    env.reset(seed=0)
    inner = env.unwrapped
    town = town_map(inner.files.net, 4.0)
    ego = (inner.cfg.ego.length_m, inner.cfg.ego.width_m)
    renderer = BEVRenderer(town, BEVConfig(size=96, pixels_per_m=4.0, mode="masks"), ego)
    stop = town.stop_lines[0]
    a, b = np.array(stop.a), np.array(stop.b)
    normal = np.array([-(b - a)[1], (b - a)[0]]) / np.linalg.norm(b - a)
    pos, yaw = (a + b) / 2 - 10 * normal, math.atan2(normal[1], normal[0])
    snap = inner.snapshot
    seen = {}
    for letter in ("r", "y", "g"):
        state = dict(snap.tls)
        links = list(state[stop.tls])
        links[stop.link] = letter
        state[stop.tls] = "".join(links)
        snap.tls = state
        bev = renderer.render(pos, yaw, snap, None)
        seen[letter] = int((bev[..., MASK_LAYERS.index("stop")] > 0).sum())
    assert seen["r"] > 0 and seen["y"] > 0
    assert seen["g"] < seen["r"]  # the other stop lines in view may still be red


def test_bev_mode_and_picture_refuse_what_they_do_not_know():
    from drivevlm_sumo.config import BEVConfig
    from drivevlm_sumo.errors import ConfigError
    from drivevlm_sumo.render.bev import bev_rgb

    with pytest.raises(ConfigError, match="'semantic'.*allowed: rgb, masks"):
        BEVConfig(mode="semantic")
    with pytest.raises(ConfigError, match="min_actor_m"):
        BEVConfig(min_actor_m=0.0)
    with pytest.raises(ValueError, match="3 or 12 channels"):
        bev_rgb(np.zeros((8, 8, 5), np.uint8))


def test_the_policy_network_reads_a_masks_bev():
    """The features extractor takes the 12-channel BEV, channels last as the env gives
    it or first as SB3 hands it over, and its first layer sees 12 input channels."""
    import torch
    from stable_baselines3.common.vec_env import VecTransposeImage

    from drivevlm_sumo.config import BEVConfig, EnvConfig
    from drivevlm_sumo.networks import DriveFeatures
    from drivevlm_sumo.observations import observation_spaces

    space = observation_spaces(EnvConfig(bev=BEVConfig(**MASKS_BEV)), ("bev", "ego_state"))
    first = type(space)({**space.spaces, "bev": VecTransposeImage.transpose_space(space["bev"])})
    assert first["bev"].shape == (12, 64, 64)
    kw = {
        "conv_channels": [8, 16, 32, 32, 64, 64],
        "conv_kernels": [4, 3, 3, 3, 3, 3],
        "conv_strides": [2, 2, 2, 1, 1, 1],
    }
    for s in (space, first):
        net = DriveFeatures(s, bev_dim=32, vector_dim=0, **kw)
        assert net.cnn[0][0].in_channels == 12
    out = net({"bev": torch.zeros(2, 12, 64, 64), "ego_state": torch.zeros(2, 3)})
    assert out.shape == (2, 32 + 3)
