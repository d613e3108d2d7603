"""The pseudo front camera: pinhole geometry, range, occlusion and detections."""

from __future__ import annotations

import math

import cv2
import libsumo
import numpy as np
import pytest
from helpers import snapshot
from typer.testing import CliRunner

from drivevlm_sumo.cli import app
from drivevlm_sumo.config import CameraConfig
from drivevlm_sumo.nets.registry import town_files
from drivevlm_sumo.render.camera import Box, CameraRenderer
from drivevlm_sumo.render.town_map import PALETTE, town_map

CFG = CameraConfig()
EGO = (100.0, 1.75, 0.0)  # on town02's southern street, looking east


@pytest.fixture(scope="module")
def camera():
    return CameraRenderer(town_map(town_files("town02").net, 4.0), CFG)


def pinhole(point_ego: tuple[float, float, float]) -> tuple[float, float]:
    """Pixel of a point given in the ego frame (x forward, y left, z up), by hand."""
    f = (CFG.width / 2) / math.tan(math.radians(CFG.fov_deg / 2))
    x, y, z = point_ego[0] - CFG.forward_m, point_ego[1], point_ego[2] - CFG.height_m
    pitch = math.radians(CFG.pitch_deg)
    # camera axes: right = -y, down = -z, forward = x; then tilt down by the pitch
    right, down, fwd = -y, -z, x
    down, fwd = (
        math.cos(pitch) * down - math.sin(pitch) * fwd,
        math.sin(pitch) * down + math.cos(pitch) * fwd,
    )
    return CFG.width / 2 + f * right / fwd, CFG.height / 2 + f * down / fwd


def test_a_car_projects_onto_the_pinhole_pixels(camera):
    ex, ey, _ = EGO
    car = (ex + 20.0, ey + 2.0, 0.0, 0.0, 0.0, 0)  # 20 m ahead, 2 m left, facing away
    _, dets = camera.render(*EGO, snapshot([car]))
    assert [d["cls"] for d in dets] == ["car"]
    corners = [
        pinhole((20.0 + a, 2.0 + b, z))
        for a in (-2.25, 2.25)
        for b in (-0.9, 0.9)
        for z in (0.0, 1.5)
    ]
    us, vs = [c[0] for c in corners], [c[1] for c in corners]
    x0, y0, x1, y1 = dets[0]["bbox"]
    assert x0 == pytest.approx(min(us), abs=1.0) and x1 == pytest.approx(max(us), abs=1.0)
    assert y0 == pytest.approx(min(vs), abs=1.0) and y1 == pytest.approx(max(vs), abs=1.0)
    assert dets[0]["visible_fraction"] > 0.95
    assert dets[0]["distance_m"] == pytest.approx(math.hypot(20.0, 2.0))


def test_actors_behind_the_camera_or_out_of_range_are_neither_drawn_nor_detected(camera):
    ex, ey, _ = EGO
    empty, _ = camera.render(*EGO, snapshot([]))
    for offset in (-10.0, CFG.range_m + 5.0):
        img, dets = camera.render(*EGO, snapshot([(ex + offset, ey, 0.0, 0.0, 0.0, 0)]))
        assert dets == []
        assert np.array_equal(img, empty)


def test_occlusion_by_a_truck_sized_box(camera):
    ex, ey, _ = EGO
    truck = Box(ex + 12.0, ey, 0.0, 10.0, 2.5, 0.0, 4.0, (200, 200, 200), "truck", "truck", 12.0)
    hidden = (ex + 25.0, ey, 0.0, 0.0, 0.0, 0)  # straight behind the truck
    _, dets = camera.render(*EGO, snapshot([hidden]), obstacles=[truck])
    assert [d["actor_id"] for d in dets] == ["truck"]
    # a car whose projected centre sits on the truck's left edge: about half of it shows
    u_edge = pinhole((7.0, 1.25, 1.0))[0]
    f = (CFG.width / 2) / math.tan(math.radians(CFG.fov_deg / 2))
    lateral = (CFG.width / 2 - u_edge) / f * (25.0 - CFG.forward_m)
    half = (ex + 25.0, ey + lateral, 0.0, 0.0, 0.0, 0)
    _, dets = camera.render(*EGO, snapshot([half]), obstacles=[truck])
    car = [d for d in dets if d["cls"] == "car"]
    assert len(car) == 1
    assert 0.3 < car[0]["visible_fraction"] < 0.7


