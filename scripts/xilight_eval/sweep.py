"""The speed-against-error sweep: every scene, technique and setting against path-traced references.

A sweep runs a list of scenes (``SceneSpec``), each at its own image size,
with its own sky and reference sample counts, and its own points. A point is
a technique (how direct light is shadowed), an indirect term (``probes``,
computed from the scene; ``constant``, the thesis's ambient; ``none``) and
further options. Each point is rendered with the scene's sky, timed, and
compared with the **global-illumination** reference (which has that sky).
Each ``constant`` point is also rendered once with ``--indirect none`` and
compared with the **direct-only** reference (no sky: to xilight the sky is
indirect light), which isolates how well its shadows match the light's.
Mitsuba's own curve (its error at increasing sample counts, against the same
references) is measured in the same run.

Metrics are taken over masks (``visibility.evaluation_masks``) and over the
whole image (``all``: every pixel, the background and the light included).
A scene may name a region (two_rooms: the room behind the wall, where no
light should leak) whose mean radiance is compared with the truth's.

Timing goes round robin: every point of every scene is timed in each of
``rounds`` passes over the whole list, and its time is the median of all its
frames. On a machine shared with other jobs the load drifts over minutes;
this way a busy spell slows one round of every point instead of every frame
of a few points.
"""

from __future__ import annotations

import csv
import hashlib
import importlib.util
import json
import os
import platform
import re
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

FORMAT = 2  # of sweep.json: 2 is the multi-scene sweep
THESIS_SAMPLES = (36, 72, 162, 648, 2592)  # Table 4.2's rows
THESIS_SHADOW_MAPS = (512, 1024, 2048)  # Table 4.2's columns
REFERENCE_NAMES = {"global": references.GLOBAL_ILLUMINATION, "direct": references.DIRECT_ONLY}
# The probe options the GI grid varies, one at a time around the default: their name, the --stats key (in
# "gi") that says which value was used, and how a label shows the value.
GI_OPTIONS = {"--probes": ("probes", "probes", "{} probes"), "--probe-rays": ("rays", "rays_per_probe", "{} rays"),
              "--gi-tolerance": ("tolerance", "tolerance", "tolerance {}")}
_NO_SKY = (0.0, 0.0, 0.0)


