"""Per-pixel geometry and light visibility, by ray casting through pixel centres.

The shadow masks must not come from either renderer's shading: a mask taken
from the noisy reference would depend on its noise, and one taken from
xilight's shadow map would excuse its own errors. So each pixel's primary hit
is traced (at the pixel centre, where a rasteriser samples) and the light is
tested from it at a stratified set of points. ``visibility`` is the fraction of
the unshadowed direct irradiance that arrives, integrated over those points
with the cosine and distance weights; 1 means the whole light is visible. The
light is the one xilight shadows: the first emitter, else the first
KHR_lights_punctual light (a point, seen or not; a direction, for a sun).
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from . import gltf, mitsuba_scene

# Light points per emitter triangle: STRATA^2 equal-area cells (64).
STRATA = 8
# Neighbouring pixels lie in the same plane when their plane offsets differ by less than this
# fraction of the scene's extent (0.56 mm in the Cornell box).
PLANE_TOLERANCE = 1e-3
# A hit counts as lying in a plane that bounds a region (``beyond``) when within this fraction of the
# scene's extent of it: 0.8 mm in two_rooms, under a tenth of a pixel at 512 x 512, far above float rounding.
REGION_TOLERANCE = 1e-4


@dataclass(frozen=True)
class PixelGeometry:
    hit: np.ndarray  # (H, W) bool: the ray hits the scene
    emissive: np.ndarray  # (H, W) bool: the hit is on an emitter
    normal: np.ndarray  # (H, W, 3) shading normal at the hit
    position: np.ndarray  # (H, W, 3) world-space hit point (meaningless where there is no hit)
    plane: np.ndarray  # (H, W) n . p: with the normal, which plane the hit lies in
    facing: np.ndarray  # (H, W) bool: some of the light is above the hit's tangent plane
    visibility: np.ndarray  # (H, W) float in [0, 1]; 0 where not facing

    def same_plane_neighbourhood(self, radius: int, tolerance: float) -> np.ndarray:
        """Pixels whose (2 radius + 1)^2 neighbours all hit the same plane (normals within 0.8 degrees,
        plane offsets within ``tolerance``): no geometric edge nearby, where a pixel-centre sample and
        a box-filtered pixel differ. Mitsuba merges meshes that share a material, so shape identity
        cannot tell the short block's top from the floor; their planes can."""
        result = self.hit.copy()
        height, width = self.hit.shape
        pad = ((radius, radius), (radius, radius))
        hit = np.pad(self.hit, pad)
        plane = np.pad(self.plane, pad)
        normal = np.pad(self.normal, pad + ((0, 0),))
        for dy in range(-radius, radius + 1):
            for dx in range(-radius, radius + 1):
                window = (slice(radius + dy, radius + dy + height), slice(radius + dx, radius + dx + width))
                result &= hit[window]
                result &= np.abs(plane[window] - self.plane) < tolerance
                result &= np.einsum("hwc,hwc->hw", normal[window], self.normal) > 0.9999
        return result


def light_points(scene: gltf.Scene) -> tuple[np.ndarray, np.ndarray, np.ndarray]:
    """(points (P, 3), light normals (P, 3), areas (P,)): centroids of equal-area cells of each emitter triangle,
    on the emitter as the ray tracer sees it (offset along its normal)."""
    offset = mitsuba_scene.EMITTER_OFFSET * mitsuba_scene.scene_extent(scene)
    points, normals, areas = [], [], []
    # Centroids of the STRATA^2 sub-triangles of a triangle, in barycentric coordinates.
    cells = []
    for i in range(STRATA):
        for j in range(STRATA - i):
            cells.append(((i + 1 / 3) / STRATA, (j + 1 / 3) / STRATA))
            if i + j < STRATA - 1:
                cells.append(((i + 2 / 3) / STRATA, (j + 2 / 3) / STRATA))
    uv = np.array(cells)
    for mesh in scene.emitters:
        for tri in mesh.triangles:
            a, b, c = mesh.positions[tri]
            cross = np.cross(b - a, c - a)
            n = cross / np.linalg.norm(cross)
            points.append(a + uv[:, :1] * (b - a) + uv[:, 1:] * (c - a) + offset * n)
            normals.append(np.repeat(n[None], len(uv), 0))
            areas.append(np.full(len(uv), 0.5 * np.linalg.norm(cross) / len(uv)))
    return np.vstack(points), np.vstack(normals), np.concatenate(areas)


