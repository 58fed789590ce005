"""Ground-truth renders, cached, with their own noise measured.

A reference is the mean of two Mitsuba renders with different seeds, each
with half the samples. Their difference measures the reference's noise
without knowing the truth: for independent estimates a and b of the same
image, E[(a - b)^2] = var(a) + var(b), and their mean has variance
(var(a) + var(b)) / 4, so the reference's RMSE against the truth is
RMSE(a, b) / 2, and its relMSE relMSE(a, b) / 4.

References are cached under ``build/references/<key>``. The key hashes what
Mitsuba is given, i.e. the converted scene description with the bytes of its
meshes, the sample count and seeds, the Mitsuba version, variant and sampler,
so a changed scene file, camera or conversion never reuses a stale image,
while an edit that changes none of them keeps the cache.
"""

from __future__ import annotations

import hashlib
import json
import math
import tempfile
from dataclasses import asdict, dataclass
from pathlib import Path

import numpy as np

from . import gltf, metrics, mitsuba_scene

DEFAULT_CACHE = Path(__file__).resolve().parents[2] / "build" / "references"
GLOBAL_ILLUMINATION = -1  # Mitsuba max_depth: unbounded paths (Russian roulette from depth 5)
DIRECT_ONLY = 2  # Mitsuba max_depth: emitters seen directly plus one bounce from them
_SEEDS = (0, 1)


@dataclass(frozen=True)
class ReferenceSpec:
    width: int
    height: int
    spp: int  # in total; each of the two halves has spp / 2, a square
    max_depth: int
    camera_offset: tuple[float, float, float] = (0.0, 0.0, 0.0)
    sky: tuple[float, float, float] = (0.0, 0.0, 0.0)  # radiance rays leaving the scene see

    @property
    def name(self) -> str:
        return "global" if self.max_depth == GLOBAL_ILLUMINATION else f"depth{self.max_depth}"


@dataclass(frozen=True)
class Reference:
    image: np.ndarray  # the mean of the two halves
    halves: tuple[np.ndarray, np.ndarray]
    spec: ReferenceSpec
    seconds: float  # wall time of both halves
    noise_rmse: float  # estimated RMSE of ``image`` against the converged image
    from_cache: bool

    def noise_rmse_in(self, mask: np.ndarray | None) -> float:
        return metrics.rmse(*self.halves, mask) / 2.0

    def noise_relmse_in(self, mask: np.ndarray | None) -> float:
        return metrics.relmse(*self.halves, mask) / 4.0


def _description(scene: gltf.Scene, spec: ReferenceSpec) -> dict:
    """The Mitsuba scene description, with each mesh file replaced by the hash of its bytes."""
    camera = scene.camera.shifted(spec.camera_offset)
    with tempfile.TemporaryDirectory(prefix="xilight-key-") as tmp:
        description = mitsuba_scene.scene_dict(scene, Path(tmp), spec.width, spec.height, spec.max_depth, camera,
                                               spec.sky)
        for shape in description.values():
            if isinstance(shape, dict) and "filename" in shape:
                shape["filename"] = hashlib.sha256(Path(shape["filename"]).read_bytes()).hexdigest()
    description["sensor"]["to_world"] = [camera.position.tolist(), camera.forward.tolist(), camera.up.tolist()]
    for key, value in description.items():  # a spot's transform, like the sensor's, as plain numbers
        if key.startswith("light_") and "to_world" in value:
            value["to_world"] = np.array(value["to_world"].matrix).tolist()
    return description


def cache_key(scene: gltf.Scene, spec: ReferenceSpec) -> str:
    import mitsuba

    payload = {"scene": _description(scene, spec), "spp": spec.spp, "seeds": _SEEDS, "mitsuba": mitsuba.__version__,
               "variant": mitsuba_scene.VARIANT, "sampler": mitsuba_scene.SAMPLER}
    return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()[:20]


def reference(scene: gltf.Scene, spec: ReferenceSpec, cache: Path = DEFAULT_CACHE) -> Reference:
    """The cached reference for ``spec``, rendering it first if needed."""
    if spec.spp % 2 or math.isqrt(spec.spp // 2) ** 2 != spec.spp // 2:
        raise ValueError(f"reference spp {spec.spp}: must be twice a square (two halves)")
    folder = cache / cache_key(scene, spec)
    meta_path = folder / "reference.json"
    from_cache = meta_path.is_file()
    if from_cache:
        meta = json.loads(meta_path.read_text())
        halves = (mitsuba_scene.read_exr(folder / "half0.exr"), mitsuba_scene.read_exr(folder / "half1.exr"))
    else:
        camera = scene.camera.shifted(spec.camera_offset)
        mi_scene = mitsuba_scene.load(scene, spec.width, spec.height, spec.max_depth, camera, spec.sky)
        renders = [mitsuba_scene.render(mi_scene, spec.spp // 2, seed) for seed in _SEEDS]
        halves = (renders[0][0], renders[1][0])
        for i, half in enumerate(halves):
            mitsuba_scene.write_exr(folder / f"half{i}.exr", half)
        meta = {"scene": str(scene.path), "spec": asdict(spec), "seconds": sum(r[1] for r in renders)}
        meta_path.write_text(json.dumps(meta, indent=2) + "\n")  # last: marks the entry complete
    image = (halves[0] + halves[1]) / 2.0
    return Reference(image, halves, spec, meta["seconds"], metrics.rmse(*halves) / 2.0, from_cache)
