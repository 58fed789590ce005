#!/usr/bin/env python3
"""Runs the speed-against-error sweep: xilight's techniques and settings on every scene of a preset
against path-traced references, plus Mitsuba's own time-error curve.

Usage: sweep.py [--preset full|ci] [--out DIR] [--xilight PATH] [--scene NAME ...] [--cache DIR]
       sweep.py --preset full --check-tree   only check that the tree is clean (exit 1 if not)
Writes DIR/sweep.json, DIR/sweep.csv, DIR/mitsuba.csv and per scene DIR/SCENE/images/*.exr and
DIR/SCENE/masks.npz. The full preset records the commit it measured and refuses a tree with changes.
Run it inside the project's virtual environment (scripts/python-env.sh).
"""

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))

from xilight_eval import references, sweep, xilight_runner  # noqa: E402


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--preset", choices=sorted(sweep.PRESETS), default="full")
    parser.add_argument("--out", type=Path, help="output folder (default: build/results/PRESET)")
    parser.add_argument("--xilight", type=Path, help="xilight binary (default: $XILIGHT, else the release build)")
    parser.add_argument("--scene", action="append", metavar="NAME",
                        help="only this scene of the preset (repeatable): " +
                             ", ".join(s.name for s in sweep.FULL.scenes))
    parser.add_argument("--cache", type=Path, default=references.DEFAULT_CACHE, help="reference cache folder")
    parser.add_argument("--check-tree", action="store_true",
                        help="only check that the preset may run on this tree, then exit")
    args = parser.parse_args()
    config = sweep.PRESETS[args.preset]
    try:
        sweep.require_clean_tree(config)
    except sweep.DirtyTree as e:
        print(f"sweep: {e}", file=sys.stderr)
        return 1
    if args.check_tree:
        return 0
    out = args.out or xilight_runner.REPO_ROOT / "build" / "results" / args.preset
    result = sweep.run(config, out, args.xilight, args.cache, only=args.scene)
    points = sum(len(s["points"]) for s in result["scenes"])
    print(f"sweep {args.preset}: {len(result['scenes'])} scenes, {points} points in {result['seconds']:.0f} s -> {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
