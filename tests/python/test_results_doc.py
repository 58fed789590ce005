"""docs/results.md exists, comes from the committed command, and covers every technique (issue 4)."""

import json
import re
import subprocess

from xilight_eval import xilight_runner

ROOT = xilight_runner.REPO_ROOT
DOC = ROOT / "docs" / "results.md"
DATA = ROOT / "docs" / "results"


def renderer_techniques(xilight) -> set[str]:
    """The techniques `xilight render --help` offers, so that a new one cannot go unmeasured."""
    done = subprocess.run([str(xilight), "render", "--help"], capture_output=True, text=True, check=True)
    choices = re.search(r"--technique \S*\{([a-z,]+)\}", done.stdout)
    assert choices, "render --help no longer lists the techniques as {a,b,c}"
    return set(choices.group(1).split(","))


def test_the_report_comes_from_the_full_sweep_of_the_committed_command(xilight):
    text = DOC.read_text()
    result = json.loads((DATA / "sweep.json").read_text())
    assert "```sh\nbash scripts/make-results.sh\n```" in text
    assert result["config"]["name"] == "full" and result["config"]["size"] == 800
    for figure in re.findall(r"\]\((results/[^)]+\.png)\)", text):
        path = ROOT / "docs" / figure
        assert path.is_file(), figure
        assert path.stat().st_size < 200_000, f"{figure} is {path.stat().st_size} bytes"
    assert len(re.findall(r"\]\((results/[^)]+\.png)\)", text)) == 4


def test_the_report_covers_every_technique(xilight):
    techniques = renderer_techniques(xilight)
    assert {"phong", "hard", "seed"} <= techniques
    result = json.loads((DATA / "sweep.json").read_text())
    assert {p["technique"] for p in result["points"]} == techniques
    text = DOC.read_text()
    for technique in techniques:
        assert f"`{technique}`" in text
