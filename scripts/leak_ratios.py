#!/usr/bin/env python3
"""How bright xilight renders the dark room of each leak scene (scenes/leak, scripts/make_leak_scenes.py)
against the path tracer's truth.

For each scene: the global-illumination reference of the scene's camera (in room B, the dark one) and of
a second view from inside room A (the lit one: near the partition and low, looking away from it), and
the direct-only reference of the first, all cached under build/references; masks of the pixels whose
surface (traced at the pixel centre, eroded by a pixel) lies in room B, resp. room A, so that room A
seen through the doorway never counts as room B; xilight's render of both views, and of the dark view
with --indirect none. A view's sample count is chosen from a pilot render so that the room's mean has a
relative noise (from the two halves' per-pixel differences) under --noise, up to --max-spp.

Printed per scene: the truth's lit/dark ratio of mean radiance, xilight's dark mean over the truth's,
the same with --indirect none (beside the truth's direct share), xilight's dark mean over the truth's
lit mean (what a sealed scene, whose truth is 0 in room B, is measured by), xilight's lit mean over the
truth's, masked pixels, seconds.

With --check it exits 1 unless every scene holds light where it belongs: no dark room above 1.25 times
its truth, every dark room of a partition at least 0.5% of the building thick within 25% of it, and no
sealed room above a thousandth of the lit room's truth.

Usage: leak_ratios.py [SCENE ...] [--size WxH] [--xilight PATH] [--json FILE] [--png DIR] [--noise F]
       [--pilot-spp S] [--max-spp S] [--cache DIR] [--check]
Run it inside the project's virtual environment (scripts/python-env.sh).
"""

from __future__ import annotations

import argparse
import json
import math
import sys
import time
from pathlib import Path

import numpy as np

sys.path.insert(0, str(Path(__file__).resolve().parent))

from xilight_eval import gltf, metrics, mitsuba_scene, references, visibility, xilight_runner  # noqa: E402

LEAK_SCENES = xilight_runner.REPO_ROOT / "scenes" / "leak"


def twice_a_square(spp: float) -> int:
    """The smallest sample count >= spp that references.reference accepts (2 k^2)."""
    return 2 * max(1, math.ceil(math.sqrt(max(spp, 2.0) / 2.0))) ** 2


def mean_and_noise(ref: references.Reference, mask: np.ndarray) -> tuple[float, float]:
    """The masked mean of the reference and its standard error, from the halves' per-pixel differences:
    the mean image's pixel variance is (a - b)^2 / 4, pixels independent."""
    mean = metrics.mean_radiance(ref.image, mask)
    d = (ref.halves[0].astype(np.float64) - ref.halves[1].astype(np.float64)).mean(axis=-1)[mask]
    return mean, float(math.sqrt(np.sum(d * d) / 4.0) / max(mask.sum(), 1))


def room_mask(scene: gltf.Scene, camera: gltf.Camera, size: tuple[int, int], lo: float, hi: float) -> np.ndarray:
    """Pixels whose primary hit (not an emitter) has lo <= x <= hi, eroded by one pixel so that no pixel
    whose footprint reaches past the region's edge (room A through the doorway) counts."""
    width, height = size
    geometry = visibility.pixel_geometry(
        scene, mitsuba_scene.load(scene, width, height, references.DIRECT_ONLY, camera), width, height)
    x = geometry.position[..., 0]
    return visibility.erode(geometry.hit & ~geometry.emissive & (x >= lo) & (x <= hi), 1)


