#!/usr/bin/env python3
"""Writes scenes/hard/*.gltf: the scenes of the numerical-stability tests.

Each scene isolates one way shadow maps fail (docs/robustness.md lists them
with the property tests/hard/ checks on each):

  grazing_80/85/89   a floor lit by a directional light at 80, 85 and 89
                     degrees incidence, with a unit box and a single-sided
                     fence on it (acne, contact shadows)
  grazing_point      the same floor and a low box under a point light 0.55
                     units above the floor (perspective map at grazing angles)
  cornell_scale_*    the Cornell box scaled by 1e-3 and 1e4, camera included
  depth_range        a point light over a tiny occluder and plate 1e-3 units
                     below it and a floor 100 units below: far/near > 1e5
  thin_wall          a wall 0.5 units thick between a point light and a floor
  lone_quad          two single-sided quads over a floor, one facing the
                     light and one facing away from it
  light_in_box       a spot light inside a closed box standing on a floor
  light_touching     a point light on the top face of a box
  coplanar_receiver  a point light in the plane of the floor, lighting a wall
  point_in_room      a point light in the middle of a closed room, six
                     floating cubes around it, one between it and each
                     wall, the floor and the ceiling
  penumbra_small/large  a square area light (0.5 and 2 units across) 4
                     units over a floor, half of which a plate at
                     height 2 hides from it: a straight penumbra whose
                     exact profile is known
  penumbra_tiny      the same under a light 0.01 across, nearly a point:
                     its penumbra is narrower than a shadow-map texel
  penumbra_ball      the same floor and plate under a spot light of radius
                     0.5 (KHR_lights_punctual extras) at height 4, pointing down
  area_light_huge    a ceiling-sized emitter, 20 units across, 3 units over
                     a floor with a unit box: the light is much larger than
                     the scene it lights
  contact_directional, contact_point  a unit box standing on a floor and a
                     thin plate (0.05 thick) lying flat on it, under a
                     directional light and a point light: contact shadows
  directional_large_ground  a unit box on a ground 200 units across, the
                     camera close to the box, a sun at 45 degrees: one
                     orthographic map for the whole ground
  several_lights     a floor with a box and a pillar under an area light, a
                     point light, a spot and a directional light at once
  unshadowed_light   two cubes with no floor, a point light between them,
                     which shadows nothing (no maps), and one beside them,
                     for which the first cube shadows the second
  no_light, no_camera  defaults apply
  degenerate         degenerate triangles, zero-length and NaN normals,
                     coincident vertices; degenerate_reference is the same
                     scene written cleanly

Every file embeds its buffer; all geometry is single-sided unless noted.

Usage:
    make_hard_scenes.py            write scenes/hard/
    make_hard_scenes.py --check    exit 1 if a committed file is missing or out of date
    make_hard_scenes.py --output DIR
"""

import base64
import json
import math
import struct
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
import make_cornell_box  # noqa: E402  (the scaled boxes start from the published one)
from gltf_scene_writer import (GREY, NAN, WHITE, SceneWriter, box_quads, floor_quad, generate_or_check, normalize,  # noqa: E402
                               quad, scale)

REPO_ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUTPUT = REPO_ROOT / "scenes" / "hard"


def floor_and_box(description, box_hi=(0.5, 1.0, 0.5), box_lo=(-0.5, 0.0, -0.5)):
    scene = SceneWriter(description)
    white = scene.material("white", WHITE)
    scene.mesh("floor", white, [floor_quad(-10.0, 30.0, -10.0, 10.0)])
    scene.mesh("box", scene.material("grey", GREY), box_quads(box_lo, box_hi))
    return scene


def grazing(incidence_degrees):
    elevation = math.radians(90.0 - incidence_degrees)
    scene = floor_and_box(f"a floor lit at {incidence_degrees} degrees incidence by a directional light, "
                          "a unit box and a single-sided fence (one layer in the maps: biased) standing on it")
    scene.mesh("fence", scene.material("fence grey", GREY),
               [quad([(0.0, 0.0, 1.5), (0.0, 0.0, 2.5), (0.0, 1.0, 2.5), (0.0, 1.0, 1.5)], (-1, 0, 0))])
    scene.light("directional", 1.0, position=(-5.0, 5.0, 0.0),
                direction=(math.cos(elevation), -math.sin(elevation), 0.0))
    scene.camera(eye=(-3.0, 6.0, 7.0), target=(3.0, 0.0, 0.0))
    return scene


