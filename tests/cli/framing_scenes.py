"""Scenes for test_framing.sh: a unit cube whose +X, +Y and +Z faces are red,
green and blue (the others white), without a camera, and the same cube with
an 18-degree camera so close that it crops the cube, upright and rolled by 30
degrees, and the cube with two cameras. Also reads 8-bit RGB
PNGs (what xilight writes) for the checks, with the standard library only.

Usage: framing_scenes.py write FOLDER
       framing_scenes.py faces IMAGE.png      prints which of red, green, blue show
       framing_scenes.py border IMAGE.png     prints the lit pixels on the border and in all
"""

import base64
import json
import math
import struct
import sys
import zlib

FACES = [  # normal axis, sign, colour
    (0, 1, (1, 0, 0)), (1, 1, (0, 1, 0)), (2, 1, (0, 0, 1)),
    (0, -1, (1, 1, 1)), (1, -1, (1, 1, 1)), (2, -1, (1, 1, 1)),
]


def face_vertices(axis, sign):
    u, v = [a for a in range(3) if a != axis]
    corners = []
    for a, b in ((-1, -1), (1, -1), (1, 1), (-1, 1)):
        p = [0.0, 0.0, 0.0]
        p[axis], p[u], p[v] = float(sign), float(a), float(b)
        corners.append(p)
    normal = [0.0, 0.0, 0.0]
    normal[axis] = float(sign)
    # Counter-clockwise seen from outside: flip the winding on the sides where u x v points inwards.
    cross = [0.0, 0.0, 0.0]
    cross[3 - u - v] = 1.0 if (v - u) % 3 == 1 else -1.0
    if cross[axis] * sign < 0:
        corners.reverse()
    return corners, normal


def cube(camera=None):
    data, meshes, accessors, views, materials = b"", [], [], [], []
    for i, (axis, sign, colour) in enumerate(FACES):
        corners, normal = face_vertices(axis, sign)
        blob = b"".join(struct.pack("<3f", *p) for p in corners)
        blob += b"".join(struct.pack("<3f", *normal) for _ in corners)
        blob += struct.pack("<6H", 0, 1, 2, 0, 2, 3)  # 108 bytes: the next face stays 4-byte aligned
        base = len(data)
        data += blob
        views += [{"buffer": 0, "byteOffset": base, "byteLength": 48},
                  {"buffer": 0, "byteOffset": base + 48, "byteLength": 48},
                  {"buffer": 0, "byteOffset": base + 96, "byteLength": 12}]
        accessors += [{"bufferView": 3 * i, "componentType": 5126, "count": 4, "type": "VEC3",
                       "min": [min(p[k] for p in corners) for k in range(3)],
                       "max": [max(p[k] for p in corners) for k in range(3)]},
                      {"bufferView": 3 * i + 1, "componentType": 5126, "count": 4, "type": "VEC3"},
                      {"bufferView": 3 * i + 2, "componentType": 5123, "count": 6, "type": "SCALAR"}]
        materials.append({"pbrMetallicRoughness": {"baseColorFactor": list(colour) + [1], "metallicFactor": 0}})
        meshes.append({"primitives": [{"attributes": {"POSITION": 3 * i, "NORMAL": 3 * i + 1}, "indices": 3 * i + 2,
                                       "material": i}]})
    nodes = [{"mesh": i} for i in range(len(FACES))]
    doc = {"asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": list(range(len(nodes)))}], "nodes": nodes,
           "meshes": meshes, "materials": materials, "accessors": accessors, "bufferViews": views,
           "buffers": [{"byteLength": len(data),
                        "uri": "data:application/octet-stream;base64," + base64.b64encode(data).decode()}]}
    if camera:
        doc["cameras"] = [{"type": "perspective", "perspective": {"yfov": camera["yfov"], "znear": 0.1, "zfar": 100}}]
        doc["nodes"].append({"camera": 0, "translation": camera["translation"], "rotation": camera.get("rotation", [0, 0, 0, 1])})
        doc["scenes"][0]["nodes"].append(len(doc["nodes"]) - 1)
    return doc


def read_png(path):
    data = open(path, "rb").read()
    assert data[:8] == b"\x89PNG\r\n\x1a\n", path
    pos, idat, width, height = 8, b"", 0, 0
    while pos < len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            width, height, depth, colour = struct.unpack(">IIBB", body[:10])
            assert depth == 8 and colour == 2, "8-bit RGB expected"
        elif kind == b"IDAT":
            idat += body
        pos += 12 + length
    raw, stride, rows, prev = zlib.decompress(idat), 3 * width, [], bytearray(3 * width)
    for y in range(height):
        kind, line = raw[y * (stride + 1)], bytearray(raw[y * (stride + 1) + 1:(y + 1) * (stride + 1)])
        for x in range(stride):
            a = line[x - 3] if x >= 3 else 0
            b, c = prev[x], prev[x - 3] if x >= 3 else 0
            p = a + b - c
            pred = [0, a, b, (a + b) // 2,
                    a if abs(p - a) <= abs(p - b) and abs(p - a) <= abs(p - c) else b if abs(p - b) <= abs(p - c) else c]
            line[x] = (line[x] + pred[kind]) & 255
        rows.append([tuple(line[3 * x:3 * x + 3]) for x in range(width)])
        prev = line
    return rows


def main():
    command, path = sys.argv[1], sys.argv[2]
    if command == "write":
        json.dump(cube(), open(path + "/cube.gltf", "w"))
        # 18 degrees from 3 units away: the cube (2 wide) fills more than the view.
        json.dump(cube({"yfov": 0.314, "translation": [0, 0, 3]}), open(path + "/cropped.gltf", "w"))
        # The same camera rolled 30 degrees about its view axis.
        roll = [0, 0, math.sin(math.radians(15)), math.cos(math.radians(15))]
        json.dump(cube({"yfov": 0.314, "translation": [0, 0, 3], "rotation": roll}), open(path + "/rolled.gltf", "w"))
        # Two cameras: "front" on +Z, and "side" on +X looking down -X (a quarter turn about +Y).
        two = cube({"yfov": 0.8, "translation": [0, 0, 5]})
        two["cameras"][0]["name"] = "front"
        two["cameras"].append({"name": "side", "type": "perspective", "perspective": {"yfov": 0.8, "znear": 0.1, "zfar": 100}})
        turn = [0, math.sin(math.radians(45)), 0, math.cos(math.radians(45))]
        two["nodes"].append({"camera": 1, "translation": [5, 0, 0], "rotation": turn})
        two["scenes"][0]["nodes"].append(len(two["nodes"]) - 1)
        json.dump(two, open(path + "/two_cameras.gltf", "w"))
    elif command == "faces":
        pixels = [p for row in read_png(path) for p in row]
        shown = [name for name, k in (("red", 0), ("green", 1), ("blue", 2))
                 if any(p[k] > 40 and all(p[k] > 3 * p[j] + 10 for j in range(3) if j != k) for p in pixels)]
        print(" ".join(shown))
    elif command == "border":
        rows = read_png(path)
        border = rows[0] + rows[-1] + [r[0] for r in rows] + [r[-1] for r in rows]
        print(sum(1 for p in border if any(p)), sum(1 for r in rows for p in r if any(p)))


main()
