"""The glTF document builder: ``Document`` collects one model's nodes, meshes, materials, textures and
its one buffer, and ``Document.files`` lays it out as an embedded .gltf (data URIs), a binary .glb
(``glb_bytes``: the images in its BIN chunk) or an external folder (the .gltf, a .bin and the PNGs).
"""

import base64
import json
import struct
from pathlib import Path

import numpy as np

from .gltf_constants import (ARRAY_BUFFER, ELEMENT_ARRAY_BUFFER, FLOAT, GLB_BIN, GLB_JSON, GLB_MAGIC, KIND_BY_WIDTH,
                             LINEAR, LINEAR_MIPMAP_LINEAR, REPEAT, TRIANGLES, UNSIGNED_SHORT)
from .png import png_bytes

SCRIPT = "scripts/make_test_models.py"  # the generator every asset names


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


def glb_bytes(doc, data):
    text = json.dumps(doc, separators=(",", ":")).encode("utf-8")
    text += b" " * (-len(text) % 4)
    data = bytes(data) + b"\0" * (-len(data) % 4)
    total = 12 + 8 + len(text) + 8 + len(data)
    return (struct.pack("<III", GLB_MAGIC, 2, total) + struct.pack("<II", len(text), GLB_JSON) + text +
            struct.pack("<II", len(data), GLB_BIN) + data)
