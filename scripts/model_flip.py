#!/usr/bin/env python3
"""FLIP of xilight's render of any glTF model against a path-traced truth of the same view, beside Mitsuba's.

xilight renders the model first, with --stats; the path tracer (Mitsuba 3) is then given the
camera, the lights and the sky that xilight rendered with, defaults included. So a model without a
camera or lights, as most are, is seen as xilight frames and lights it (a sun from behind the
camera and a uniform sky, engine/scene/scene_defaults.cpp). Materials convert as the rest of the
evaluation converts them (scripts/xilight_eval/gltf.py: factor-only, Lambertian).

It prints xilight's mean FLIP against the truth and Mitsuba's at 8 samples per pixel (on the
log-log line through its errors at 4, 9 and 16, as docs/results.md reads it), and writes into --out
the images side by side: truth, xilight, Mitsuba at 9 spp, and xilight's FLIP map. --check exits 1
when xilight's FLIP is above Mitsuba's at 8 spp. The truth is cached in --cache.

Usage: model_flip.py MODEL [--size N] [--reference-spp N] [--check] [--out DIR] [--cache DIR]
                      [--xilight PATH] [-- XILIGHT_RENDER_OPTIONS...]
Example: model_flip.py /usr/share/assimp/models/glTF2/2CylinderEngine-glTF-Binary/2CylinderEngine.glb
"""

from __future__ import annotations

import argparse
import dataclasses
import sys
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))
from xilight_eval import compare, gltf, metrics, mitsuba_scene, references, xilight_runner  # noqa: E402

MITSUBA_SPP = (4, 9, 16)  # squares, as the sampler needs; 8 lies on the line between 4 and 9


def view_from_stats(scene: gltf.Scene, stats: dict) -> gltf.Scene:
    """The scene with xilight's camera and punctual lights as it rendered them (area lights are the file's
    emissive meshes, which the converter reads itself)."""
    c = stats["camera"]
    camera = gltf.Camera(np.array(c["position"], float), np.array(c["forward"], float), np.array(c["up"], float),
                         float(c["yfov"]))
    lights = []
    for light in stats["lights"]:
        if light["type"] == "area":
            continue
        if light["radius"] > 0.0:
            raise gltf.GltfError(f"{scene.path}: light {light['name']!r} has a radius; the converter reads points only")
        lights.append(gltf.Light(light["name"], light["type"], np.array(light["position"], float),
                                 np.array(light["direction"], float), tuple(light["color"]),
                                 float(light["inner_cone"]), float(light["outer_cone"])))
    return dataclasses.replace(scene, camera=camera, lights=lights)


def side_by_side(radiance: list[np.ndarray], flip_map: np.ndarray, path: Path) -> None:
    """Radiance images (sRGB-encoded, clipped) and then the FLIP map (0 to 1 as grey), in one row."""
    from PIL import Image

    tiles = [np.clip(metrics.srgb_encode(image), 0.0, 1.0) for image in radiance]
    tiles.append(np.repeat(np.clip(flip_map, 0.0, 1.0)[..., None], 3, axis=2))
    strip = np.concatenate(tiles, axis=1)
    Image.fromarray((strip * 255.0 + 0.5).astype(np.uint8)).save(path)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("model", type=Path)
    parser.add_argument("--size", type=int, default=512, help="image width and height (default 512)")
    parser.add_argument("--reference-spp", type=int, default=2048,
                        help="the truth's samples per pixel, twice a square (default 2048)")
    parser.add_argument("--check", action="store_true", help="exit 1 when xilight's FLIP exceeds Mitsuba's at 8 spp")
    parser.add_argument("--out", type=Path, default=Path("model_flip"), help="folder for the images (default model_flip)")
    parser.add_argument("--cache", type=Path, default=references.DEFAULT_CACHE, help="reference cache folder")
    parser.add_argument("--xilight", type=Path, default=None, help="the xilight binary (default: $XILIGHT or build/release)")
    argv = sys.argv[1:]
    split = argv.index("--") if "--" in argv else len(argv)
    args = parser.parse_args(argv[:split])
    args.options = argv[split + 1:]  # xilight render options, after --
    if not args.model.is_file():
        print(f"model_flip: {args.model}: no such file", file=sys.stderr)
        return 2
    try:
        scene = gltf.load(args.model, require_camera=False)
        settings = xilight_runner.Settings(technique="soft", samples=None, shadow_map=None, extra=tuple(args.options))
        ours = xilight_runner.render(args.model, settings, args.size, args.size, xilight=args.xilight)
        scene = view_from_stats(scene, ours.stats)
    except (gltf.GltfError, RuntimeError, FileNotFoundError) as e:
        print(f"model_flip: {e}", file=sys.stderr)
        return 2
    sky = tuple(float(v) for v in ours.stats["settings"]["sky"])
    spec = references.ReferenceSpec(args.size, args.size, args.reference_spp, references.GLOBAL_ILLUMINATION, sky=sky)
    truth = references.reference(scene, spec, args.cache)
    mi_scene = mitsuba_scene.load(scene, args.size, args.size, references.GLOBAL_ILLUMINATION, sky=sky)
    renders = {spp: mitsuba_scene.render(mi_scene, spp, 100 + spp)[0] for spp in MITSUBA_SPP}
    errors = [metrics.mean_flip(renders[spp], truth.image) for spp in MITSUBA_SPP]
    at_8 = compare.at_samples(list(MITSUBA_SPP), errors, 8).value
    flip_map = metrics.flip_map(ours.image, truth.image)
    flip = metrics.mean_flip(ours.image, truth.image, error_map=flip_map)
    args.out.mkdir(parents=True, exist_ok=True)
    side_by_side([truth.image, ours.image, renders[9]], flip_map, args.out / f"{args.model.stem}_truth_xilight_mitsuba9_flip.png")
    print(f"{args.model.name}: {args.size}x{args.size}, truth {args.reference_spp} spp (noise RMSE {truth.noise_rmse:.2g})")
    print("  Mitsuba FLIP at " + ", ".join(f"{spp} spp {e:.4f}" for spp, e in zip(MITSUBA_SPP, errors)) +
          f"; at 8 spp {at_8:.4f}")
    print(f"  xilight FLIP {flip:.4f} ({flip / at_8:.2f}x Mitsuba at 8 spp), "
          f"{ours.stats['frame_ms_median']:.0f} ms a frame")
    print(f"  images: {args.out}")
    if args.check and flip > at_8:
        print("model_flip: xilight's FLIP is above Mitsuba's at 8 spp", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
