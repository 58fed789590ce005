#!/usr/bin/env python3
"""Writes scenes/gi/*.gltf: the scenes on which the indirect light is measured against a path tracer.

- cornell_variant: a Cornell-style room with its light off to one side, a floating cube, a thin
  partition and a rotated block (millimetres, as the Cornell box);
- sun_room: a closed room of thick walls lit only by a sun through a window;
- open_sky: an open ground with blocks, a sun and a sky (the sky is xilight's --sky, not in the file);
- two_rooms: two rooms behind one wall 1% of the scene's size thick, joined by a doorway at the back:
  only the left one is lit, so light in the right one came round through the doorway, never
  through the wall (the leak test).

Usage: make_gi_scenes.py [--check] [--output DIR]
"""

import json
import math
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from gltf_scene_writer import SceneWriter, box_quads, generate_or_check, normalize, quad  # noqa: E402

REPO_ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUTPUT = REPO_ROOT / "scenes" / "gi"
# Cornell-box reflectances and light (scripts/make_cornell_box.py's, rounded).
WHITE, RED, GREEN = (0.73, 0.71, 0.68), (0.63, 0.065, 0.05), (0.14, 0.45, 0.091)
CORNELL_LIGHT = (17.0, 12.0, 4.0)
# The sky open_sky is rendered under, in xilight (--sky) and in the path tracer.
OPEN_SKY = (0.25, 0.35, 0.55)
GENERATOR = "scripts/make_gi_scenes.py"


def turned_box(centre, size, degrees):
    """A closed box standing on y = centre[1] - size[1] / 2, turned by `degrees` about the vertical."""
    a = math.radians(degrees)
    c, s = math.cos(a), math.sin(a)
    half = [v / 2.0 for v in size]

    def corner(dx, dy, dz):
        x, z = dx * half[0], dz * half[2]
        return (centre[0] + c * x + s * z, centre[1] + dy * half[1], centre[2] - s * x + c * z)

    faces = []
    for axis in range(3):
        for sign in (-1, 1):
            others = [i for i in range(3) if i != axis]
            corners = []
            for u, v in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
                d = [0, 0, 0]
                d[axis], d[others[0]], d[others[1]] = sign, u, v
                corners.append(corner(*d))
            outward = [0.0, 0.0, 0.0]
            outward[axis] = float(sign)
            facing = (c * outward[0] + s * outward[2], outward[1], -s * outward[0] + c * outward[2])
            faces.append(quad(corners, facing))
    return faces


def ceiling_light(x0, x1, z0, z1, y):
    """A quad at height y, emitting downwards."""
    return quad([(x0, y, z0), (x1, y, z0), (x1, y, z1), (x0, y, z1)], (0, -1, 0))


def cornell_variant():
    scene = SceneWriter("a Cornell-style room: the light off to one side, a floating cube, a thin partition "
                        "and a block turned by 30 degrees", GENERATOR)
    white, red, green = scene.material("white", WHITE), scene.material("red", RED), scene.material("green", GREEN)
    lamp = scene.material("light", (0.78, 0.78, 0.78), emission=CORNELL_LIGHT)
    size = 555.0
    inward = box_quads((0.0, 0.0, 0.0), (size, size, size), inward=True)
    # box_quads' faces: +x, -x, +y (ceiling), +z (the open front, left out), -z (back), -y (floor).
    scene.mesh("left_wall", red, [inward[0]])
    scene.mesh("right_wall", green, [inward[1]])
    scene.mesh("ceiling", white, [inward[2]])
    scene.mesh("back_wall", white, [quad([(0, 0, size), (size, 0, size), (size, size, size), (0, size, size)], (0, 0, -1))])
    scene.mesh("floor", white, [inward[5]])
    scene.mesh("light", lamp, [ceiling_light(70.0, 180.0, 370.0, 480.0, size - 0.5)])
    scene.mesh("floating_cube", white, box_quads((310.0, 230.0, 130.0), (460.0, 380.0, 280.0)))
    scene.mesh("partition", white, box_quads((272.0, 0.0, 300.0), (278.0, 300.0, size)))
    scene.mesh("turned_block", white, turned_box((160.0, 130.0, 240.0), (130.0, 260.0, 130.0), 30.0))
    scene.camera(eye=(278.0, 273.0, -800.0), target=(278.0, 273.0, 0.0), yfov_degrees=39.3, znear=10.0, zfar=3000.0)
    return scene


