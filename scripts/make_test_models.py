#!/usr/bin/env python3
"""Writes the small glTF 2.0 test models of scenes/models/ and checks them.

    "$(bash scripts/python-env.sh)" scripts/make_test_models.py          # write scenes/models/, then check it
    "$(bash scripts/python-env.sh)" scripts/make_test_models.py --check  # exit 1 if a file differs or fails a check

Standard library and numpy only. The PNG textures come from the small writer below
(zlib + struct); the models need nothing but themselves at render time. Every model
has no camera and no lights: the renderer frames it and lights it by default.

Conventions, the same in every model:
  * right-handed, +Y up, metres; triangles wound counter-clockwise seen from outside;
  * glTF texture coordinates: (0, 0) is the top-left corner of the image, v grows downwards;
    every textured face shows its image upright and unmirrored seen from outside
    (the image's right along dP/du, the image's up along -dP/dv);
  * one buffer; one buffer view per attribute (byteStride given, target 34962) and per index
    list (target 34963), except vertex_colors.gltf, whose vertices are interleaved.
"""

import argparse
import base64
import json
import math
import struct
import sys
import zlib
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
DEFAULT_OUTPUT = ROOT / "scenes" / "models"
SCRIPT = "scripts/make_test_models.py"
MAX_MODEL_BYTES = 150 * 1024

# glTF enumerations
BYTE, UNSIGNED_BYTE, SHORT, UNSIGNED_SHORT, UNSIGNED_INT, FLOAT = 5120, 5121, 5122, 5123, 5125, 5126
ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER = 34962, 34963
NEAREST, LINEAR, LINEAR_MIPMAP_LINEAR = 9728, 9729, 9987
CLAMP_TO_EDGE, MIRRORED_REPEAT, REPEAT = 33071, 33648, 10497
TRIANGLES = 4

COMPONENT_SIZE = {BYTE: 1, UNSIGNED_BYTE: 1, SHORT: 2, UNSIGNED_SHORT: 2, UNSIGNED_INT: 4, FLOAT: 4}
COMPONENT_DTYPE = {BYTE: "<i1", UNSIGNED_BYTE: "<u1", SHORT: "<i2", UNSIGNED_SHORT: "<u2", UNSIGNED_INT: "<u4",
                   FLOAT: "<f4"}
TYPE_COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT2": 4, "MAT3": 9, "MAT4": 16}
KIND_BY_WIDTH = {1: "SCALAR", 2: "VEC2", 3: "VEC3", 4: "VEC4"}


# --------------------------------------------------------------------------------------------
# PNG
# --------------------------------------------------------------------------------------------

PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"
PNG_COLOUR_TYPE = {1: 0, 2: 4, 3: 2, 4: 6}  # channels -> grey, grey+alpha, RGB, RGBA
PNG_CHANNELS = {v: k for k, v in PNG_COLOUR_TYPE.items()}


def _png_chunk(tag, data):
    return struct.pack(">I", len(data)) + tag + data + struct.pack(">I", zlib.crc32(tag + data) & 0xFFFFFFFF)


def png_bytes(pixels):
    """An 8-bit PNG of `pixels` (H x W, or H x W x 1..4 uint8). Each row gets the filter, of
    none, sub and up, with the smallest sum of absolute differences."""
    image = np.asarray(pixels)
    assert image.dtype == np.uint8, image.dtype
    if image.ndim == 2:
        image = image[:, :, None]
    height, width, channels = image.shape
    rows = image.reshape(height, width * channels).astype(np.int16)
    previous = np.vstack([np.zeros((1, width * channels), np.int16), rows[:-1]])
    left = np.hstack([np.zeros((height, channels), np.int16), rows[:, :-channels]])
    candidates = [rows, rows - left, rows - previous]  # filter types 0, 1, 2
    raw = bytearray()
    for y in range(height):
        filtered = [c[y].astype(np.uint8) for c in candidates]
        cost = [int(np.abs(f.astype(np.int8).astype(np.int32)).sum()) for f in filtered]
        kind = int(np.argmin(cost))
        raw.append(kind)
        raw += filtered[kind].tobytes()
    header = struct.pack(">IIBBBBB", width, height, 8, PNG_COLOUR_TYPE[channels], 0, 0, 0)
    return (PNG_SIGNATURE + _png_chunk(b"IHDR", header) + _png_chunk(b"IDAT", zlib.compress(bytes(raw), 9)) +
            _png_chunk(b"IEND", b""))


def png_decode(data):
    """Decodes an 8-bit, non-interlaced PNG (any filter) to an H x W x C uint8 array; checks the CRCs."""
    if data[:8] != PNG_SIGNATURE:
        raise ValueError("not a PNG (bad signature)")
    pos, header, idat = 8, None, bytearray()
    while True:
        if pos + 8 > len(data):
            raise ValueError("PNG ends without IEND")
        (length,) = struct.unpack(">I", data[pos:pos + 4])
        tag = data[pos + 4:pos + 8]
        body = data[pos + 8:pos + 8 + length]
        (crc,) = struct.unpack(">I", data[pos + 8 + length:pos + 12 + length])
        if zlib.crc32(tag + body) & 0xFFFFFFFF != crc:
            raise ValueError(f"PNG chunk {tag!r} has a bad CRC")
        pos += 12 + length
        if tag == b"IHDR":
            header = struct.unpack(">IIBBBBB", body)
        elif tag == b"IDAT":
            idat += body
        elif tag == b"IEND":
            break
    width, height, depth, colour_type, _, _, interlace = header
    if depth != 8 or interlace != 0 or colour_type not in PNG_CHANNELS:
        raise ValueError(f"unsupported PNG: depth {depth}, colour type {colour_type}, interlace {interlace}")
    channels = PNG_CHANNELS[colour_type]
    stride = width * channels
    raw = np.frombuffer(zlib.decompress(bytes(idat)), np.uint8)
    if raw.size != height * (stride + 1):
        raise ValueError("PNG image data has the wrong size")
    raw = raw.reshape(height, stride + 1)
    out = np.zeros((height, stride), np.uint8)
    prior = np.zeros(stride, np.int32)
    for y in range(height):
        kind, line = raw[y, 0], raw[y, 1:].astype(np.int32)
        if kind == 0:
            row = line
        elif kind == 1:
            row = np.cumsum(line.reshape(width, channels), axis=0).reshape(-1) & 0xFF
        elif kind == 2:
            row = (line + prior) & 0xFF
        elif kind in (3, 4):
            row = np.zeros(stride, np.int32)
            for x in range(stride):
                a = row[x - channels] if x >= channels else 0
                b = prior[x]
                c = prior[x - channels] if x >= channels else 0
                if kind == 3:
                    predictor = (a + b) // 2
                else:
                    p = a + b - c
                    pa, pb, pc = abs(p - a), abs(p - b), abs(p - c)
                    predictor = a if pa <= pb and pa <= pc else (b if pb <= pc else c)
                row[x] = (line[x] + predictor) & 0xFF
        else:
            raise ValueError(f"PNG row {y} has filter type {kind}")
        out[y] = row
        prior = row.astype(np.int32)
    return out.reshape(height, width, channels)


