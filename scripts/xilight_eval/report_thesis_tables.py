"""The tables of the thesis's Cornell-box analysis, and the measures they share with its findings.

Table 4.2 next to the thesis's frame rates, the references' own noise, the errors by region, the
Pareto fronts, the comparison with Mitsuba at equal time and equal error, the cost per hemisphere
sample and the error by radius, all read from a thesis view (report_thesis.thesis_view). Only
Table 4.2's frame rates are typed in, and they are the thesis's.
"""

from __future__ import annotations

import statistics

import numpy as np

from . import compare
from .report_format import _by, _extrapolated, _f, _ms, _signed, _span, _table
from .sweep import THESIS_SHADOW_MAPS


# Table 4.2 of the thesis (fps on a GeForce GT 630M, 800 x 800, r = 30), by N and shadow-map size.
THESIS_FPS = {2592: (0.87, 0.7, 0.5), 648: (3.38, 3, 2.2), 162: (13, 12, 9), 72: (30, 26, 19), 36: (44, 39, 29)}
MASK_WORDS = {"image": "whole image", "lit": "fully lit", "shadow": "shadow (umbra + penumbra)", "umbra": "umbra",
              "penumbra": "penumbra", "away": "facing away from the light"}


def _references(result: dict) -> str:
    points = result["points"]
    rows = []
    for name, info in result["references"].items():
        for metric in ("rmse", "relmse", "flip"):
            for mask in ("image", "shadow"):
                key = f"{metric}_{mask}"
                smallest = min(p[f"{name}_{key}"] for p in points)
                noise = info["noise"][key]
                rows.append([name, f"{metric} ({MASK_WORDS[mask]})", _f(noise), _f(smallest),
                             f"{noise / smallest:.1%}"])
    return _table(["reference", "metric", "reference's own error", "smallest error of any xilight point",
                   "ratio"], rows)


def _table_4_2(result: dict) -> str:
    points = result["points"]
    sizes = sorted({p["shadow_map"] for p in points if p["technique"] == "seed"})
    header = ["N"]
    for s in sizes:
        header += [f"{s}²: thesis fps", "ms", "RMSE GI", "FLIP GI", "RMSE direct, shadow"]
    def cells(found: list[dict]) -> list[str]:
        if not found:
            return ["", "", "", ""]  # a reduced sweep leaves out part of the grid
        p = found[0]
        return [_ms(p["ms"]), _f(p["global_rmse_image"]), _f(p["global_flip_image"]), _f(p["direct_rmse_shadow"])]

    rows = []
    for n in sorted(THESIS_FPS, reverse=True):
        row = [str(n)]
        for s in sizes:
            fps = THESIS_FPS[n][THESIS_SHADOW_MAPS.index(s)] if s in THESIS_SHADOW_MAPS else None
            row += [_f(fps) if fps else ""] + cells(_by(points, technique="seed", samples=n, shadow_map=s,
                                                        radius=30.0))
        rows.append(row)
    for technique in ("hard", "phong"):
        row = [technique]
        for s in sizes:
            found = _by(points, technique="phong") if technique == "phong" else _by(points, technique="hard",
                                                                                       shadow_map=s)
            row += [""] + cells(found)
        rows.append(row)
    return _table(header, rows)


def _quartiles(result: dict, label: str) -> tuple[float, float]:
    return tuple(float(q) for q in np.percentile(result["frame_ms"][label], [25, 75]))


def _spread(result: dict) -> float:
    """The median over points of the interquartile range of their frame times, relative to the median."""
    timed = [p for p in result["points"] if p["frames"] >= 4] or [p for p in result["points"] if p["frames"] >= 2]
    return float(np.median([(lambda q: (q[1] - q[0]) / p["ms"])(_quartiles(result, p["label"])) for p in timed]))


def _all_points(result: dict) -> str:
    rows = [[p["label"], str(p["frames"]), _ms(p["ms"]),
             "-".join(_ms(q) for q in _quartiles(result, p["label"])), f"{p['load']:.1f}"] +
            [_f(p[f"global_{k}"]) for k in ("rmse_image", "flip_image", "rmse_umbra", "rmse_penumbra")] +
            [_f(p[f"direct_{k}"]) for k in ("rmse_shadow", "flip_shadow")] for p in result["points"]]
    return _table(["point", "frames", "ms", "quartiles", "load", "GI: RMSE image", "GI: FLIP image", "GI: RMSE umbra",
                   "GI: RMSE penumbra", "direct: RMSE shadow", "direct: FLIP shadow"], rows)


