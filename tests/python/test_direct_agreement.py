"""xilight and Mitsuba agree on direct light where the light is fully visible.

This checks that the converted scene's camera, units and materials line up with xilight's:
xilight's unshadowed direct light (``--technique phong --indirect none``, exact polygon
irradiance) against Mitsuba's direct-only render (``max_depth`` 2, box pixel filter).

The mask rule: a pixel is compared when
1. ray casting through its centre in the converted scene (``visibility.fully_lit``) finds a
   surface that faces the light and sees all 128 light points, and so does every pixel within
   MARGIN pixels, all of them in the same plane: no penumbra, no emitter, no geometric edge
   (where a pixel-centre sample and a pixel average differ) in the neighbourhood; and
2. xilight's own shadow map agrees that it is lit (``hard --indirect none`` equals ``phong
   --indirect none`` there).
The check: the per-channel ratio Mitsuba / xilight is within 2% of 1 on at least 99% of those
pixel channels, and its mean within 1% of 1. Moving Mitsuba's camera by SHIFT makes it fail.
"""

import numpy as np
import pytest

from xilight_eval import gltf, mitsuba_scene, references, visibility, xilight_runner

SIZE = 128
SPP = 512  # two halves of 256: per-pixel noise well under the 2% tolerance
MARGIN = 2
SHIFT = (20.0, 0.0, 0.0)  # scene units (mm): about 3 pixels at this size


def direct_renders(path, xilight):
    """The scene, xilight's direct light (phong, no indirect light), the pixels' geometry, and the
    mask of pixels where the light is fully visible and hard's shadow test agrees."""
    scene = gltf.load(path)
    phong = xilight_runner.render(path, xilight_runner.Settings("phong", indirect="none"), SIZE, SIZE,
                                  xilight=xilight).image
    hard = xilight_runner.render(path, xilight_runner.Settings("hard", indirect="none"), SIZE, SIZE,
                                 xilight=xilight).image
    geometry = visibility.pixel_geometry(scene, mitsuba_scene.load(scene, SIZE, SIZE, references.DIRECT_ONLY),
                                         SIZE, SIZE)
    mask = visibility.fully_lit(geometry, scene, MARGIN) & (phong == hard).all(axis=-1)
    return scene, phong, geometry, mask


@pytest.fixture(scope="module")
def setup(cornell_box, xilight, tmp_path_factory):
    scene, phong, _, mask = direct_renders(cornell_box, xilight)
    return scene, phong, mask, tmp_path_factory.mktemp("references")


def agreement(scene, phong, mask, cache, offset) -> tuple[bool, str]:
    ref = references.reference(scene, references.ReferenceSpec(SIZE, SIZE, SPP, references.DIRECT_ONLY, offset),
                               cache)
    ratio = (ref.image[mask] / phong[mask]).ravel()
    within = float(np.mean(np.abs(ratio - 1.0) < 0.02))
    mean = float(ratio.mean())
    p1, p50, p99 = np.percentile(ratio, [1, 50, 99])
    report = (f"camera offset {offset}: {mask.sum()} pixels ({mask.mean():.0%} of the image), "
              f"ratio Mitsuba/xilight median {p50:.4f}, 1st-99th percentile {p1:.4f}-{p99:.4f}, "
              f"mean {mean:.4f}, within 2%: {within:.2%}; reference noise RMSE {ref.noise_rmse:.5f}")
    return within >= 0.99 and abs(mean - 1.0) < 0.01, report


def test_direct_light_agrees_where_the_light_is_fully_visible(setup):
    scene, phong, mask, cache = setup
    assert mask.mean() > 0.3, "the mask should keep most lit surfaces"
    ok, report = agreement(scene, phong, mask, cache, (0.0, 0.0, 0.0))
    print("\n" + report)
    assert ok, report


def test_a_shifted_camera_fails_the_same_check(setup):
    scene, phong, mask, cache = setup
    ok, report = agreement(scene, phong, mask, cache, SHIFT)
    print("\n" + report)
    assert not ok, "the check cannot see a camera moved by 20 units: " + report


# The punctual lights the conversion learnt (KHR_lights_punctual), each over a floor with a box
# on it: xilight's direct light and Mitsuba's agree the same way where the light is fully visible
# (for the spot, inside its inner cone: between the cones the two fade by different laws).
PUNCTUAL = {
    "point": dict(intensity=20.0, position=(-2.0, 4.0, 1.0)),
    "spot": dict(intensity=30.0, position=(-1.0, 5.0, 1.0), direction=(0.2, -1.0, -0.1), inner_cone=0.6,
                 outer_cone=0.9),
    "directional": dict(intensity=2.0, direction=(0.4, -1.0, -0.3)),
}


@pytest.fixture(scope="module", params=sorted(PUNCTUAL))
def punctual_setup(request, xilight, tmp_path_factory):
    import json

    import make_hard_scenes

    kind = request.param
    writer = make_hard_scenes.floor_and_box(f"a floor and a box under a {kind} light")
    writer.light(kind, **PUNCTUAL[kind])
    writer.camera(eye=(-4.0, 5.0, 7.0), target=(1.0, 0.0, 0.0))
    folder = tmp_path_factory.mktemp(kind)
    path = folder / f"{kind}.gltf"
    path.write_text(json.dumps(writer.document(), indent=1) + "\n")
    scene, phong, geometry, mask = direct_renders(path, xilight)
    if kind == "spot":
        light = scene.lights[0]
        to_point = geometry.position - np.asarray(light.position)
        cos_angle = to_point @ np.asarray(light.direction) / np.linalg.norm(to_point, axis=-1)
        mask &= cos_angle > np.cos(light.inner_cone) + 0.01
    return kind, scene, phong, mask, folder


def test_punctual_lights_agree_where_they_are_fully_visible(punctual_setup):
    kind, scene, phong, mask, cache = punctual_setup
    assert mask.mean() > 0.2, f"{kind}: the mask should keep most of the lit floor"
    ok, report = agreement(scene, phong, mask, cache, (0.0, 0.0, 0.0))
    print(f"\n{kind} light: " + report)
    assert ok, report