def pixel_geometry(scene: gltf.Scene, mi_scene, width: int, height: int) -> PixelGeometry:
    """Traces the pixel centres of ``mi_scene``'s sensor (built by mitsuba_scene from ``scene``)."""
    mi = mitsuba_scene.import_mitsuba()
    import drjit as dr

    sensor = mi_scene.sensors()[0]
    index = dr.arange(mi.UInt32, width * height)
    centre = mi.Point2f((mi.Float(index % width) + 0.5) / width, (mi.Float(index // width) + 0.5) / height)
    ray, _ = sensor.sample_ray(0.0, 0.5, centre, mi.Point2f(0.5, 0.5))
    si = mi_scene.ray_intersect(ray)
    emissive = si.is_valid() & (si.shape.emitter() != mi.EmitterPtr(None))

    normal = si.sh_frame.n
    total = dr.zeros(mi.Float, width * height)
    visible = dr.zeros(mi.Float, width * height)
    if not scene.emitters and scene.lights and scene.lights[0].kind == "directional":
        towards = mi.Vector3f(*(float(-c) for c in scene.lights[0].direction))
        weight = dr.maximum(dr.dot(normal, towards), 0.0)
        active = si.is_valid() & (weight > 0.0)
        occluded = mi_scene.ray_test(si.spawn_ray(towards), active)
        total = dr.select(active, weight, 0.0)
        visible = dr.select(active & ~occluded, weight, 0.0)
        points, light_normals, areas = np.zeros((0, 3)), np.zeros((0, 3)), np.zeros(0)
    elif not scene.emitters and scene.lights:
        # A point (or spot) light: one point that shines the same way everywhere it reaches.
        points, light_normals, areas = scene.lights[0].position[None], np.zeros((1, 3)), np.ones(1)
    else:
        points, light_normals, areas = light_points(scene)
    for q, nq, area in zip(points, light_normals, areas, strict=True):
        target = mi.Point3f(*(dr.opaque(mi.Float, float(c)) for c in q))
        d = target - si.p
        dist2 = dr.squared_norm(d)
        d = d * dr.rsqrt(dist2)
        cos_light = -dr.dot(mi.Vector3f(*(dr.opaque(mi.Float, float(c)) for c in nq)), d) if nq.any() else 1.0
        weight = dr.maximum(dr.dot(normal, d), 0.0) * dr.maximum(cos_light, 0.0) / dist2 * dr.opaque(mi.Float, area)
        active = si.is_valid() & ~emissive & (weight > 0.0)
        occluded = mi_scene.ray_test(si.spawn_ray_to(target), active)
        total += dr.select(active, weight, 0.0)
        visible += dr.select(active & ~occluded, weight, 0.0)
        dr.eval(total, visible)

    total_np = np.array(total).reshape(height, width)
    facing = total_np > 0.0
    vis = np.where(facing, np.array(visible).reshape(height, width) / np.where(facing, total_np, 1.0), 0.0)
    normal_np = _to_hw3(normal, width, height)
    hit = np.array(si.is_valid()).reshape(height, width)
    position = np.where(hit[..., None], _to_hw3(si.p, width, height), 0.0)
    return PixelGeometry(
        hit=hit,
        emissive=np.array(emissive).reshape(height, width),
        normal=normal_np,
        position=position,
        plane=np.einsum("hwc,hwc->hw", normal_np, position),
        facing=facing,
        visibility=vis,
    )


def _to_hw3(v, width: int, height: int) -> np.ndarray:
    return np.stack([np.array(v.x), np.array(v.y), np.array(v.z)], axis=-1).reshape(height, width, 3)


def erode(mask: np.ndarray, radius: int) -> np.ndarray:
    """Pixels whose whole (2 radius + 1)^2 neighbourhood is in ``mask``."""
    height, width = mask.shape
    padded = np.pad(mask, radius)
    result = mask.copy()
    for dy in range(-radius, radius + 1):
        for dx in range(-radius, radius + 1):
            result &= padded[radius + dy:radius + dy + height, radius + dx:radius + dx + width]
    return result


def _plane_tolerance(scene: gltf.Scene) -> float:
    return PLANE_TOLERANCE * mitsuba_scene.scene_extent(scene)


def fully_lit(geometry: PixelGeometry, scene: gltf.Scene, radius: int) -> np.ndarray:
    """Pixels that see every light point, whose neighbours within ``radius`` pixels do too and lie
    in the same plane: there a pixel's direct light is the unshadowed polygon irradiance, and it
    does not matter whether it is sampled at the pixel centre or averaged over the pixel."""
    lit = geometry.facing & (geometry.visibility >= 1.0) & ~geometry.emissive
    return erode(lit, radius) & geometry.same_plane_neighbourhood(radius, _plane_tolerance(scene))


def evaluation_masks(geometry: PixelGeometry, scene: gltf.Scene) -> dict[str, np.ndarray]:
    """The pixels the metrics are taken over.

    ``image``: every pixel showing the scene except the light and pixels next to it or to a
    geometric edge (the light lies in the ceiling's plane, so it needs its own margin). Those
    are the same in every technique but differ between a rasteriser's pixel-centre sample and
    the reference's pixel average: next to the light (radiance 18 against about 0.5) they would
    dominate any mean and hide the lighting being compared.
    ``lit``: of those, surfaces that see all of the light, where every technique computes the
    same exact direct light and differs from the truth only by its ambient term.
    ``shadow``: of those, shadow and penumbra, i.e. surfaces facing the light that do not see
    all of it. Surfaces facing away get no direct light and no shadow test in any technique.
    ``umbra`` (no part of the light visible) and ``penumbra`` (some) split ``shadow``: the
    thesis's model darkens the first and blurs the second, and they can go different ways.
    ``away``: the rest of ``image``, surfaces facing away from the light, lit by ambient alone.
    """
    image = geometry.same_plane_neighbourhood(1, _plane_tolerance(scene)) & erode(~geometry.emissive, 1)
    shadow = image & geometry.facing & (geometry.visibility < 1.0)
    return {"image": image, "lit": image & geometry.facing & (geometry.visibility >= 1.0), "shadow": shadow,
            "umbra": shadow & (geometry.visibility <= 0.0),
            "penumbra": shadow & (geometry.visibility > 0.0), "away": image & ~geometry.facing}


def beyond(geometry: PixelGeometry, scene: gltf.Scene, axis: int, offset: float) -> np.ndarray:
    """Pixels whose primary hit lies at or beyond the plane ``position[axis] = offset`` (an emitter's
    excepted): a region of the scene, such as the room behind a wall, by where its surfaces are rather
    than by how they look. A surface lying in the plane itself (the wall's face) counts, to within
    ``REGION_TOLERANCE`` of the scene's extent, so that rounding cannot split it."""
    margin = REGION_TOLERANCE * mitsuba_scene.scene_extent(scene)
    return geometry.hit & ~geometry.emissive & (geometry.position[..., axis] > offset - margin)
