"""Geometry and glTF writing for the scene generators (scripts/make_*_scenes.py).

Vectors are tuples; quads are wound counter-clockwise seen from the side they
face; every document has one embedded buffer and one buffer view per accessor.
"""

import argparse
import base64
import math
import struct
import sys
from pathlib import Path

WHITE = (0.8, 0.8, 0.8)
GREY = (0.5, 0.5, 0.5)
NAN = float("nan")


def add(a, b):
    return tuple(x + y for x, y in zip(a, b))


def sub(a, b):
    return tuple(x - y for x, y in zip(a, b))


def scale(v, s):
    return tuple(x * s for x in v)


def dot(a, b):
    return sum(x * y for x, y in zip(a, b))


def cross(a, b):
    return (a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0])


def normalize(v):
    length = math.sqrt(dot(v, v))
    assert length > 0.0, f"zero-length vector {v}"
    return scale(v, 1.0 / length)


def quad(corners, facing):
    """Four corners wound counter-clockwise seen from `facing`, and their normal."""
    corners = [tuple(float(c) for c in p) for p in corners]
    normal = normalize(cross(sub(corners[1], corners[0]), sub(corners[2], corners[0])))
    if dot(normal, facing) < 0.0:
        corners.reverse()
        normal = scale(normal, -1.0)
    assert dot(normal, normalize(facing)) > 0.999, f"quad {corners} is not perpendicular to {facing}"
    return corners, normal


def floor_quad(x0, x1, z0, z1, y=0.0, facing=(0, 1, 0)):
    return quad([(x0, y, z0), (x1, y, z0), (x1, y, z1), (x0, y, z1)], facing)


