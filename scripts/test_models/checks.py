"""The checks of the test models: ``check_model`` reads one model back (``reader``) and lists its
problems as sentences (accessor bounds, buffer view targets and strides, unit normals and tangents,
winding, PNGs that decode at 64 to 256 texels a side, textures upright and unmirrored from outside);
``check_all`` checks every model, its size under MAX_MODEL_BYTES and the orientation pattern's range.
"""

import json
import math
import struct
import sys
import zlib
from pathlib import Path

import numpy as np

from .gltf_constants import ARRAY_BUFFER, COMPONENT_SIZE, ELEMENT_ARRAY_BUFFER, TRIANGLES, TYPE_COMPONENTS
from .patterns import orientation_pattern
from .png import png_decode
from .reader import image_bytes, read_accessor, read_model

MAX_MODEL_BYTES = 150 * 1024


class Problems(list):
    def need(self, condition, message):
        if not condition:
            self.append(message)
        return condition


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
