"""The xilight scene as a Mitsuba 3 scene, and rendering it on the CPU.

Same geometry (world-space triangles and the glTF's shading normals), same
camera (pinhole, glTF yfov along the image's y axis, pixel centres as in a
rasteriser), same Lambertian reflectances and the same emitters (one-sided
``area`` emitters with the glTF radiance), so that a Mitsuba image and an
xilight EXR are in the same linear units and can be compared pixel by pixel.

One deliberate difference: an emitter is moved off its glTF plane by
``EMITTER_OFFSET`` of the scene's extent along its normal. The published
Cornell box light lies exactly in the ceiling's plane; a ray tracer then hits
the ceiling or the light at random (the rasteriser resolves it with its depth
test), so camera and indirect rays would miss emission. 1e-4 of the extent is
0.056 mm in the Cornell box and changes direct irradiance by under 0.03%.
"""

from __future__ import annotations

import glob
import math
import os
import tempfile
import time
from pathlib import Path
from types import ModuleType

import numpy as np

from . import gltf

VARIANT = "llvm_ad_rgb"
# Correlated multi-jittered samples: for the same error, about 8x fewer samples than independent
# ones on this scene (measured: RMSE 0.0018 against 0.0147 at 256 spp, direct light). The count
# must be a square (the sampler rounds others up); unlike ldsampler's powers of four from 4 on,
# 1 works. Different seeds give independent randomizations, so two renders measure the noise.
SAMPLER = "multijitter"
EMITTER_OFFSET = 1e-4
# Debian 12's default LLVM 15 crashes Dr.Jit's LLVM backend; 19 works.
_LLVM_CANDIDATES = ["/usr/lib/x86_64-linux-gnu/libLLVM-19.so", "/usr/lib/llvm-19/lib/libLLVM.so*",
                    "/usr/lib/*/libLLVM.so.19*"]


def import_mitsuba(variant: str = VARIANT) -> ModuleType:
    """Mitsuba with ``variant`` set, pointing Dr.Jit at LLVM 19 unless DRJIT_LIBLLVM_PATH says otherwise."""
    if "DRJIT_LIBLLVM_PATH" not in os.environ:
        for pattern in _LLVM_CANDIDATES:
            found = sorted(glob.glob(pattern))
            if found:
                os.environ["DRJIT_LIBLLVM_PATH"] = found[0]
                break
        else:
            raise RuntimeError("libLLVM 19 not found: apt-get install libllvm19, or set DRJIT_LIBLLVM_PATH")
    import mitsuba as mi

    if mi.variant() != variant:
        mi.set_variant(variant)
    return mi


def _write_ply(path: Path, positions: np.ndarray, normals: np.ndarray, triangles: np.ndarray) -> None:
    """Binary PLY with per-vertex normals: Mitsuba's native mesh input, no extra dependency."""
    vertices = np.hstack([positions, normals]).astype("<f4")
    faces = np.zeros(len(triangles), dtype=[("n", "u1"), ("v", "<i4", 3)])
    faces["n"] = 3
    faces["v"] = triangles
    header = (f"ply\nformat binary_little_endian 1.0\nelement vertex {len(vertices)}\n"
              "property float x\nproperty float y\nproperty float z\n"
              "property float nx\nproperty float ny\nproperty float nz\n"
              f"element face {len(faces)}\nproperty list uchar int vertex_indices\nend_header\n")
    path.write_bytes(header.encode("ascii") + vertices.tobytes() + faces.tobytes())


def scene_extent(scene: gltf.Scene) -> float:
    points = np.vstack([m.positions for m in scene.meshes])
    return float(np.max(points.max(axis=0) - points.min(axis=0)))


def sensor_dict(mi: ModuleType, camera: gltf.Camera, width: int, height: int) -> dict:
    """Mitsuba's look_at puts the camera's left on local +x and its perspective sensor
    flips x, so image right is forward x up, as in xilight: no mirroring."""
    origin = [float(c) for c in camera.position]
    return {
        "type": "perspective",
        "fov": math.degrees(camera.yfov),
        "fov_axis": "y",
        "near_clip": 1e-3,
        "far_clip": 1e7,
        "to_world": mi.ScalarTransform4f().look_at(
            origin=origin, target=[float(o + f) for o, f in zip(origin, camera.forward, strict=True)],
            up=[float(c) for c in camera.up]),
        "film": {"type": "hdrfilm", "width": width, "height": height, "pixel_format": "rgb",
                 "rfilter": {"type": "box"}},
        "sampler": {"type": SAMPLER},
    }