def _mitsuba_table(result: dict) -> str:
    rows = [[m["reference"], str(m["spp"]), _ms(m["ms"]), _f(m["rmse_image"]), _f(m["flip_image"]),
             _f(m["rmse_shadow"])] for m in result["mitsuba"]]
    return _table(["reference", "spp", "ms (wall, CPU)", "RMSE image", "FLIP image", "RMSE shadow"], rows)


def _brightness(label: str, bias: float) -> str:
    return f"{label} too {'bright' if bias > 0 else 'dark'} ({_signed(bias)})"


def _regions(result: dict, reference: str) -> tuple[str, list[str]]:
    """Per mask: RMSE and bias of phong, hard and seed, and how often seed beats hard with the same map."""
    points = result["points"]
    seeds = _by(points, technique="seed")
    (phong,) = _by(points, technique="phong")
    largest = max(p["shadow_map"] for p in seeds)
    (hard,) = _by(points, technique="hard", shadow_map=largest)
    typical = min(seeds, key=lambda p: (p["samples"], -p["shadow_map"], abs(p["radius"] - 30.0)))
    rows, lines = [], []
    for mask in ("image", "lit", "shadow", "umbra", "penumbra", "away"):
        rmse, bias = f"{reference}_rmse_{mask}", f"{reference}_bias_{mask}"
        versus_hard = [p[rmse] - _by(points, technique="hard", shadow_map=p["shadow_map"])[0][rmse] for p in seeds]
        tolerance = 1e-6 * hard[rmse]
        wins = sum(d < -tolerance for d in versus_hard)
        ties = sum(abs(d) <= tolerance for d in versus_hard)
        best = min(seeds, key=lambda p: p[rmse])
        rows.append([MASK_WORDS[mask], str(result["mask_pixels"][mask]),
                     f"{_f(phong[rmse])} / {_signed(phong[bias])}", f"{_f(hard[rmse])} / {_signed(hard[bias])}",
                     f"{_f(typical[rmse])} / {_signed(typical[bias])}", f"{_f(best[rmse])} ({best['label']})",
                     f"{wins} of {len(seeds)}" + (f" ({ties} equal)" if ties else "")])
        if ties == len(seeds):
            verdict = "gives the same error as `hard` with the same shadow map"
        elif wins == len(seeds):
            verdict = "beats `hard` with the same shadow map at every setting"
        elif wins == 0:
            verdict = "never beats `hard` with the same shadow map"
        else:
            verdict = f"beats `hard` with the same shadow map at {wins} of {len(seeds)} settings"
        lines.append(f"- **{MASK_WORDS[mask]}**: `seed` {verdict} (best {_f(best[rmse])}, `hard` SM{largest} "
                     f"{_f(hard[rmse])}, `phong` {_f(phong[rmse])}); " +
                     ", ".join(_brightness(f"`{p['label']}`", p[bias]) for p in (phong, hard, typical)) + ".")
    table = _table(["region", "pixels", "phong: RMSE / bias", f"hard SM{largest}: RMSE / bias",
                    f"{typical['label']}: RMSE / bias", "best seed: RMSE", "seed beats hard (same map)"], rows)
    return table, lines


def _front(result: dict, reference: str, metric: str) -> list[dict]:
    """The Pareto front, with error differences below the reference's own error counted as ties."""
    points, key = result["points"], f"{reference}_{metric}"
    noise = result["references"][reference]["noise"][metric]
    return [points[i] for i in compare.pareto_front([p["ms"] for p in points], [p[key] for p in points], noise)]


def _fronts(result: dict) -> list[str]:
    lines = []
    for reference, metric in (("global", "rmse_image"), ("global", "flip_image"), ("global", "rmse_shadow"),
                              ("direct", "rmse_shadow"), ("direct", "flip_shadow")):
        front = _front(result, reference, metric)
        lines.append(f"- {reference}, {metric.replace('_', ' ')}: " +
                     ", ".join(f"{p['label']} ({_ms(p['ms'])} ms, {_f(p[f'{reference}_{metric}'])})" for p in front))
    return lines


