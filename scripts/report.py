#!/usr/bin/env python3
"""Writes docs/results.md and its figures from a finished sweep (scripts/sweep.py).

Usage: report.py SWEEP_DIR [--doc docs/results.md] [--data docs/results] [--command TEXT]
The figures and copies of sweep.json, sweep.csv and mitsuba.csv go into --data. Into the
repository's docs/ goes only the full preset run on a clean commit: anything else is written
elsewhere (make-results.sh puts a ci run beside its sweep).
"""

import argparse
import json
import os
import shutil
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from xilight_eval import plots, report, sweep, xilight_runner  # noqa: E402

ROOT = xilight_runner.REPO_ROOT


def publishable(result: dict) -> str | None:
    """Why ``result`` may not become the repository's docs/results.md, or None if it may."""
    if result.get("format") != sweep.FORMAT:
        return f"its sweep.json has format {result.get('format')}, the report reads {sweep.FORMAT}"
    if result["config"]["name"] != "full":
        return f"it is the {result['config']['name']} preset, not the full one"
    if not result["machine"].get("clean"):
        return f"it ran on a tree with changes ({result['machine']['commit']})"
    return None


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("sweep", type=Path, help="the sweep's output folder")
    parser.add_argument("--doc", type=Path, default=ROOT / "docs" / "results.md")
    parser.add_argument("--data", type=Path, default=ROOT / "docs" / "results")
    parser.add_argument("--command", default="bash scripts/make-results.sh",
                        help="the command that regenerates everything, quoted in the report")
    args = parser.parse_args()
    result = json.loads((args.sweep / "sweep.json").read_text())
    docs = (ROOT / "docs").resolve()
    if any(p.resolve().is_relative_to(docs) for p in (args.doc, args.data)):
        why = publishable(result)
        if why:
            print(f"report: not writing into {docs}: {why}. The published results are the full preset's on a "
                  "clean commit; write this one elsewhere with --doc and --data.", file=sys.stderr)
            return 1
    args.data.mkdir(parents=True, exist_ok=True)
    for name in ("sweep.json", "sweep.csv", "mitsuba.csv"):
        shutil.copyfile(args.sweep / name, args.data / name)
    figures = {p.stem: os.path.relpath(p, args.doc.parent) for p in plots.all_figures(args.sweep, args.data)}
    text = report.render(result, figures, args.command, os.path.relpath(args.data, args.doc.parent))
    args.doc.parent.mkdir(parents=True, exist_ok=True)
    args.doc.write_text(text)
    print(f"wrote {args.doc} and {len(figures)} figures in {args.data}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