# --------------------------------------------------------------------------------------------
# Textures (sRGB 8-bit unless said otherwise)
# --------------------------------------------------------------------------------------------

def _grid(height, width):
    """Pixel-centre coordinates: x to the right, y downwards, both in [0, 1)."""
    y, x = np.mgrid[0:height, 0:width]
    return (x + 0.5) / width, (y + 0.5) / height


def orientation_pattern(size=128):
    """Four quadrants of different colours (top-left red, top-right green, bottom-left blue,
    bottom-right yellow) under a dark letter F and a light arrow pointing right along the
    bottom: asymmetric under every flip and rotation. Every channel lies in 30..220."""
    x, y = _grid(size, size)
    image = np.empty((size, size, 3), np.uint8)
    top, leftside = y < 0.5, x < 0.5
    image[top & leftside] = (200, 70, 60)
    image[top & ~leftside] = (70, 160, 80)
    image[~top & leftside] = (60, 90, 190)
    image[~top & ~leftside] = (210, 180, 70)
    stem = (x >= 0.20) & (x < 0.34) & (y >= 0.14) & (y < 0.84)
    arm = (x >= 0.20) & (x < 0.80) & (y >= 0.14) & (y < 0.27)
    bar = (x >= 0.20) & (x < 0.62) & (y >= 0.44) & (y < 0.56)
    image[stem | arm | bar] = (35, 35, 40)
    shaft = (x >= 0.45) & (x < 0.78) & (y >= 0.80) & (y < 0.85)
    head = (x >= 0.78) & (x < 0.92) & (np.abs(y - 0.825) < 0.09 * (0.92 - x) / 0.14)
    image[shaft | head] = (220, 215, 200)
    return image


ATLAS_COLOURS = [(200, 70, 60), (70, 160, 80), (60, 90, 190), (210, 180, 70), (70, 180, 190), (180, 80, 170),
                 (110, 110, 110), (110, 110, 110)]


def atlas_pattern(cell=64, columns=4, rows=2):
    """A 4 x 2 atlas of 64-texel cells, cell k = column k % 4, row k // 4. Cell k has its own colour,
    k + 1 light bars and a dark triangle in its top-left corner; cells 6 and 7 are grey filler."""
    image = np.empty((rows * cell, columns * cell, 3), np.uint8)
    x, y = _grid(cell, cell)
    for k in range(columns * rows):
        tile = np.empty((cell, cell, 3), np.uint8)
        tile[:] = ATLAS_COLOURS[k]
        if k < 6:
            for bar in range(k + 1):
                x0 = 0.40 + 0.09 * bar
                tile[(x >= x0) & (x < x0 + 0.05) & (y >= 0.35) & (y < 0.85)] = (220, 220, 210)
            tile[(x + y < 0.45)] = (35, 35, 40)
        row, column = divmod(k, columns)
        image[row * cell:(row + 1) * cell, column * cell:(column + 1) * cell] = tile
    return image


def occlusion_pattern(size=64, border=6):
    """White with a dark (40) border `border` texels wide; linear, occlusion is read from red."""
    image = np.full((size, size, 3), 255, np.uint8)
    image[:border] = image[-border:] = 40
    image[:, :border] = image[:, -border:] = 40
    return image


def checker_alpha_pattern(size=64, cells=8):
    """Orange RGB, alpha a checker of 0 and 255 (the top-left cell opaque)."""
    image = np.empty((size, size, 4), np.uint8)
    image[..., :3] = (220, 130, 50)
    index = np.arange(size) * cells // size
    image[..., 3] = np.where((index[:, None] + index[None, :]) % 2 == 0, 255, 0)
    return image


def pbr_base_colour(width=256, height=128):
    """A 16 x 8 checker of warm and cool greys, with a dark band across the top eighth (the north pole)."""
    x, y = _grid(height, width)
    image = np.empty((height, width, 3), np.uint8)
    checker = (np.floor(x * 16).astype(int) + np.floor(y * 8).astype(int)) % 2 == 0
    image[checker] = (190, 160, 120)
    image[~checker] = (100, 120, 160)
    image[y < 0.0625] = (50, 45, 40)
    return image


def pbr_metallic_roughness(width=256, height=128):
    """Linear. B (metalness): 8 vertical stripes, metal (255) and dielectric (0) in turn.
    G (roughness): 4 horizontal bands, 0.15, 0.4, 0.65, 0.9 from the top. R unused (0)."""
    x, y = _grid(height, width)
    image = np.zeros((height, width, 3), np.uint8)
    image[..., 2] = np.where(np.floor(x * 8).astype(int) % 2 == 0, 255, 0)
    roughness = np.array([0.15, 0.40, 0.65, 0.90])[np.minimum(np.floor(y * 4).astype(int), 3)]
    image[..., 1] = np.round(roughness * 255).astype(np.uint8)
    return image


