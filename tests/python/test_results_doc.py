"""docs/results.md exists, comes from the committed command run on a clean commit, and covers every technique,
every indirect term and every scene of the full preset."""

import json
import re
import subprocess

import pytest

from xilight_eval import sweep, xilight_runner

ROOT = xilight_runner.REPO_ROOT
DOC = ROOT / "docs" / "results.md"
DATA = ROOT / "docs" / "results"


def renderer_choices(xilight, option: str) -> set[str]:
    """The values `xilight render --help` offers for ``option``, so that a new one cannot go unmeasured."""
    done = subprocess.run([str(xilight), "render", "--help"], capture_output=True, text=True, check=True)
    choices = re.search(rf"{option} \S*\{{([a-z,]+)\}}", done.stdout)
    assert choices, f"render --help no longer lists {option}'s values as {{a,b,c}}"
    return set(choices.group(1).split(","))


@pytest.fixture(scope="module")
def result() -> dict:
    result = json.loads((DATA / "sweep.json").read_text())
    if result.get("format") != sweep.FORMAT:
        pytest.fail(f"docs/results/sweep.json has format {result.get('format')}, older than the sweep's "
                    f"{sweep.FORMAT}: regenerate it with bash scripts/make-results.sh")
    return result


def test_the_report_comes_from_the_full_sweep_of_the_committed_command():
    text = DOC.read_text()
    assert "```sh\nbash scripts/make-results.sh\n```" in text
    figures = re.findall(r"\]\((results/[^)]+\.png)\)", text)
    for figure in figures:
        path = ROOT / "docs" / figure
        assert path.is_file(), figure
        assert path.stat().st_size < 200_000, f"{figure} is {path.stat().st_size} bytes"
    assert len(figures) >= 4


def test_the_report_records_a_clean_commit_of_every_scene(result):
    assert result["config"]["name"] == "full" and result["machine"]["clean"]
    assert "+" not in result["machine"]["commit"]
    assert [s["name"] for s in result["scenes"]] == [s.name for s in sweep.FULL.scenes]
    assert {s["name"]: s["size"] for s in result["scenes"]} == {s.name: s.size for s in sweep.FULL.scenes}
    text = DOC.read_text()
    for s in result["scenes"]:
        assert f"### {s['name']}" in text
        assert f"results/gi_error_{s['name']}.png" in text and f"results/gi_strip_{s['name']}.png" in text


def test_the_report_covers_every_technique_and_indirect_term(xilight, result):
    techniques = renderer_choices(xilight, "--technique")
    assert {"phong", "hard", "seed"} <= techniques
    points = [p for s in result["scenes"] for p in s["points"]]
    assert {p["technique"] for p in points} == techniques
    measured = {p["indirect"] for p in points} | ({"none"} if any("direct_rmse_image" in p for p in points) else set())
    assert measured == renderer_choices(xilight, "--indirect")
    text = DOC.read_text()
    for technique in techniques:
        assert f"`{technique}`" in text
