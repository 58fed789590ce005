"""Reads a test model back from its bytes, as a loader would: ``read_model`` parses a .gltf or a .glb
(its header and chunks) and resolves its buffers (data URIs, files beside it or the BIN chunk);
``read_accessor`` decodes an accessor through its buffer view, stride and normalization;
``image_bytes`` fetches an image's PNG from its buffer view or URI.
"""

import base64
import json
import struct
from pathlib import Path

import numpy as np

from .gltf_constants import COMPONENT_DTYPE, GLB_BIN, GLB_JSON, GLB_MAGIC, TYPE_COMPONENTS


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