def truth(scene, size, mask, offset, args, label):
    """The reference of one view, its sample count chosen from a pilot so that the masked mean's noise
    is under args.noise; returns (reference, mean, noise, seconds of every render it took)."""
    def render(spp):
        spec = references.ReferenceSpec(size[0], size[1], spp, references.GLOBAL_ILLUMINATION, camera_offset=offset)
        ref = references.reference(scene, spec, args.cache)
        return ref, *mean_and_noise(ref, mask), (0.0 if ref.from_cache else ref.seconds)

    ref, mean, noise, seconds = render(args.pilot_spp)
    spent, cached = seconds, ref.seconds
    if mean > 0.0 and noise > args.noise * mean:
        spp = min(twice_a_square(args.pilot_spp * (noise / (args.noise * mean)) ** 2 * 1.15), args.max_spp)
        if spp > args.pilot_spp:
            ref, mean, noise, seconds = render(spp)
            spent, cached = spent + seconds, cached + ref.seconds
    print(f"  {label}: {ref.spec.spp} spp, mean {mean:.4g} +- {100 * noise / mean if mean > 0 else 0:.2g}%, "
          f"{cached:.0f} s of Mitsuba ({spent:.0f} s now)", flush=True)
    return ref, mean, noise, cached


def xilight(exe: Path, scene: Path, size, extra: list[str]) -> tuple[np.ndarray, float, dict]:
    """xilight's default (soft shadows, probes) with `extra` options: image, wall seconds, stats."""
    settings = xilight_runner.Settings("soft", samples=None, shadow_map=None, extra=tuple(extra))
    start = time.perf_counter()
    result = xilight_runner.render(scene, settings, size[0], size[1], xilight=exe)
    return result.image, time.perf_counter() - start, result.stats


def save_png(path: Path, rows: list[list[np.ndarray]]) -> None:
    from PIL import Image

    grid = np.concatenate([np.concatenate(row, axis=1) for row in rows], axis=0)
    Image.fromarray((metrics.srgb_encode(grid) * 255.0 + 0.5).astype(np.uint8)).save(path)


def measure(path: Path, size, args) -> dict:
    scene = gltf.load(path)
    extras = json.loads(path.read_text())["asset"]["extras"]
    part, build = extras["partition"], extras["building"]
    width, height, depth = build["inner_size"]
    sealed = build["opening"] is None
    tol = min(1e-4 * mitsuba_scene.scene_extent(scene), part["thickness"] / 4.0)
    cam = scene.camera
    # The lit view: the same camera moved into room A, near the partition and low, looking away from it.
    offset = (0.95 * part["x_a"] - float(cam.position[0]), -0.35 * height, 0.0)  # low: A's floor in view
    lit_cam = cam.shifted(offset)
    dark_mask = room_mask(scene, cam, size, part["x_b"] - tol, width + tol)
    lit_mask = room_mask(scene, lit_cam, size, -tol, part["x_a"] + tol)
    print(f"{path.name}: {dark_mask.sum()} dark-room pixels, {lit_mask.sum()} lit-room pixels", flush=True)
    dark_ref, dark_truth, dark_noise, dark_s = truth(scene, size, dark_mask, (0.0, 0.0, 0.0), args, "dark view")
    lit_ref, lit_truth, lit_noise, lit_s = truth(scene, size, lit_mask, offset, args, "lit view")
    direct_spec = references.ReferenceSpec(size[0], size[1], args.pilot_spp, references.DIRECT_ONLY)
    direct_ref = references.reference(scene, direct_spec, args.cache)
    direct_truth = metrics.mean_radiance(direct_ref.image, dark_mask)

    exe = xilight_runner.binary(args.xilight)
    image, xl_seconds, stats = xilight(exe, path, size, [])
    none_image, none_seconds, _ = xilight(exe, path, size, ["--indirect", "none"])
    p, f, u = lit_cam.position, lit_cam.position + lit_cam.forward, lit_cam.up
    lit_image, _, _ = xilight(exe, path, size, ["--camera-position", ",".join(map(repr, p.tolist())),
                                                "--camera-target", ",".join(map(repr, f.tolist())),
                                                "--camera-up", ",".join(map(repr, u.tolist()))])
    xl_dark, none_dark = metrics.mean_radiance(image, dark_mask), metrics.mean_radiance(none_image, dark_mask)
    xl_lit = metrics.mean_radiance(lit_image, lit_mask)

    def ratio(a, b):
        return a / b if b > 0.0 else None

    row = {"scene": path.stem, "light": build["light"], "inner_size": build["inner_size"], "sealed": sealed,
           "thickness": part["thickness"], "pct_of_width": part["pct_of_width"],
           "pct_of_probe_spacing": part["pct_of_probe_spacing"], "dark_pixels": int(dark_mask.sum()),
           "lit_pixels": int(lit_mask.sum()), "truth_dark_mean": dark_truth, "truth_dark_noise": dark_noise,
           "truth_lit_mean": lit_truth, "truth_lit_noise": lit_noise,
           "truth_lit_over_dark": ratio(lit_truth, dark_truth),
           "xilight_dark_mean": xl_dark, "xilight_dark_over_truth": ratio(xl_dark, dark_truth),
           "none_dark_mean": none_dark, "none_dark_over_truth": ratio(none_dark, dark_truth),
           "truth_direct_dark_mean": direct_truth, "truth_direct_over_truth": ratio(direct_truth, dark_truth),
           "xilight_dark_over_truth_lit": ratio(xl_dark, lit_truth), "xilight_lit_over_truth": ratio(xl_lit, lit_truth),
           "spp_dark": dark_ref.spec.spp, "spp_lit": lit_ref.spec.spp,
           "mitsuba_seconds": dark_s + lit_s + direct_ref.seconds,
           "xilight_seconds": xl_seconds, "xilight_frame_ms": stats.get("frame_ms_median"),
           "probe_spacing": stats.get("gi", {}).get("probe_spacing"), "gi_updates": stats.get("gi", {}).get("updates"),
           "references": {v: str(args.cache / references.cache_key(scene, r.spec))
                          for v, r in (("dark", dark_ref), ("lit", lit_ref), ("dark_direct", direct_ref))}}
    if args.png:
        args.png.mkdir(parents=True, exist_ok=True)
        exposure = 0.18 / max(dark_truth if dark_truth > 0.0 else xl_dark, 1e-12)
        shown = np.repeat(dark_mask[..., None].astype(np.float32), 3, axis=-1)
        save_png(args.png / f"{path.stem}.png",
                 [[dark_ref.image, image, none_image, shown],
                  [dark_ref.image * exposure, image * exposure, none_image * exposure, shown * 0.0],
                  [lit_ref.image, lit_image, lit_ref.image * 0.18 / max(lit_truth, 1e-12),
                   np.repeat(lit_mask[..., None].astype(np.float32), 3, axis=-1)]])
    return row