def sun_room():
    scene = SceneWriter("a closed room of 0.15 m walls lit only by a sun through a window in its east wall", GENERATOR)
    white, wood, grey = (scene.material("white", (0.8, 0.8, 0.78)), scene.material("wood", (0.45, 0.3, 0.18)),
                         scene.material("grey", (0.5, 0.5, 0.5)))
    t = 0.15  # wall thickness
    width, height, depth = 6.0, 3.0, 4.0
    scene.mesh("floor", wood, box_quads((-t, -t, -t), (width + t, 0.0, depth + t)))
    scene.mesh("ceiling", white, box_quads((-t, height, -t), (width + t, height + t, depth + t)))
    scene.mesh("west_wall", white, box_quads((-t, 0.0, 0.0), (0.0, height, depth)))
    scene.mesh("south_wall", white, box_quads((0.0, 0.0, -t), (width, height, 0.0)))
    scene.mesh("north_wall", white, box_quads((0.0, 0.0, depth), (width, height, depth + t)))
    # The east wall around a window 1.6 m wide and 1.2 m high.
    w0, w1, h0, h1 = 1.2, 2.8, 1.0, 2.2
    scene.mesh("east_wall", white,
               box_quads((width, 0.0, 0.0), (width + t, height, w0)) + box_quads((width, 0.0, w1), (width + t, height, depth))
               + box_quads((width, 0.0, w0), (width + t, h0, w1)) + box_quads((width, h1, w0), (width + t, height, w1)))
    scene.mesh("table", grey, box_quads((3.0, 0.0, 2.6), (4.2, 0.75, 3.4)))
    scene.light("directional", 4.0, direction=normalize((-0.62, -0.5, 0.25)))
    scene.camera(eye=(0.4, 1.6, 0.5), target=(5.0, 0.7, 2.6), yfov_degrees=60.0, znear=0.05, zfar=40.0)
    return scene


def open_sky():
    scene = SceneWriter("an open ground with blocks under a sun and a sky (rendered with --sky 0.25,0.35,0.55)", GENERATOR)
    ground, white, red = (scene.material("ground", (0.45, 0.42, 0.38)), scene.material("white", (0.75, 0.75, 0.72)),
                          scene.material("brick", (0.55, 0.22, 0.15)))
    scene.mesh("ground", ground, [quad([(-20, 0, -20), (20, 0, -20), (20, 0, 20), (-20, 0, 20)], (0, 1, 0))])
    scene.mesh("tower", white, box_quads((-1.0, 0.0, -1.0), (1.0, 4.0, 1.0)))
    scene.mesh("wall", red, box_quads((-4.5, 0.0, 2.0), (0.5, 1.5, 2.5)))
    scene.mesh("block", white, turned_box((3.0, 0.6, 1.5), (1.6, 1.2, 1.6), 25.0))
    scene.light("directional", 3.0, direction=normalize((0.45, -0.75, -0.5)))
    scene.camera(eye=(8.0, 5.0, 10.0), target=(-0.5, 1.0, 0.0), yfov_degrees=45.0, znear=0.05, zfar=100.0)
    return scene


def two_rooms():
    scene = SceneWriter("two rooms open at the front behind a wall 8 cm thick (1% of the scene), joined by a doorway "
                        "at the back; only the left room has a light", GENERATOR)
    white = scene.material("white", (0.78, 0.78, 0.78))
    lamp = scene.material("light", (0.78, 0.78, 0.78), emission=(12.0, 12.0, 12.0))
    wall = 0.08
    width, height, depth = 8.0 + wall, 3.0, 4.0
    middle = 4.0
    inward = box_quads((0.0, 0.0, 0.0), (width, height, depth), inward=True)
    scene.mesh("outer_walls", white, [inward[0], inward[1], inward[2], inward[5]])
    scene.mesh("back_wall", white, [quad([(0, 0, 0), (width, 0, 0), (width, height, 0), (0, height, 0)], (0, 0, 1))])
    # The middle wall around a doorway 0.8 m wide and 2 m high near the back.
    d0, d1, top = 0.2, 1.0, 2.0
    x0, x1 = middle, middle + wall
    scene.mesh("middle_wall", white,
               box_quads((x0, 0.0, 0.0), (x1, height, d0)) + box_quads((x0, 0.0, d1), (x1, height, depth))
               + box_quads((x0, top, d0), (x1, height, d1)))
    scene.mesh("light", lamp, [ceiling_light(1.5, 2.5, 1.5, 2.5, height - 0.01)])
    scene.camera(eye=(middle + wall / 2, 1.5, 10.5), target=(middle + wall / 2, 1.4, 2.0), yfov_degrees=42.0,
                 znear=0.05, zfar=60.0)
    return scene


def scenes():
    writers = {"cornell_variant": cornell_variant(), "sun_room": sun_room(), "open_sky": open_sky(),
               "two_rooms": two_rooms()}
    return {f"{name}.gltf": (json.dumps(w.document(), indent=1, allow_nan=False) + "\n").encode("utf-8")
            for name, w in sorted(writers.items())}


def main():
    return generate_or_check(scenes(), __doc__.splitlines()[0], DEFAULT_OUTPUT, Path(__file__).name)


if __name__ == "__main__":
    sys.exit(main())