def pbr_normal(width=256, height=128, columns=16, rows=8, amplitude=5.0):
    """Linear tangent-space normals (glTF: +X along +u, +Y towards the image's top, +Z out)
    of a grid of round bumps, each a raised cosine dome `amplitude` texels high."""
    cell_w, cell_h = width / columns, height / rows
    radius = 0.42 * min(cell_w, cell_h)
    col, row = np.meshgrid(np.arange(width) + 0.5, np.arange(height) + 0.5)
    dx = (col % cell_w) - cell_w / 2
    dy = (row % cell_h) - cell_h / 2
    distance = np.hypot(dx, dy)
    inside = distance < radius
    # h = A cos^2(pi d / 2r); dh/dd = -A (pi / 2r) sin(pi d / r)
    slope = np.where(inside, -amplitude * (math.pi / (2 * radius)) * np.sin(math.pi * distance / radius), 0.0)
    with np.errstate(invalid="ignore", divide="ignore"):
        ux = np.where(distance > 0, dx / distance, 0.0)
        uy = np.where(distance > 0, dy / distance, 0.0)
    dh_dcol, dh_drow = slope * ux, slope * uy
    # the image's up is -row, so dh/dup = -dh/drow
    normal = np.stack([-dh_dcol, dh_drow, np.ones_like(dh_dcol)], axis=-1)
    normal /= np.linalg.norm(normal, axis=-1, keepdims=True)
    return np.round((normal * 0.5 + 0.5) * 255).astype(np.uint8)


def pbr_emissive(width=256, height=128):
    """Black with 24 small glowing dots (8 x 3, radius 3 texels), between the bumps."""
    col, row = np.meshgrid(np.arange(width) + 0.5, np.arange(height) + 0.5)
    image = np.zeros((height, width, 3), np.uint8)
    for j in range(8):
        for i in range(3):
            cx, cy = (j + 0.5) * width / 8 + width / 32, (i + 1) * height / 4
            image[np.hypot(col - cx, row - cy) < 3.0] = (255, 190, 80)
    return image


# --------------------------------------------------------------------------------------------
# Geometry
# --------------------------------------------------------------------------------------------

# (normal, right, up) of each cube face seen from outside; right x up = normal
CUBE_FACES = [
    ("+X", (1, 0, 0), (0, 0, -1), (0, 1, 0)),
    ("-X", (-1, 0, 0), (0, 0, 1), (0, 1, 0)),
    ("+Y", (0, 1, 0), (1, 0, 0), (0, 0, -1)),
    ("-Y", (0, -1, 0), (1, 0, 0), (0, 0, 1)),
    ("+Z", (0, 0, 1), (1, 0, 0), (0, 1, 0)),
    ("-Z", (0, 0, -1), (-1, 0, 0), (0, 1, 0)),
]
# corners of a face: bottom-left, bottom-right, top-right, top-left (counter-clockwise from outside)
CORNER_SIGNS = [(-1, -1), (1, -1), (1, 1), (-1, 1)]
CORNER_UVS = [(0.0, 1.0), (1.0, 1.0), (1.0, 0.0), (0.0, 0.0)]
QUAD_TRIANGLES = [(0, 1, 2), (0, 2, 3)]


def cube(size=1.0):
    """A cube centred on the origin: 24 vertices, each face its own 4 with the face's normal and
    the whole image upright on it. Returns a dict of float32 arrays and uint16 indices, and each
    vertex's face index."""
    positions, normals, uvs, faces, indices = [], [], [], [], []
    for f, (_, n, r, u) in enumerate(CUBE_FACES):
        n, r, u = (np.array(v, float) for v in (n, r, u))
        assert np.allclose(np.cross(r, u), n)
        base = len(positions)
        for (sr, su), uv in zip(CORNER_SIGNS, CORNER_UVS):
            positions.append(0.5 * size * (n + sr * r + su * u))
            normals.append(n)
            uvs.append(uv)
            faces.append(f)
        indices += [base + i for tri in QUAD_TRIANGLES for i in tri]
    return {"POSITION": np.array(positions, np.float32), "NORMAL": np.array(normals, np.float32),
            "TEXCOORD_0": np.array(uvs, np.float32), "indices": np.array(indices, np.uint16),
            "face": np.array(faces)}


def quad(center, width, height):
    """A quad facing +Z centred on `center`, the whole image upright on it."""
    c = np.array(center, float)
    r, u = np.array([1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0])
    positions = [c + 0.5 * (sr * width * r + su * height * u) for sr, su in CORNER_SIGNS]
    return {"POSITION": np.array(positions, np.float32),
            "NORMAL": np.tile(np.array([0.0, 0.0, 1.0], np.float32), (4, 1)),
            "TEXCOORD_0": np.array(CORNER_UVS, np.float32),
            "indices": np.array([i for tri in QUAD_TRIANGLES for i in tri], np.uint16)}


def uv_sphere(radius=1.0, segments=32, rings=16, tangents=False):
    """A UV sphere: (rings + 1) x (segments + 1) vertices, the seam and the poles duplicated.
    Vertex (i, j): polar angle pi i / rings from +Y, azimuth phi = 2 pi j / segments,
    P = (sin t cos phi, cos t, -sin t sin phi), u = j / segments, v = i / rings, so the
    image wraps once around, its top row at the north pole, upright seen from outside.
    The one degenerate triangle of each quad next to a pole is left out."""
    i, j = np.meshgrid(np.arange(rings + 1), np.arange(segments + 1), indexing="ij")
    theta, phi = math.pi * i / rings, 2 * math.pi * j / segments
    normal = np.stack([np.sin(theta) * np.cos(phi), np.cos(theta), -np.sin(theta) * np.sin(phi)], axis=-1)
    normal[0, :] = (0.0, 1.0, 0.0)
    normal[-1, :] = (0.0, -1.0, 0.0)
    uv = np.stack([j / segments, i / rings], axis=-1)
    vertex = (i * (segments + 1) + j)
    indices = []
    for a in range(rings):
        for b in range(segments):
            tl, tr = vertex[a, b], vertex[a, b + 1]
            bl, br = vertex[a + 1, b], vertex[a + 1, b + 1]
            if a != 0:
                indices += [bl, tr, tl]
            if a != rings - 1:
                indices += [bl, br, tr]
    normal = normal.reshape(-1, 3)
    normal /= np.linalg.norm(normal, axis=1, keepdims=True)
    mesh = {"POSITION": (radius * normal).astype(np.float32), "NORMAL": normal.astype(np.float32),
            "TEXCOORD_0": uv.reshape(-1, 2).astype(np.float32), "indices": np.array(indices, np.uint16)}
    if tangents:
        # dP/du is along (-sin phi, 0, -cos phi); the image's up (-dP/dv) is normal x tangent, so w = +1
        phi = phi.reshape(-1)
        tangent = np.stack([-np.sin(phi), np.zeros_like(phi), -np.cos(phi), np.ones_like(phi)], axis=-1)
        mesh["TANGENT"] = tangent.astype(np.float32)
    return mesh