def test_a_pedestrian_on_a_crosswalk_ahead_is_detected_as_a_person(make_env):
    env = make_env(
        town="town02", density="empty", observations=("bev", "ego_state", "waypoints", "camera")
    )
    env.reset(seed=0)
    inner = env.unwrapped
    st = inner.ego.state
    c, s = math.cos(st.yaw), math.sin(st.yaw)
    target = None
    for edge in inner.network.net.getEdges(withInternal=True):
        if edge.getFunction() != "crossing":
            continue
        mid = np.mean(edge.getLanes()[0].getShape(), axis=0)[:2]
        d = mid - st.xy
        fwd, left = c * d[0] + s * d[1], -s * d[0] + c * d[1]
        if 6.0 < fwd < 40.0 and abs(left) < 0.6 * fwd:
            target, ego_frame = mid, (fwd, left)
            break
    assert target is not None, "no crosswalk ahead of the start"
    walk = inner.network.walkable_edges()[0].getID()
    libsumo.person.add("p_cross", walk, 0.0)
    libsumo.person.appendWaitingStage("p_cross", 1000)
    env.step(np.array([0.0, -1.0]))
    libsumo.person.moveToXY("p_cross", "", *target, keepRoute=2)
    obs, _, _, _, info = env.step(np.array([0.0, -1.0]))
    people = [d for d in info["detections"] if d["actor_id"] == "p_cross"]
    assert len(people) == 1 and people[0]["cls"] == "person"
    u, v = pinhole((ego_frame[0], ego_frame[1], 0.9))
    x0, y0, x1, y1 = people[0]["bbox"]
    assert x0 <= u <= x1 and y0 <= v <= y1
    assert obs["camera"].shape == (CFG.height, CFG.width, 3)


def test_camera_observation_passes_the_env_checker(make_env):
    from gymnasium.utils.env_checker import check_env

    env = make_env(
        town="town02", density="regular", observations=("bev", "ego_state", "waypoints", "camera")
    )
    check_env(env.unwrapped, skip_render_check=True)
    obs, _ = env.reset(seed=0)
    assert env.observation_space["camera"].contains(obs["camera"])


def test_without_the_camera_key_nothing_is_drawn_until_asked(make_env):
    env = make_env(town="town02", density="regular")
    env.reset(seed=0)
    _, _, _, _, info = env.step(np.array([0.0, 0.0]))
    assert "detections" not in info and env.unwrapped.timings["camera"] == 0.0
    img, dets = env.unwrapped.camera_frame()
    assert img.shape == (224, 224, 3) and isinstance(dets, list)


@pytest.mark.parametrize("suffix", [".mp4", ".gif"])
def test_render_writes_a_video_with_the_expected_frames(tmp_path, suffix):
    out = tmp_path / f"episode{suffix}"
    res = CliRunner().invoke(
        app,
        [
            "render",
            "--policy",
            "autopilot",
            "--town",
            "town02",
            "--density",
            "regular",
            "--steps",
            "12",
            "--out",
            str(out),
        ],
    )
    assert res.exit_code == 0, res.output
    if suffix == ".mp4":
        cap = cv2.VideoCapture(str(out))
        assert int(cap.get(cv2.CAP_PROP_FRAME_COUNT)) == 12
        size = (int(cap.get(cv2.CAP_PROP_FRAME_HEIGHT)), int(cap.get(cv2.CAP_PROP_FRAME_WIDTH)))
    else:
        from PIL import Image

        img = Image.open(out)
        assert img.n_frames == 12
        size = (img.height, img.width)
    assert size == (224 + 64, 224 + 2 + 224)


def test_render_drives_a_trained_run_as_evaluate_does(tmp_path):
    """A trained run's video is its test-protocol episode: the run's env settings (its
    observation scales), the reset seed given; --tail keeps the last frames only."""
    from drivevlm_sumo.evaluation.evaluate import EvalCell, evaluate_cell
    from drivevlm_sumo.resources import REFERENCE_RUN

    model = str(REFERENCE_RUN)
    steps, _ = evaluate_cell(EvalCell(model=model, episodes=1, max_steps=120), progress=False)
    out = tmp_path / "tail.gif"
    args = ["render", "--policy", model, "--route", "0", "--seed", "0", "--steps", "120"]
    res = CliRunner().invoke(app, [*args, "--tail", "7", "--out", str(out)], terminal_width=200)
    assert res.exit_code == 0, res.output
    from PIL import Image

    assert Image.open(out).n_frames == 7
    assert steps["distance_m"].iloc[-1] > 5.0  # it drives: the comparison below means something
    assert f"step 120, {steps['distance_m'].iloc[-1]:.2f} m driven" in " ".join(res.output.split())


