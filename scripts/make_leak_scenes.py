#!/usr/bin/env python3
"""Writes scenes/leak/*.gltf: two rooms behind a thin partition, on which light leaking through it is measured.

Each scene is a closed building (floor, ceiling and outer walls solid boxes) of two rooms side by
side along x. Room A (x below the partition) is lit, by a sun through a window in its south wall
(z = 0) onto its floor, or by an emissive quad under its ceiling. Room B gets light only through a
doorway in the partition, or none when sealed. The camera stands in room B and looks at the
partition, the doorway in view; scripts/leak_ratios.py compares room B's radiance with the truth's.

A name says the light (sun | area), the building's inner size x by y by z, the opening (door: floor
to lintel; hatch: small, at the floor; sealed: none) and the partition's thickness t: `pct` of the
building's outer width (x extent of the scene's bounds), or `pct_spacing` of xilight's default
probe spacing along x (fit_probe_grid in engine/gi/probe_grid.cpp with 512 probes, as probe_spacing
below reproduces it; the scene's extras record both).

Usage: make_leak_scenes.py [--check] [--output DIR]
"""

import json
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from gltf_scene_writer import SceneWriter, box_quads, generate_or_check, normalize, quad  # noqa: E402

REPO_ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUTPUT = REPO_ROOT / "scenes" / "leak"
GENERATOR = "scripts/make_leak_scenes.py"
PROBE_BUDGET = 512  # engine/render/probe_volume.hpp default_probe_budget
WALL_COLOUR, FLOOR_COLOUR = (0.75, 0.75, 0.73), (0.5, 0.45, 0.4)
SUN_IRRADIANCE = 4.0
SUN_DIRECTION = normalize((0.2, -0.75, 0.6))  # travels north (+z) and down: through the south window onto A's floor
LAMP_RADIANCE = 12.0
YFOV = 65.0


def probe_spacing(extent, budget=PROBE_BUDGET):
    """fit_probe_grid's spacing (per axis) for a scene of this bounds extent, without --probe-spacing."""
    largest = max(extent)
    sized = [max(e, 0.1 * largest) for e in extent]

    def fit():
        cell = (sized[0] * sized[1] * sized[2] / budget) ** (1.0 / 3.0)
        for _ in range(64):
            if math.prod(max(math.ceil(s / cell), 2) for s in sized) <= budget:
                break
            cell *= 1.02
        return cell

    cell = fit()
    # An axis at least a cell across is not stretched (fit_probe_grid says why).
    unstretched = [e if e >= cell else s for e, s in zip(extent, sized)]
    if unstretched != sized:
        sized = unstretched
        cell = fit()
    return [s / max(math.ceil(s / cell - 1e-4), 2) for s in sized]


def slab_with_hole(lo, hi, hole, axes):
    """The box lo..hi less the hole (a0, a1, b0, b1) across it along `axes` (a, b): up to four boxes."""
    if hole is None:
        return box_quads(lo, hi)
    a, b = axes
    a0, a1, b0, b1 = hole
    pieces = []
    for (pa0, pa1), (pb0, pb1) in (((lo[a], a0), (lo[b], hi[b])), ((a1, hi[a]), (lo[b], hi[b])),
                                   ((a0, a1), (lo[b], b0)), ((a0, a1), (b1, hi[b]))):
        if pa1 - pa0 > 1e-9 and pb1 - pb0 > 1e-9:
            plo, phi = list(lo), list(hi)
            plo[a], phi[a], plo[b], phi[b] = pa0, pa1, pb0, pb1
            pieces += box_quads(tuple(plo), tuple(phi))
    return pieces