def light_dict(mi: ModuleType, light: gltf.Light) -> dict:
    """A KHR_lights_punctual light as Mitsuba's emitter of the same units. Mitsuba's spot fades
    linearly in angle between the cones where glTF (and xilight) use a smooth step in cosine:
    the two agree inside the inner cone and outside the outer one."""
    value = {"type": "rgb", "value": list(light.value)}
    if light.kind == "point":
        return {"type": "point", "position": [float(c) for c in light.position], "intensity": value}
    if light.kind == "directional":
        return {"type": "directional", "direction": [float(c) for c in light.direction], "irradiance": value}
    origin = [float(c) for c in light.position]
    up = [0.0, 1.0, 0.0] if abs(light.direction[1]) < 0.99 else [1.0, 0.0, 0.0]
    return {"type": "spot", "intensity": value, "cutoff_angle": math.degrees(light.outer_cone),
            "beam_width": math.degrees(light.inner_cone),
            "to_world": mi.ScalarTransform4f().look_at(
                origin=origin, target=[o + float(d) for o, d in zip(origin, light.direction, strict=True)], up=up)}


def scene_dict(scene: gltf.Scene, mesh_dir: Path, width: int, height: int, max_depth: int,
               camera: gltf.Camera | None = None, sky: tuple[float, float, float] = (0.0, 0.0, 0.0)) -> dict:
    """A ``mi.load_dict`` description; the meshes are written as PLY files into ``mesh_dir``.

    ``max_depth`` is Mitsuba's path length: 2 is direct light only, -1 full global illumination.
    ``sky`` is the radiance rays leaving the scene see (xilight's --sky), Mitsuba's ``constant`` emitter.
    """
    mi = import_mitsuba()
    mesh_dir.mkdir(parents=True, exist_ok=True)
    offset = EMITTER_OFFSET * scene_extent(scene)
    result: dict = {
        "type": "scene",
        "integrator": {"type": "path", "max_depth": max_depth, "hide_emitters": False},
        "sensor": sensor_dict(mi, camera or scene.camera, width, height),
    }
    for i, mesh in enumerate(scene.meshes):
        material = mesh.material
        positions = mesh.positions + (offset * mesh.normals if material.emissive else 0.0)
        ply = mesh_dir / f"{i:03d}_{mesh.name}.ply"
        _write_ply(ply, positions, mesh.normals, mesh.triangles)
        shape = {"type": "ply", "filename": str(ply),
                 "bsdf": {"type": "diffuse", "reflectance": {"type": "rgb", "value": list(material.reflectance)}}}
        if material.emissive:
            shape["emitter"] = {"type": "area", "radiance": {"type": "rgb", "value": list(material.emission)}}
        result[f"shape_{i:03d}"] = shape
    for i, light in enumerate(scene.lights):
        result[f"light_{i:03d}"] = light_dict(mi, light)
    if max(sky) > 0.0:
        result["sky"] = {"type": "constant", "radiance": {"type": "rgb", "value": list(sky)}}
    return result


def load(scene: gltf.Scene, width: int, height: int, max_depth: int, camera: gltf.Camera | None = None,
         sky: tuple[float, float, float] = (0.0, 0.0, 0.0)):
    """The loaded ``mi.Scene``; its PLY files are only needed while Mitsuba reads them."""
    mi = import_mitsuba()
    with tempfile.TemporaryDirectory(prefix="xilight-mitsuba-") as tmp:
        return mi.load_dict(scene_dict(scene, Path(tmp), width, height, max_depth, camera, sky))


def render(mi_scene, spp: int, seed: int) -> tuple[np.ndarray, float]:
    """(linear RGB image as float32 H x W x 3, wall seconds of the render including JIT and sync)."""
    if spp < 1 or math.isqrt(spp) ** 2 != spp:
        raise ValueError(f"spp {spp}: the {SAMPLER} sampler needs a square sample count")
    mi = import_mitsuba()
    import drjit as dr

    start = time.perf_counter()
    image = mi.render(mi_scene, spp=spp, seed=seed)
    dr.eval(image)
    dr.sync_thread()
    seconds = time.perf_counter() - start
    return np.array(image, dtype=np.float32)[..., :3], seconds


def read_exr(path: Path) -> np.ndarray:
    """An EXR's RGB as float32 (H, W, 3): Mitsuba's Bitmap is the EXR codec, no extra dependency."""
    mi = import_mitsuba()
    return np.array(mi.Bitmap(str(path)), dtype=np.float32)[..., :3]


def write_exr(path: Path, image: np.ndarray) -> None:
    mi = import_mitsuba()
    path.parent.mkdir(parents=True, exist_ok=True)
    mi.Bitmap(np.ascontiguousarray(image, dtype=np.float32)).write(str(path))
