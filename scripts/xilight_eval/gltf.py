"""A minimal glTF 2.0 reader: what a path tracer needs to render the scene xilight renders.

Both .gltf and binary .glb files are read. Only the subset xilight's scenes use is read, and anything outside it is an
error rather than silently dropped, so that the ground truth can never render
a different scene than xilight without saying so: triangle lists, float
positions and normals, node transforms, factor-only metallic-roughness
materials (read as Lambertian, as in docs/method.md), emission with
KHR_materials_emissive_strength, KHR_lights_punctual lights (read
radiometrically, as xilight reads them), and the first perspective camera.
"""

from __future__ import annotations

import base64
import hashlib
import json
import math
import struct
from dataclasses import dataclass, field
from pathlib import Path

import numpy as np

_COMPONENTS = {"SCALAR": 1, "VEC2": 2, "VEC3": 3, "VEC4": 4, "MAT4": 16}
_DTYPES = {5121: np.uint8, 5123: np.uint16, 5125: np.uint32, 5126: np.float32}
_TRIANGLES = 4


class GltfError(ValueError):
    """The file is not glTF, or uses a feature the converter does not reproduce."""


@dataclass(frozen=True)
class Material:
    name: str
    reflectance: tuple[float, float, float]
    emission: tuple[float, float, float]  # radiance: emissiveFactor * emissiveStrength

    @property
    def emissive(self) -> bool:
        return max(self.emission) > 0.0


@dataclass(frozen=True)
class Mesh:
    """One primitive, in world space."""

    name: str
    positions: np.ndarray  # (V, 3) float64
    normals: np.ndarray  # (V, 3) float64, unit length
    triangles: np.ndarray  # (T, 3) int64
    material: Material


@dataclass(frozen=True)
class Camera:
    position: np.ndarray  # (3,)
    forward: np.ndarray  # (3,) unit
    up: np.ndarray  # (3,) unit, orthogonal to forward
    yfov: float  # radians

    def shifted(self, offset: tuple[float, float, float]) -> Camera:
        """The same camera moved by a world-space offset (used to prove a check can fail)."""
        return Camera(self.position + np.asarray(offset, float), self.forward, self.up, self.yfov)


@dataclass(frozen=True)
class Light:
    """A KHR_lights_punctual light in world space, in xilight's units: point and spot intensity in
    W/sr, directional irradiance in W/m^2 (docs/method.md)."""

    name: str
    kind: str  # point | spot | directional
    position: np.ndarray  # (3,)
    direction: np.ndarray  # (3,) unit: where the light travels (spot, directional)
    value: tuple[float, float, float]  # color * intensity
    inner_cone: float = 0.0  # spot, radians
    outer_cone: float = math.pi / 4.0


@dataclass(frozen=True)
class Scene:
    path: Path
    digest: str  # sha256 of the file's bytes: what the reference cache is keyed on
    meshes: list[Mesh] = field(default_factory=list)
    camera: Camera | None = None
    lights: list[Light] = field(default_factory=list)

    @property
    def emitters(self) -> list[Mesh]:
        return [m for m in self.meshes if m.material.emissive]


def _quat_matrix(q: list[float]) -> np.ndarray:
    x, y, z, w = q
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)],
    ])


def _local_matrix(node: dict) -> np.ndarray:
    if "matrix" in node:
        return np.array(node["matrix"], float).reshape(4, 4).T  # glTF stores column-major
    m = np.eye(4)
    m[:3, :3] = _quat_matrix(node.get("rotation", [0, 0, 0, 1])) * np.array(node.get("scale", [1, 1, 1]))
    m[:3, 3] = node.get("translation", [0, 0, 0])
    return m


def _split_glb(path: Path, raw: bytes) -> tuple[bytes, bytes | None]:
    """A binary glTF's JSON chunk and its BIN chunk (None when it has none)."""
    magic, version, length = struct.unpack_from("<4sII", raw, 0) if len(raw) >= 12 else (b"", 0, 0)
    if magic != b"glTF" or version != 2 or length > len(raw):
        raise GltfError(f"{path}: not a glTF 2.0 binary (magic, version or length wrong)")
    chunks, offset = {}, 12
    while offset + 8 <= length:
        size, kind = struct.unpack_from("<I4s", raw, offset)
        chunks.setdefault(kind, raw[offset + 8:offset + 8 + size])
        offset += 8 + size
    if b"JSON" not in chunks:
        raise GltfError(f"{path}: binary glTF without a JSON chunk")
    return chunks[b"JSON"], chunks.get(b"BIN\0")