def _load_scene_script():
    """scripts/make_gi_scenes.py, which generates the GI scenes: the sky open_sky is rendered under is its."""
    path = xilight_runner.REPO_ROOT / "scripts" / "make_gi_scenes.py"
    spec = importlib.util.spec_from_file_location("make_gi_scenes", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


OPEN_SKY = tuple(float(c) for c in _load_scene_script().OPEN_SKY)


@dataclass(frozen=True)
class Point:
    technique: str  # phong | hard | seed | soft | pcf | pcss: how direct light is shadowed
    indirect: str = "constant"  # probes | constant | none
    samples: int | None = None  # seed only; None: xilight's default
    shadow_map: int | None = None  # hard and seed; None: xilight's default
    radius: float | None = None  # seed only; None: xilight's default
    extra: tuple[str, ...] = ()  # further options, as pairs: ("--probes", "64")

    def settings(self, indirect: str | None = None, sky: tuple[float, float, float] = _NO_SKY,
                 ) -> xilight_runner.Settings:
        """The command line; ``indirect`` replaces the point's own (the direct-only companion render)."""
        sky_args = ("--sky", ",".join(f"{c:g}" for c in sky)) if max(sky) > 0.0 else ()
        return xilight_runner.Settings(
            self.technique, self.samples if self.technique == "seed" else None,
            self.radius if self.technique == "seed" else None,
            self.shadow_map if self.technique != "phong" else None, indirect=indirect or self.indirect,
            extra=sky_args + self.extra)

    @property
    def direct_companion(self) -> bool:
        """Rendered also with --indirect none against the direct-only reference: the thesis's baselines."""
        return self.indirect == "constant"

    @property
    def options(self) -> dict[str, str]:
        return dict(zip(self.extra[::2], self.extra[1::2], strict=True))

    @property
    def label(self) -> str:
        """'phong', 'hard SM1024', 'seed N36 SM512 r30' (constant ambient, the thesis's names);
        'soft probes', 'soft probes (64 probes)', 'seed probes'; 'hard none'."""
        words = [self.technique]
        if self.technique == "seed" and self.samples is not None:
            words.append(f"N{self.samples}")
        if self.technique != "phong" and self.shadow_map is not None:
            words.append(f"SM{self.shadow_map}")
        if self.technique == "seed" and self.radius is not None:
            words.append(f"r{self.radius:g}")
        if self.indirect != "constant":
            words.append(self.indirect)
        label = " ".join(words)
        if self.extra:
            label += " (" + ", ".join(
                GI_OPTIONS[option][2].format(value) if option in GI_OPTIONS else f"{option} {value}"
                for option, value in self.options.items()) + ")"
        return label

    @property
    def file_name(self) -> str:
        return re.sub(r"[^A-Za-z0-9.]+", "_", self.label).strip("_")


# xilight's default: what `xilight render SCENE` does.
DEFAULT = Point("soft", "probes")


@dataclass(frozen=True)
class Region:
    """Pixels whose primary hit lies at or beyond the plane position[axis] = offset (visibility.beyond)."""
    name: str
    axis: int
    offset: float
    words: str  # what it is, for the report


# two_rooms' middle wall runs from x = 4.0 to 4.08 (scripts/make_gi_scenes.py); the unlit room lies beyond.
DARK_ROOM = Region("dark_room", 0, 4.08, "the unlit room, behind the wall (primary hit at x >= 4.08)")
# leak_sun_hatch's room B, behind a partition 0.5% of the building thick (scripts/make_leak_scenes.py's x_b).
LEAK_ROOM = Region("dark_room", 0, 4.02075, "room B, behind the partition (primary hit at x >= 4.02075)")


@dataclass(frozen=True)
class SceneSpec:
    name: str
    path: str  # relative to the repository
    size: int  # square images
    reference_spp: dict[str, int]  # by reference name, in total (two halves, each a square)
    mitsuba_spp: dict[str, tuple[int, ...]]  # Mitsuba's own curve, by reference name (squares)
    points: tuple[Point, ...]
    sky: tuple[float, float, float] = _NO_SKY  # xilight's --sky; the global reference's constant emitter
    region: Region | None = None  # a region whose mean radiance is compared with the truth's
    strip: tuple[Point, ...] = ()  # points whose images are kept for the thesis's strips
    thesis: bool = False  # the Cornell box: Table 4.2 and the thesis's analysis

    def file(self) -> Path:
        return xilight_runner.REPO_ROOT / self.path

    def reference_spec(self, name: str) -> references.ReferenceSpec:
        """Global illumination gets the scene's sky; direct light only has none (the sky is indirect light)."""
        return references.ReferenceSpec(self.size, self.size, self.reference_spp[name], REFERENCE_NAMES[name],
                                        sky=self.sky if name == "global" else _NO_SKY)

    @property
    def kept(self) -> tuple[Point, ...]:
        """Points whose images are kept: the strips', the default and the hard constant baselines."""
        baselines = tuple(p for p in self.points if p.technique == "hard" and p.indirect == "constant")
        return tuple(dict.fromkeys(self.strip + (DEFAULT,) + baselines))


@dataclass(frozen=True)
class Config:
    name: str
    scenes: tuple[SceneSpec, ...]
    rounds: int  # passes over every scene's points for timing
    repeats: dict[int, int]  # frames per round of a constant or none point, by N (phong and hard: by N = 0)
    gi_repeats: int  # frames per round of a probes point
    clean_tree: bool  # refuse to run on a tree with changes: the results record a commit

    def repeat(self, point: Point) -> int:
        if point.indirect == "probes":
            return self.gi_repeats
        return self.repeats[point.samples or 0]


def thesis_grid(radii: tuple[float, ...]) -> tuple[Point, ...]:
    """Table 4.2's grid with the constant ambient: phong, hard per shadow map, seed per N, map and radius."""
    points = [Point("phong")] + [Point("hard", shadow_map=s) for s in THESIS_SHADOW_MAPS]
    points += [Point("seed", samples=n, shadow_map=s, radius=r) for r in radii for s in THESIS_SHADOW_MAPS
               for n in THESIS_SAMPLES]
    return tuple(points)


def gi_grid(probes=(64, 216, 1000), rays=(64, 256), tolerances=(0.05, 0.005)) -> tuple[Point, ...]:
    """The default, then one probe option at a time around it (the default's values are left out: they are
    the default point), and seed's shadows with the probes."""
    points = [DEFAULT]
    points += [Point(DEFAULT.technique, "probes", extra=("--probes", str(n))) for n in probes]
    points += [Point(DEFAULT.technique, "probes", extra=("--probe-rays", str(n))) for n in rays]
    points += [Point(DEFAULT.technique, "probes", extra=("--gi-tolerance", f"{t:g}")) for t in tolerances]
    points.append(Point("seed", "probes"))
    return tuple(points)


BASELINES = (Point("phong"), Point("hard"), Point("seed"))  # the thesis's techniques, xilight's defaults
# Shadows as the lights cast them: soft (the default 16 and 36 light samples) beside the usual
# filtering baselines, PCF 3x3 and 5x5 and PCSS, each with the constant ambient and its direct-only render.
SHADOWS = (Point("soft"), Point("soft", extra=("--light-samples", "36")), Point("pcf"),
           Point("pcf", extra=("--pcf-size", "5")), Point("pcss"))

CORNELL_SPP = {"global": 800, "direct": 800}
GI_SPP = {"global": 1152, "direct": 288}
CURVE = (1, 4, 9, 16, 36, 64)  # Mitsuba's samples per pixel (squares), at most 1/8 of the reference's
GI_CURVE = {"global": CURVE, "direct": (1, 4, 9, 16, 36)}

# The benchmark: the Cornell box with Table 4.2's grid at 800 x 800 (radii around the thesis's 30), and
# the scenes for the indirect light at 512 x 512.
FULL = Config(
    name="full",
    scenes=(
        SceneSpec("cornell_box", "scenes/cornell_box.gltf", 800, CORNELL_SPP, {"global": CURVE, "direct": CURVE},
                  thesis_grid((15.0, 30.0, 60.0)) + SHADOWS + gi_grid(),
                  strip=(Point("phong"), Point("hard", shadow_map=2048), Point("seed", samples=36, shadow_map=2048,
                                                                               radius=30.0),
                         Point("seed", samples=2592, shadow_map=2048, radius=30.0),
                         Point("seed", samples=648, shadow_map=2048, radius=60.0)),
                  thesis=True),
        SceneSpec("cornell_variant", "scenes/gi/cornell_variant.gltf", 512, GI_SPP, GI_CURVE,
                  BASELINES + SHADOWS + gi_grid()),
        SceneSpec("sun_room", "scenes/gi/sun_room.gltf", 512, GI_SPP, GI_CURVE, BASELINES + SHADOWS + gi_grid()),
        SceneSpec("open_sky", "scenes/gi/open_sky.gltf", 512, GI_SPP, GI_CURVE, BASELINES + SHADOWS + gi_grid(),
                  sky=OPEN_SKY),
        SceneSpec("two_rooms", "scenes/gi/two_rooms.gltf", 512, GI_SPP, GI_CURVE, BASELINES + SHADOWS + gi_grid(),
                  region=DARK_ROOM),
        SceneSpec("leak_sun_hatch", "scenes/leak/leak_sun_8x3x5_hatch_t0.5pct.gltf", 512, GI_SPP, GI_CURVE,
                  BASELINES + SHADOWS + gi_grid(), region=LEAK_ROOM),
    ),
    rounds=3,
    repeats={0: 3, 36: 3, 72: 3, 162: 3, 648: 1, 2592: 1},
    gi_repeats=3,
    clean_tree=True,
)

# CI: the same pipeline on two scenes at 64 and 48 pixels, so that it cannot rot; not a measurement. The
# Cornell box keeps the thesis's analysis going (phong, hard and seed with their direct-only renders) and
# gets the default; two_rooms the dark room, a probe option and seed with probes. The curves reach 9 spp,
# so that Mitsuba at 8 spp is interpolated, not extrapolated.
CI = Config(
    name="ci",
    scenes=(
        SceneSpec("cornell_box", "scenes/cornell_box.gltf", 64, {"global": 32, "direct": 32},
                  {"global": (1, 4, 9), "direct": (1, 4)},
                  (Point("phong"), Point("hard", shadow_map=512), Point("seed", samples=36, shadow_map=512,
                                                                        radius=30.0), DEFAULT),
                  strip=(Point("phong"), Point("hard", shadow_map=512),
                         Point("seed", samples=36, shadow_map=512, radius=30.0)), thesis=True),
        SceneSpec("two_rooms", "scenes/gi/two_rooms.gltf", 48, {"global": 32, "direct": 8},
                  {"global": (1, 4, 9), "direct": (1, 4)},
                  (Point("hard"), DEFAULT, Point(DEFAULT.technique, "probes", extra=("--probes", "64")),
                   Point("seed", "probes")),
                  region=DARK_ROOM),
    ),
    rounds=2,
    repeats={0: 1, 36: 1},
    gi_repeats=1,
    clean_tree=False,
)
PRESETS = {c.name: c for c in (FULL, CI)}


def _git(*args: str) -> str:
    command = ["git", "-C", str(xilight_runner.REPO_ROOT), *args]
    try:
        return subprocess.run(command, capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def tree_changes(root: Path = xilight_runner.REPO_ROOT) -> list[str]:
    """What ``git status`` lists in ``root``: changed, staged and untracked (not ignored) files, as
    'XY path'; empty for a clean tree. Not being a git checkout is a change too: nothing names the tree."""
    try:
        done = subprocess.run(["git", "-C", str(root), "status", "--porcelain"], capture_output=True, text=True,
                              check=True)
    except (OSError, subprocess.CalledProcessError) as e:
        return [f"?? (not a git checkout: {e})"]
    return [line for line in done.stdout.splitlines() if line.strip()]


class DirtyTree(RuntimeError):
    """The preset records a commit, and the tree is not that commit."""


def require_clean_tree(config: Config, root: Path = xilight_runner.REPO_ROOT) -> None:
    """Raises DirtyTree, saying what to do, when ``config`` records its results and ``root`` has changes."""
    if not config.clean_tree:
        return
    changes = tree_changes(root)
    if changes:
        shown = "\n".join(f"  {c}" for c in changes[:10]) + (f"\n  ... and {len(changes) - 10} more"
                                                             if len(changes) > 10 else "")
        raise DirtyTree(f"the {config.name} preset records the commit it measured, and {root} has "
                        f"{len(changes)} uncommitted change(s):\n{shown}\n"
                        "Commit them (or stash them: git stash -u) and run it again; the ci preset runs on any tree.")


def machine_info() -> dict:
    mitsuba_scene.import_mitsuba()  # which LLVM Dr.Jit uses is settled on import
    import drjit
    import mitsuba

    cpu = next((line.split(":", 1)[1].strip() for line in Path("/proc/cpuinfo").read_text().splitlines()
                if line.startswith("model name")), platform.processor())
    dirty = tree_changes()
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
        "clean": not dirty,
    }


def _changed_since(machine: dict) -> list[str]:
    """What changed in the tree while the sweep ran (it was measured as it was at the start); warns."""
    changes = tree_changes()
    head = _git("rev-parse", "--short", "HEAD")
    if head != machine["commit"].split("+", 1)[0]:
        changes = [f"HEAD moved from {machine['commit']} to {head}", *changes]
    if machine["clean"] and changes:
        print("sweep: warning: the tree changed while the sweep ran; the results describe it as it was at the "
              f"start ({machine['commit']}):\n" + "\n".join(f"  {c}" for c in changes[:10]), file=sys.stderr)
    return changes if machine["clean"] else []


def _binary_info(exe: Path) -> dict:
    """Which binary was measured: the tree's commit alone does not say when it was built."""
    path = exe.resolve()
    shown = path.relative_to(xilight_runner.REPO_ROOT) if path.is_relative_to(xilight_runner.REPO_ROOT) else path
    return {"path": str(shown), "sha256": hashlib.sha256(path.read_bytes()).hexdigest(),
            "modified": datetime.fromtimestamp(path.stat().st_mtime, UTC).isoformat(timespec="seconds")}


def _image_name(point: Point, reference: str) -> str:
    return f"{point.file_name}_{reference}.exr"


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


@dataclass
class _Scene:
    """A scene while the sweep runs: its references, masks and rows."""
    spec: SceneSpec
    scene: gltf.Scene
    out: Path
    refs: dict[str, references.Reference] = field(default_factory=dict)
    masks: dict[str, np.ndarray] = field(default_factory=dict)
    region: np.ndarray | None = None
    rows: list[dict] = field(default_factory=list)
    curve: list[dict] = field(default_factory=list)
    seconds: dict[str, float] = field(default_factory=dict)  # wall time of the sweep's steps on this scene


def _region_metrics(image: np.ndarray, ref: np.ndarray, region: np.ndarray | None) -> dict[str, float]:
    if region is None:
        return {}
    return {f"region_{k}": v for k, v in metrics.region_ratio(image, ref, region).items()}


def _mitsuba_curve(s: _Scene, name: str, progress: tqdm) -> list[dict]:
    """Mitsuba's time and error at increasing sample counts; seeds differ from the reference's.
    The first render compiles the kernels and is not timed; counts up to 16 are timed three times."""
    spec = s.spec.reference_spec(name)
    mi_scene = mitsuba_scene.load(s.scene, spec.width, spec.height, spec.max_depth, sky=spec.sky)
    mitsuba_scene.render(mi_scene, 1, 999)
    rows = []
    ref = s.refs[name].image
    for k, spp in enumerate(s.spec.mitsuba_spp[name]):
        runs = [mitsuba_scene.render(mi_scene, spp, 100 + 10 * k + i) for i in range(3 if spp <= 16 else 1)]
        seconds = sorted(r[1] for r in runs)
        rows.append({"scene": s.spec.name, "reference": name, "spp": spp, "ms": 1000.0 * seconds[len(seconds) // 2],
                     "runs": len(runs), **metrics.evaluate(runs[0][0], ref, s.masks),
                     **_region_metrics(runs[0][0], ref, s.region)})
        progress.update(1)
    return rows


def _prepare(spec: SceneSpec, out: Path, cache: Path, progress: tqdm) -> _Scene:
    """The references (rendered or from the cache), the masks and the region of one scene."""
    s = _Scene(spec, gltf.load(spec.file()), out / spec.name)
    for name in REFERENCE_NAMES:
        progress.set_postfix_str(f"{spec.name}: reference {name}, {spec.reference_spp[name]} spp")
        s.refs[name] = references.reference(s.scene, spec.reference_spec(name), cache)
        mitsuba_scene.write_exr(s.out / "images" / f"reference_{name}.exr", s.refs[name].image)
        progress.update(1)
    geometry = visibility.pixel_geometry(
        s.scene, mitsuba_scene.load(s.scene, spec.size, spec.size, references.DIRECT_ONLY), spec.size, spec.size)
    masks = visibility.evaluation_masks(geometry, s.scene)
    # A mask a scene does not have (a sun casts no penumbra) is left out rather than measured empty.
    s.masks = {"all": np.ones((spec.size, spec.size), bool), **{k: m for k, m in masks.items() if m.any()}}
    saved = dict(s.masks)
    if spec.region is not None:
        s.region = visibility.beyond(geometry, s.scene, spec.region.axis, spec.region.offset)
        saved[spec.region.name] = s.region
    # The shadow mask goes into the strips even where it is empty.
    np.savez_compressed(s.out / "masks.npz", **{**saved, "shadow": masks["shadow"]})
    return s


def _first_round(s: _Scene, config: Config, point: Point, exe: Path) -> dict:
    """Renders a point, timed, against global illumination (and its direct-only companion); its row."""
    spec = s.spec
    start = time.perf_counter()
    timed = xilight_runner.render(spec.file(), point.settings(sky=spec.sky), spec.size, spec.size,
                                  config.repeat(point), exe)
    wall = time.perf_counter() - start
    used = timed.stats["settings"]
    row = {"scene": spec.name, "label": point.label, "technique": point.technique, "indirect": point.indirect,
           "samples": point.samples, "shadow_map": point.shadow_map, "radius": point.radius,
           "extra": " ".join(point.extra), "default": point == DEFAULT,
           "shadow_map_used": used["shadow_map"], "samples_used": used["samples"], "radius_used": used["radius"],
           "ambient": used["ambient"], "_stats": [timed.stats], "_load": [os.getloadavg()[0]], "_wall": [wall]}
    row.update({f"global_{k}": v for k, v in metrics.evaluate(timed.image, s.refs["global"].image, s.masks).items()})
    row.update({f"global_{k}": v for k, v in _region_metrics(timed.image, s.refs["global"].image, s.region).items()})
    keep = point in spec.kept
    if keep:
        mitsuba_scene.write_exr(s.out / "images" / _image_name(point, "global"), timed.image)
    if point.direct_companion:
        start = time.perf_counter()
        direct = xilight_runner.render(spec.file(), point.settings("none"), spec.size, spec.size, 1, exe)
        row["direct_render_s"] = time.perf_counter() - start
        row.update({f"direct_{k}": v for k, v in metrics.evaluate(direct.image, s.refs["direct"].image,
                                                                  s.masks).items()})
        if keep:
            mitsuba_scene.write_exr(s.out / "images" / _image_name(point, "direct"), direct.image)
    return row


def _passes(pass_ms: dict[str, float]) -> dict[str, float]:
    """Per pass; the probe updates' passes (gi_check_1, gi_relight_1, ...) summed over the updates."""
    result: dict[str, float] = {}
    for name, ms in pass_ms.items():
        kind = re.sub(r"_\d+$", "", name) if name.startswith("gi_") else name
        result[kind] = result.get(kind, 0.0) + ms
    return result


def _summarize(row: dict) -> list[float]:
    """Medians over the rounds into the row; returns all its frame times."""
    stats, load, wall = row.pop("_stats"), row.pop("_load"), row.pop("_wall")
    frames = [ms for s in stats for ms in s["frame_ms"]]
    row["render_s"] = float(sum(wall))  # wall time of its timed renders, process start to exit, all rounds
    row["frames"] = len(frames)
    row["ms"] = float(np.median(frames))
    row["load"] = float(np.mean(load))
    passes = [_passes(s["pass_ms"]) for s in stats]
    for name in passes[0]:
        row[f"pass_ms_{name}"] = float(np.median([p.get(name, 0.0) for p in passes]))
    gi = stats[0].get("gi")
    if gi:
        for key in ("probes", "active_probes", "relocated_probes", "rays_per_probe", "updates", "max_updates",
                    "converged", "tolerance", "last_change"):
            if key in gi:
                row[f"gi_{key}"] = gi[key]
        row["gi_probe_counts"] = "x".join(str(n) for n in gi.get("probe_counts", []))
        row["gi_capture_ms"] = float(np.median([s["gi"]["capture_ms"] for s in stats]))
        row["gi_gpu_ms"] = float(np.median([s["gi"]["gpu_ms"] for s in stats]))
        if len({(s["gi"]["updates"], s["gi"]["converged"]) for s in stats}) > 1:
            row["gi_updates_varied"] = True  # the same settings must converge the same way every run
    # A still image: everything the frame does, plus the one-time capture of the probes (CPU).
    row["still_ms"] = row["ms"] + row.get("gi_capture_ms", 0.0)
    return frames


def run(config: Config, out: Path, xilight: Path | None = None, cache: Path = references.DEFAULT_CACHE,
        command: str | None = None, only: list[str] | None = None) -> dict:
    """Runs the sweep (of the scenes named in ``only``, else all) and writes ``sweep.json``,
    ``sweep.csv``, ``mitsuba.csv`` and per scene its kept images and masks into ``out``."""
    require_clean_tree(config)
    started = time.time()
    machine = machine_info()  # the tree as it was checked: what was built and is measured
    specs = [s for s in config.scenes if only is None or s.name in only]
    if only is not None and len(specs) != len(set(only)):
        known = ", ".join(s.name for s in config.scenes)
        raise ValueError(f"unknown scene in {only}: the {config.name} preset has {known}")
    out.mkdir(parents=True, exist_ok=True)
    exe = xilight_runner.binary(xilight)
    steps = sum(2 + config.rounds * len(s.points) + sum(len(v) for v in s.mitsuba_spp.values()) for s in specs)
    progress = tqdm(total=steps, desc=f"sweep {config.name}", unit="step", file=sys.stderr, dynamic_ncols=True)

    scenes = []
    for spec in specs:
        start = time.time()
        scenes.append(_prepare(spec, out, cache, progress))
        scenes[-1].seconds["prepare"] = time.time() - start
    device = {}
    for s in scenes:
        start = time.time()
        for point in s.spec.points:
            progress.set_postfix_str(f"{s.spec.name}: {point.label}, round 1")
            s.rows.append(_first_round(s, config, point, exe))
            device = s.rows[-1]["_stats"][0]["device"]
            progress.update(1)
        s.seconds["first_round"] = time.time() - start
    for k in range(1, config.rounds):
        for s in scenes:
            for point, row in zip(s.spec.points, s.rows, strict=True):
                progress.set_postfix_str(f"{s.spec.name}: {point.label}, round {k + 1}")
                row["_load"].append(os.getloadavg()[0])
                start = time.perf_counter()
                timed = xilight_runner.render(s.spec.file(), point.settings(sky=s.spec.sky), s.spec.size,
                                              s.spec.size, config.repeat(point), exe)
                row["_wall"].append(time.perf_counter() - start)
                row["_stats"].append(timed.stats)
                progress.update(1)
    frames = {s.spec.name: {row["label"]: _summarize(row) for row in s.rows} for s in scenes}

    for s in scenes:
        start = time.time()
        for name in REFERENCE_NAMES:
            progress.set_postfix_str(f"{s.spec.name}: mitsuba {name}")
            s.curve += _mitsuba_curve(s, name, progress)
        s.seconds["mitsuba"] = time.time() - start
    progress.close()

    result = {
        "format": FORMAT,
        "config": {"name": config.name, "rounds": config.rounds, "repeats": config.repeats,
                   "gi_repeats": config.gi_repeats, "clean_tree": config.clean_tree},
        "command": command or shlex.join(sys.argv),
        "machine": {**machine, "changes_during_run": _changed_since(machine)},
        "device": device,
        "xilight": _binary_info(exe),
        "scenes": [_scene_result(s, frames[s.spec.name]) for s in scenes],
        "seconds": time.time() - started,
    }
    (out / "sweep.json").write_text(json.dumps(result, indent=2) + "\n")
    _write_csv(out / "sweep.csv", [r for s in scenes for r in s.rows], result)
    _write_csv(out / "mitsuba.csv", [r for s in scenes for r in s.curve], result)
    return result


def _scene_result(s: _Scene, frames: dict[str, list[float]]) -> dict:
    spec = s.spec
    return {
        "name": spec.name,
        "path": spec.path,
        "size": spec.size,
        "sky": list(spec.sky),
        "thesis": spec.thesis,
        "region": asdict(spec.region) if spec.region else None,
        "mask_pixels": {"total": spec.size * spec.size, **{k: int(m.sum()) for k, m in s.masks.items()},
                        **({spec.region.name: int(s.region.sum())} if spec.region else {})},
        "references": {name: {"spp": r.spec.spp, "max_depth": r.spec.max_depth, "sky": list(r.spec.sky),
                              "seconds": r.seconds, "from_cache": r.from_cache,
                              "noise": _noise(r, s.masks)} for name, r in s.refs.items()},
        "points": s.rows,
        "frame_ms": frames,
        "mitsuba": s.curve,
        "images": {p.label: {r: _image_name(p, r) for r in REFERENCE_NAMES
                             if r == "global" or p.direct_companion} for p in spec.kept},
        "strip": [p.label for p in spec.strip],
        "seconds": {**s.seconds, "renders": sum(r["render_s"] + r.get("direct_render_s", 0.0) for r in s.rows)},
    }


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