# --------------------------------------------------------------------------------------------
# glTF documents
# --------------------------------------------------------------------------------------------

def _float_list(values):
    return [float(v) for v in values]


class Document:
    """One glTF document with one buffer. Images are kept as PNG bytes and placed by `files`:
    as data URIs (embedded), in the GLB's BIN chunk (glb), or as files beside it (external)."""

    def __init__(self, purpose):
        self.purpose = purpose
        self.data = bytearray()
        self.nodes, self.meshes, self.materials = [], [], []
        self.accessors, self.buffer_views = [], []
        self.textures, self.samplers, self.images = [], [], []
        self.extensions_used = set()

    def _view(self, payload, target=None, stride=None):
        while len(self.data) % 4:
            self.data.append(0)
        view = {"buffer": 0, "byteOffset": len(self.data), "byteLength": len(payload)}
        if stride is not None:
            view["byteStride"] = stride
        if target is not None:
            view["target"] = target
        self.data += payload
        self.buffer_views.append(view)
        return len(self.buffer_views) - 1

    def _accessor(self, view, component_type, kind, count, byte_offset=0, bounds=None, normalized=False):
        accessor = {"bufferView": view, "componentType": component_type, "count": int(count), "type": kind}
        if byte_offset:
            accessor["byteOffset"] = byte_offset
        if normalized:
            accessor["normalized"] = True
        if bounds is not None:
            accessor["min"], accessor["max"] = _float_list(bounds[0]), _float_list(bounds[1])
        self.accessors.append(accessor)
        return len(self.accessors) - 1

    def attribute(self, values, with_bounds=False):
        """A float attribute in a buffer view of its own."""
        values = np.ascontiguousarray(values, dtype="<f4")
        width = values.shape[1]
        view = self._view(values.tobytes(), ARRAY_BUFFER, stride=4 * width)
        bounds = (values.min(axis=0), values.max(axis=0)) if with_bounds else None
        return self._accessor(view, FLOAT, KIND_BY_WIDTH[width], len(values), bounds=bounds)

    def indices(self, values):
        values = np.ascontiguousarray(values, dtype="<u2")
        view = self._view(values.tobytes(), ELEMENT_ARRAY_BUFFER)
        return self._accessor(view, UNSIGNED_SHORT, "SCALAR", len(values))

    def primitive(self, mesh, material):
        """Writes a mesh dict's attributes and indices; returns a glTF primitive. Texture
        coordinates and tangents are left out where the material has no texture."""
        slots = dict(self.materials[material]["pbrMetallicRoughness"], **self.materials[material])
        textured = any(key.endswith("Texture") for key in slots)
        attributes = {}
        for name in ("POSITION", "NORMAL", "TANGENT", "TEXCOORD_0", "TEXCOORD_1"):
            if name in mesh and (textured or name in ("POSITION", "NORMAL")):
                attributes[name] = self.attribute(mesh[name], with_bounds=(name == "POSITION"))
        return {"attributes": attributes, "indices": self.indices(mesh["indices"]), "material": material,
                "mode": TRIANGLES}

    def add_mesh(self, name, primitives, translation=None):
        self.meshes.append({"name": name, "primitives": primitives})
        node = {"name": name, "mesh": len(self.meshes) - 1}
        if translation is not None:
            node["translation"] = _float_list(translation)
        self.nodes.append(node)
        return len(self.meshes) - 1

    def material(self, name, base_colour=(1.0, 1.0, 1.0, 1.0), metallic=0.0, roughness=0.7, **extra):
        pbr = {"baseColorFactor": _float_list(base_colour), "metallicFactor": float(metallic),
               "roughnessFactor": float(roughness)}
        for key in ("baseColorTexture", "metallicRoughnessTexture"):
            if key in extra:
                pbr[key] = extra.pop(key)
        material = {"name": name, "pbrMetallicRoughness": pbr}
        material.update(extra)
        self.materials.append(material)
        return len(self.materials) - 1

    def sampler(self, mag=LINEAR, min_filter=LINEAR_MIPMAP_LINEAR, wrap=REPEAT):
        self.samplers.append({"magFilter": mag, "minFilter": min_filter, "wrapS": wrap, "wrapT": wrap})
        return len(self.samplers) - 1

    def texture(self, name, pixels, sampler, file_name=None):
        """A texture of its own image; `file_name` names the image file of the external layout."""
        self.images.append({"name": name, "png": png_bytes(pixels), "file": file_name or name + ".png"})
        self.textures.append({"sampler": sampler, "source": len(self.images) - 1})
        return len(self.textures) - 1

    def json(self, layout, bin_name):
        data = bytearray(self.data)
        buffer_views = [dict(v) for v in self.buffer_views]
        images = []
        for image in self.images:
            entry = {"name": image["name"]}
            if layout == "embedded":
                entry["uri"] = "data:image/png;base64," + base64.b64encode(image["png"]).decode("ascii")
            elif layout == "external":
                entry["uri"] = image["file"]
            else:
                while len(data) % 4:
                    data.append(0)
                buffer_views.append({"buffer": 0, "byteOffset": len(data), "byteLength": len(image["png"])})
                data += image["png"]
                entry["bufferView"] = len(buffer_views) - 1
                entry["mimeType"] = "image/png"
            images.append(entry)
        while len(data) % 4:
            data.append(0)
        buffer = {"byteLength": len(data)}
        if layout == "embedded":
            buffer["uri"] = "data:application/octet-stream;base64," + base64.b64encode(bytes(data)).decode("ascii")
        elif layout == "external":
            buffer["uri"] = bin_name
        doc = {"asset": {"version": "2.0", "generator": "xilight " + SCRIPT, "extras": {"purpose": self.purpose}}}
        if self.extensions_used:
            doc["extensionsUsed"] = sorted(self.extensions_used)
        doc.update({"scene": 0, "scenes": [{"nodes": list(range(len(self.nodes)))}], "nodes": self.nodes,
                    "meshes": self.meshes, "materials": self.materials})
        if self.textures:
            doc.update({"textures": self.textures, "samplers": self.samplers, "images": images})
        doc.update({"accessors": self.accessors, "bufferViews": buffer_views, "buffers": [buffer]})
        return doc, bytes(data)

    def files(self, name, layout="embedded", bin_name=None):
        """{relative path: bytes} of the document in `layout`: embedded (.gltf, data URIs),
        glb, or external (a folder with the .gltf, the .bin and the PNGs)."""
        if layout == "embedded":
            doc, _ = self.json(layout, None)
            return {name: _json_bytes(doc)}
        if layout == "external":
            folder = Path(name).parent
            doc, data = self.json(layout, bin_name)
            out = {name: _json_bytes(doc), str(folder / bin_name): data}
            for image in self.images:
                out[str(folder / image["file"])] = image["png"]
            return out
        doc, data = self.json("glb", None)
        return {name: glb_bytes(doc, data)}


