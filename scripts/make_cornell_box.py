#!/usr/bin/env python3
"""Writes scenes/cornell_box.gltf: the published Cornell box data as glTF 2.0.

Geometry, camera, reflectances and light radiance follow
shared/brief/cornell-box.md (Cornell Program of Computer Graphics data, RGB
values of Mitsuba 3's built-in box). Scene units are the published
millimetres. Every quad is single-sided and the room stays open (no front
wall, no block bottoms), exactly as published.

The published corner order is not trusted: each quad's normal is computed
from its corners, the winding is flipped where it disagrees with the
orientation rule (room surfaces face into the room, block faces face out of
their block, the light emits downward) and the result is asserted.

Usage:
    make_cornell_box.py            write scenes/cornell_box.gltf
    make_cornell_box.py --check    exit 1 if the committed file is out of date
    make_cornell_box.py --output PATH
"""

import argparse
import base64
import json
import math
import struct
import sys
from pathlib import Path

sys.path.insert(0, str(Path(__file__).resolve().parent))
from gltf_scene_writer import cross, dot, normalize, sub  # noqa: E402

REPO_ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUTPUT = REPO_ROOT / "scenes" / "cornell_box.gltf"

WHITE = (0.885809, 0.698859, 0.666422)
GREEN = (0.105421, 0.37798, 0.076425)
RED = (0.570068, 0.0430135, 0.0443706)
LIGHT_RADIANCE = (18.387, 13.9873, 6.75357)

# Table 4.1: pinhole with a 35 mm focal length and a 25 mm square film.
CAMERA_POSITION = (278.0, 273.0, -800.0)
CAMERA_YFOV = 2.0 * math.atan(0.0125 / 0.035)
CAMERA_ZNEAR = 10.0
CAMERA_ZFAR = 3000.0

SHORT_BLOCK = [
    [(130, 165, 65), (82, 165, 225), (240, 165, 272), (290, 165, 114)],
    [(290, 0, 114), (290, 165, 114), (240, 165, 272), (240, 0, 272)],
    [(130, 0, 65), (130, 165, 65), (290, 165, 114), (290, 0, 114)],
    [(82, 0, 225), (82, 165, 225), (130, 165, 65), (130, 0, 65)],
    [(240, 0, 272), (240, 165, 272), (82, 165, 225), (82, 0, 225)],
]
TALL_BLOCK = [
    [(423, 330, 247), (265, 330, 296), (314, 330, 456), (472, 330, 406)],
    [(423, 0, 247), (423, 330, 247), (472, 330, 406), (472, 0, 406)],
    [(472, 0, 406), (472, 330, 406), (314, 330, 456), (314, 0, 456)],
    [(314, 0, 456), (314, 330, 456), (265, 330, 296), (265, 0, 296)],
    [(265, 0, 296), (265, 330, 296), (423, 330, 247), (423, 0, 247)],
]

# (name, material, quads, the direction each face must roughly face).
# The room surfaces face into the room; None means "out of the block".
SURFACES = [
    ("floor", "white",
     [[(552.8, 0, 0), (0, 0, 0), (0, 0, 559.2), (549.6, 0, 559.2)]], (0, 1, 0)),
    ("ceiling", "white",
     [[(556, 548.8, 0), (556, 548.8, 559.2), (0, 548.8, 559.2), (0, 548.8, 0)]],
     (0, -1, 0)),
    ("back_wall", "white",
     [[(549.6, 0, 559.2), (0, 0, 559.2), (0, 548.8, 559.2), (556, 548.8, 559.2)]],
     (0, 0, -1)),
    ("green_wall", "green",
     [[(0, 0, 559.2), (0, 0, 0), (0, 548.8, 0), (0, 548.8, 559.2)]], (1, 0, 0)),
    ("red_wall", "red",
     [[(552.8, 0, 0), (549.6, 0, 559.2), (556, 548.8, 559.2), (556, 548.8, 0)]],
     (-1, 0, 0)),
    ("short_block", "white", SHORT_BLOCK, None),
    ("tall_block", "white", TALL_BLOCK, None),
    ("light", "light",
     [[(343, 548.8, 227), (343, 548.8, 332), (213, 548.8, 332), (213, 548.8, 227)]],
     (0, -1, 0)),
]

# A triangle's normal must lie within about 25 degrees of the required direction.
MIN_ALIGNMENT = 0.9


def mean(points):
    return tuple(sum(p[i] for p in points) / len(points) for i in range(3))


def quad_normal(quad):
    """Newell's normal: well defined for the slightly non-planar published quads."""
    n = [0.0, 0.0, 0.0]
    for i, p in enumerate(quad):
        q = quad[(i + 1) % len(quad)]
        n[0] += (p[1] - q[1]) * (p[2] + q[2])
        n[1] += (p[2] - q[2]) * (p[0] + q[0])
        n[2] += (p[0] - q[0]) * (p[1] + q[1])
    return normalize(n)


def triangles_of(quad):
    return [(quad[0], quad[1], quad[2]), (quad[0], quad[2], quad[3])]


def block_center(block):
    """Middle of the block's volume: its top face's centre, halfway down to the floor."""
    top = mean(block[0])
    return (top[0], top[1] / 2.0, top[2])


def required_direction(quad, facing, block):
    if facing is not None:
        return normalize(facing)
    return normalize(sub(mean(quad), block_center(block)))


