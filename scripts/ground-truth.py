#!/usr/bin/env python3
"""Renders (or finds in the cache) the path-traced references of an xilight glTF scene:
full global illumination and direct light only, with their measured noise.

Usage: ground-truth.py [SCENE] [--size N] [--spp-global S] [--spp-direct S] [--sky R,G,B] [--cache DIR]
       [--dump FILE.json]   also write the Mitsuba scene description (meshes as PLY beside it)
A scene of the sweep (scripts/xilight_eval/sweep.py's full preset) gets the sweep's size, sample counts
and sky unless told otherwise, so that its references are the ones the sweep finds in the cache; any
other scene gets those of the sweep's GI scenes (512 pixels, no sky).
Run it inside the project's virtual environment (scripts/python-env.sh).
"""

import argparse
import json
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from xilight_eval import gltf, mitsuba_scene, references, sweep, xilight_runner  # noqa: E402


def sweep_defaults(scene: Path) -> tuple[int, dict[str, int], tuple[float, float, float]]:
    """Size, reference samples and sky of `scene` in the full sweep, or of its GI scenes for another scene."""
    for spec in sweep.FULL.scenes:
        if spec.file().resolve() == scene.resolve():
            return spec.size, spec.reference_spp, spec.sky
    return 512, sweep.GI_SPP, (0.0, 0.0, 0.0)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scene", type=Path, nargs="?", default=xilight_runner.REPO_ROOT / "scenes" / "cornell_box.gltf")
    parser.add_argument("--size", type=int)
    parser.add_argument("--spp-global", type=int)
    parser.add_argument("--spp-direct", type=int)
    parser.add_argument("--sky", help="radiance R,G,B of the sky (xilight's --sky)")
    parser.add_argument("--cache", type=Path, default=references.DEFAULT_CACHE)
    parser.add_argument("--dump", type=Path, help="write the Mitsuba scene dictionary as JSON")
    args = parser.parse_args()
    size, spp, sky = sweep_defaults(args.scene)
    args.size = args.size or size
    args.spp_global = args.spp_global or spp["global"]
    args.spp_direct = args.spp_direct or spp["direct"]
    scene = gltf.load(args.scene)
    if args.sky is not None:
        sky = tuple(float(c) for c in args.sky.split(","))
    if len(sky) != 3:
        parser.error("--sky: expected R,G,B")
    if args.dump:
        description = mitsuba_scene.scene_dict(scene, args.dump.parent / (args.dump.stem + "_meshes"), args.size,
                                               args.size, references.GLOBAL_ILLUMINATION)
        description["sensor"]["to_world"] = np.array(description["sensor"]["to_world"].matrix).tolist()
        args.dump.write_text(json.dumps(description, indent=2) + "\n")
        print(f"wrote {args.dump}")
    for name, depth, spp in (("global", references.GLOBAL_ILLUMINATION, args.spp_global),
                             ("direct", references.DIRECT_ONLY, args.spp_direct)):
        # Direct light only means the scene's lights: the sky is indirect light to xilight.
        spec = references.ReferenceSpec(args.size, args.size, spp, depth,
                                        sky=sky if depth == references.GLOBAL_ILLUMINATION else (0.0, 0.0, 0.0))
        ref = references.reference(scene, spec, args.cache)
        where = args.cache / references.cache_key(scene, spec)
        print(f"{name}: {spp} spp, {ref.seconds:.1f} s{' (cached)' if ref.from_cache else ''}, "
              f"noise RMSE {ref.noise_rmse:.5f} -> {where}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