def grazing_point():
    scene = floor_and_box("a floor lit by a point light 0.55 units above it: 80 to 89 degrees incidence "
                          "from 3.1 to 31 units away; a 0.3 unit box 6 units from the light",
                          box_lo=(-0.3, 0.0, -0.3), box_hi=(0.3, 0.3, 0.3))
    scene.light("point", 4.0, position=(-6.0, 0.55, 0.0))
    scene.camera(eye=(-2.0, 4.0, 5.0), target=(3.5, 0.0, 0.0))
    return scene


def scaled_cornell_box(factor):
    """The published box with every length multiplied by `factor`: vertices, camera, clip planes."""
    doc = make_cornell_box.build_gltf()
    data = bytearray(base64.b64decode(doc["buffers"][0]["uri"].split(",", 1)[1]))
    for mesh in doc["meshes"]:
        accessor = doc["accessors"][mesh["primitives"][0]["attributes"]["POSITION"]]
        view = doc["bufferViews"][accessor["bufferView"]]
        values = []
        for i in range(accessor["count"]):
            offset = view["byteOffset"] + 12 * i
            scaled = struct.unpack_from("<3f", data, offset)
            scaled = struct.unpack("<3f", struct.pack("<3f", *scale(scaled, factor)))
            struct.pack_into("<3f", data, offset, *scaled)
            values.append(scaled)
        accessor["min"] = [min(v[i] for v in values) for i in range(3)]
        accessor["max"] = [max(v[i] for v in values) for i in range(3)]
    for node in doc["nodes"]:
        if "camera" in node:
            node["translation"] = scale(node["translation"], factor)
    lens = doc["cameras"][0]["perspective"]
    lens["znear"] *= factor
    lens["zfar"] *= factor
    doc["buffers"][0]["uri"] = "data:application/octet-stream;base64," + base64.b64encode(bytes(data)).decode("ascii")
    doc["asset"]["generator"] = "xilight scripts/make_hard_scenes.py"
    doc["asset"]["extras"]["units"] = f"the published millimetres times {factor:g}"
    return doc


def depth_range():
    scene = SceneWriter("a point light at the origin; a 1e-4 cube 1.5e-3 below it over a 9e-4 plate 3e-3 below "
                        "it, and 100 below a floor with a 10x20x10 box: the light's far/near ratio exceeds 1e5")
    white, grey = scene.material("white", WHITE), scene.material("grey", GREY)
    scene.mesh("near_cube", grey, box_quads((-5e-5, -1.55e-3, -5e-5), (5e-5, -1.45e-3, 5e-5)))
    scene.mesh("near_plate", white, [floor_quad(-4.5e-4, 4.5e-4, -4.5e-4, 4.5e-4, y=-3e-3)])
    scene.mesh("floor", white, [floor_quad(-60.0, 60.0, -60.0, 60.0, y=-100.0)])
    scene.mesh("far_box", grey, box_quads((20.0, -100.0, -5.0), (30.0, -80.0, 5.0)))
    scene.light("point", 1e4)
    scene.camera(eye=(0.0, -20.0, 90.0), target=(15.0, -100.0, 0.0), znear=1.0, zfar=400.0)
    return scene


def thin_wall():
    scene = SceneWriter("a wall 0.5 units thick, 6 tall, between a point light and the floor behind it")
    white, grey = scene.material("white", WHITE), scene.material("grey", GREY)
    scene.mesh("floor", white, [floor_quad(-8.0, 16.0, -8.0, 8.0)])
    scene.mesh("wall", grey, box_quads((0.0, 0.0, -4.0), (0.5, 6.0, 4.0)))
    scene.light("point", 20.0, position=(-4.0, 4.0, 0.0))
    scene.camera(eye=(-3.0, 10.0, 9.0), target=(3.0, 0.0, 0.0))
    return scene