# The targets --check holds every scene to.
MOST_OVER_TRUTH = 1.25  # any scene: more light than this in the dark room is a leak
LEAST_OVER_TRUTH = 0.75  # partitions at least THICK_ENOUGH of the building's width
THICK_ENOUGH = 0.5  # percent
SEALED_MOST = 1e-3  # a sealed room's mean over the lit room's truth


def failures(row: dict) -> list[str]:
    """What --check finds wrong with one scene's numbers."""
    if row["sealed"]:
        ratio = row["xilight_dark_over_truth_lit"]
        return [] if ratio <= SEALED_MOST else [f"sealed room at {ratio:.2e} of the lit room (at most {SEALED_MOST:g})"]
    ratio = row["xilight_dark_over_truth"]
    out = []
    if ratio > MOST_OVER_TRUTH:
        out.append(f"dark room at {ratio:.2f} times the truth (at most {MOST_OVER_TRUTH})")
    if row["pct_of_width"] >= THICK_ENOUGH and ratio < LEAST_OVER_TRUTH:
        out.append(f"dark room at {ratio:.2f} times the truth (at least {LEAST_OVER_TRUTH} for a partition "
                   f"{row['pct_of_width']:.2g}% of the building thick)")
    return out


def fmt(value, spec):
    return "-".rjust(int(spec.split(".")[0])) if value is None else format(value, spec)


