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