def lone_quad():
    scene = SceneWriter("a point light over two lone single-sided quads: the left faces the light, the right "
                        "faces away from it (only the front-face-culled map sees it)")
    white, grey = scene.material("white", WHITE), scene.material("grey", GREY)
    scene.mesh("floor", white, [floor_quad(-8.0, 8.0, -8.0, 8.0)])
    scene.mesh("quad_facing_light", grey, [floor_quad(-3.0, -1.0, -1.0, 1.0, y=2.0)])
    scene.mesh("quad_facing_away", grey, [floor_quad(1.0, 3.0, -1.0, 1.0, y=2.0, facing=(0, -1, 0))])
    scene.light("point", 15.0, position=(0.0, 5.0, 0.0))
    scene.camera(eye=(0.0, 9.0, 9.0), target=(0.0, 0.0, 0.0))
    return scene


def light_in_box():
    scene = SceneWriter("a spot light inside a closed box standing on a floor, a pillar outside: "
                        "everything the camera sees is in shadow")
    white, grey = scene.material("white", WHITE), scene.material("grey", GREY)
    scene.mesh("floor", white, [floor_quad(-5.0, 5.0, -5.0, 5.0)])
    scene.mesh("box", grey, box_quads((-1.0, 0.0, -1.0), (1.0, 2.0, 1.0)))
    scene.mesh("pillar", grey, box_quads((2.5, 0.0, -0.5), (3.5, 1.5, 0.5)))
    scene.light("spot", 5.0, position=(0.0, 1.5, 0.0), direction=(0.0, -1.0, 0.0), outer_cone=1.3)
    scene.camera(eye=(2.0, 6.0, 8.0), target=(0.5, 0.0, 0.0))
    return scene


def light_touching():
    scene = SceneWriter("a point light touching the centre of a box's top face; the box stands on a floor")
    white, grey = scene.material("white", WHITE), scene.material("grey", GREY)
    scene.mesh("floor", white, [floor_quad(-4.0, 4.0, -4.0, 4.0)])
    scene.mesh("box", grey, box_quads((-0.5, 0.0, -0.5), (0.5, 1.0, 0.5)))
    scene.light("point", 2.0, position=(0.0, 1.0, 0.0))
    scene.camera(eye=(2.0, 4.0, 6.0), target=(0.0, 0.5, 0.0))
    return scene


def coplanar_receiver():
    scene = SceneWriter("a point light lying in the floor's plane lights a wall; a box between them "
                        "shadows the wall; the floor receives no direct light")
    white, grey = scene.material("white", WHITE), scene.material("grey", GREY)
    scene.mesh("floor", white, [floor_quad(-2.0, 8.0, -5.0, 5.0)])
    scene.mesh("wall", white, [quad([(8.0, 0.0, -5.0), (8.0, 0.0, 5.0), (8.0, 5.0, 5.0), (8.0, 5.0, -5.0)],
                                    (-1, 0, 0))])
    scene.mesh("box", grey, box_quads((3.0, 0.0, -0.5), (4.0, 1.0, 0.5)))
    scene.light("point", 50.0, position=(0.0, 0.0, 0.0))
    scene.camera(eye=(-1.0, 4.0, 7.0), target=(5.0, 1.0, 0.0))
    return scene


def point_in_room():
    scene = SceneWriter("a point light in the middle of a closed room 8 x 4 x 8; a floating cube between "
                        "it and each wall, the floor and the ceiling shadows each of them")
    white, grey = scene.material("white", WHITE), scene.material("grey", GREY)
    names = ("wall_px", "wall_nx", "ceiling", "wall_pz", "wall_nz", "floor")
    for name, face in zip(names, box_quads((-4.0, 0.0, -4.0), (4.0, 4.0, 4.0), inward=True), strict=True):
        scene.mesh(name, white, [face])
    for i, (x, y, z) in enumerate(((1.5, 2.0, 0.0), (-1.5, 2.0, 0.0), (0.0, 3.2, 0.0), (0.0, 2.0, 1.5),
                                   (0.0, 2.0, -1.5), (0.0, 0.8, 0.0))):
        scene.mesh(f"cube_{i}", grey, box_quads((x - 0.3, y - 0.3, z - 0.3), (x + 0.3, y + 0.3, z + 0.3)))
    scene.light("point", 20.0, position=(0.0, 2.0, 0.0))
    scene.camera(eye=(3.5, 3.5, 3.5), target=(-2.0, 1.5, -2.0), yfov_degrees=90.0)
    return scene


# Under the plate, looking down at the floor across the penumbra.
PENUMBRA_CAMERA = {"eye": (1.0, 1.8, 0.0), "target": (1.0, 0.0, 0.0), "yfov_degrees": 100.0}


