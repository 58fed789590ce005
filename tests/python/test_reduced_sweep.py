"""The whole pipeline end to end on a reduced sweep, so that it cannot rot.

scripts/make-results.sh --preset ci: the Cornell box at 64 x 64 (phong, hard and seed with the constant ambient
and their direct-only renders, and the default) and two_rooms at 48 x 48 (the default, a probe option, seed with
probes, the dark room), low-sample references and short Mitsuba curves, into a temporary folder. This is not a
measurement.
"""

import csv
import importlib.util
import json
import os
import subprocess

from xilight_eval import sweep, xilight_runner

ROOT = xilight_runner.REPO_ROOT


def _check_docs():
    spec = importlib.util.spec_from_file_location("check_docs", ROOT / "tests" / "docs" / "check_docs.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_make_results_ci_preset(tmp_path, xilight):
    doc, data = tmp_path / "results.md", tmp_path / "results"
    done = subprocess.run(["bash", str(ROOT / "scripts" / "make-results.sh"), "--preset", "ci", "--doc", str(doc),
                           "--data", str(data), "--work", str(tmp_path / "work"), "--cache", str(tmp_path / "cache")],
                          capture_output=True, text=True, env={**os.environ, "XILIGHT": str(xilight)})
    assert done.returncode == 0, done.stderr[-3000:]

    result = json.loads((data / "sweep.json").read_text())
    assert result["format"] == sweep.FORMAT and result["config"]["name"] == "ci"
    assert [s["name"] for s in result["scenes"]] == [s.name for s in sweep.CI.scenes]
    assert result["device"]["name"] and result["device"]["driver"] and result["machine"]["commit"]
    points = [p for s in result["scenes"] for p in s["points"]]
    assert {p["technique"] for p in points} == {"phong", "hard", "seed", sweep.DEFAULT.technique}
    assert {p["indirect"] for p in points} == {"constant", "probes"}
    for s in result["scenes"]:
        assert {m["reference"] for m in s["mitsuba"]} == {"global", "direct"}
        assert s["mask_pixels"]["all"] == s["size"] ** 2
        for p in s["points"]:
            assert p["ms"] > 0.0 and p["global_rmse_all"] > 0.0 and p["still_ms"] >= p["ms"]
            assert ("direct_rmse_image" in p) == (p["indirect"] == "constant")
            if p["indirect"] == "probes":
                assert p["gi_probes"] > 0 and p["gi_updates"] >= 1 and p["gi_capture_ms"] > 0.0
                assert p["still_ms"] == p["ms"] + p["gi_capture_ms"]
    (rooms,) = [s for s in result["scenes"] if s["region"]]
    assert rooms["mask_pixels"]["dark_room"] > 0
    assert all(p["global_region_ratio"] > 0.0 for p in rooms["points"])
    assert all(m["region_ratio"] > 0.0 for m in rooms["mitsuba"])

    with (data / "sweep.csv").open() as f:
        rows = list(csv.DictReader(f))
    assert len(rows) == len(points)
    assert {"scene", "device", "driver", "commit", "ms", "still_ms", "global_flip_all", "global_flip_shadow",
            "gi_capture_ms"} <= set(rows[0])

    text = doc.read_text()
    thesis = ["error_vs_ms_global", "error_vs_ms_direct", "strip_global", "strip_direct"]
    gi = [f"gi_{kind}_{s['name']}" for s in result["scenes"] for kind in ("error", "strip")]
    for figure in thesis + gi:
        assert (data / f"{figure}.png").stat().st_size > 1000
        assert f"results/{figure}.png" in text
    for technique in ("phong", "hard", "seed"):
        assert f"`{technique}`" in text
    assert "bash scripts/make-results.sh --preset ci" in text
    assert "## Indirect light: the targets" in text
    for s in result["scenes"]:
        assert f"### {s['name']}" in text
    assert "8 (interpolated)" in text and "dark room" in text

    # The report says nothing a published page may not (check_docs), except, where the tree had changes, that.
    check_docs = _check_docs()
    findings = check_docs.check_page(str(tmp_path), "results.md")
    allowed = {"+uncommitted"} if "+uncommitted" in result["machine"]["commit"] else set()
    assert [f for f in findings if f[2] not in allowed] == []