class _Reader:
    def __init__(self, path: Path, doc: dict, binary: bytes | None = None):
        self.path = path
        self.doc = doc
        self.binary = binary
        self.buffers = [self._load_buffer(b) for b in doc.get("buffers", [])]

    def _load_buffer(self, buffer: dict) -> bytes:
        uri = buffer.get("uri")
        if uri is None:
            if self.binary is None:
                raise GltfError(f"{self.path}: a buffer without a uri, and no binary chunk")
            data = self.binary
        elif uri.startswith("data:"):
            data = base64.b64decode(uri.split(",", 1)[1])
        else:
            data = (self.path.parent / uri).read_bytes()
        if len(data) < buffer["byteLength"]:
            raise GltfError(f"{self.path}: buffer {(uri or 'BIN')[:40]} is shorter than its byteLength")
        return data

    def accessor(self, index: int) -> np.ndarray:
        acc = self.doc["accessors"][index]
        if "sparse" in acc or acc.get("normalized", False) or "bufferView" not in acc:
            raise GltfError(f"{self.path}: accessor {index}: sparse, normalized or view-less accessors are unsupported")
        view = self.doc["bufferViews"][acc["bufferView"]]
        dtype = np.dtype(_DTYPES[acc["componentType"]])
        width = _COMPONENTS[acc["type"]]
        stride = view.get("byteStride", dtype.itemsize * width)
        start = view.get("byteOffset", 0) + acc.get("byteOffset", 0)
        raw = self.buffers[view["buffer"]]
        return np.ndarray((acc["count"], width), dtype, raw, start, (stride, dtype.itemsize)).copy()

    def material(self, index: int | None) -> Material:
        if index is None:
            return Material("default", (1.0, 1.0, 1.0), (0.0, 0.0, 0.0))
        m = self.doc["materials"][index]
        pbr = m.get("pbrMetallicRoughness", {})
        if any(k in pbr for k in ("baseColorTexture", "metallicRoughnessTexture")) or "emissiveTexture" in m:
            raise GltfError(f"{self.path}: material {m.get('name', index)}: textures are not converted")
        if pbr.get("metallicFactor", 1.0) > 0.0 or pbr.get("roughnessFactor", 1.0) < 1.0:
            raise GltfError(f"{self.path}: material {m.get('name', index)}: only Lambertian materials are converted")
        strength = m.get("extensions", {}).get("KHR_materials_emissive_strength", {}).get("emissiveStrength", 1.0)
        base = pbr.get("baseColorFactor", [1, 1, 1, 1])
        emission = [c * strength for c in m.get("emissiveFactor", [0, 0, 0])]
        return Material(m.get("name", f"material{index}"), tuple(base[:3]), tuple(emission))

    def mesh(self, node_name: str, mesh_index: int, world: np.ndarray) -> list[Mesh]:
        result = []
        normal_matrix = np.linalg.inv(world[:3, :3]).T
        for k, prim in enumerate(self.doc["meshes"][mesh_index]["primitives"]):
            if prim.get("mode", _TRIANGLES) != _TRIANGLES:
                raise GltfError(f"{self.path}: {node_name}: only triangle lists are converted")
            local = self.accessor(prim["attributes"]["POSITION"]).astype(float)
            positions = local @ world[:3, :3].T + world[:3, 3]
            if "indices" in prim:
                triangles = self.accessor(prim["indices"]).astype(np.int64).reshape(-1, 3)
            else:
                triangles = np.arange(len(positions)).reshape(-1, 3)
            if "NORMAL" in prim["attributes"]:
                normals = self.accessor(prim["attributes"]["NORMAL"]).astype(float) @ normal_matrix.T
            else:
                normals = _vertex_normals(positions, triangles)
            normals /= np.linalg.norm(normals, axis=1, keepdims=True)
            result.append(Mesh(f"{node_name}_{k}", positions, normals, triangles, self.material(prim.get("material"))))
        return result

    def camera(self, index: int, world: np.ndarray) -> Camera | None:
        cam = self.doc["cameras"][index]
        if cam.get("type") != "perspective":
            return None
        rotation = world[:3, :3] / np.linalg.norm(world[:3, :3], axis=0)
        forward = rotation @ np.array([0.0, 0.0, -1.0])
        up = rotation @ np.array([0.0, 1.0, 0.0])
        up = up - forward * np.dot(up, forward)
        return Camera(world[:3, 3].copy(), forward / np.linalg.norm(forward), up / np.linalg.norm(up),
                      float(cam["perspective"]["yfov"]))


    def light(self, index: int, node_name: str, world: np.ndarray) -> Light:
        lights = self.doc.get("extensions", {}).get("KHR_lights_punctual", {}).get("lights", [])
        if index >= len(lights):
            raise GltfError(f"{self.path}: {node_name}: no KHR_lights_punctual light {index}")
        light = lights[index]
        kind = light.get("type")
        if kind not in ("point", "spot", "directional"):
            raise GltfError(f"{self.path}: {node_name}: light type {kind!r} is not converted")
        if "range" in light:
            raise GltfError(f"{self.path}: {node_name}: a light's range is not converted")
        direction = world[:3, :3] @ np.array([0.0, 0.0, -1.0])
        value = tuple(float(c) * float(light.get("intensity", 1.0)) for c in light.get("color", [1.0, 1.0, 1.0]))
        spot = light.get("spot", {})
        return Light(light.get("name", node_name), kind, world[:3, 3].copy(), direction / np.linalg.norm(direction),
                     value, float(spot.get("innerConeAngle", 0.0)), float(spot.get("outerConeAngle", math.pi / 4.0)))


