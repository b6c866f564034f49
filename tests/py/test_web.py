"""raytri.web.solve: JSON string in, strict JSON string out, never an exception."""

import json

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from raytri import closest_point, intersect
from raytri.web import solve

SCENE = {
    "P": [0.7, 0.9, 2.3],
    "r": [-0.6, -0.7, -2.0],
    "v1": [0.1, 0.2, 0.3],
    "v2": [1.7, 0.3, 0.1],
    "v3": [0.3, 1.1, 0.7],
}


def strict_loads(text: str):
    """Parse JSON, refusing NaN and Infinity (which json.loads accepts by default)."""

    def refuse(constant):
        raise AssertionError(f"not strict JSON: {constant}")

    return json.loads(text, parse_constant=refuse)


def answer(scene) -> dict:
    """Solve a scene given as a dict (or any JSON value) and parse the answer."""
    text = solve(json.dumps(scene))
    assert isinstance(text, str)
    return strict_loads(text)


def test_round_trip_equals_the_python_api():
    data = answer(SCENE)
    assert data == {
        "ok": True,
        "intersect": intersect(**SCENE).to_dict(),
        "closest": closest_point(SCENE["P"], SCENE["v1"], SCENE["v2"], SCENE["v3"]).to_dict(),
    }


def test_extra_keys_are_ignored():
    assert answer(SCENE | {"name": "demo", "extra": [1, 2]}) == answer(SCENE)


def test_degenerate_and_parallel_scenes_are_answers_not_errors():
    parallel = answer(SCENE | {"r": [1.6, 0.1, -0.2]})
    assert parallel["ok"] is True
    assert parallel["intersect"]["status"] == "parallel"
    degenerate = answer(SCENE | {"v3": [3.3, 0.4, -0.1]})
    assert degenerate["intersect"]["status"] == "degenerate"
    assert degenerate["closest"]["status"] == "degenerate"


@pytest.mark.parametrize(
    ("text", "words"),
    [
        ("", "not valid JSON"),
        ("{", "not valid JSON"),
        ("{'P': [1, 2, 3]}", "not valid JSON"),
        ("[" * 100_000, "not valid JSON"),
        ("[1, 2, 3]", "must be a JSON object"),
        ("null", "must be a JSON object"),
        ('"P"', "must be a JSON object"),
        ("{}", "missing P, r, v1, v2, v3"),
        ('{"P": [0, 0, 1], "r": [0, 0, -1]}', "missing v1, v2, v3"),
        ("1" * 5000, "not valid JSON"),
    ],
)
def test_malformed_scenes_are_ok_false_with_a_message(text, words):
    data = strict_loads(solve(text))
    assert data["ok"] is False
    assert words in data["error"]


@pytest.mark.parametrize(
    ("key", "value", "words"),
    [
        ("P", "NaN", "P must be a list of 3 finite numbers, got float nan"),
        ("v2", "[1, NaN, 0]", "v2 must have 3 finite numbers, got [1, nan, 0]"),
        ("v3", "[Infinity, 0, 0]", "v3 must have 3 finite numbers"),
        ("v1", "[1e400, 0, 0]", "v1 must have 3 finite numbers"),
        ("r", "[0, 0, 0]", "r must be a non-zero direction"),
        ("r", '["1", 0, 0]', "r must have 3 finite numbers"),
        ("P", "[true, 0, 0]", "P must have 3 finite numbers"),
        ("P", "null", "P must be a list of 3 finite numbers"),
        ("v2", "[1e200, 0, 0]", "e12 = v2 − v1"),
        ("v1", "[1, 2]", "v1 must have 3 finite numbers"),
    ],
)
def test_bad_values_are_ok_false_naming_the_argument(key, value, words):
    others = ", ".join(f'"{k}": {json.dumps(v)}' for k, v in SCENE.items() if k != key)
    data = strict_loads(solve(f'{{"{key}": {value}, {others}}}'))
    assert data == {"ok": False, "error": data["error"]}
    assert words in data["error"]


def test_overflowing_results_are_ok_false():
    scene = {"P": [1e308, 0, 1], "r": [1, 0, 0], "v1": [-1e308, 0, 0]}
    data = answer(scene | {"v2": [-1e308, 1, 0], "v3": [-1e308, 0, 1]})
    assert data["ok"] is False
    assert "too large or too small" in data["error"]


def test_non_string_input_is_ok_false():
    for value in (None, b"{}", 42, SCENE):
        data = strict_loads(solve(value))
        assert data["ok"] is False
        assert "must be a JSON string" in data["error"]


@settings(max_examples=300)
@given(st.text())
def test_never_raises_on_any_text(text):
    data = strict_loads(solve(text))
    assert isinstance(data["ok"], bool)
    if not data["ok"]:
        assert isinstance(data["error"], str)
        assert data["error"]


json_values = st.recursive(
    st.none()
    | st.booleans()
    | st.integers()
    | st.floats()
    | st.text(max_size=5)
    | st.sampled_from(["NaN", "Infinity", "1e400", "-0.0"]),
    lambda children: st.lists(children, max_size=4) | st.dictionaries(st.text(), children),
    max_leaves=12,
)
maybe_vector = st.one_of(
    st.lists(st.floats(), min_size=3, max_size=3),
    st.lists(st.integers(), min_size=3, max_size=3),
    json_values,
)


@settings(max_examples=300)
@given(st.dictionaries(st.sampled_from(["P", "r", "v1", "v2", "v3", "x"]), maybe_vector))
def test_never_raises_on_any_scene_shaped_json(scene):
    # json.dumps writes NaN/Infinity for non-finite floats, as a careless caller might.
    data = strict_loads(solve(json.dumps(scene)))
    assert isinstance(data["ok"], bool)
    if data["ok"]:
        assert {"intersect", "closest"} <= set(data)
    else:
        assert isinstance(data["error"], str)
