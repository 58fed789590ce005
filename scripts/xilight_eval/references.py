"""Ground-truth renders, cached, with their own noise measured.

A reference is the mean of two Mitsuba renders with different seeds, each
with half the samples. Their difference measures the reference's noise
without knowing the truth: for independent estimates a and b of the same
image, E[(a - b)^2] = var(a) + var(b), and their mean has variance
(var(a) + var(b)) / 4, so the reference's RMSE against the truth is
RMSE(a, b) / 2, and its relMSE relMSE(a, b) / 4.

References are cached under ``build/references/<key>``; the key hashes the
scene file's bytes, the settings and the converter's source, so a changed
scene, camera or converter never reuses a stale image.
"""

from __future__ import annotations

import hashlib
import json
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
    spp: int  # in total; each of the two halves has spp / 2
    max_depth: int
    camera_offset: tuple[float, float, float] = (0.0, 0.0, 0.0)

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

    def noise_rmse_in(self, mask: np.ndarray | None) -> float:
        return metrics.rmse(*self.halves, mask) / 2.0

    def noise_relmse_in(self, mask: np.ndarray | None) -> float:
        return metrics.relmse(*self.halves, mask) / 4.0


def _source_digest() -> str:
    here = Path(__file__).resolve().parent
    h = hashlib.sha256()
    for module in ("gltf.py", "mitsuba_scene.py", "references.py"):
        h.update((here / module).read_bytes())
    return h.hexdigest()


def cache_key(scene: gltf.Scene, spec: ReferenceSpec) -> str:
    import mitsuba

    payload = {"scene": scene.digest, "spec": asdict(spec), "mitsuba": mitsuba.__version__,
               "variant": mitsuba_scene.VARIANT, "sampler": mitsuba_scene.SAMPLER, "code": _source_digest()}
    return hashlib.sha256(json.dumps(payload, sort_keys=True).encode()).hexdigest()[:20]


def _write_exr(path: Path, image: np.ndarray) -> None:
    mi = mitsuba_scene.import_mitsuba()
    mi.Bitmap(np.ascontiguousarray(image, dtype=np.float32)).write(str(path))


def _read_exr(path: Path) -> np.ndarray:
    mi = mitsuba_scene.import_mitsuba()
    return np.array(mi.Bitmap(str(path)), dtype=np.float32)[..., :3]


def reference(scene: gltf.Scene, spec: ReferenceSpec, cache: Path = DEFAULT_CACHE) -> Reference:
    """The cached reference for ``spec``, rendering it first if needed."""
    if spec.spp < 2 or spec.spp % 2:
        raise ValueError(f"reference spp {spec.spp}: two halves need an even count")
    folder = cache / cache_key(scene, spec)
    meta_path = folder / "reference.json"
    if meta_path.is_file():
        meta = json.loads(meta_path.read_text())
        halves = (_read_exr(folder / "half0.exr"), _read_exr(folder / "half1.exr"))
    else:
        camera = scene.camera.shifted(spec.camera_offset)
        mi_scene = mitsuba_scene.load(scene, spec.width, spec.height, spec.max_depth, camera)
        renders = [mitsuba_scene.render(mi_scene, spec.spp // 2, seed) for seed in _SEEDS]
        halves = (renders[0][0], renders[1][0])
        folder.mkdir(parents=True, exist_ok=True)
        for i, half in enumerate(halves):
            _write_exr(folder / f"half{i}.exr", half)
        meta = {"scene": str(scene.path), "spec": asdict(spec), "seconds": sum(r[1] for r in renders)}
        meta_path.write_text(json.dumps(meta, indent=2) + "\n")  # last: marks the entry complete
    image = (halves[0] + halves[1]) / 2.0
    return Reference(image, halves, spec, meta["seconds"], metrics.rmse(*halves) / 2.0)