def building(name, size, wall, light, opening, thickness):
    """The glTF document. size: inner (x, y, z); opening: None or (z0, z1, y0, y1) in the partition;
    thickness: ('pct' | 'pct_spacing', value)."""
    width, height, depth = size
    extent = (width + 2 * wall, height + 2 * wall, depth + 2 * wall)
    spacing = probe_spacing(extent)[0]
    kind, value = thickness
    t = value / 100.0 * (extent[0] if kind == "pct" else spacing)
    xa, xb = width / 2 - t / 2, width / 2 + t / 2  # the partition's faces on A's and B's side
    door = "sealed" if opening is None else f"a {opening[1] - opening[0]:g} x {opening[3] - opening[2]:g} opening"
    scene = SceneWriter(f"{name}: two rooms of a closed {width:g} x {height:g} x {depth:g} building behind a "
                        f"partition {t:.4g} thick ({100 * t / extent[0]:.3g}% of its width, {100 * t / spacing:.3g}% "
                        f"of the default probe spacing {spacing:.4g}), {door}; room A lit by "
                        f"{'a sun through a window' if light == 'sun' else 'a ceiling light'}", GENERATOR)
    white, floor = scene.material("wall", WALL_COLOUR), scene.material("floor", FLOOR_COLOUR)
    scene.mesh("floor", floor, box_quads((-wall, -wall, -wall), (width + wall, 0.0, depth + wall)))
    scene.mesh("ceiling", white, box_quads((-wall, height, -wall), (width + wall, height + wall, depth + wall)))
    scene.mesh("west_wall", white, box_quads((-wall, 0.0, 0.0), (0.0, height, depth)))
    scene.mesh("east_wall", white, box_quads((width, 0.0, 0.0), (width + wall, height, depth)))
    scene.mesh("north_wall", white, box_quads((0.0, 0.0, depth), (width, height, depth + wall)))
    window = None
    if light == "sun":
        w = min(0.3 * xa, 2.0)
        window = (xa / 2 - w / 2, xa / 2 + w / 2, 0.35 * height, 0.8 * height)  # x0, x1, y0, y1
        scene.light("directional", SUN_IRRADIANCE, direction=SUN_DIRECTION)
    else:
        lamp = scene.material("lamp", WALL_COLOUR, emission=(LAMP_RADIANCE,) * 3)
        s = 0.1 * min(xa, depth)
        cx, cz, y = xa / 2, depth / 2, height - 0.01
        scene.mesh("lamp", lamp, [quad([(cx - s, y, cz - s), (cx + s, y, cz - s), (cx + s, y, cz + s),
                                        (cx - s, y, cz + s)], (0, -1, 0))])
    scene.mesh("south_wall", white, slab_with_hole((0.0, 0.0, -wall), (width, height, 0.0), window, (0, 1)))
    scene.mesh("partition", white, slab_with_hole((xa, 0.0, 0.0), (xb, height, depth), opening, (2, 1)))
    distance = min(0.85 * (width - xb), 0.5 * depth / math.tan(math.radians(YFOV / 2)))
    scene.camera(eye=(xb + distance, 0.55 * height, depth / 2), target=(xb, 0.45 * height, depth / 2),
                 yfov_degrees=YFOV, znear=0.01, zfar=2.0 * sum(extent))
    doc = scene.document()
    doc["asset"]["extras"].update({
        "building": {"inner_size": list(size), "wall": wall, "light": light, "opening": opening},
        "partition": {"x_a": xa, "x_b": xb, "thickness": t, "pct_of_width": 100 * t / extent[0],
                      "pct_of_probe_spacing": 100 * t / spacing, "probe_spacing_x": spacing},
        "room_a": [[0.0, 0.0, 0.0], [xa, height, depth]], "room_b": [[xb, 0.0, 0.0], [width, height, depth]]})
    return doc


def pct_label(thickness):
    kind, value = thickness
    return f"t{value:g}{kind}"


SMALL, HALL, LONG = ((8.0, 3.0, 5.0), 0.15), ((20.0, 4.0, 8.0), 0.2), ((50.0, 3.0, 12.0), 0.3)
DOOR_SMALL = (0.4, 1.3, 0.0, 2.1)  # z0, z1, y0, y1: a door next to the south wall
DOOR_HALL = (6.0, 7.0, 0.0, 2.2)  # near the north wall, away from the sun patch
DOOR_LONG = (5.5, 6.5, 0.0, 2.2)  # in the middle
HATCH_SMALL = (4.1, 4.6, 0.0, 0.5)  # at the floor next to the north wall, far from the sun patch
HATCH_HALL = (6.8, 7.4, 0.0, 0.5)  # 0.6 x 0.5 at the floor next to the north wall
HATCH_LONG = (5.5, 6.5, 0.0, 0.6)  # 1 x 0.6 at the floor, in the middle
VARIANTS = [  # (light, building, opening name, opening, thickness)
    ("sun", SMALL, "hatch", HATCH_SMALL, ("pct", 0.5)),
    ("sun", SMALL, "hatch", HATCH_SMALL, ("pct", 0.1)),
    ("sun", SMALL, "sealed", None, ("pct", 0.5)),
    ("area", SMALL, "door", DOOR_SMALL, ("pct", 0.5)),
    ("area", HALL, "hatch", HATCH_HALL, ("pct_spacing", 50.0)),
    ("area", HALL, "hatch", HATCH_HALL, ("pct", 0.1)),
    ("sun", HALL, "door", DOOR_HALL, ("pct_spacing", 7.0)),
    ("area", HALL, "sealed", None, ("pct_spacing", 1.0)),
    ("sun", LONG, "hatch", HATCH_LONG, ("pct_spacing", 0.25)),
    ("area", LONG, "door", DOOR_LONG, ("pct_spacing", 1.0)),
]


def scenes():
    files = {}
    for light, (size, wall), opening_name, opening, thickness in VARIANTS:
        dims = "x".join(f"{v:g}" for v in size)
        name = f"leak_{light}_{dims}_{opening_name}_{pct_label(thickness)}"
        doc = building(name, size, wall, light, opening, thickness)
        files[f"{name}.gltf"] = (json.dumps(doc, indent=1, allow_nan=False) + "\n").encode("utf-8")
    return dict(sorted(files.items()))


def main():
    return generate_or_check(scenes(), __doc__.splitlines()[0], DEFAULT_OUTPUT, Path(__file__).name)


if __name__ == "__main__":
    sys.exit(main())
