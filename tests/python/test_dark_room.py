"""The dark room of two_rooms: the pixels whose primary hit lies beyond the wall, and their mean radiance
against the truth's."""

import numpy as np
import pytest

from xilight_eval import gltf, metrics, mitsuba_scene, references, sweep, visibility

SIZE = 48


@pytest.fixture(scope="module")
def two_rooms():
    spec = next(s for s in sweep.FULL.scenes if s.name == "two_rooms")
    scene = gltf.load(spec.file())
    geometry = visibility.pixel_geometry(scene, mitsuba_scene.load(scene, SIZE, SIZE, references.DIRECT_ONLY),
                                         SIZE, SIZE)
    return spec, scene, geometry


def test_the_dark_room_is_every_hit_beyond_the_wall(two_rooms):
    spec, scene, geometry = two_rooms
    room = visibility.beyond(geometry, scene, spec.region.axis, spec.region.offset)
    x = geometry.position[..., 0]
    assert 0.2 < room.mean() < 0.6, "the right room fills about half of the view"
    assert (x[room] > 4.08 - 1e-3).all()
    assert not (room & (x < 4.0)).any(), "nothing of the lit room"
    assert (room == (geometry.hit & ~geometry.emissive & (x > 4.08))).mean() > 0.99
    assert not room[~geometry.hit].any(), "misses (the night outside) are no room"


def test_a_hit_in_the_bounding_plane_counts_despite_rounding(two_rooms):
    _, scene, geometry = two_rooms
    hit = np.ones((1, 3), bool)
    position = np.array([[[4.08, 1.0, 1.0], [np.nextafter(np.float32(4.08), 0), 1.0, 1.0], [4.07, 1.0, 1.0]]])
    flat = visibility.PixelGeometry(hit, ~hit, np.zeros((1, 3, 3)), position, np.zeros((1, 3)), hit,
                                    np.ones((1, 3)))
    assert visibility.beyond(flat, scene, 0, 4.08).tolist() == [[True, True, False]]


def test_the_region_ratio_says_how_much_light_leaked():
    truth = np.full((4, 4, 3), 0.02, np.float32)
    room = np.zeros((4, 4), bool)
    room[:, 2:] = True
    leaked = truth.copy()
    leaked[room] *= 1.5  # light through the wall
    leaked[~room] = 5.0  # the lit room does not count
    r = metrics.region_ratio(leaked, truth, room)
    assert r["ratio"] == pytest.approx(1.5) and r["mean"] == pytest.approx(0.03)
    assert r["reference_mean"] == pytest.approx(0.02)
    assert abs(r["ratio"] - 1.0) > 0.25  # outside the target
    assert metrics.region_ratio(truth, truth, room)["ratio"] == pytest.approx(1.0)
    assert metrics.region_ratio(truth, np.zeros_like(truth), room)["ratio"] == float("inf")
