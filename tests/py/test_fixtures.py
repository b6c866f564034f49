"""The answer fixture the TypeScript unit tests use is what Python really answers."""

import json
from pathlib import Path

from raytri import web

FIXTURE = Path(__file__).parent.parent / "fixtures" / "default-answer.json"


def test_default_answer_fixture_matches_the_solver():
    """Regenerate tests/fixtures/default-answer.json if this fails after a solver change."""
    fixture = json.loads(FIXTURE.read_text())
    assert json.loads(web.solve(json.dumps(fixture["scene"]))) == fixture["answer"]
