"""Every scene of the cases gallery (web/src/cases/cases.json) shows what its caption claims."""

import json
from pathlib import Path

import pytest

import raytri

CASES_JSON = Path(__file__).resolve().parents[2] / "web" / "src" / "cases" / "cases.json"
CASES = json.loads(CASES_JSON.read_text("utf-8"))


@pytest.mark.parametrize("case", CASES, ids=[c["name"] for c in CASES])
def test_gallery_case_matches_its_caption(case: dict) -> None:
    """The status, boundary, behind flag and closest-point region are those the case names."""
    s = case["scene"]
    expect = case["expect"]
    hit = raytri.intersect(s["P"], s["r"], s["v1"], s["v2"], s["v3"])
    near = raytri.closest_point(s["P"], s["v1"], s["v2"], s["v3"])
    if "status" in expect:
        assert hit.status == expect["status"]
        assert hit.boundary == expect["boundary"]
        assert hit.behind == expect["behind"]
    if "region" in expect:
        assert near.region == expect["region"]


def test_nearly_parallel_case_is_ill_conditioned() -> None:
    """The nearly parallel case shows a tiny determinant, a huge condition number and inverse."""
    s = next(c for c in CASES if c["name"] == "nearly-parallel")["scene"]
    hit = raytri.intersect(s["P"], s["r"], s["v1"], s["v2"], s["v3"])
    assert abs(hit.det) < 1e-2
    assert hit.cond > 1e3
    assert max(abs(x) for row in hit.inverse for x in row) > 100


def test_case_names_are_unique_permalinks() -> None:
    """Names are unique and fit the hash's preset syntax."""
    names = [c["name"] for c in CASES]
    assert len(set(names)) == len(names)
    assert all(n.replace("-", "").isalnum() and n == n.lower() and len(n) <= 40 for n in names)
