"""The whole pipeline end to end on a reduced sweep, so that it cannot rot (issue 4).

scripts/make-results.sh --preset ci: 64 x 64 images, three points (phong, hard, seed), low-sample
references and a two-point Mitsuba curve, into a temporary folder. This is not a measurement.
"""

import csv
import json
import os
import subprocess

from xilight_eval import xilight_runner

ROOT = xilight_runner.REPO_ROOT


def test_make_results_ci_preset(tmp_path, xilight):
    doc, data = tmp_path / "results.md", tmp_path / "results"
    done = subprocess.run(["bash", str(ROOT / "scripts" / "make-results.sh"), "--preset", "ci", "--doc", str(doc),
                           "--data", str(data), "--work", str(tmp_path / "work"), "--cache", str(tmp_path / "cache")],
                          capture_output=True, text=True, env={**os.environ, "XILIGHT": str(xilight)})
    assert done.returncode == 0, done.stderr[-3000:]

    result = json.loads((data / "sweep.json").read_text())
    assert {p["technique"] for p in result["points"]} == {"phong", "hard", "seed"}
    assert result["device"]["name"] and result["device"]["driver"] and result["machine"]["commit"]
    assert {m["reference"] for m in result["mitsuba"]} == {"global", "direct"}
    for p in result["points"]:
        assert p["ms"] > 0.0 and all(p[f"{r}_rmse_image"] > 0.0 for r in ("global", "direct"))

    with (data / "sweep.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == 3 and {"device", "driver", "commit", "ms", "global_flip_shadow"} <= set(rows[0])

    text = doc.read_text()
    for figure in ("error_vs_ms_global", "error_vs_ms_direct", "strip_global", "strip_direct"):
        assert (data / f"{figure}.png").stat().st_size > 1000
        assert f"results/{figure}.png" in text
    for technique in ("phong", "hard", "seed"):
        assert f"`{technique}`" in text
    assert "bash scripts/make-results.sh --preset ci" in text
