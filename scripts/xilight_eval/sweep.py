"""The speed-against-error sweep: every technique and setting against both references.

For each point xilight renders twice: with its default (scene-derived)
ambient, compared with the global-illumination reference; and with
``--ambient 0``, compared with the direct-only reference, which isolates how
well each technique's shadows match the area light's. Mitsuba's own curve
(its error at increasing sample counts, against the same references) is
measured in the same run.

Timing goes round robin: every point is timed in each of ``rounds`` passes
over the grid, and its time is the median of all its frames. On a machine
shared with other jobs the load drifts over minutes; this way a busy spell
slows one round of every point instead of every frame of a few points.
"""

from __future__ import annotations

import csv
import hashlib
import json
import os
import platform
import shlex
import subprocess
import sys
import time
from dataclasses import asdict, dataclass, field
from datetime import UTC, datetime
from pathlib import Path

import numpy as np
from tqdm import tqdm

from . import gltf, metrics, mitsuba_scene, references, visibility, xilight_runner

THESIS_SAMPLES = (36, 72, 162, 648, 2592)  # Table 4.2's rows
THESIS_SHADOW_MAPS = (512, 1024, 2048)  # Table 4.2's columns
REFERENCE_NAMES = {"global": references.GLOBAL_ILLUMINATION, "direct": references.DIRECT_ONLY}


@dataclass(frozen=True)
class Point:
    technique: str
    samples: int | None = None  # seed only
    shadow_map: int | None = None  # hard and seed
    radius: float | None = None  # seed only

    def settings(self, ambient: float | None) -> xilight_runner.Settings:
        """The command-line settings; the placeholders for N and map size are ignored where unused."""
        return xilight_runner.Settings(self.technique, self.samples or 1, self.radius, self.shadow_map or 512,
                                       indirect="none" if ambient == 0.0 else "constant", ambient=ambient or None)

    @property
    def label(self) -> str:
        if self.technique == "phong":
            return "phong"
        if self.technique == "hard":
            return f"hard SM{self.shadow_map}"
        return f"seed N{self.samples} SM{self.shadow_map} r{self.radius:g}"


@dataclass(frozen=True)
class Config:
    name: str
    size: int  # square images, as in the thesis
    points: list[Point]
    rounds: int  # passes over the grid for timing
    repeats: dict[int, int]  # frames per point and round, by N (phong and hard: by N = 0)
    reference_spp: dict[str, int]  # by reference name, in total (two halves, each a square)
    mitsuba_spp: dict[str, list[int]]  # Mitsuba's own curve, by reference name (squares, <= 1/8 of the reference)
    strip: list[Point] = field(default_factory=list)  # points whose images are kept for the strips

    def repeat(self, point: Point) -> int:
        return self.repeats[point.samples or 0]


def _grid(radii: tuple[float, ...]) -> list[Point]:
    points = [Point("phong")] + [Point("hard", shadow_map=s) for s in THESIS_SHADOW_MAPS]
    points += [Point("seed", n, s, r) for r in radii for s in THESIS_SHADOW_MAPS for n in THESIS_SAMPLES]
    return points


# The benchmark: Table 4.2's grid at 800 x 800, radii around the thesis's 30.
FULL = Config(
    name="full",
    size=800,
    points=_grid((15.0, 30.0, 60.0)),
    rounds=3,
    repeats={0: 3, 36: 3, 72: 3, 162: 3, 648: 1, 2592: 1},
    reference_spp={"global": 800, "direct": 800},
    mitsuba_spp={"global": [1, 4, 9, 16, 36, 64, 100], "direct": [1, 4, 9, 16, 36, 64, 100]},
    strip=[Point("phong"), Point("hard", shadow_map=2048), Point("seed", 36, 2048, 30.0),
           Point("seed", 2592, 2048, 30.0), Point("seed", 648, 2048, 60.0)],
)

# CI: the same pipeline on a few points at 64 x 64, so that it cannot rot; not a measurement.
CI = Config(
    name="ci",
    size=64,
    points=[Point("phong"), Point("hard", shadow_map=512), Point("seed", 36, 512, 30.0)],
    rounds=2,
    repeats={0: 2, 36: 2},
    reference_spp={"global": 32, "direct": 32},  # two halves of 16
    mitsuba_spp={"global": [1, 4], "direct": [1, 4]},
    strip=[Point("phong"), Point("hard", shadow_map=512), Point("seed", 36, 512, 30.0)],
)
PRESETS = {c.name: c for c in (FULL, CI)}