def _json_bytes(doc):
    return (json.dumps(doc, indent=1) + "\n").encode("utf-8")


GLB_MAGIC, GLB_JSON, GLB_BIN = 0x46546C67, 0x4E4F534A, 0x004E4942


def glb_bytes(doc, data):
    text = json.dumps(doc, separators=(",", ":")).encode("utf-8")
    text += b" " * (-len(text) % 4)
    data = bytes(data) + b"\0" * (-len(data) % 4)
    total = 12 + 8 + len(text) + 8 + len(data)
    return (struct.pack("<III", GLB_MAGIC, 2, total) + struct.pack("<II", len(text), GLB_JSON) + text +
            struct.pack("<II", len(data), GLB_BIN) + data)


# --------------------------------------------------------------------------------------------
# The models
# --------------------------------------------------------------------------------------------

def textured_box():
    doc = Document("a unit cube, 24 vertices, each face showing the whole orientation texture upright "
                   "and unmirrored from outside: a flipped or rotated mapping is visible")
    sampler = doc.sampler()
    texture = doc.texture("pattern", orientation_pattern(), sampler, "pattern.png")
    material = doc.material("pattern", roughness=0.8, baseColorTexture={"index": texture})
    doc.add_mesh("textured_box", [doc.primitive(cube(), material)])
    return doc


