"""The test models' meshes: a cube of 24 vertices (each face its own four, the whole image upright on
it), a quad facing +Z and a UV sphere with optional tangents. Each is a dict of float32 attribute
arrays named as glTF names them (POSITION, NORMAL, TEXCOORD_0, TANGENT) and uint16 "indices",
wound counter-clockwise seen from outside.
"""

import math

import numpy as np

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