def _git(*args: str) -> str:
    command = ["git", "-C", str(xilight_runner.REPO_ROOT), *args]
    try:
        return subprocess.run(command, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def machine_info() -> dict:
    import drjit
    import mitsuba

    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), platform.processor())
    dirty = _git("status", "--porcelain", "--untracked-files=no")
    return {
        "cpus": len(os.sched_getaffinity(0)),
        "niceness": os.nice(0),
        "cpu_model": cpu,
        "memory_gib": round(os.sysconf("SC_PAGE_SIZE") * os.sysconf("SC_PHYS_PAGES") / 2**30, 1),
        "os": Path("/etc/os-release").read_text().split('PRETTY_NAME="', 1)[-1].split('"', 1)[0],
        "python": platform.python_version(),
        "mitsuba": mitsuba.__version__,
        "drjit": drjit.__version__,
        "mitsuba_variant": mitsuba_scene.VARIANT,
        "libllvm": os.environ.get("DRJIT_LIBLLVM_PATH", ""),
        "commit": _git("rev-parse", "--short", "HEAD") + ("+uncommitted changes" if dirty else ""),
    }


def _binary_info(exe: Path) -> dict:
    """Which binary was measured: the tree's commit alone does not say when it was built."""
    path = exe.resolve()
    shown = path.relative_to(xilight_runner.REPO_ROOT) if path.is_relative_to(xilight_runner.REPO_ROOT) else path
    return {"path": str(shown), "sha256": hashlib.sha256(path.read_bytes()).hexdigest(),
            "modified": datetime.fromtimestamp(path.stat().st_mtime, UTC).isoformat(timespec="seconds")}


def _image_name(point: Point, reference: str) -> str:
    return point.label.replace(" ", "_") + f"_{reference}.exr"


def _noise(ref: references.Reference, masks: dict[str, np.ndarray]) -> dict[str, float]:
    """The reference's own error in each metric: RMSE and relMSE of the mean of the halves; for FLIP,
    which is not additive, the FLIP between the two halves (each with half the samples): an upper bound."""
    flip = metrics.flip_map(*ref.halves)
    result = {}
    for name, mask in masks.items():
        result[f"rmse_{name}"] = ref.noise_rmse_in(mask)
        result[f"relmse_{name}"] = ref.noise_relmse_in(mask)
        result[f"flip_{name}"] = metrics.mean_flip(*ref.halves, mask, flip)
    return result


