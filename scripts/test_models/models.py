"""The test models of scenes/models/, one function each (textured box, two texture coordinate sets,
KHR_texture_transform, metallic-roughness spheres, every PBR texture, interleaved vertex colours,
alpha modes), and ``all_files``: every file they make, {path relative to scenes/models/: bytes}.
"""

import numpy as np

from .document import Document
from .geometry import CORNER_UVS, cube, quad, uv_sphere
from .gltf_constants import ARRAY_BUFFER, FLOAT, TRIANGLES, UNSIGNED_BYTE
from .patterns import (atlas_pattern, checker_alpha_pattern, occlusion_pattern, orientation_pattern, pbr_base_colour,
                       pbr_emissive, pbr_metallic_roughness, pbr_normal)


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
