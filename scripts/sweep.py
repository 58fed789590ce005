#!/usr/bin/env python3
"""Runs the speed-against-error sweep of issue 4: xilight's techniques and settings against
path-traced references, plus Mitsuba's own time-error curve.

Usage: sweep.py [--preset full|ci] [--out DIR] [--xilight PATH] [--scene GLTF] [--cache DIR]
Writes DIR/sweep.json, DIR/sweep.csv, DIR/mitsuba.csv and DIR/images/*.exr.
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
    parser.add_argument("--scene", type=Path, default=xilight_runner.REPO_ROOT / "scenes" / "cornell_box.gltf")
    parser.add_argument("--cache", type=Path, default=references.DEFAULT_CACHE, help="reference cache folder")
    args = parser.parse_args()
    out = args.out or xilight_runner.REPO_ROOT / "build" / "results" / args.preset
    result = sweep.run(sweep.PRESETS[args.preset], args.scene, out, args.xilight, args.cache)
    print(f"sweep {args.preset}: {len(result['points'])} points in {result['seconds']:.0f} s -> {out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