def _vertex_normals(positions: np.ndarray, triangles: np.ndarray) -> np.ndarray:
    """Area-weighted normals, as a loader repairs a primitive without NORMAL."""
    a, b, c = (positions[triangles[:, i]] for i in range(3))
    face = np.cross(b - a, c - a)
    normals = np.zeros_like(positions)
    for i in range(3):
        np.add.at(normals, triangles[:, i], face)
    return normals


def load(path: str | Path, require_camera: bool = True) -> Scene:
    """Reads a .gltf or .glb file into world-space meshes and its first perspective camera. Without
    ``require_camera``, a file without one loads with ``camera`` None (scripts/model_flip.py takes
    xilight's, from its --stats)."""
    path = Path(path)
    raw = path.read_bytes()
    text, binary = _split_glb(path, raw) if raw[:4] == b"glTF" else (raw, None)
    try:
        doc = json.loads(text)
    except json.JSONDecodeError as e:
        raise GltfError(f"{path}: not JSON: {e}") from e
    reader = _Reader(path, doc, binary)
    meshes: list[Mesh] = []
    lights: list[Light] = []
    camera: Camera | None = None
    scene_index = doc.get("scene", 0)
    stack = [(n, np.eye(4)) for n in reversed(doc["scenes"][scene_index]["nodes"])]
    while stack:
        index, parent = stack.pop()
        node = doc["nodes"][index]
        world = parent @ _local_matrix(node)
        if "mesh" in node:
            meshes += reader.mesh(node.get("name", f"node{index}"), node["mesh"], world)
        if "camera" in node and camera is None:
            camera = reader.camera(node["camera"], world)
        punctual = node.get("extensions", {}).get("KHR_lights_punctual")
        if punctual is not None:
            lights.append(reader.light(int(punctual["light"]), node.get("name", f"node{index}"), world))
        stack += [(c, world) for c in reversed(node.get("children", []))]
    if camera is None:
        if require_camera:
            raise GltfError(f"{path}: no perspective camera; the ground truth needs xilight's camera")
    elif not math.isfinite(camera.yfov) or not 0.0 < camera.yfov < math.pi:
        raise GltfError(f"{path}: camera yfov {camera.yfov} is not in (0, pi)")
    return Scene(path, hashlib.sha256(raw).hexdigest(), meshes, camera, lights)