def texcoords_box():
    doc = Document("a cube with two texture coordinate sets: baseColorTexture reads TEXCOORD_1 (each face "
                   "its own cell of a 4 x 2 atlas), occlusionTexture reads TEXCOORD_0 (the whole image per face)")
    sampler = doc.sampler()
    atlas = doc.texture("atlas", atlas_pattern(), sampler)
    occlusion = doc.texture("occlusion", occlusion_pattern(), sampler)
    material = doc.material("atlas_with_occlusion", roughness=0.8, baseColorTexture={"index": atlas, "texCoord": 1},
                            occlusionTexture={"index": occlusion, "texCoord": 0, "strength": 1.0})
    mesh = cube()
    cells = mesh["face"]  # face f -> cell f: column f % 4, row f // 4, of a 4 x 2 atlas
    corner = np.tile(np.array(CORNER_UVS), (6, 1))
    uv1 = np.stack([(cells % 4 + corner[:, 0]) / 4.0, (cells // 4 + corner[:, 1]) / 2.0], axis=-1)
    mesh["TEXCOORD_1"] = uv1.astype(np.float32)
    doc.add_mesh("texcoords_box", [doc.primitive(mesh, material)])
    return doc


TRANSFORMS = [
    ("offset", {"offset": [0.25, 0.5]}),
    ("rotation", {"rotation": 0.5}),
    ("scale", {"scale": [2.0, 2.0]}),
]


def texture_transform():
    doc = Document("three quads facing +Z, left to right, with the orientation texture under a "
                   "KHR_texture_transform of offset [0.25, 0.5] only, rotation 0.5 rad only, scale [2, 2] only")
    doc.extensions_used.add("KHR_texture_transform")
    sampler = doc.sampler()
    texture = doc.texture("pattern", orientation_pattern(), sampler)
    for k, (name, transform) in enumerate(TRANSFORMS):
        material = doc.material(name, roughness=0.8, baseColorTexture={
            "index": texture, "extensions": {"KHR_texture_transform": transform}})
        doc.add_mesh("quad_" + name, [doc.primitive(quad(((k - 1) * 1.25, 0.0, 0.0), 1.0, 1.0), material)])
    return doc


ROUGHNESSES = [0.0, 0.25, 0.5, 0.75, 1.0]
GOLD, RED = (1.0, 0.78, 0.34, 1.0), (0.8, 0.1, 0.1, 1.0)


def mr_spheres():
    doc = Document("a 5 x 2 grid of spheres: top row metallic 1 (gold), bottom row metallic 0 (red), "
                   "roughness 0, 0.25, 0.5, 0.75, 1 from left to right")
    sphere = uv_sphere(radius=0.45, segments=32, rings=16)
    shared = None
    for row, (metallic, colour, label) in enumerate([(1.0, GOLD, "metal"), (0.0, RED, "dielectric")]):
        for column, roughness in enumerate(ROUGHNESSES):
            material = doc.material(f"{label}_roughness_{roughness:.2f}", colour, metallic, roughness)
            if shared is None:
                shared = doc.primitive(sphere, material)
            primitive = dict(shared, material=material)  # every sphere shares the accessors
            doc.add_mesh(f"{label}_roughness_{roughness:.2f}", [primitive],
                         translation=((column - 2) * 1.1, 0.55 - 1.1 * row, 0.0))
    return doc


def textured_pbr():
    doc = Document("a sphere with every texture of the metallic-roughness model: base colour (checker), "
                   "metallic-roughness (B metal stripes, G roughness bands), tangent-space normal map (bumps; "
                   "TANGENT given), emissive (small dots, emissiveFactor 1)")
    sampler = doc.sampler()
    base = doc.texture("base_colour", pbr_base_colour(), sampler)
    mr = doc.texture("metallic_roughness", pbr_metallic_roughness(), sampler)
    normal = doc.texture("normal", pbr_normal(), sampler)
    emissive = doc.texture("emissive", pbr_emissive(), sampler)
    material = doc.material("textured_pbr", metallic=1.0, roughness=1.0, baseColorTexture={"index": base},
                            metallicRoughnessTexture={"index": mr}, normalTexture={"index": normal, "scale": 1.0},
                            emissiveTexture={"index": emissive}, emissiveFactor=[1.0, 1.0, 1.0])
    doc.add_mesh("textured_pbr", [doc.primitive(uv_sphere(1.0, 48, 24, tangents=True), material)])
    return doc


FACE_COLOURS = [(200, 50, 40), (50, 170, 60), (50, 70, 200), (210, 190, 50), (50, 190, 200), (190, 60, 180)]


def vertex_colors():
    doc = Document("a unit cube whose faces have COLOR_0 of six colours (+X red, -X green, +Y blue, -Y yellow, "
                   "+Z cyan, -Z magenta), unsigned bytes normalized, interleaved with POSITION and NORMAL "
                   "(byteStride 28); white material, no texture")
    mesh = cube()
    count = len(mesh["POSITION"])
    vertex = np.dtype([("position", "<f4", 3), ("normal", "<f4", 3), ("colour", "u1", 3), ("pad", "u1")])
    assert vertex.itemsize == 28
    records = np.zeros(count, vertex)
    records["position"], records["normal"] = mesh["POSITION"], mesh["NORMAL"]
    records["colour"] = np.array(FACE_COLOURS, np.uint8)[mesh["face"]]
    view = doc._view(records.tobytes(), ARRAY_BUFFER, stride=vertex.itemsize)
    position = mesh["POSITION"]
    attributes = {
        "POSITION": doc._accessor(view, FLOAT, "VEC3", count, 0, (position.min(axis=0), position.max(axis=0))),
        "NORMAL": doc._accessor(view, FLOAT, "VEC3", count, 12),
        "COLOR_0": doc._accessor(view, UNSIGNED_BYTE, "VEC3", count, 24, normalized=True),
    }
    material = doc.material("white", (1.0, 1.0, 1.0, 1.0), roughness=0.7)
    primitive = {"attributes": attributes, "indices": doc.indices(mesh["indices"]), "material": material,
                 "mode": TRIANGLES}
    doc.add_mesh("vertex_colors", [primitive])
    return doc


def alpha_modes():
    doc = Document("three quads facing +Z, one behind another: an OPAQUE grey back quad (z -0.5), a MASK quad "
                   "(z 0) whose texture's alpha is an 8 x 8 checker (alphaCutoff 0.5), a BLEND green quad "
                   "(z 0.5, lower right) of baseColorFactor alpha 0.5")
    sampler = doc.sampler()
    checker = doc.texture("alpha_checker", checker_alpha_pattern(), sampler)
    opaque = doc.material("opaque", (0.8, 0.8, 0.8, 1.0), alphaMode="OPAQUE")
    mask = doc.material("mask", baseColorTexture={"index": checker}, alphaMode="MASK", alphaCutoff=0.5)
    blend = doc.material("blend", (0.2, 0.7, 0.3, 0.5), alphaMode="BLEND")
    doc.add_mesh("opaque_back", [doc.primitive(quad((0.0, 0.0, -0.5), 2.0, 2.0), opaque)])
    doc.add_mesh("mask_middle", [doc.primitive(quad((0.0, 0.0, 0.0), 1.6, 1.6), mask)])
    doc.add_mesh("blend_front", [doc.primitive(quad((0.4, -0.4, 0.5), 1.2, 1.2), blend)])
    return doc


def all_files():
    files = {}
    box = textured_box()
    files.update(box.files("textured_box.gltf"))
    files.update(box.files("textured_box.glb", layout="glb"))
    files.update(box.files("textured_box_external/textured_box.gltf", layout="external", bin_name="box.bin"))
    files.update(texcoords_box().files("texcoords_box.gltf"))
    files.update(texture_transform().files("texture_transform.gltf"))
    files.update(mr_spheres().files("mr_spheres.gltf"))
    files.update(textured_pbr().files("textured_pbr.gltf"))
    files.update(vertex_colors().files("vertex_colors.gltf"))
    files.update(alpha_modes().files("alpha_modes.gltf"))
    return files


# --------------------------------------------------------------------------------------------
# Checks: read every model back from its bytes, as a loader would
# --------------------------------------------------------------------------------------------

class Problems(list):
    def need(self, condition, message):
        if not condition:
            self.append(message)
        return condition


def _uri_bytes(uri, folder, files):
    if uri.startswith("data:"):
        header, _, payload = uri.partition(",")
        if not header.endswith(";base64"):
            raise ValueError(f"data URI {header!r} is not base64")
        return base64.b64decode(payload, validate=True)
    return files[str(Path(folder) / uri) if str(folder) != "." else uri]


def read_model(name, files):
    """(document, [buffer bytes]) of the .gltf or .glb `name` among `files`."""
    content = files[name]
    glb_bin = None
    if name.endswith(".glb"):
        magic, version, total = struct.unpack("<III", content[:12])
        if magic != GLB_MAGIC or version != 2 or total != len(content):
            raise ValueError(f"bad GLB header: magic {magic:#x}, version {version}, length {total} of {len(content)}")
        length, kind = struct.unpack("<II", content[12:20])
        if kind != GLB_JSON or length % 4:
            raise ValueError("the first GLB chunk is not a 4-byte aligned JSON chunk")
        doc = json.loads(content[20:20 + length].decode("utf-8"))
        pos = 20 + length
        if pos < len(content):
            length, kind = struct.unpack("<II", content[pos:pos + 8])
            if kind != GLB_BIN or length % 4 or pos + 8 + length != total:
                raise ValueError("the second GLB chunk is not a 4-byte aligned BIN chunk ending the file")
            glb_bin = content[pos + 8:pos + 8 + length]
    else:
        doc = json.loads(content.decode("utf-8"))
    folder = Path(name).parent
    buffers = []
    for b in doc["buffers"]:
        data = glb_bin if "uri" not in b else _uri_bytes(b["uri"], folder, files)
        if data is None:
            raise ValueError("a buffer without uri, outside a GLB")
        if len(data) < b["byteLength"]:
            raise ValueError(f"buffer has {len(data)} bytes, byteLength says {b['byteLength']}")
        buffers.append(data)
    return doc, buffers


def read_accessor(doc, buffers, index):
    accessor = doc["accessors"][index]
    view = doc["bufferViews"][accessor["bufferView"]]
    width = TYPE_COMPONENTS[accessor["type"]]
    dtype = np.dtype(COMPONENT_DTYPE[accessor["componentType"]])
    element = dtype.itemsize * width
    stride = view.get("byteStride", element)
    start = view.get("byteOffset", 0) + accessor.get("byteOffset", 0)
    count = accessor["count"]
    data = buffers[view["buffer"]]
    out = np.empty((count, width), dtype)
    raw = np.frombuffer(data, np.uint8, count=(count - 1) * stride + element, offset=start)
    for k in range(count):
        out[k] = np.frombuffer(raw[k * stride:k * stride + element].tobytes(), dtype)
    if accessor.get("normalized"):
        out = out.astype(np.float64) / float(np.iinfo(dtype).max)
    return out


def image_bytes(doc, buffers, index, folder, files):
    image = doc["images"][index]
    if "bufferView" in image:
        view = doc["bufferViews"][image["bufferView"]]
        offset = view.get("byteOffset", 0)
        return buffers[view["buffer"]][offset:offset + view["byteLength"]]
    return _uri_bytes(image["uri"], folder, files)


def check_model(name, files):
    """Every problem found in model `name`, as sentences; none when it is valid."""
    problems = Problems()
    try:
        doc, buffers = read_model(name, files)
    except (ValueError, KeyError, json.JSONDecodeError, struct.error) as error:
        return [f"cannot be read: {error}"]
    folder = Path(name).parent
    need = problems.need
    need(doc.get("asset", {}).get("version") == "2.0", "asset.version is not 2.0")
    need("cameras" not in doc, "has cameras")
    need("KHR_lights_punctual" not in json.dumps(doc.get("extensions", {})), "has lights")
    need(not doc.get("extensionsRequired"), "requires extensions")

    views = doc.get("bufferViews", [])
    for v, view in enumerate(views):
        end = view.get("byteOffset", 0) + view["byteLength"]
        need(end <= doc["buffers"][view["buffer"]]["byteLength"], f"bufferView {v} ends past its buffer")
        if "byteStride" in view:
            need(4 <= view["byteStride"] <= 252 and view["byteStride"] % 4 == 0,
                 f"bufferView {v} has byteStride {view['byteStride']}")
    index_views, vertex_views = set(), set()
    for a, accessor in enumerate(doc["accessors"]):
        view = views[accessor["bufferView"]]
        size = COMPONENT_SIZE[accessor["componentType"]]
        element = size * TYPE_COMPONENTS[accessor["type"]]
        offset = accessor.get("byteOffset", 0)
        stride = view.get("byteStride", element)
        need((view.get("byteOffset", 0) + offset) % size == 0, f"accessor {a} is misaligned")
        need(stride >= element, f"accessor {a}: byteStride {stride} < element {element}")
        need(offset + stride * (accessor["count"] - 1) + element <= view["byteLength"],
             f"accessor {a} reads past bufferView {accessor['bufferView']}")

    used_extensions = set()
    texture_refs = []  # (material index, slot name, textureInfo)
    for m, material in enumerate(doc.get("materials", [])):
        slots = dict(material.get("pbrMetallicRoughness", {}))
        slots.update(material)
        for slot in ("baseColorTexture", "metallicRoughnessTexture", "normalTexture", "occlusionTexture",
                     "emissiveTexture"):
            if slot in slots:
                texture_refs.append((m, slot, slots[slot]))
                used_extensions |= set(slots[slot].get("extensions", {}))
        factor = material.get("pbrMetallicRoughness", {}).get("baseColorFactor", [1, 1, 1, 1])
        need(all(0.0 <= f <= 1.0 for f in factor), f"material {m} has baseColorFactor {factor}")
    need(used_extensions <= set(doc.get("extensionsUsed", [])),
         f"extensions {sorted(used_extensions)} not all in extensionsUsed")
    for m, slot, info in texture_refs:
        need(0 <= info["index"] < len(doc.get("textures", [])), f"material {m} {slot} has no texture")

    for mesh_index, mesh in enumerate(doc["meshes"]):
        for p, primitive in enumerate(mesh["primitives"]):
            where = f"mesh {mesh_index} primitive {p}"
            attributes = primitive["attributes"]
            for attribute, a in attributes.items():
                vertex_views.add(doc["accessors"][a]["bufferView"])
            index_views.add(doc["accessors"][primitive["indices"]]["bufferView"])
            need(primitive.get("mode", TRIANGLES) == TRIANGLES, f"{where} is not a triangle list")
            pos_accessor = doc["accessors"][attributes["POSITION"]]
            positions = read_accessor(doc, buffers, attributes["POSITION"]).astype(np.float64)
            count = len(positions)
            need("min" in pos_accessor and "max" in pos_accessor, f"{where}: POSITION has no min/max")
            if "min" in pos_accessor:
                need(np.array_equal(np.float32(pos_accessor["min"]), positions.min(axis=0).astype(np.float32)) and
                     np.array_equal(np.float32(pos_accessor["max"]), positions.max(axis=0).astype(np.float32)),
                     f"{where}: POSITION min/max differ from the data")
            for attribute, a in attributes.items():
                need(doc["accessors"][a]["count"] == count, f"{where}: {attribute} count differs from POSITION's")
            indices = read_accessor(doc, buffers, primitive["indices"])[:, 0].astype(np.int64)
            need(len(indices) % 3 == 0 and indices.max() < count, f"{where}: indices out of range or not triangles")
            triangles = indices.reshape(-1, 3)
            corners = positions[triangles]
            geometric = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
            area = np.linalg.norm(geometric, axis=1)
            need(area.min() > 1e-9, f"{where}: {int((area <= 1e-9).sum())} degenerate triangles")
            normals = None
            if "NORMAL" in attributes:
                normals = read_accessor(doc, buffers, attributes["NORMAL"]).astype(np.float64)
                need(np.abs(np.linalg.norm(normals, axis=1) - 1.0).max() < 1e-5, f"{where}: normals not unit length")
                facing = np.einsum("ij,ij->i", geometric, normals[triangles].sum(axis=1))
                need(facing.min() > 0.0, f"{where}: {int((facing <= 0).sum())} triangles wound against their normals")
            if "TANGENT" in attributes:
                tangents = read_accessor(doc, buffers, attributes["TANGENT"]).astype(np.float64)
                need(np.abs(np.linalg.norm(tangents[:, :3], axis=1) - 1.0).max() < 1e-5, f"{where}: tangents not unit")
                need(np.all(np.abs(tangents[:, 3]) == 1.0), f"{where}: tangent w not +-1")
                if normals is not None:
                    need(np.abs(np.einsum("ij,ij->i", tangents[:, :3], normals)).max() < 1e-5,
                         f"{where}: tangents not perpendicular to normals")
            for attribute in attributes:
                if not attribute.startswith("TEXCOORD_"):
                    continue
                uv = read_accessor(doc, buffers, attributes[attribute]).astype(np.float64)
                need(np.isfinite(uv).all(), f"{where}: {attribute} not finite")
                # Per triangle, dP/du and dP/dv; the image's right (dP/du) x its up (-dP/dv)
                # must point out of the surface: upright, unmirrored seen from outside.
                t = uv[triangles]
                e1, e2 = corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0]
                d1, d2 = t[:, 1] - t[:, 0], t[:, 2] - t[:, 0]
                det = d1[:, 0] * d2[:, 1] - d2[:, 0] * d1[:, 1]
                need(np.abs(det).min() > 1e-12, f"{where}: {attribute} has triangles of zero UV area")
                dp_du = (e1 * d2[:, 1:2] - e2 * d1[:, 1:2]) / det[:, None]
                dp_dv = (e2 * d1[:, 0:1] - e1 * d2[:, 0:1]) / det[:, None]
                outward = np.einsum("ij,ij->i", np.cross(dp_du, -dp_dv), geometric)
                need(outward.min() > 0.0, f"{where}: {attribute} mirrors the image on "
                                          f"{int((outward <= 0).sum())} triangles")
                # on walls (faces within 45 degrees of vertical) the image's top is up, +Y
                wall = np.abs(geometric[:, 1]) < math.sqrt(0.5) * area
                upright = -dp_dv[wall, 1]
                need(upright.size == 0 or upright.min() > 0.0, f"{where}: {attribute} turns the image's top away "
                                                               f"from +Y on {int((upright <= 0).sum())} wall triangles")
                if "TANGENT" in attributes and attribute == "TEXCOORD_0":
                    tangents = read_accessor(doc, buffers, attributes["TANGENT"]).astype(np.float64)
                    along = np.einsum("ij,ij->i", tangents[triangles, :3].sum(axis=1), dp_du)
                    need(along.min() > 0.0, f"{where}: TANGENT does not follow dP/du")
                    bitangent = np.cross(normals, tangents[:, :3]) * tangents[:, 3:4]
                    up = np.einsum("ij,ij->i", bitangent[triangles].sum(axis=1), -dp_dv)
                    need(up.min() > 0.0, f"{where}: bitangent (normal x tangent * w) does not point up the image")
            material = doc["materials"][primitive["material"]]
            for m, slot, info in texture_refs:
                if m == primitive["material"]:
                    need(f"TEXCOORD_{info.get('texCoord', 0)}" in attributes,
                         f"{where}: material {material['name']} {slot} reads a missing TEXCOORD_{info.get('texCoord', 0)}")
    for v in vertex_views:
        need(views[v].get("target") == ARRAY_BUFFER, f"bufferView {v} of vertex data has target "
                                                        f"{views[v].get('target')}")
        need("byteStride" in views[v], f"bufferView {v} of vertex data has no byteStride")
    for v in index_views:
        need(views[v].get("target") == ELEMENT_ARRAY_BUFFER and "byteStride" not in views[v],
             f"bufferView {v} of indices has target {views[v].get('target')} or a byteStride")

    for i in range(len(doc.get("images", []))):
        image = doc["images"][i]
        try:
            pixels = png_decode(image_bytes(doc, buffers, i, folder, files))
        except (ValueError, KeyError, zlib.error) as error:
            problems.append(f"image {i} does not decode: {error}")
            continue
        if "bufferView" in image:
            need(image.get("mimeType") == "image/png", f"image {i} in a bufferView has no mimeType image/png")
            need("target" not in views[image["bufferView"]], f"image {i}'s bufferView has a target")
        else:
            need(image["uri"].startswith("data:image/png;base64,") or image["uri"].endswith(".png"),
                 f"image {i} uri is not a PNG")
        height, width = pixels.shape[:2]
        need(64 <= width <= 256 and 64 <= height <= 256, f"image {i} is {width} x {height}")
    for t, texture in enumerate(doc.get("textures", [])):
        need(0 <= texture["source"] < len(doc["images"]) and 0 <= texture["sampler"] < len(doc["samplers"]),
             f"texture {t} refers to a missing image or sampler")
    return problems


def model_sizes(files):
    """{model name: bytes of every file it loads} for each .gltf and .glb."""
    sizes = {}
    for name in files:
        if name.endswith((".gltf", ".glb")):
            folder = str(Path(name).parent)
            sizes[name] = sum(len(c) for n, c in files.items()
                              if n == name or (folder != "." and str(Path(n).parent) == folder))
    return sizes


def check_all(files):
    failures = 0
    for name, size in sorted(model_sizes(files).items()):
        problems = check_model(name, files)
        if size > MAX_MODEL_BYTES:
            problems.append(f"is {size} bytes, more than {MAX_MODEL_BYTES}")
        for problem in problems:
            print(f"{name}: {problem}", file=sys.stderr)
        failures += bool(problems)
        print(f"  {name}: {size} bytes, {'ok' if not problems else 'FAILED'}")
    # the orientation pattern keeps every channel in 30..220 (no pure white, no pure black)
    pattern = orientation_pattern()
    if pattern.min() < 30 or pattern.max() > 220:
        print("the orientation pattern leaves 30..220", file=sys.stderr)
        failures += 1
    return failures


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
