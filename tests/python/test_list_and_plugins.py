"""starling.list() (as `starling list --json`), the built-in plugins loaded at import, and
load_plugin()'s errors."""

import json

import pytest

import starling


def test_list_is_the_cli_json(cli):
    expected = json.loads(cli("list", "--json").stdout)
    assert starling.list() == expected


def test_builtin_plugins_are_loaded():
    names = {a["name"] for a in starling.list()["algorithms"]}
    problems = {p["name"] for p in starling.list()["problems"]}
    assert "uav-path" in problems  # the path-planning plugin
    assert any(n.startswith("pagmo-") for n in names)  # the pagmo plugin
    plugins = starling.plugins()
    assert any("path_planning" in p for p in plugins) and any("pagmo" in p for p in plugins)


def test_load_plugin_errors(tmp_path):
    with pytest.raises(starling.Error, match="file not found"):
        starling.load_plugin(tmp_path / "libmissing.so")
    fake = tmp_path / "libfake.so"
    fake.write_text("not a library")
    with pytest.raises(starling.Error, match="cannot be loaded as a shared library"):
        starling.load_plugin(fake)


def test_loading_a_plugin_twice_is_a_no_op():
    before = starling.plugins()
    starling.load_plugin(before[0])
    assert starling.plugins() == before


def test_version():
    assert starling.version().count(".") == 2