def _versus_mitsuba(result: dict) -> tuple[str, list[str]]:
    """The table of Pareto points against Mitsuba, and one sentence per (reference, metric) summing it up.

    Beyond Mitsuba's most samples the curve is extended along its last segment (more samples could
    be rendered). Below one sample per pixel it is not: Mitsuba cannot render less, so a technique
    faster than that has no equal-time partner, and one less accurate than that is only bounded."""
    rows, lines = [], []
    for reference, metric in (("global", "rmse_image"), ("global", "flip_image"), ("direct", "rmse_shadow")):
        curve = sorted((m for m in result["mitsuba"] if m["reference"] == reference), key=lambda m: m["spp"])
        times, errors = [m["ms"] for m in curve], [m[metric] for m in curve]
        fastest, roughest = curve[0]["ms"], curve[0][metric]
        what = f"{reference}, {metric.replace('_', ' ')}"
        ratios, speedups = [], []
        for p in _front(result, reference, metric):
            error = p[f"{reference}_{metric}"]
            v = compare.versus(p["ms"], error, times, errors)
            if p["ms"] < fastest:
                equal_time, ratio = f"none: 1 spp takes {_ms(fastest)} ms", "-"
            else:
                equal_time, ratio = _f(v.equal_time_error.value) + _extrapolated(v.equal_time_error), \
                    f"{v.error_ratio:.2f}"
                ratios.append((v.error_ratio, p))
            if error >= roughest:
                equal_error, speedup = f"< {_ms(fastest)} (1 spp: {_f(roughest)})", f"< {fastest / p['ms']:.2g}"
                speedups.append((fastest / p["ms"], p, "at most "))
            else:
                equal_error, speedup = _ms(v.equal_error_time.value) + _extrapolated(v.equal_error_time), \
                    f"{v.speedup:.2g}"
                speedups.append((v.speedup, p, ""))
            rows.append([what, p["label"], _ms(p["ms"]), _f(error), equal_time, ratio, equal_error, speedup])
        sentence = f"- {what}: "
        if ratios:
            ratios.sort(key=lambda r: r[0])
            sentence += (f"at equal time xilight's error is {_span([(f'{r:.2f}x', p) for r, p in ratios])} "
                         "Mitsuba's (below 1: xilight is more accurate); ")
        else:
            sentence += f"every Pareto point is faster than Mitsuba's 1 spp ({_ms(fastest)} ms); "
        speedups.sort(key=lambda r: r[0])
        sentence += (f"to reach xilight's error Mitsuba needs "
                     f"{_span([(f'{bound}{v:.2g}x', p) for v, p, bound in speedups])} xilight's time "
                     "(above 1: xilight is faster).")
        lines.append(sentence)
    table = _table(["reference, metric", "Pareto point", "xilight ms", "xilight error", "Mitsuba error, equal time",
                    "error ratio (xilight / Mitsuba)", "Mitsuba ms, equal error", "speed-up (Mitsuba ms / xilight ms)"],
                   rows)
    return table, lines


def _cost(result: dict) -> list[str]:
    """ms per hemisphere sample: slope of a least-squares line through ms against N, per shadow map at r = 30."""
    lines = []
    for s in sorted({p["shadow_map"] for p in result["points"] if p["technique"] == "seed"}):
        seeds = _by(result["points"], technique="seed", shadow_map=s, radius=30.0)
        if len({p["samples"] for p in seeds}) < 2:
            lines.append(f"SM{s}: not measured (one N only)")
            continue
        slope, intercept = np.polyfit([p["samples"] for p in seeds], [p["ms"] for p in seeds], 1)
        lines.append(f"SM{s}: {_f(slope)} ms per sample per frame (+ {_ms(intercept)} ms)")
    return lines


def _radius(result: dict) -> list[str]:
    seeds = _by(result["points"], technique="seed")
    lines = []
    for key in ("global_rmse_penumbra", "global_rmse_umbra", "direct_rmse_shadow"):
        means = {r: statistics.mean(p[key] for p in seeds if p["radius"] == r)
                 for r in sorted({p["radius"] for p in seeds})}
        lines.append(f"{key.replace('_', ' ')}: " + ", ".join(f"r = {r:g}: {_f(v)}" for r, v in means.items()))
    return lines
