"""Runs ``xilight render`` and reads back its linear EXR and its --stats JSON."""

from __future__ import annotations

import json
import os
import subprocess
import tempfile
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from . import mitsuba_scene

REPO_ROOT = Path(__file__).resolve().parents[2]
DEFAULT_BINARY = REPO_ROOT / "build" / "release" / "engine" / "app" / "xilight"


def binary(explicit: str | Path | None = None) -> Path:
    """The xilight binary: an explicit path, else $XILIGHT, else the release build."""
    path = Path(explicit or os.environ.get("XILIGHT") or DEFAULT_BINARY)
    if not path.is_file():
        raise FileNotFoundError(f"xilight binary not found at {path}: build it (scripts/build.sh release) "
                                "or pass its path (--xilight or XILIGHT)")
    return path


@dataclass(frozen=True)
class Settings:
    technique: str  # phong | hard | seed
    samples: int | None = 36  # None: xilight's default
    radius: float | None = None  # None: xilight's default
    shadow_map: int | None = 2048  # None: xilight's default
    indirect: str | None = None  # probes | constant | none; None: xilight's default (probes)
    ambient: float | None = None  # --indirect constant: None is xilight's scene-derived default
    extra: tuple[str, ...] = ()   # further options, e.g. ("--probes", "216")

    def args(self) -> list[str]:
        args = ["--technique", self.technique]
        if self.samples is not None:
            args += ["--samples", str(self.samples)]
        if self.shadow_map is not None:
            args += ["--shadow-map", str(self.shadow_map)]
        if self.radius is not None:
            args += ["--radius", repr(self.radius)]
        if self.indirect is not None:
            args += ["--indirect", self.indirect]
        if self.ambient is not None:
            args += ["--ambient", repr(self.ambient)]
        return args + list(self.extra)


@dataclass(frozen=True)
class Result:
    image: np.ndarray  # (H, W, 3) float32 linear radiance
    stats: dict


def render(scene: Path, settings: Settings, width: int, height: int, repeat: int = 1,
           xilight: Path | None = None) -> Result:
    """One ``xilight render`` run; timings in ``stats`` are medians over ``repeat`` executions."""
    exe = binary(xilight)
    with tempfile.TemporaryDirectory(prefix="xilight-eval-") as tmp:
        exr, stats = Path(tmp) / "image.exr", Path(tmp) / "stats.json"
        command = [str(exe), "render", str(scene), "-o", str(exr), "--size", f"{width}x{height}",
                   "--repeat", str(repeat), "--stats", str(stats), *settings.args()]
        done = subprocess.run(command, capture_output=True, text=True)
        if done.returncode != 0:
            raise RuntimeError(f"{' '.join(command)} exited {done.returncode}: {done.stderr.strip()}")
        return Result(mitsuba_scene.read_exr(exr), json.loads(stats.read_text()))