def floor_under_half_plate(description):
    """The penumbra scenes' floor and the double-sided plate at height 2 over its x < 0 half; the light 4 units
    up, and then the camera (PENUMBRA_CAMERA), are the caller's."""
    scene = SceneWriter(description)
    white, grey = scene.material("white", WHITE), scene.material("grey", GREY)
    scene.mesh("floor", white, [floor_quad(-6.0, 6.0, -6.0, 6.0)])
    scene.mesh("plate", grey, [floor_quad(-8.0, 0.0, -8.0, 8.0, y=2.0, facing=(0, 1, 0)),
                               floor_quad(-8.0, 0.0, -8.0, 8.0, y=2.0, facing=(0, -1, 0))])
    return scene


def penumbra(side):
    scene = floor_under_half_plate(f"a square area light {side} units across, 4 units over a floor; a plate at "
                                   "height 2 covers x < 0 and hides part of the light from the floor near x = 0")
    lamp = scene.material("lamp", WHITE, emission=(10.0, 10.0, 10.0))
    half = side / 2.0
    scene.mesh("lamp", lamp, [floor_quad(-half, half, -half, half, y=4.0, facing=(0, -1, 0))])
    scene.camera(**PENUMBRA_CAMERA)
    return scene


def penumbra_ball():
    scene = floor_under_half_plate("a spot light of radius 0.5 (extras.radius) 4 units over a floor, pointing "
                                   "down; a plate at height 2 covers x < 0 and hides part of the ball from the "
                                   "floor near x = 0")
    scene.light("spot", 40.0, position=(0.0, 4.0, 0.0), direction=(0.0, -1.0, 0.0), outer_cone=1.4, radius=0.5)
    scene.camera(**PENUMBRA_CAMERA)
    return scene


def area_light_huge():
    scene = SceneWriter("a square area light 20 units across, 3 units over a floor 24 units across with a "
                        "unit box in its middle: the emitter fills most of the floor's sky")
    white, grey = scene.material("white", WHITE), scene.material("grey", GREY)
    lamp = scene.material("lamp", WHITE, emission=(1.0, 1.0, 1.0))
    scene.mesh("floor", white, [floor_quad(-12.0, 12.0, -12.0, 12.0)])
    scene.mesh("box", grey, box_quads((-0.5, 0.0, -0.5), (0.5, 1.0, 0.5)))
    scene.mesh("lamp", lamp, [floor_quad(-10.0, 10.0, -10.0, 10.0, y=3.0, facing=(0, -1, 0))])
    # Below the emitter, seeing the box, the floor around it and, at the
    # bottom of the image, floor more than 6 units away that sees all of it.
    scene.camera(eye=(1.5, 2.6, 8.5), target=(0.0, 0.0, 1.0), yfov_degrees=70.0)
    return scene


# The light of the contact scenes: it travels towards +x (and a little +z) at
# 40 degrees elevation; the point light sits where the sun would come from.
CONTACT_ELEVATION, CONTACT_AZIMUTH = math.radians(40.0), math.radians(20.0)
CONTACT_TRAVEL = normalize((math.cos(CONTACT_ELEVATION) * math.cos(CONTACT_AZIMUTH), -math.sin(CONTACT_ELEVATION),
                            math.cos(CONTACT_ELEVATION) * math.sin(CONTACT_AZIMUTH)))


def contact(kind):
    scene = SceneWriter("a unit box standing on a floor and a plate 2 x 0.05 x 1.5 lying flat on it, under a "
                        f"{kind} light at about 40 degrees elevation: shadows that touch their occluder")
    white, grey = scene.material("white", WHITE), scene.material("grey", GREY)
    scene.mesh("floor", white, [floor_quad(-6.0, 6.0, -6.0, 6.0)])
    scene.mesh("box", grey, box_quads((-0.5, 0.0, -0.5), (0.5, 1.0, 0.5)))
    scene.mesh("plate", grey, box_quads((-1.0, 0.0, -3.0), (1.0, 0.05, -1.5)))
    if kind == "directional":
        scene.light("directional", 1.0, position=(-5.0, 5.0, -2.0), direction=CONTACT_TRAVEL)
    else:
        scene.light("point", 40.0, position=scale(CONTACT_TRAVEL, -7.0), direction=CONTACT_TRAVEL)
    scene.camera(eye=(4.0, 4.5, 4.0), target=(0.3, 0.0, -0.8))
    return scene


