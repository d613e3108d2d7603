"""make-nets: deterministic builds from the committed specs, generators, bad specs."""

from __future__ import annotations

import pytest
from typer.testing import CliRunner

from drivevlm_sumo.cli import app
from drivevlm_sumo.errors import ConfigError
from drivevlm_sumo.nets.generate import generate_spec
from drivevlm_sumo.nets.registry import NETS_DIR, make_town, town_files
from drivevlm_sumo.nets.spec import load_spec, parse_spec


def test_building_town02_twice_gives_the_committed_files_byte_for_byte(tmp_path):
    spec = load_spec(NETS_DIR / "town02" / "town.yaml")
    a = make_town(spec, tmp_path / "a")
    b = make_town(spec, tmp_path / "b")
    committed = town_files("town02")
    for x, y, z in (
        (a.net, b.net, committed.net),
        (a.spawn_points, b.spawn_points, committed.spawn_points),
        (a.routes, b.routes, committed.routes),
    ):
        assert x.read_bytes() == y.read_bytes() == z.read_bytes(), x.name


@pytest.mark.parametrize("kind", ["grid", "radial", "random"])
def test_cli_generates_a_town_with_spawn_points_and_ten_routes(tmp_path, kind):
    out = tmp_path / kind
    res = CliRunner().invoke(
        app, ["make-nets", "--generate", kind, "--seed", "7", "--out", str(out)]
    )
    assert res.exit_code == 0, res.output
    files = town_files(str(out / f"{kind}.net.xml"))
    assert (out / "town.yaml").is_file()
    assert len(files.load_points()) == 60
    routes = files.load_routes()
    assert len(routes) == 10
    assert all(150 <= r.length_m <= 500 for r in routes)


def test_random_generator_depends_on_the_seed():
    a = generate_spec("random", "r", seed=1)
    b = generate_spec("random", "r", seed=1)
    c = generate_spec("random", "r", seed=2)
    assert a == b and a["nodes"] != c["nodes"]


def test_radial_generator_has_a_junction_with_every_arm():
    spec = generate_spec("radial", "r", seed=0, arms=5)
    assert sum(1 for r in spec["roads"] if "c" in (r["from"], r["to"])) == 5


def test_unknown_generator_is_named():
    with pytest.raises(ConfigError, match="unknown generator 'hexagon'.*grid, radial, random"):
        generate_spec("hexagon", "x")
    with pytest.raises(ConfigError, match=r"unknown grid generator option\(s\) \['arms'\]"):
        generate_spec("grid", "x", arms=3)
    assert generate_spec("grid", "x", arms=None, rows=3)["name"] == "x"  # None: the default


def test_malformed_specs_name_the_problem(tmp_path):
    with pytest.raises(ConfigError, match="unknown key.*'lanez'"):
        parse_spec({"name": "x", "nodes": {}, "roads": [], "lanez": 2})
    with pytest.raises(ConfigError, match="unknown node 'q'"):
        parse_spec({"name": "x", "nodes": {"a": [0, 0]}, "roads": [{"from": "a", "to": "q"}]})
    with pytest.raises(ConfigError, match="missing required key 'roads'"):
        parse_spec({"name": "x", "nodes": {}})
    bad = tmp_path / "bad.yaml"
    bad.write_text("name: [unclosed\n")
    with pytest.raises(ConfigError, match="not valid YAML"):
        load_spec(bad)


def test_make_nets_rejects_an_unknown_town():
    res = CliRunner().invoke(app, ["make-nets", "--town", "town09"])
    assert res.exit_code == 2
    assert "unknown town 'town09'" in res.output and "town01" in res.output