def table(rows: list[dict]) -> str:
    head = (f"{'scene':<42} {'light':<5} {'t':>8} {'%w':>6} {'%sp':>6} {'px':>6} {'truth lit':>9} {'truth dark':>10} "
            f"{'lit/dark':>9} {'+-%':>4} {'xl/truth':>8} {'none/tr':>7} {'dir/tr':>6} {'xl d/lit':>9} {'xl lit':>6} "
            f"{'spp d/l':>10} "
            f"{'mi s':>5} {'xl s':>5}")
    lines = [head, "-" * len(head)]
    for r in rows:
        noise = 100 * r["truth_dark_noise"] / r["truth_dark_mean"] if r["truth_dark_mean"] > 0 else None
        lines.append(
            f"{r['scene']:<42} {r['light']:<5} {r['thickness']:>8.4g} {r['pct_of_width']:>6.3g} "
            f"{r['pct_of_probe_spacing']:>6.3g} {r['dark_pixels']:>6} {r['truth_lit_mean']:>9.4g} "
            f"{r['truth_dark_mean']:>10.3g} {fmt(r['truth_lit_over_dark'], '9.0f')} {fmt(noise, '4.1f')} "
            f"{fmt(r['xilight_dark_over_truth'], '8.2f')} {fmt(r['none_dark_over_truth'], '7.2f')} "
            f"{fmt(r['truth_direct_over_truth'], '6.2f')} "
            f"{r['xilight_dark_over_truth_lit']:>9.2e} {fmt(r['xilight_lit_over_truth'], '6.2f')} "
            f"{str(r['spp_dark']) + '/' + str(r['spp_lit']):>10} {r['mitsuba_seconds']:>5.0f} "
            f"{r['xilight_seconds']:>5.1f}")
    return "\n".join(lines)


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("scenes", type=Path, nargs="*", help="default: scenes/leak/*.gltf")
    parser.add_argument("--size", default="256x256")
    parser.add_argument("--xilight", type=Path, help="the binary (default: $XILIGHT, else the release build)")
    parser.add_argument("--json", type=Path, help="write the numbers as JSON")
    parser.add_argument("--png", type=Path, help="write per scene a PNG (sRGB, clipped): truth | xilight | "
                        "--indirect none | room B's mask at exposure 1, the same scaled to put the truth's room B "
                        "mean at 0.18, and the lit view: truth | xilight | truth scaled likewise | room A's mask")
    parser.add_argument("--noise", type=float, default=0.02, help="relative noise of a room's truth mean to reach")
    parser.add_argument("--pilot-spp", type=int, default=32)
    parser.add_argument("--max-spp", type=int, default=4608)
    parser.add_argument("--cache", type=Path, default=references.DEFAULT_CACHE)
    parser.add_argument("--check", action="store_true", help="exit 1 unless every scene meets the targets")
    args = parser.parse_args()
    size = tuple(int(v) for v in args.size.lower().split("x"))
    paths = args.scenes or sorted(LEAK_SCENES.glob("*.gltf"))
    rows = [measure(p, size, args) for p in paths]
    print()
    print(table(rows))
    print("t: thickness, %w: of the building's width, %sp: of the default probe spacing; px: dark-room pixels; "
          "xl/truth: xilight's dark-room mean over the truth's (none/tr: with --indirect none; dir/tr: the truth's "
          "direct light only, Mitsuba max_depth 2, over its total); xl d/lit: xilight's "
          "dark-room mean over the truth's lit-room mean (sealed: truth 0); xl lit: xilight's lit-room mean over "
          "the truth's; +-%: the truth's dark-room noise; mi s: Mitsuba seconds of the references used")
    if args.json:
        args.json.write_text(json.dumps({"size": list(size), "xilight": str(xilight_runner.binary(args.xilight)),
                                         "scenes": rows}, indent=1) + "\n")
    if not args.check:
        return 0
    wrong = [(r["scene"], f) for r in rows for f in failures(r)]
    for scene, failure in wrong:
        print(f"FAIL {scene}: {failure}")
    print(f"{len(rows) - len({s for s, _ in wrong})} of {len(rows)} scenes meet the targets")
    return 1 if wrong else 0


if __name__ == "__main__":
    sys.exit(main())
