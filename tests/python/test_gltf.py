"""The glTF reader sees the scene xilight renders, and refuses what it cannot convert."""

import math

import numpy as np
import pytest

from xilight_eval import gltf


def test_cornell_box(cornell_box):
    scene = gltf.load(cornell_box)
    assert len(scene.meshes) == 8
    assert sum(len(m.triangles) for m in scene.meshes) == 2 * (5 + 5 + 5 + 1)
    (light,) = scene.emitters
    assert light.material.emission == pytest.approx((18.387, 13.9873, 6.75357), rel=1e-6)
    assert np.allclose(light.normals, [0.0, -1.0, 0.0])  # emits downwards
    camera = scene.camera
    assert camera.position == pytest.approx([278.0, 273.0, -800.0])
    assert camera.forward == pytest.approx([0.0, 0.0, 1.0], abs=1e-12)
    assert camera.up == pytest.approx([0.0, 1.0, 0.0], abs=1e-12)
    assert camera.yfov == pytest.approx(2.0 * math.atan(0.0125 / 0.035))


def test_a_scene_without_a_camera_is_refused(cornell_box):
    with pytest.raises(gltf.GltfError, match="camera"):
        gltf.load(cornell_box.parents[1] / "tests" / "data" / "gltf" / "triangle.gltf")


def _as_glb(gltf_path, glb_path):
    """The .gltf file packed as a binary glTF: its one embedded buffer as the BIN chunk."""
    import base64
    import json
    import struct

    doc = json.loads(gltf_path.read_text())
    (buffer,) = doc["buffers"]
    binary = base64.b64decode(buffer.pop("uri").split(",", 1)[1])
    binary += b"\0" * (-len(binary) % 4)
    text = json.dumps(doc).encode()
    text += b" " * (-len(text) % 4)
    chunks = struct.pack("<I4s", len(text), b"JSON") + text + struct.pack("<I4s", len(binary), b"BIN\0") + binary
    glb_path.write_bytes(struct.pack("<4sII", b"glTF", 2, 12 + len(chunks)) + chunks)


def test_a_binary_gltf_reads_as_its_text_twin(cornell_box, tmp_path):
    glb = tmp_path / "cornell_box.glb"
    _as_glb(cornell_box, glb)
    text, binary = gltf.load(cornell_box), gltf.load(glb)
    assert [m.name for m in binary.meshes] == [m.name for m in text.meshes]
    for a, b in zip(text.meshes, binary.meshes):
        assert np.array_equal(a.positions, b.positions) and np.array_equal(a.triangles, b.triangles)
    assert binary.camera.position == pytest.approx(text.camera.position)
    glb.write_bytes(glb.read_bytes()[:20])
    with pytest.raises(gltf.GltfError, match="binary"):
        gltf.load(glb)


def test_the_view_xilight_rendered_is_the_one_converted(xilight, tmp_path):
    """A scene without camera or light: scripts/model_flip.py takes xilight's default camera and sun
    from --stats, and Mitsuba then sees what xilight saw."""
    import model_flip
    from xilight_eval import xilight_runner

    path = xilight_runner.REPO_ROOT / "scenes" / "hard" / "no_light.gltf"
    scene = gltf.load(path, require_camera=False)
    ours = xilight_runner.render(path, xilight_runner.Settings(technique="hard", samples=None, shadow_map=256),
                                 32, 32, xilight=xilight)
    assert not ours.stats["camera"]["default"]
    (sun,) = ours.stats["lights"]
    assert sun["default"] and sun["type"] == "directional"
    viewed = model_flip.view_from_stats(scene, ours.stats)
    assert viewed.camera.position == pytest.approx(scene.camera.position, rel=1e-6)
    (light,) = viewed.lights
    assert light.kind == "directional" and light.value == pytest.approx((2.0, 2.0, 2.0))
    assert np.linalg.norm(light.direction) == pytest.approx(1.0)
    assert light.direction[1] < 0.0  # the default sun shines down