def _mitsuba_curve(scene: gltf.Scene, config: Config, name: str, ref: references.Reference,
                   masks: dict[str, np.ndarray], progress: tqdm) -> list[dict]:
    """Mitsuba's time and error at increasing sample counts; seeds differ from the reference's.
    The first render compiles the kernels and is not timed; counts up to 16 are timed three times."""
    mi_scene = mitsuba_scene.load(scene, config.size, config.size, REFERENCE_NAMES[name])
    mitsuba_scene.render(mi_scene, 1, 999)
    rows = []
    for k, spp in enumerate(config.mitsuba_spp[name]):
        runs = [mitsuba_scene.render(mi_scene, spp, 100 + 10 * k + i) for i in range(3 if spp <= 16 else 1)]
        seconds = sorted(r[1] for r in runs)
        rows.append({"reference": name, "spp": spp, "ms": 1000.0 * seconds[len(seconds) // 2],
                     "runs": len(runs), **metrics.evaluate(runs[0][0], ref.image, masks)})
        progress.update(1)
    return rows


def run(config: Config, scene_path: Path, out: Path, xilight: Path | None = None,
        cache: Path = references.DEFAULT_CACHE, command: str | None = None) -> dict:
    """Runs the sweep and writes ``sweep.json``, ``sweep.csv`` and the strip images into ``out``."""
    started = time.time()
    out.mkdir(parents=True, exist_ok=True)
    exe = xilight_runner.binary(xilight)
    scene = gltf.load(scene_path)
    size = config.size
    steps = 2 + config.rounds * len(config.points) + sum(len(v) for v in config.mitsuba_spp.values())
    progress = tqdm(total=steps, desc=f"sweep {config.name}", unit="step", file=sys.stderr, dynamic_ncols=True)

    refs: dict[str, references.Reference] = {}
    for name, depth in REFERENCE_NAMES.items():
        progress.set_postfix_str(f"reference {name}, {config.reference_spp[name]} spp")
        refs[name] = references.reference(scene, references.ReferenceSpec(size, size, config.reference_spp[name],
                                                                          depth), cache)
        mitsuba_scene.write_exr(out / "images" / f"reference_{name}.exr", refs[name].image)
        progress.update(1)

    geometry = visibility.pixel_geometry(scene, mitsuba_scene.load(scene, size, size, references.DIRECT_ONLY),
                                         size, size)
    masks = visibility.evaluation_masks(geometry, scene)
    np.savez_compressed(out / "masks.npz", **masks)
    reference_info = {name: {"spp": r.spec.spp, "max_depth": r.spec.max_depth, "seconds": r.seconds,
                             "from_cache": r.from_cache, "noise": _noise(r, masks)} for name, r in refs.items()}

    rows, device = [], {}
    for point in config.points:
        progress.set_postfix_str(f"{point.label}, round 1")
        timed = xilight_runner.render(scene_path, point.settings(None), size, size, config.repeat(point), exe)
        direct = xilight_runner.render(scene_path, point.settings(0.0), size, size, 1, exe)
        device = timed.stats["device"]
        row = {**asdict(point), "label": point.label, "radius_used": timed.stats["settings"]["radius"],
               "ambient": timed.stats["settings"]["ambient"], "_stats": [timed.stats], "_load": [os.getloadavg()[0]]}
        row.update({f"global_{k}": v for k, v in metrics.evaluate(timed.image, refs["global"].image, masks).items()})
        row.update({f"direct_{k}": v for k, v in metrics.evaluate(direct.image, refs["direct"].image, masks).items()})
        rows.append(row)
        if point in config.strip:
            mitsuba_scene.write_exr(out / "images" / _image_name(point, "global"), timed.image)
            mitsuba_scene.write_exr(out / "images" / _image_name(point, "direct"), direct.image)
        progress.update(1)
    for k in range(1, config.rounds):
        for point, row in zip(config.points, rows, strict=True):
            progress.set_postfix_str(f"{point.label}, round {k + 1}")
            row["_load"].append(os.getloadavg()[0])
            timed = xilight_runner.render(scene_path, point.settings(None), size, size, config.repeat(point), exe)
            row["_stats"].append(timed.stats)
            progress.update(1)
    frames = {}
    for row in rows:
        stats, load = row.pop("_stats"), row.pop("_load")
        frames[row["label"]] = [ms for s in stats for ms in s["frame_ms"]]
        row["frames"] = len(frames[row["label"]])
        row["ms"] = float(np.median(frames[row["label"]]))
        row["load"] = float(np.mean(load))
        for name in stats[0]["pass_ms"]:
            row[f"pass_ms_{name}"] = float(np.median([s["pass_ms"][name] for s in stats]))

    curve = []
    for name in REFERENCE_NAMES:
        progress.set_postfix_str(f"mitsuba {name}")
        curve += _mitsuba_curve(scene, config, name, refs[name], masks, progress)
    progress.close()

    result = {
        "config": asdict(config),
        "scene": str(scene_path),
        "command": command or shlex.join(sys.argv),
        "machine": machine_info(),
        "device": device,
        "xilight": _binary_info(exe),
        "mask_pixels": {"total": size * size, **{k: int(m.sum()) for k, m in masks.items()}},
        "references": reference_info,
        "points": rows,
        "frame_ms": frames,
        "mitsuba": curve,
        "strip": [{"label": p.label, **{r: _image_name(p, r) for r in REFERENCE_NAMES}} for p in config.strip],
        "seconds": time.time() - started,
    }
    (out / "sweep.json").write_text(json.dumps(result, indent=2) + "\n")
    _write_csv(out / "sweep.csv", rows, result)
    _write_csv(out / "mitsuba.csv", curve, result)
    return result


def _write_csv(path: Path, rows: list[dict], result: dict) -> None:
    """One row per point; device, driver and commit are repeated on every row so that a row stands alone.
    Techniques run different passes, so the columns are the union of the rows' keys."""
    extra = {"device": result["device"].get("name", ""), "driver": result["device"].get("driver", ""),
             "commit": result["machine"]["commit"]}
    columns = list(dict.fromkeys(k for row in rows for k in row)) + list(extra)
    with path.open("w", newline="") as f:
        writer = csv.DictWriter(f, columns, restval="")
        writer.writeheader()
        for row in rows:
            writer.writerow({**{k: ("" if v is None else v) for k, v in row.items()}, **extra})
