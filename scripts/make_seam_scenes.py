#!/usr/bin/env python3
"""Writes scenes/seams/*.gltf: closed rooms built of separate quads, lit only from outside through one opening.

Every wall, the floor and the ceiling is its own single-sided quad facing into the room, and the
wall or ceiling that holds the opening is four quads around it. Nothing joins two quads but their
shared edges, so a shadow test that lets light through where they meet shows thin lit lines along
the room's outline. tests/hard/test_seams.cpp counts the pixels lit outside the opening's patch, for
every technique, light type and multisampling level.

A name says the room and the light: `box` (6 x 3 x 4, a window in its +x wall) or `hall` (14 x 2.4 x
3.5, long and low, a skylight in its ceiling), lit by a `sun`, a `point` or `spot` light, or an
`area` light (an emissive quad) outside the opening, each bringing about the same irradiance
(SUN_IRRADIANCE) to the patch.

Usage: make_seam_scenes.py [--check] [--output DIR]
"""

import json
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from gltf_scene_writer import SceneWriter, add, cross, generate_or_check, normalize, quad, scale, sub  # noqa: E402

REPO_ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUTPUT = REPO_ROOT / "scenes" / "seams"
GENERATOR = "scripts/make_seam_scenes.py"
WHITE, GREY = (0.8, 0.8, 0.8), (0.5, 0.45, 0.4)
SUN_IRRADIANCE = 4.0
LIGHTS = ("sun", "point", "spot", "area")


class Room:
    """An axis-aligned room from the origin to `size`, its opening in the +x wall (y0, y1, z0, z1) or in
    the ceiling (x0, x1, z0, z1); light from outside travels along `travel`, from `distance` away."""

    def __init__(self, name, size, opening_in, opening, travel, distance, camera):
        self.name, self.size, self.opening_in, self.opening = name, size, opening_in, opening
        self.travel, self.distance, self.camera = normalize(travel), distance, camera

    def opening_centre(self):
        w, h, _ = self.size
        a0, a1, b0, b1 = self.opening
        if self.opening_in == "east":
            return (w, 0.5 * (a0 + a1), 0.5 * (b0 + b1))
        return (0.5 * (a0 + a1), h, 0.5 * (b0 + b1))

    def quads(self):
        """(name, quad) of every piece: the four around the opening named after where they lie."""
        w, h, d = self.size
        pieces = [("floor", quad([(0, 0, 0), (w, 0, 0), (w, 0, d), (0, 0, d)], (0, 1, 0))),
                  ("west_wall", quad([(0, 0, 0), (0, 0, d), (0, h, d), (0, h, 0)], (1, 0, 0))),
                  ("south_wall", quad([(0, 0, 0), (w, 0, 0), (w, h, 0), (0, h, 0)], (0, 0, 1))),
                  ("north_wall", quad([(0, 0, d), (w, 0, d), (w, h, d), (0, h, d)], (0, 0, -1)))]
        a0, a1, b0, b1 = self.opening
        if self.opening_in == "east":
            pieces.append(("ceiling", quad([(0, h, 0), (w, h, 0), (w, h, d), (0, h, d)], (0, -1, 0))))
            corner = lambda y, z: (w, y, z)  # noqa: E731
            a_end, b_end, facing, wall = h, d, (-1, 0, 0), "east_wall"
        else:
            pieces.append(("east_wall", quad([(w, 0, 0), (w, 0, d), (w, h, d), (w, h, 0)], (-1, 0, 0))))
            corner = lambda x, z: (x, h, z)  # noqa: E731
            a_end, b_end, facing, wall = w, d, (0, -1, 0), "ceiling"
        for where, (pa0, pa1, pb0, pb1) in (("below", (0.0, a0, 0.0, b_end)), ("above", (a1, a_end, 0.0, b_end)),
                                             ("south", (a0, a1, 0.0, b0)), ("north", (a0, a1, b1, b_end))):
            corners = [corner(pa0, pb0), corner(pa1, pb0), corner(pa1, pb1), corner(pa0, pb1)]
            pieces.append((f"{wall}_{where}", quad(corners, facing)))
        return pieces


ROOMS = (
    Room("box", (6.0, 3.0, 4.0), "east", (1.0, 2.2, 1.2, 2.8), travel=(-0.62, -0.5, 0.25), distance=3.0,
         camera={"eye": (0.4, 1.6, 0.5), "target": (5.0, 1.5, 2.6), "yfov_degrees": 75.0}),
    Room("hall", (14.0, 2.4, 3.5), "ceiling", (6.0, 7.5, 1.0, 2.2), travel=(0.35, -1.0, 0.2), distance=2.5,
         camera={"eye": (0.6, 1.2, 0.5), "target": (9.0, 1.4, 2.4), "yfov_degrees": 70.0}),
)


def room_scene(room, light):
    scene = SceneWriter(f"a closed room {' x '.join(f'{s:g}' for s in room.size)} of separate single-sided quads "
                        f"facing in, lit only by a {light} light outside its opening "
                        f"({'a window in the +x wall' if room.opening_in == 'east' else 'a skylight'}): "
                        "the seams where quads meet must stay dark", GENERATOR)
    white, floor = scene.material("white", WHITE), scene.material("floor", GREY)
    for name, piece in room.quads():
        scene.mesh(name, floor if name == "floor" else white, [piece])
    centre = room.opening_centre()
    source = sub(centre, scale(room.travel, room.distance))
    # A point light's irradiance at the opening is I / distance^2; an area light's about L * A / distance^2.
    if light == "sun":
        scene.light("directional", SUN_IRRADIANCE, direction=room.travel)
    elif light == "point":
        scene.light("point", SUN_IRRADIANCE * room.distance ** 2, position=source)
    elif light == "spot":
        scene.light("spot", SUN_IRRADIANCE * room.distance ** 2, position=source, direction=room.travel,
                    inner_cone=0.35, outer_cone=0.6)
    else:
        side = 0.8
        lamp = scene.material("lamp", WHITE, emission=(SUN_IRRADIANCE * room.distance ** 2 / side ** 2,) * 3)
        up = (0.0, 1.0, 0.0) if abs(room.travel[1]) < 0.9 else (1.0, 0.0, 0.0)
        right = normalize(cross(room.travel, up))
        up = cross(right, room.travel)
        corners = [add(source, add(scale(right, sx * side / 2), scale(up, sy * side / 2)))
                   for sx, sy in ((-1, -1), (1, -1), (1, 1), (-1, 1))]
        scene.mesh("lamp", lamp, [quad(corners, room.travel)])
    scene.camera(znear=0.05, zfar=60.0, **room.camera)
    return scene.document()


def scenes():
    return {f"{room.name}_{light}.gltf": (json.dumps(room_scene(room, light), indent=1) + "\n").encode("utf-8")
            for room in ROOMS for light in LIGHTS}


def main():
    return generate_or_check(scenes(), __doc__.splitlines()[0], DEFAULT_OUTPUT, Path(__file__).name)


if __name__ == "__main__":
    sys.exit(main())