def oriented_quads(name, quads, facing):
    """The quads wound counter-clockwise seen from the side they must face."""
    result = []
    for quad in quads:
        quad = [tuple(float(c) for c in p) for p in quad]
        wanted = required_direction(quad, facing, quads)
        if dot(quad_normal(quad), wanted) < 0.0:
            quad = quad[::-1]
        for a, b, c in triangles_of(quad):
            n = normalize(cross(sub(b, a), sub(c, a)))
            assert dot(n, wanted) > MIN_ALIGNMENT, (
                f"{name}: triangle {a} {b} {c} faces {n}, expected about {wanted}")
        result.append(quad)
    return result


class BufferWriter:
    """One binary buffer; each accessor gets its own tightly packed buffer view."""

    def __init__(self):
        self.data = bytearray()
        self.buffer_views = []
        self.accessors = []

    def add(self, payload, target, accessor):
        while len(self.data) % 4:
            self.data.append(0)
        self.buffer_views.append({
            "buffer": 0, "byteOffset": len(self.data), "byteLength": len(payload),
            "target": target})
        self.data += payload
        accessor["bufferView"] = len(self.buffer_views) - 1
        self.accessors.append(accessor)
        return len(self.accessors) - 1

    def add_vec3(self, values, with_bounds):
        payload = b"".join(struct.pack("<3f", *v) for v in values)
        accessor = {"componentType": 5126, "count": len(values), "type": "VEC3"}
        if with_bounds:
            accessor["min"] = [min(v[i] for v in values) for i in range(3)]
            accessor["max"] = [max(v[i] for v in values) for i in range(3)]
        return self.add(payload, 34962, accessor)

    def add_indices(self, indices):
        payload = struct.pack(f"<{len(indices)}H", *indices)
        return self.add(payload, 34963,
                        {"componentType": 5123, "count": len(indices), "type": "SCALAR"})


def material(name, base_color):
    return {
        "name": name,
        "pbrMetallicRoughness": {
            "baseColorFactor": [*base_color, 1.0],
            "metallicFactor": 0.0,
            "roughnessFactor": 1.0,
        },
        "doubleSided": False,
    }


def build_materials():
    strength = max(LIGHT_RADIANCE)
    light = material("light", WHITE)  # reflects like the white walls, as in Mitsuba 3
    light["emissiveFactor"] = [c / strength for c in LIGHT_RADIANCE]
    light["extensions"] = {"KHR_materials_emissive_strength": {"emissiveStrength": strength}}
    materials = [material("white", WHITE), material("red", RED), material("green", GREEN), light]
    index = {m["name"]: i for i, m in enumerate(materials)}
    return materials, index


def build_gltf():
    materials, material_index = build_materials()
    writer = BufferWriter()
    meshes = []
    for name, material_name, quads, facing in SURFACES:
        positions, normals, indices = [], [], []
        for quad in oriented_quads(name, quads, facing):
            base = len(positions)
            positions += quad
            normals += [quad_normal(quad)] * 4
            indices += [base, base + 1, base + 2, base, base + 2, base + 3]
        meshes.append({
            "name": name,
            "primitives": [{
                "attributes": {
                    "POSITION": writer.add_vec3(positions, with_bounds=True),
                    "NORMAL": writer.add_vec3(normals, with_bounds=False),
                },
                "indices": writer.add_indices(indices),
                "material": material_index[material_name],
                "mode": 4,
            }],
        })

    nodes = [{"name": m["name"], "mesh": i} for i, m in enumerate(meshes)]
    # glTF cameras look down their local -Z; half a turn about +Y makes that +Z.
    nodes.append({"name": "camera", "camera": 0,
                  "translation": list(CAMERA_POSITION), "rotation": [0.0, 1.0, 0.0, 0.0]})

    uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(writer.data)).decode("ascii")
    return {
        "asset": {
            "version": "2.0",
            "generator": "xilight scripts/make_cornell_box.py",
            "extras": {
                "units": "millimetres: 1 scene unit = 1 mm, as in the published Cornell box data",
                "source": "Cornell Program of Computer Graphics, Cornell box data; "
                          "RGB reflectances and radiance of Mitsuba 3's built-in Cornell box",
                "light_material": "the light reflects like the white material",
            },
        },
        "extensionsUsed": ["KHR_materials_emissive_strength"],
        "scene": 0,
        "scenes": [{"name": "cornell_box", "nodes": list(range(len(nodes)))}],
        "nodes": nodes,
        "meshes": meshes,
        "materials": materials,
        "cameras": [{
            "name": "table_4_1",
            "type": "perspective",
            "perspective": {"yfov": CAMERA_YFOV, "aspectRatio": 1.0,
                            "znear": CAMERA_ZNEAR, "zfar": CAMERA_ZFAR},
        }],
        "accessors": writer.accessors,
        "bufferViews": writer.buffer_views,
        "buffers": [{"byteLength": len(writer.data), "uri": uri}],
    }


def render():
    return (json.dumps(build_gltf(), indent=2) + "\n").encode("utf-8")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true",
                        help="regenerate in memory and exit 1 if the file differs")
    parser.add_argument("--output", type=Path, default=DEFAULT_OUTPUT)
    args = parser.parse_args()

    content = render()
    if args.check:
        if not args.output.is_file() or args.output.read_bytes() != content:
            print(f"{args.output} is out of date; run {Path(__file__).name}", file=sys.stderr)
            return 1
        print(f"{args.output} is up to date")
        return 0
    args.output.parent.mkdir(parents=True, exist_ok=True)
    args.output.write_bytes(content)
    print(f"wrote {args.output}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