@pytest.mark.parametrize("bad", [["--tail", "-1"], ["--policy", "no_such_run"]])
def test_render_refuses_bad_input_by_name(tmp_path, bad):
    res = CliRunner().invoke(app, ["render", *bad, "--out", str(tmp_path / "x.gif")])
    assert res.exit_code != 0
    assert bad[1] in res.output


def test_rgb_array_frame_holds_bev_camera_and_strip(make_env):
    env = make_env(town="town02", density="regular", render_mode="rgb_array")
    env.reset(seed=0)
    env.step(np.array([0.0, 0.5]))
    frame = env.render()
    assert frame.shape == (288, 450, 3)
    assert np.array_equal(frame[:224, :224], env.unwrapped._last_bev)


def test_ground_pixels_show_the_town_surface_under_them(camera):
    """The ground warp agrees with the pinhole projection of the town raster."""
    ex, ey, eyaw = EGO
    img, _ = camera.render(*EGO, snapshot([]))
    town = camera.town
    rng = np.random.default_rng(0)
    agree = total = other = other_agree = 0
    road = PALETTE["road"]
    for _ in range(400):
        fwd, left = rng.uniform(4.0, 30.0), rng.uniform(-8.0, 8.0)
        u, v = pinhole((fwd, left, 0.0))
        if not (0 <= u < CFG.width and 0 <= v < CFG.height):
            continue
        x = ex + fwd * math.cos(eyaw) - left * math.sin(eyaw)
        y = ey + fwd * math.sin(eyaw) + left * math.cos(eyaw)
        col, row = int((x - town.x0) * town.ppm), int((town.y1 - y) * town.ppm)
        expected = tuple(town.image[row, col])
        same = tuple(img[int(v), int(u)]) == expected
        total += 1
        agree += same
        if expected != road:  # sidewalks, kerbside ground, markings: where a wrong warp shows
            other += 1
            other_agree += same
    # nearest-pixel rounding at surface borders accounts for the misses
    assert total > 150 and agree / total > 0.85
    assert other > 40 and other_agree / other > 0.8
    # above the horizon is sky
    assert tuple(img[0, 0]) == (150, 190, 235)


def test_quick_detections_agree_with_the_drawn_camera(make_env):
    from drivevlm_sumo.policies import Autopilot

    env = make_env(town="town02", density="regular", route=0)
    env.reset(seed=2)
    inner, drive = env.unwrapped, Autopilot()
    agree = total = 0
    for k in range(200):
        env.step(drive(env))
        if k % 10:
            continue
        st = inner.ego.state
        _, drawn = inner.camera_renderer.render(st.x, st.y, st.yaw, inner.snapshot)
        quick = inner.camera_renderer.quick_detections(st.x, st.y, st.yaw, inner.snapshot)
        clear = {
            d["actor_id"]
            for d in drawn
            if d["visible_fraction"] > 0.5 and d["cls"] != "traffic light"
        }
        found = {d["actor_id"] for d in quick}
        total += len(clear)
        agree += len(clear & found)
        for q in quick:  # boxes of the same actor coincide
            match = [d for d in drawn if d["actor_id"] == q["actor_id"]]
            if match and match[0]["visible_fraction"] > 0.9:
                assert (
                    max(abs(a - b) for a, b in zip(q["bbox"], match[0]["bbox"], strict=True)) <= 2
                )
    assert total > 20 and agree / total > 0.95


def test_the_frame_strip_shows_reward_terms(make_env):
    env = make_env(town="town02", density="regular", reward="drivevlm", render_mode="rgb_array")
    env.reset(seed=0)
    env.step(np.array([0.0, 0.5]))
    with_terms = env.render()
    plain = make_env(town="town02", density="regular", render_mode="rgb_array")
    plain.reset(seed=0)
    plain.step(np.array([0.0, 0.5]))
    without = plain.render()
    assert with_terms.shape == without.shape
    # same scene, same seed: only the reward bars of the strip differ
    assert np.array_equal(with_terms[:224], without[:224])
    assert not np.array_equal(with_terms[224:, 214:], without[224:, 214:])