def directional_large_ground():
    scene = SceneWriter("a unit box on a ground 200 units across lit by a sun at 45 degrees elevation; the "
                        "camera frames the box: the light's one orthographic map covers the whole ground")
    white, grey = scene.material("white", WHITE), scene.material("grey", GREY)
    scene.mesh("ground", white, [floor_quad(-100.0, 100.0, -100.0, 100.0)])
    scene.mesh("box", grey, box_quads((-0.5, 0.0, -0.5), (0.5, 1.0, 0.5)))
    elevation, azimuth = math.radians(45.0), math.radians(30.0)
    scene.light("directional", 1.0, position=(-5.0, 5.0, -3.0),
                direction=(math.cos(elevation) * math.cos(azimuth), -math.sin(elevation),
                           math.cos(elevation) * math.sin(azimuth)))
    scene.camera(eye=(-0.5, 2.6, 3.6), target=(0.7, 0.0, 0.5), yfov_degrees=50.0, znear=0.05, zfar=400.0)
    return scene


def several_lights():
    scene = SceneWriter("a floor with a box and a pillar lit by four lights of the four kinds at once: an "
                        "area light above the camera's view, a point light, a spot and a directional light")
    white, grey = scene.material("white", WHITE), scene.material("grey", GREY)
    lamp = scene.material("lamp", WHITE, emission=(8.0, 8.0, 8.0))
    scene.mesh("floor", white, [floor_quad(-6.0, 6.0, -6.0, 6.0)])
    scene.mesh("box", grey, box_quads((-0.5, 0.0, -0.5), (0.5, 1.0, 0.5)))
    scene.mesh("pillar", grey, box_quads((2.0, 0.0, -2.0), (2.5, 2.0, -1.5)))
    scene.mesh("lamp", lamp, [floor_quad(-2.5, -1.5, -2.5, -1.5, y=4.0, facing=(0, -1, 0))])
    scene.light("point", 6.0, position=(2.5, 2.5, 1.5))
    scene.light("spot", 10.0, position=(-1.0, 4.0, 2.0), direction=(0.3, -1.0, -0.4), inner_cone=0.3,
                outer_cone=0.6)
    scene.light("directional", 0.3, direction=(-0.5, -1.0, -0.3))
    # Below the lamp's plane and looking down: the camera never sees the emitter itself.
    scene.camera(eye=(0.0, 3.5, 7.0), target=(0.0, 0.0, 0.0))
    return scene


def unshadowed_light():
    scene = SceneWriter("two cubes 2 units apart with no floor: the point light between them shadows nothing (the "
                        "faces it lights face each other), the one beside them casts the first cube's shadow on the second")
    grey = scene.material("grey", GREY)
    scene.mesh("left_cube", grey, box_quads((-3.0, -1.0, -1.0), (-1.0, 1.0, 1.0)))
    scene.mesh("right_cube", grey, box_quads((1.0, -1.0, -1.0), (3.0, 1.0, 1.0)))
    scene.light("point", 4.0, position=(0.0, 0.0, 0.0))
    scene.light("point", 30.0, position=(-6.0, 3.0, 2.0))
    scene.camera(eye=(-1.5, 3.0, 7.0), target=(1.0, 0.0, 0.0))
    return scene


def corner_room(description):
    """A floor, a back wall and a box: the default light hangs just under the wall's top."""
    scene = SceneWriter(description)
    white, grey = scene.material("white", WHITE), scene.material("grey", GREY)
    scene.mesh("floor", white, [floor_quad(-4.0, 4.0, -4.0, 4.0)])
    scene.mesh("back_wall", white, [quad([(-4.0, 0.0, -4.0), (4.0, 0.0, -4.0), (4.0, 4.0, -4.0), (-4.0, 4.0, -4.0)],
                                         (0, 0, 1))])
    scene.mesh("box", grey, box_quads((1.0, 0.0, 0.5), (2.0, 1.0, 1.5)))
    return scene


def no_light():
    scene = corner_room("a floor, a wall and a box with a camera and no light: the default light applies")
    scene.camera(eye=(0.0, 5.0, 9.0), target=(0.0, 1.0, 0.0))
    return scene


