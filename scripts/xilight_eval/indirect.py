"""Reading one scene's results for the indirect light: the default, its baselines, the GI grid's axes,
Mitsuba at 8 samples per pixel, and the targets the default is held to.

The targets, as the report states them:
- accuracy: the default's whole-image mean FLIP (mask ``all``) against the global-illumination
  reference is at most Mitsuba's at 8 spp on the same scene. Mitsuba's sampler needs square counts,
  so 8 spp is interpolated on the log-log curve of FLIP against spp between 4 and 9 spp (the verdict
  uses it); the measured 9 spp, a stricter bar, is given beside it;
- cost: a converged still image (the frame with all its probe updates, plus the one-time capture of
  the probes on the CPU) costs at most 3x the frame of ``hard`` with the constant ambient and the
  same shadow map, timed in the same run;
- a scene's region (two_rooms' unlit room, leak_sun_hatch's room B) gets within 25% of the truth's mean radiance.

Everything works on a scene of sweep.json (``sweep._scene_result``): plain dicts.
"""

from __future__ import annotations

from dataclasses import dataclass

from . import compare

TARGET_SPP = 8  # Mitsuba's samples per pixel the default's FLIP is held to
TARGET_COST = 3.0  # most still-image cost, in frames of hard with the constant ambient
TARGET_REGION = 0.25  # most relative difference of a region's mean radiance from the truth's
METRIC = "flip_all"  # whole image, no mask


def default(scene: dict) -> dict | None:
    return next((p for p in scene["points"] if p.get("default")), None)


def probe_points(scene: dict) -> list[dict]:
    return [p for p in scene["points"] if p["indirect"] == "probes"]


def baseline(scene: dict, technique: str) -> dict | None:
    """The constant-ambient point of ``technique`` closest to xilight's defaults: the default's shadow map,
    samples and radius (on the Cornell box the thesis's grid has several; elsewhere there is one)."""
    ref = default(scene)
    found = [p for p in scene["points"] if p["technique"] == technique and p["indirect"] == "constant"
             and not p["extra"]]
    if ref is not None and technique != "phong":
        found = [p for p in found if p["shadow_map_used"] == ref["shadow_map_used"]] or found
    if not found:
        return None
    if ref is None or technique != "seed":
        return found[0]
    return min(found, key=lambda p: (p["samples_used"] != ref["samples_used"],
                                     abs(p["radius_used"] - ref["radius_used"])))


def baselines(scene: dict) -> list[dict]:
    return [p for p in (baseline(scene, t) for t in ("phong", "hard", "seed")) if p is not None]


def shadow_points(scene: dict) -> list[dict]:
    """The constant-ambient points of the shadowing techniques beyond the thesis's (soft, pcf, pcss)."""
    return [p for p in scene["points"] if p["technique"] in ("soft", "pcf", "pcss") and p["indirect"] == "constant"]


def compared(scene: dict) -> list[dict]:
    """The points the scene's indirect-light table and plot show: the baselines and every probes point."""
    return baselines(scene) + probe_points(scene)


def curve(scene: dict, reference: str = "global") -> list[dict]:
    return sorted((m for m in scene["mitsuba"] if m["reference"] == reference), key=lambda m: m["spp"])


@dataclass(frozen=True)
class Threshold:
    spp: int
    value: float  # Mitsuba's error at ``spp``, interpolated on the log-log curve
    extrapolated: bool  # ``spp`` lies outside the measured counts
    below: int  # the measured counts either side of it (equal to it where measured)
    above: int
    at_above: float  # the measured error at ``above``


def mitsuba_threshold(scene: dict, metric: str = METRIC, spp: int = TARGET_SPP) -> Threshold:
    rows = curve(scene)
    counts = [m["spp"] for m in rows]
    value = compare.at_samples(counts, [m[metric] for m in rows], spp)
    below = max((n for n in counts if n <= spp), default=counts[0])
    above = min((n for n in counts if n >= spp), default=counts[-1])
    at_above = next(m[metric] for m in rows if m["spp"] == above)
    return Threshold(spp, value.value, value.extrapolated, below, above, at_above)


def front(scene: dict, metric: str = METRIC) -> list[dict]:
    """The Pareto front of the compared points on still-image time against ``metric``, with error
    differences below the reference's own error counted as ties."""
    points = compared(scene)
    noise = scene["references"]["global"]["noise"][metric]
    return [points[i] for i in compare.pareto_front([p["still_ms"] for p in points],
                                                    [p[f"global_{metric}"] for p in points], noise)]


def axes(scene: dict) -> dict[str, list[dict]]:
    """By probe option: the default and the hard-probes points that set only that option, by the value used."""
    from .sweep import GI_OPTIONS

    ref = default(scene)
    result = {}
    for option, (_, key, _) in GI_OPTIONS.items():
        found = [p for p in probe_points(scene) if p["technique"] == "hard" and p["extra"].split()[:1] == [option]
                 and len(p["extra"].split()) == 2]
        if found:
            result[option] = sorted(found + ([ref] if ref else []), key=lambda p: p[f"gi_{key}"])
    return result


@dataclass(frozen=True)
class Verdicts:
    flip: float | None = None  # the default's whole-image FLIP
    threshold: Threshold | None = None
    flip_ok: bool | None = None  # at most Mitsuba at 8 spp (interpolated)
    flip_ok_above: bool | None = None  # at most Mitsuba at the measured count above (9)
    hard: dict | None = None  # the cost baseline
    cost: float | None = None  # still ms / hard ms
    cost_ok: bool | None = None
    region: float | None = None  # the default's region mean / the truth's
    region_ok: bool | None = None


def verdicts(scene: dict) -> Verdicts:
    ref = default(scene)
    if ref is None:
        return Verdicts()
    flip = ref[f"global_{METRIC}"]
    threshold = mitsuba_threshold(scene) if len(curve(scene)) >= 2 else None
    hard = baseline(scene, "hard")
    cost = ref["still_ms"] / hard["ms"] if hard else None
    region = ref.get("global_region_ratio")
    return Verdicts(
        flip, threshold, flip <= threshold.value if threshold else None,
        flip <= threshold.at_above if threshold else None, hard, cost,
        cost <= TARGET_COST if cost is not None else None, region,
        abs(region - 1.0) <= TARGET_REGION if region is not None else None)
