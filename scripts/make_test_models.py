#!/usr/bin/env python3
"""Writes the small glTF 2.0 test models of scenes/models/ and checks them.

    "$(bash scripts/python-env.sh)" scripts/make_test_models.py          # write scenes/models/, then check it
    "$(bash scripts/python-env.sh)" scripts/make_test_models.py --check  # exit 1 if a file differs or fails a check

Standard library and numpy only. The generator is the package scripts/test_models/ (its
__init__ lists the modules); the PNG textures come from its small writer (zlib + struct);
the models need nothing but themselves at render time. Every model has no camera and no
lights: the renderer frames it and lights it by default.

Conventions, the same in every model:
  * right-handed, +Y up, metres; triangles wound counter-clockwise seen from outside;
  * glTF texture coordinates: (0, 0) is the top-left corner of the image, v grows downwards;
    every textured face shows its image upright and unmirrored seen from outside
    (the image's right along dP/du, the image's up along -dP/dv);
  * one buffer; one buffer view per attribute (byteStride given, target 34962) and per index
    list (target 34963), except vertex_colors.gltf, whose vertices are interleaved.
"""

import argparse
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from test_models.checks import check_all  # noqa: E402
from test_models.document import SCRIPT  # noqa: E402
from test_models.models import all_files  # noqa: E402

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUTPUT = ROOT / "scenes" / "models"


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--check", action="store_true",
                        help="regenerate in memory and exit 1 if a file is missing, differs or fails a check")
    parser.add_argument("--output", type=Path, default=DEFAULT_OUTPUT)
    args = parser.parse_args()
    files = all_files()
    if args.check:
        stale = [n for n, c in files.items() if not (args.output / n).is_file() or (args.output / n).read_bytes() != c]
        for name in stale:
            print(f"{args.output / name} is missing or out of date; run {SCRIPT}", file=sys.stderr)
        on_disk = {n: (args.output / n).read_bytes() for n in files if (args.output / n).is_file()}
        failures = check_all(on_disk) if not stale else check_all(files)
        return 1 if stale or failures else 0
    for name, content in files.items():
        path = args.output / name
        path.parent.mkdir(parents=True, exist_ok=True)
        path.write_bytes(content)
    print(f"wrote {len(files)} files to {args.output}")
    on_disk = {n: (args.output / n).read_bytes() for n in files}
    return 1 if check_all(on_disk) else 0


if __name__ == "__main__":
    sys.exit(main())