def no_camera():
    scene = corner_room("a floor, a wall and a box lit by a point light, with no camera: the default camera applies")
    scene.light("point", 10.0, position=(-1.0, 3.5, 1.0))
    return scene


DEGENERATE_FLOOR = [(-4.0, 0.0, -4.0), (-4.0, 0.0, 4.0), (4.0, 0.0, 4.0), (4.0, 0.0, -4.0)]  # facing +Y


def broken_geometry(clean):
    """A floor and a box; unless `clean`, with every repair the loader makes."""
    scene = SceneWriter("degenerate triangles, zero-length and NaN normals, coincident vertices"
                        if not clean else "the scene degenerate.gltf describes, written cleanly")
    white, grey = scene.material("white", WHITE), scene.material("grey", GREY)
    up = (0.0, 1.0, 0.0)
    positions = list(DEGENERATE_FLOOR)
    normals = [up, up, up, up]
    indices = [0, 1, 2, 0, 2, 3]
    if not clean:
        normals = [(0.0, 0.0, 0.0), (NAN, NAN, NAN), up, (0.0, NAN, 0.0)]
        # Coincident vertices: a copy of corner 2 used by the second triangle.
        positions.append(DEGENERATE_FLOOR[2])
        normals.append((0.0, 0.0, 0.0))
        indices = [0, 1, 2, 0, 4, 3]
        # Degenerate triangles: a repeated corner, collinear corners far outside
        # the scene (kept, they would move the bounds and the light's frustum),
        # and three coincident vertices.
        positions += [(500.0, 0.0, 0.0), (1000.0, 0.0, 0.0), (1500.0, 0.0, 0.0), (1.0, 0.0, 1.0), (1.0, 0.0, 1.0)]
        normals += [up, (NAN, 0.0, 0.0), up, up, up]
        indices += [0, 0, 1, 5, 6, 7, 8, 9, 8]
    scene.raw_mesh("floor", white, positions, normals, indices)
    box = box_quads((-0.5, 0.0, -0.5), (0.5, 1.0, 0.5))
    if clean:
        scene.mesh("box", grey, box)
    else:
        # No NORMAL at all: flat normals from the geometry.
        box_positions = [p for corners, _ in box for p in corners]
        box_indices = [4 * f + i for f in range(len(box)) for i in (0, 1, 2, 0, 2, 3)]
        scene.raw_mesh("box", grey, box_positions, None, box_indices)
    scene.light("point", 10.0, position=(-2.0, 3.0, 1.0))
    scene.camera(eye=(-2.0, 6.0, 7.0), target=(1.0, 0.0, 0.0))
    return scene


def scenes():
    writers = {f"grazing_{angle}": grazing(angle) for angle in (80, 85, 89)}
    writers.update({
        "grazing_point": grazing_point(), "depth_range": depth_range(), "thin_wall": thin_wall(),
        "lone_quad": lone_quad(), "light_in_box": light_in_box(), "light_touching": light_touching(),
        "coplanar_receiver": coplanar_receiver(), "several_lights": several_lights(),
        "unshadowed_light": unshadowed_light(),
        "penumbra_small": penumbra(0.5), "penumbra_large": penumbra(2.0), "penumbra_tiny": penumbra(0.01),
        "penumbra_ball": penumbra_ball(),
        "area_light_huge": area_light_huge(), "contact_directional": contact("directional"),
        "contact_point": contact("point"), "directional_large_ground": directional_large_ground(),
        "point_in_room": point_in_room(),
        "no_light": no_light(), "no_camera": no_camera(),
        "degenerate": broken_geometry(clean=False), "degenerate_reference": broken_geometry(clean=True),
    })
    documents = {name: writer.document() for name, writer in writers.items()}
    documents["cornell_scale_1e-3"] = scaled_cornell_box(1e-3)
    documents["cornell_scale_1e4"] = scaled_cornell_box(1e4)
    # NaN normals are binary data; the JSON itself stays standard (no NaN literals).
    return {f"{name}.gltf": (json.dumps(doc, indent=1, allow_nan=False) + "\n").encode("utf-8")
            for name, doc in sorted(documents.items())}


def main():
    return generate_or_check(scenes(), __doc__.splitlines()[0], DEFAULT_OUTPUT, Path(__file__).name)


if __name__ == "__main__":
    sys.exit(main())