def box_quads(lo, hi, inward=False, bottom=True):
    """The faces of an axis-aligned box, facing out (or into the box)."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    faces = [
        ([(x1, y0, z0), (x1, y1, z0), (x1, y1, z1), (x1, y0, z1)], (1, 0, 0)),
        ([(x0, y0, z0), (x0, y1, z0), (x0, y1, z1), (x0, y0, z1)], (-1, 0, 0)),
        ([(x0, y1, z0), (x1, y1, z0), (x1, y1, z1), (x0, y1, z1)], (0, 1, 0)),
        ([(x0, y0, z1), (x1, y0, z1), (x1, y1, z1), (x0, y1, z1)], (0, 0, 1)),
        ([(x0, y0, z0), (x1, y0, z0), (x1, y1, z0), (x0, y1, z0)], (0, 0, -1)),
    ]
    if bottom:
        faces.append(([(x0, y0, z0), (x1, y0, z0), (x1, y0, z1), (x0, y0, z1)], (0, -1, 0)))
    sign = -1.0 if inward else 1.0
    return [quad(corners, scale(facing, sign)) for corners, facing in faces]


def rotation_towards(direction, up=(0.0, 1.0, 0.0)):
    """The unit quaternion (x, y, z, w) turning a node's -Z onto `direction`."""
    back = scale(normalize(direction), -1.0)
    if abs(dot(back, normalize(up))) > 0.999:
        up = (0.0, 0.0, 1.0)
    right = normalize(cross(up, back))
    true_up = cross(back, right)
    m = [[right[i], true_up[i], back[i]] for i in range(3)]  # columns: local X, Y, Z
    trace = m[0][0] + m[1][1] + m[2][2]
    if trace > 0.0:
        s = 2.0 * math.sqrt(1.0 + trace)
        q = ((m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, s / 4.0)
    else:
        i = max(range(3), key=lambda k: m[k][k])
        j, k = (i + 1) % 3, (i + 2) % 3
        s = 2.0 * math.sqrt(1.0 + m[i][i] - m[j][j] - m[k][k])
        q = [0.0, 0.0, 0.0, (m[k][j] - m[j][k]) / s]
        q[i] = s / 4.0
        q[j] = (m[j][i] + m[i][j]) / s
        q[k] = (m[k][i] + m[i][k]) / s
        q = tuple(q)
    return [round(c, 12) for c in q]


class SceneWriter:
    """One glTF document with one embedded buffer; one buffer view per accessor."""

    def __init__(self, description, generator="scripts/make_hard_scenes.py"):
        self.description = description
        self.generator = generator
        self.data = bytearray()
        self.accessors, self.buffer_views = [], []
        self.meshes, self.nodes, self.materials = [], [], []
        self.cameras, self.lights = [], []

    def _accessor(self, payload, component_type, kind, count, bounds=None):
        while len(self.data) % 4:
            self.data.append(0)
        self.buffer_views.append({"buffer": 0, "byteOffset": len(self.data), "byteLength": len(payload)})
        self.data += payload
        accessor = {"bufferView": len(self.buffer_views) - 1, "componentType": component_type,
                    "count": count, "type": kind}
        if bounds:
            accessor["min"], accessor["max"] = bounds
        self.accessors.append(accessor)
        return len(self.accessors) - 1

    def vec3(self, values, with_bounds=False):
        payload = b"".join(struct.pack("<3f", *v) for v in values)
        bounds = None
        if with_bounds:
            # min/max must describe the float32 values as stored.
            stored = [struct.unpack("<3f", struct.pack("<3f", *v)) for v in values]
            bounds = ([min(v[i] for v in stored) for i in range(3)], [max(v[i] for v in stored) for i in range(3)])
        return self._accessor(payload, 5126, "VEC3", len(values), bounds)

    def indices(self, values):
        return self._accessor(struct.pack(f"<{len(values)}H", *values), 5123, "SCALAR", len(values))

    def material(self, name, color, emission=None, double_sided=False):
        entry = {"name": name, "pbrMetallicRoughness": {"baseColorFactor": [*color, 1.0], "metallicFactor": 0.0,
                                                        "roughnessFactor": 1.0}, "doubleSided": double_sided}
        if emission:
            strength = max(emission)
            entry["emissiveFactor"] = [c / strength for c in emission]
            entry["extensions"] = {"KHR_materials_emissive_strength": {"emissiveStrength": strength}}
        self.materials.append(entry)
        return len(self.materials) - 1

    def raw_mesh(self, name, material, positions, normals, indices):
        attributes = {"POSITION": self.vec3(positions, with_bounds=True)}
        if normals is not None:
            attributes["NORMAL"] = self.vec3(normals)
        primitive = {"attributes": attributes, "indices": self.indices(indices), "material": material, "mode": 4}
        self.meshes.append({"name": name, "primitives": [primitive]})
        self.nodes.append({"name": name, "mesh": len(self.meshes) - 1})

    def mesh(self, name, material, quads):
        positions, normals, indices = [], [], []
        for corners, normal in quads:
            base = len(positions)
            positions += corners
            normals += [normal] * 4
            indices += [base, base + 1, base + 2, base, base + 2, base + 3]
        self.raw_mesh(name, material, positions, normals, indices)

    def camera(self, eye, target, yfov_degrees=50.0, znear=0.05, zfar=200.0):
        self.cameras.append({"type": "perspective", "perspective": {
            "yfov": math.radians(yfov_degrees), "aspectRatio": 1.0, "znear": znear, "zfar": zfar}})
        self.nodes.append({"name": "camera", "camera": len(self.cameras) - 1, "translation": list(eye),
                           "rotation": rotation_towards(sub(target, eye))})

    def light(self, kind, intensity, position=(0.0, 0.0, 0.0), direction=(0.0, -1.0, 0.0), outer_cone=None,
              inner_cone=0.0, radius=None):
        """A KHR_lights_punctual light; `radius` (extras, read by xilight) makes a point or spot light a ball."""
        light = {"name": f"{kind} light", "type": kind, "color": [1.0, 1.0, 1.0], "intensity": intensity}
        if outer_cone is not None:
            light["spot"] = {"innerConeAngle": inner_cone, "outerConeAngle": outer_cone}
        if radius is not None:
            light["extras"] = {"radius": radius}
        self.lights.append(light)
        self.nodes.append({"name": light["name"], "translation": list(position),
                           "rotation": rotation_towards(direction),
                           "extensions": {"KHR_lights_punctual": {"light": len(self.lights) - 1}}})

    def document(self):
        uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(self.data)).decode("ascii")
        doc = {"asset": {"version": "2.0", "generator": "xilight " + self.generator,
                         "extras": {"purpose": self.description}},
               "scene": 0, "scenes": [{"nodes": list(range(len(self.nodes)))}], "nodes": self.nodes,
               "meshes": self.meshes, "materials": self.materials, "accessors": self.accessors,
               "bufferViews": self.buffer_views, "buffers": [{"byteLength": len(self.data), "uri": uri}]}
        if self.cameras:
            doc["cameras"] = self.cameras
        used = []
        if any("extensions" in m for m in self.materials):
            used.append("KHR_materials_emissive_strength")
        if self.lights:
            used.append("KHR_lights_punctual")
            doc["extensions"] = {"KHR_lights_punctual": {"lights": self.lights}}
        if used:
            doc["extensionsUsed"] = used
        return doc


def generate_or_check(files, description, default_output, script):
    """The command line of a scene generator: write `files` ({name: bytes}) into --output, or with
    --check exit 1 when a file there is missing, out of date, or not one of them. Returns the exit code."""
    parser = argparse.ArgumentParser(description=description)
    parser.add_argument("--check", action="store_true",
                        help="regenerate in memory and exit 1 if a file is missing or differs")
    parser.add_argument("--output", type=Path, default=default_output)
    args = parser.parse_args()
    if args.check:
        stale = [name for name, content in files.items()
                 if not (args.output / name).is_file() or (args.output / name).read_bytes() != content]
        extra = sorted(p.name for p in args.output.glob("*.gltf") if p.name not in files) if args.output.is_dir() else []
        for name in stale:
            print(f"{args.output / name} is missing or out of date; run {script}", file=sys.stderr)
        for name in extra:
            print(f"{args.output / name} is not written by {script}", file=sys.stderr)
        if stale or extra:
            return 1
        print(f"{args.output}: {len(files)} scenes up to date")
        return 0
    args.output.mkdir(parents=True, exist_ok=True)
    for name, content in files.items():
        (args.output / name).write_bytes(content)
    print(f"wrote {len(files)} scenes to {args.output}")
    return 0
