"""docs/results.md from a sweep: the tables, the figures and what they say, all from sweep.json.

The prose that states a finding is computed from the data, so a regenerated
report cannot keep a stale claim: each sentence is built from the numbers it
quotes. Only Table 4.2's frame rates are typed in, and they are the thesis's.
"""

from __future__ import annotations

import statistics
from pathlib import Path

import numpy as np

from . import compare, indirect
from .sweep import THESIS_SHADOW_MAPS

# Table 4.2 of the thesis (fps on a GeForce GT 630M, 800 x 800, r = 30), by N and shadow-map size.
THESIS_FPS = {2592: (0.87, 0.7, 0.5), 648: (3.38, 3, 2.2), 162: (13, 12, 9), 72: (30, 26, 19), 36: (44, 39, 29)}
MASK_WORDS = {"image": "whole image", "lit": "fully lit", "shadow": "shadow (umbra + penumbra)", "umbra": "umbra",
              "penumbra": "penumbra", "away": "facing away from the light"}


def _f(x: float, digits: int = 3) -> str:
    """Significant digits, never scientific notation for the magnitudes in this report."""
    if x == 0 or not np.isfinite(x):
        return f"{x:g}"
    decimals = max(0, digits - 1 - int(np.floor(np.log10(abs(x)))))
    return f"{x:.{decimals}f}"


def _ms(x: float) -> str:
    return f"{x:.0f}" if x >= 100 else _f(x)


def _table(header: list[str], rows: list[list[str]]) -> str:
    lines = ["| " + " | ".join(header) + " |", "|" + "---|" * len(header)]
    lines += ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join(lines)


def _by(points: list[dict], **where) -> list[dict]:
    return [p for p in points if all(p[k] == v for k, v in where.items())]


def _machine(result: dict) -> str:
    m, d = result["machine"], result["device"]
    rows = [
        ["CPU", f"{m['cpu_model']}, {m['cpus']} cores available (`nproc`), {m['memory_gib']} GiB; the sweep ran "
                f"at niceness {m['niceness']}"],
        ["OS", m["os"]],
        ["Vulkan device (xilight)", f"{d['name']}; driver {d['driver']}"],
        ["path tracer", f"Mitsuba {m['mitsuba']} (Dr.Jit {m['drjit']}), variant `{m['mitsuba_variant']}` "
                        f"on the CPU, LLVM `{m['libllvm']}`"],
        ["Python", m["python"]],
        ["commit", f"`{m['commit']}` (the tree the sweep ran on)"],
        ["xilight binary", f"`{result['xilight']['path']}`, built {result['xilight']['modified']}, sha256 "
                           f"`{result['xilight']['sha256'][:16]}`"],
    ]
    return _table(["", ""], rows)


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


def _signed(x: float) -> str:
    return ("+" if x >= 0 else "-") + _f(abs(x), 2)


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


def _span(values: list[tuple[str, dict]]) -> str:
    """'a (point) to b (point)', or 'a (point)' when there is one."""
    words = [f"{v} ({p['label']})" for v, p in (values[0], values[-1])]
    return words[0] if len(values) == 1 else f"{words[0]} to {words[1]}"


def _extrapolated(value: compare.Interpolated) -> str:
    return " (extrapolated)" if value.extrapolated else ""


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


def _count(points: list[dict], key: str, seeds: list[dict]) -> int:
    """How many seed points have a lower ``key`` than hard with the same shadow map."""
    return sum(p[key] < _by(points, technique="hard", shadow_map=p["shadow_map"])[0][key] for p in seeds)


def _shadow_technique_lines(result: dict, hard: dict, best_seed: dict) -> list[str]:
    """soft, pcf and pcss against hard, the best seed and Mitsuba, direct light only, each number quoted."""
    others = [p for p in result["points"] if p["technique"] in ("soft", "pcf", "pcss")]
    direct = {m["spp"]: m for m in result["mitsuba"] if m["reference"] == "direct"}
    if not others or 16 not in direct:
        return []
    best = min(others, key=lambda p: p["direct_rmse_penumbra"])
    m16 = direct[16]
    words = ", ".join(f"{p['label']} {_f(p['direct_rmse_penumbra'])} ({p['ms'] / hard['ms']:.2f}x)" for p in others)
    soft = [p for p in others if p["technique"] == "soft"]
    line = (f"- **Shadows as the light casts them** (direct light only, penumbra RMSE, frame time against `hard`'s): "
            f"{words}; `hard` {_f(hard['direct_rmse_penumbra'])}, the best `seed` "
            f"{_f(best_seed['direct_rmse_penumbra'])}. The best, {best['label']}, has "
            f"{best['direct_rmse_penumbra'] / best_seed['direct_rmse_penumbra']:.2f}x the best `seed`'s.")
    if soft:
        first = soft[0]
        line += (f" `{first['label']}`'s mean FLIP in the image mask is {_f(first['direct_flip_image'])}, Mitsuba's "
                 f"at 16 spp {_f(m16['flip_image'])} in {_ms(m16['ms'])} ms"
                 + (": at most the path tracer's." if first["direct_flip_image"] <= m16["flip_image"] else "."))
    return [line]


def _summary(result: dict) -> list[str]:
    """The findings in a few sentences, each built from the numbers it quotes."""
    points = result["points"]
    seeds = _by(points, technique="seed")
    (phong,) = _by(points, technique="phong")
    largest = max(p["shadow_map"] for p in seeds)
    (hard,) = _by(points, technique="hard", shadow_map=largest)
    n = len(seeds)
    lit_noise = result["references"]["direct"]["noise"]["rmse_lit"]
    lit_same = all(abs(p["global_rmse_lit"] - phong["global_rmse_lit"]) <= 1e-6 * phong["global_rmse_lit"]
                   for p in points)
    lines = [
        f"- **Lit surfaces.** Where the whole light is visible ({result['mask_pixels']['lit']} pixels) "
        + ("every point has the same error" if lit_same else "the points differ little")
        + f": RMSE {_f(phong['global_rmse_lit'])} against global illumination, all of it from the constant "
        f"ambient term, which is too {'bright' if phong['global_bias_lit'] > 0 else 'dark'} there "
        f"(bias {_signed(phong['global_bias_lit'])}). Against the direct-only reference these pixels differ "
        f"by RMSE {_f(phong['direct_rmse_lit'])}, the reference's own noise being {_f(lit_noise)}"
        + (": the direct light is exact." if phong["direct_rmse_lit"] <= 2.0 * lit_noise else "."),
    ]
    regions = ("lit", "shadow", "away")
    worst = max(regions, key=lambda m: phong[f"global_rmse_{m}"])
    lines.append(
        f"- **Surfaces facing away from the light** ({result['mask_pixels']['away']} pixels: the ceiling and the "
        "sides of the blocks turned from it) get no direct light and no shadow test, so every technique shows "
        f"the constant ambient alone there: RMSE {_f(phong['global_rmse_away'])}, bias "
        f"{_signed(phong['global_bias_away'])}, mean FLIP {_f(phong['global_flip_away'])} against global "
        f"illumination" + (", the largest of the three regions (lit, shadow, facing away)." if worst == "away"
                           else "."))
    umbra, penumbra = _count(points, "global_rmse_umbra", seeds), _count(points, "global_rmse_penumbra", seeds)
    best_umbra = min(seeds, key=lambda p: p["global_rmse_umbra"])
    hard_bias, seed_bias = hard["global_bias_umbra"], best_umbra["global_bias_umbra"]
    lines.append(
        f"- **Shadows, against global illumination.** `seed` has a lower RMSE than `hard` (constant ambient "
        f"with a binary shadow) with the same shadow map at {umbra} of {n} settings in the umbra and {penumbra} of "
        f"{n} in the penumbra. In the umbra the bias of `phong` is {_signed(phong['global_bias_umbra'])}, of "
        f"`hard` {_signed(hard_bias)} and of the best `seed` ({best_umbra['label']}) {_signed(seed_bias)}, "
        f"RMSE {_f(best_umbra['global_rmse_umbra'])} against `hard`'s {_f(hard['global_rmse_umbra'])}."
        + (" So the thesis's model wins there through the ambient: the constant ambient is too high in the "
           "shadow, and ξ takes it away." if hard_bias > 0 and abs(seed_bias) < abs(hard_bias) else ""))
    d_umbra, d_penumbra = _count(points, "direct_rmse_umbra", seeds), _count(points, "direct_rmse_penumbra", seeds)
    best_pen = min(seeds, key=lambda p: p["direct_rmse_penumbra"])
    best_dumbra = min(seeds, key=lambda p: p["direct_rmse_umbra"])
    umbra_words = ("worse than `hard` at every setting" if d_umbra == 0 else
                   f"better than `hard` at {d_umbra} of {n} settings")
    lines.append(
        f"- **Shadows alone** (`--indirect none` against direct light only). In the penumbra `seed` is better than "
        f"`hard` at {d_penumbra} of {n} settings (best RMSE {_f(best_pen['direct_rmse_penumbra'])}, "
        f"{best_pen['label']}, against {_f(hard['direct_rmse_penumbra'])})"
        + (": ξ softens the shadow's edge towards the area light's penumbra" if 2 * d_penumbra > n else "")
        + f". In the umbra (`hard` RMSE {_f(hard['direct_rmse_umbra'])}) it is "
        f"{umbra_words}: hemisphere samples that reach out of the shadow "
        f"{'add' if best_dumbra['direct_bias_umbra'] > 0 else 'take away'} direct light there (best "
        f"{_f(best_dumbra['direct_rmse_umbra'])}, bias {_signed(best_dumbra['direct_bias_umbra'])}).")
    lines += _shadow_technique_lines(result, hard, best_pen)
    hards = sorted(_by(points, technique="hard"), key=lambda p: p["shadow_map"])
    shadow_passes = [k for k in hards[0] if k.startswith("pass_ms_") and k not in phong]
    forward_gap = abs(hards[0]["pass_ms_forward"] - phong["pass_ms_forward"]) / phong["pass_ms_forward"]
    lines.append(
        f"- **Cost.** Median frame: `phong` {_ms(phong['ms'])} ms (forward pass "
        f"{_ms(phong['pass_ms_forward'])}); `hard` " + ", ".join(
            f"SM{p['shadow_map']} {_ms(p['ms'])} ms (forward {_ms(p['pass_ms_forward'])}, shadow maps and "
            f"combine {_ms(sum(p[k] for k in shadow_passes))})" for p in hards)
        + f". The forward passes of `phong` and `hard` SM{hards[0]['shadow_map']} differ by {forward_gap:.0%}, "
        + ("less than the frame-time spread (the same shading, plus one shadow-map test)"
           if forward_gap < _spread(result) else "more than the frame-time spread")
        + "; of the shadow work, `combine` takes " + _span(
            [(f"{_ms(p['pass_ms_combine'])} ms", {"label": f"{p['shadow_map']}²"}) for p in hards])
        + " and the two depth passes " + _span(
            [(f"{_ms(p['pass_ms_shadow_back_faces_culled'] + p['pass_ms_shadow_front_faces_culled'])} ms",
              {"label": f"{p['shadow_map']}²"}) for p in hards]) + ".")
    spreads = []
    for sm in sorted({p["shadow_map"] for p in seeds}):
        for r in sorted({p["radius"] for p in seeds}):
            values = [p["direct_rmse_shadow"] for p in _by(seeds, shadow_map=sm, radius=r)]
            spreads.append((max(values) - min(values)) / min(values))
    by_radius = {r: statistics.mean(p["direct_rmse_shadow"] for p in _by(seeds, radius=r))
                 for r in sorted({p["radius"] for p in seeds})}
    lines.append(
        f"- **N and r.** At a fixed shadow map and radius, going from N = {min(p['samples'] for p in seeds)} to "
        f"{max(p['samples'] for p in seeds)} changes the shadow's RMSE (direct) by at most "
        f"{max(spreads):.0%}, while the cost grows with N ({'; '.join(_cost(result))}). The radius matters "
        "more: mean shadow RMSE " + ", ".join(f"{_f(v)} at r = {r:g}" for r, v in by_radius.items()) + ".")
    for reference, metric, words in (("global", "rmse_image", "whole-image RMSE against global illumination"),
                                      ("direct", "rmse_shadow", "shadow RMSE against direct light")):
        front = _front(result, reference, metric)
        lines.append(f"- **Pareto front, {words}**: " + ", ".join(f"`{p['label']}`" for p in front) + ".")
    curve = sorted((m for m in result["mitsuba"] if m["reference"] == "global"), key=lambda m: m["spp"])
    slope = np.polyfit(np.log([m["ms"] for m in curve]), np.log([m["rmse_image"] for m in curve]), 1)[0]
    best = min(points, key=lambda p: p["global_rmse_image"])
    lines.append(
        f"- **Against the path tracer.** Mitsuba's error against global illumination falls as time^{slope:.2f} "
        f"(RMSE {_f(curve[0]['rmse_image'])} at 1 spp in {_ms(curve[0]['ms'])} ms, {_f(curve[-1]['rmse_image'])} at "
        f"{curve[-1]['spp']} spp); xilight's is bias and does not fall with time: its best whole-image RMSE is "
        f"{_f(best['global_rmse_image'])} ({best['label']}) and its best mean FLIP "
        f"{_f(min(p['global_flip_image'] for p in points))}, against Mitsuba's {_f(curve[0]['flip_image'])} at 1 spp. "
        "The equal-time and equal-error ratios are in the table above and summed up here:")
    return lines


def thesis_view(result: dict, scene: dict) -> dict:
    """The thesis scene's results shaped as the thesis's analysis reads them: its constant-ambient points
    (each with its direct-only companion), their references, masks, curve and strip."""
    return {
        "config": {**result["config"], "size": scene["size"]},
        "machine": result["machine"],
        "device": result["device"],
        "scene": scene["path"],
        "mask_pixels": scene["mask_pixels"],
        "references": scene["references"],
        "points": [p for p in scene["points"] if p["indirect"] == "constant"],
        "frame_ms": scene["frame_ms"],
        "mitsuba": scene["mitsuba"],
        "strip": [{"label": label, **scene["images"][label]} for label in scene["strip"]],
    }


def _thesis(view: dict, figures: dict[str, str], heading: str) -> list[str]:
    """The thesis's techniques (Table 4.2's grid, constant ambient) on the Cornell box, as sections."""
    cfg = view["config"]
    seeds = _by(view["points"], technique="seed")
    radii = sorted({p["radius"] for p in seeds})
    samples = sorted({p["samples"] for p in seeds})
    sizes = sorted({p["shadow_map"] for p in seeds})
    versus_table, versus_lines = _versus_mitsuba(view)
    global_table, global_lines = _regions(view, "global")
    direct_table, direct_lines = _regions(view, "direct")
    frames = ", ".join(f"{'phong/hard' if str(n) == '0' else f'N = {n}'}: {cfg['rounds'] * k}"
                       for n, k in cfg["repeats"].items())
    pixels = view["mask_pixels"]
    return [
        f"## {heading}",
        "",
        f"The thesis's three techniques with its constant ambient (`--indirect constant`), on "
        f"`{Path(view['scene']).name}` at {cfg['size']} x {cfg['size']}.",
        "",
        "### What was measured",
        "",
        f"- Points: `phong`; `hard` with shadow maps {', '.join(map(str, sizes))}; `seed` with N in "
        f"{', '.join(map(str, samples))}, the same shadow maps and radius r in {', '.join(f'{r:g}' for r in radii)} "
        "scene units (mm; the thesis used 30, xilight's default is 28): "
        f"{len(view['points'])} points.",
        "- Each point is rendered twice. With the constant ambient (derived from the scene, docs/method.md) it is "
        "timed and compared with the **global-illumination** reference (Mitsuba `path`, unbounded depth). With "
        "`--indirect none` it is compared with the **direct-only** reference (`max_depth` 2): that isolates the "
        "shadows, i.e. how well each technique reproduces the area light's penumbra.",
        f"- Frames per point: {frames} (over {cfg['rounds']} rounds). The last table gives each point's quartiles "
        f"and the 1-minute load average while it was timed ({view['machine']['cpus']} cores): the interquartile "
        f"range is typically {_spread(view):.0%} of the median, so smaller differences in time are not resolved.",
        f"- Masks: **image** {pixels['image']} of {pixels['total']} pixels; **lit** {pixels['lit']}; **shadow** "
        f"{pixels['shadow']} (**umbra** {pixels.get('umbra', 0)}, **penumbra** {pixels.get('penumbra', 0)}); "
        f"**facing away** {pixels.get('away', 0)}.",
        "",
        "### The references and their own noise",
        "",
        "The sample counts were chosen so that the references' noise stays well below the smallest error measured:",
        "",
        _references(view),
        "",
        "### Error against time",
        "",
        f"![error against time, global illumination]({figures['error_vs_ms_global']})",
        "",
        f"![error against time, direct light]({figures['error_vs_ms_direct']})",
        "",
        "Orange rings: the Pareto front of xilight's points (nothing else is both faster and more accurate; "
        "error differences smaller than the reference's own error count as ties, since the reference cannot "
        "tell them apart). "
        "Grey: Mitsuba at increasing samples per pixel. Dotted: the reference's own noise.",
        "",
        "Pareto fronts (point: ms, error):",
        "",
        *_fronts(view),
        "",
        "### Table 4.2, with time and error",
        "",
        "The thesis's frame rates (its OpenGL implementation on a GeForce GT 630M) next to this run's at r = 30. "
        "RMSE GI and FLIP GI: whole image mask, constant ambient, against global illumination. RMSE direct, "
        "shadow: `--indirect none` against the direct-only reference, in the shadow mask.",
        "",
        _table_4_2(view),
        "",
        "Cost per hemisphere sample (least squares over N at r = 30): " + "; ".join(_cost(view)) +
        ". The thesis's GPU needed about 0.44-0.77 ms per sample per frame.",
        "",
        "### Against Mitsuba at equal time and equal error",
        "",
        "For each point on a Pareto front, Mitsuba's error in the same time and Mitsuba's time to the same "
        "error, interpolated on its log-log curve (extrapolated along the end segment outside the measured "
        "sample counts, and marked so).",
        "",
        versus_table,
        "",
        "Mitsuba's curve:",
        "",
        _mitsuba_table(view),
        "",
        "### What the numbers say",
        "",
        *_summary(view),
        *versus_lines,
        "",
        "#### By region",
        "",
        "Against global illumination, with the constant ambient, by region. Bias is the mean of "
        "xilight minus the reference (positive: too bright), in linear radiance:",
        "",
        global_table,
        "",
        *global_lines,
        "",
        "Shadows alone: `--indirect none` against the direct-only reference:",
        "",
        direct_table,
        "",
        *direct_lines,
        "",
        "Mean RMSE of all `seed` points by radius: " + "; ".join(_radius(view)) + ".",
        "",
        "### Images",
        "",
        f"![images against global illumination]({figures['strip_global']})",
        "",
        f"![images against direct light]({figures['strip_direct']})",
        "",
        "Top: Mitsuba's reference and xilight's images (sRGB, reduced to about 200 pixels). Bottom: FLIP error "
        "maps (black: none, yellow: large), computed at full size, and the shadow mask.",
        "",
        "### All points",
        "",
        _all_points(view),
        "",
    ]


def _sky(scene: dict) -> str:
    return "none" if max(scene["sky"]) <= 0.0 else ",".join(f"{c:g}" for c in scene["sky"])


def _verdict(ok: bool | None) -> str:
    return "-" if ok is None else ("**yes**" if ok else "**no**")


def _label(p: dict) -> str:
    return f"`{p['label']}`" + (" (default)" if p.get("default") else "")


def _region_header(region: dict | None) -> list[str]:
    return [f"{region['name'].replace('_', ' ')} / truth"] if region else []


def _errors(row: dict, prefix: str, region: dict | None) -> list[str]:
    """The whole-image errors of a row (xilight's: prefix "global_"; Mitsuba's: none), and its region's ratio."""
    cells = [_f(row[f"{prefix}flip_all"]), _f(row[f"{prefix}flip_image"]), _f(row[f"{prefix}rmse_all"]),
             _signed(row[f"{prefix}bias_all"])]
    return cells + ([_f(row[f"{prefix}region_ratio"])] if region else [])


def _gi_table(scene: dict) -> str:
    region = scene["region"]
    header = ["point", "frames", "ms (frame)", "capture ms (CPU)", "still ms", "updates", "probes (active)", "rays",
              "FLIP all", "FLIP image", "RMSE all", "bias all"] + _region_header(region)
    rows = []
    for p in indirect.compared(scene):
        probes = p["indirect"] == "probes"
        row = [_label(p), str(p["frames"]), _ms(p["ms"]), _ms(p["gi_capture_ms"]) if probes else "-",
               _ms(p["still_ms"]),
               (f"{p['gi_updates']}" + ("" if p.get("gi_converged", True) else " (not converged)")) if probes else "-",
               f"{p['gi_probes']} ({p['gi_active_probes']})" if probes else "-",
               str(p["gi_rays_per_probe"]) if probes else "-", *_errors(p, "global_", region)]
        rows.append(row)
    return _table(header, rows)


def _curve_table(scene: dict) -> str:
    region = scene["region"]
    header = ["Mitsuba spp", "ms (wall, CPU)", "FLIP all", "FLIP image", "RMSE all", "bias all"] + _region_header(region)
    rows = []
    curve = indirect.curve(scene)
    threshold = indirect.mitsuba_threshold(scene) if len(curve) >= 2 else None
    for m in curve:
        if threshold and threshold.below < threshold.spp < m["spp"] and threshold.above == m["spp"]:
            rows.append([f"{threshold.spp} (interpolated)", "", _f(threshold.value), "", "", ""] +
                        ([""] if region else []))
        rows.append([str(m["spp"]), _ms(m["ms"]), *_errors(m, "", region)])
    return _table(header, rows)


_DIRECT_ERRORS = ("flip_all", "flip_image", "rmse_image", "rmse_lit", "rmse_shadow", "rmse_penumbra")


def _direct_table(scene: dict) -> str:
    """Every shadowing technique's direct light (the baselines, soft, pcf, pcss), Mitsuba's direct-only
    curve and the reference's own noise, with the frame time against hard's."""
    hard = indirect.baseline(scene, "hard")
    rows = []
    for p in indirect.baselines(scene) + indirect.shadow_points(scene):
        label = f"`{p['technique']}`" if p in indirect.baselines(scene) else f"`{p['label']}`"
        ratio = f"{p['ms'] / hard['ms']:.2f}" if hard else "-"
        rows.append([label, _ms(p["ms"]), ratio] +
                    [_f(p[f"direct_{k}"]) if f"direct_{k}" in p else "-" for k in _DIRECT_ERRORS])
    for m in indirect.curve(scene, "direct"):
        rows.append([f"Mitsuba {m['spp']} spp", _ms(m["ms"]), "-"] + [_f(m[k]) if k in m else "-" for k in _DIRECT_ERRORS])
    noise = scene["references"]["direct"]["noise"]
    rows.append(["reference's own noise", "", ""] + [_f(noise[k]) if k in noise else "-" for k in _DIRECT_ERRORS])
    return _table(["`--indirect none`", "frame ms", "/ hard", "FLIP all", "FLIP image", "RMSE image", "RMSE lit",
                   "RMSE shadow", "RMSE penumbra"], rows)


def _threshold_words(t: indirect.Threshold) -> str:
    if t.below == t.spp == t.above:
        return f"{_f(t.value)} (measured)"
    how = "extrapolated beyond" if t.extrapolated else "interpolated between"
    return (f"{_f(t.value)} ({how} {t.below} and {t.above} spp on the log-log curve; {_f(t.at_above)} "
            f"at {t.above} spp)")


def _scene_lines(scene: dict) -> list[str]:
    """What one scene's numbers say about the indirect light, each sentence from the numbers it quotes."""
    ref = indirect.default(scene)
    if ref is None:
        return ["- No default point was measured on this scene."]
    v = indirect.verdicts(scene)
    lines = []
    hard = indirect.baseline(scene, "hard")
    sentence = f"- **The default** (`{ref['label']}`): mean FLIP {_f(v.flip)} over the whole image"
    if v.threshold:
        sentence += (f", Mitsuba at {v.threshold.spp} spp {_threshold_words(v.threshold)}: "
                     + ("at most that" if v.flip_ok else "above that")
                     + (f", and {'at most' if v.flip_ok_above else 'above'} the {v.threshold.above} spp value"
                        if v.threshold.above != v.threshold.spp else ""))
    if hard:
        gain = 1.0 - v.flip / hard["global_flip_all"]
        sentence += (f". The constant ambient (`{hard['label']}`) scores {_f(hard['global_flip_all'])}: the probes "
                     f"{'take' if gain >= 0 else 'add'} {abs(gain):.0%} of its FLIP "
                     f"{'away' if gain >= 0 else ''}".rstrip())
    lines.append(sentence + ".")
    if hard:
        lines.append(
            f"- **Cost**: a still image takes {_ms(ref['ms'])} ms of frame ({_ms(ref['gi_gpu_ms'])} ms of it in the "
            f"{ref['gi_updates']} probe updates and their passes) plus {_ms(ref['gi_capture_ms'])} ms of capture, "
            f"{_ms(ref['still_ms'])} ms, against {_ms(hard['ms'])} ms for a `{hard['label']}` frame: "
            f"{v.cost:.2f}x ({'within' if v.cost_ok else 'over'} {indirect.TARGET_COST:g}x).")
    if v.region is not None:
        region = scene["region"]
        truth, mine = ref["global_region_reference_mean"], ref["global_region_mean"]
        constant = f"; with the constant ambient (`{hard['label']}`) {_f(hard['global_region_ratio'])}x" if hard else ""
        lines.append(
            f"- **{region['words'][0].upper() + region['words'][1:]}** ({scene['mask_pixels'][region['name']]} "
            f"pixels): mean radiance {_f(mine)} against the truth's {_f(truth)}, {_f(v.region)}x "
            f"({'within' if v.region_ok else 'outside'} {indirect.TARGET_REGION:.0%}){constant}.")
    for option, points in indirect.axes(scene).items():
        from .sweep import GI_OPTIONS

        word, key, _ = GI_OPTIONS[option]
        values = []
        for p in points:
            used = p[f"gi_{key}"]
            shown = f"{used:g}" if isinstance(used, float) else str(used)
            if key == "probes":
                shown += f" ({p['gi_probe_counts']})"
            values.append(f"{shown}{' (default)' if p.get('default') else ''}: FLIP {_f(p['global_flip_all'])} in "
                          f"{_ms(p['still_ms'])} ms, {p['gi_updates']} updates")
        flips = [p["global_flip_all"] for p in points]
        lines.append(f"- **{word.capitalize()}** (`{option}`): " + "; ".join(values) +
                     f". FLIP spans {_f(min(flips))}-{_f(max(flips))}.")
    seed = next((p for p in indirect.probe_points(scene) if p["technique"] == "seed" and not p["extra"]), None)
    if seed:
        delta = seed["global_flip_all"] - v.flip
        lines.append(f"- **ξ with the probes** (`{seed['label']}`): FLIP {_f(seed['global_flip_all'])}, "
                     f"{'higher' if delta > 0 else 'lower'} than the default's by {_f(abs(delta), 2)}, in "
                     f"{_ms(seed['still_ms'])} ms.")
    curve = indirect.curve(scene)
    front = indirect.front(scene)
    lines.append("- **Pareto front** (still ms, FLIP all): " + ", ".join(
        f"`{p['label']}` ({_ms(p['still_ms'])} ms, {_f(p['global_flip_all'])})" for p in front) + ".")
    if len(curve) >= 2:
        times, errors = [m["ms"] for m in curve], [m["flip_all"] for m in curve]
        at_error = compare.loglog_interpolate(errors, times, v.flip)
        if v.flip >= curve[0]["flip_all"]:
            words = f"Mitsuba's 1 spp is already more accurate ({_f(curve[0]['flip_all'])} in {_ms(curve[0]['ms'])} ms)"
        else:
            words = (f"Mitsuba needs {_ms(at_error.value)} ms{_extrapolated(at_error)} to reach the default's FLIP, "
                     f"{at_error.value / ref['still_ms']:.2g}x its still time (both on this machine's CPU)")
        lines.append(f"- **Against the path tracer**: {words}.")
    return lines


def _scene_section(scene: dict, figures: dict[str, str]) -> list[str]:
    name = scene["name"]
    refs = scene["references"]
    sky = _sky(scene)
    return [
        f"### {name}",
        "",
        f"`{scene['path']}`, {scene['size']} x {scene['size']}, sky {sky}"
        + (f" (`--sky {sky}` in every xilight render; the global reference's constant emitter)" if sky != "none"
           else "") + f"; references {refs['global']['spp']} spp (global) and {refs['direct']['spp']} spp (direct).",
        "",
        f"![error against time, {name}]({figures[f'gi_error_{name}']})",
        "",
        "Every probes point and the constant-ambient baselines against global illumination. *still ms*: what a "
        "converged still image costs, the frame (all its probe updates included) plus, for probes, the "
        "one-time capture on the CPU; the plot's time axis. *updates*: probe updates to convergence.",
        "",
        _gi_table(scene),
        "",
        "Mitsuba against the same reference:",
        "",
        _curve_table(scene),
        "",
        *_scene_lines(scene),
        "",
        "Direct light alone, against the direct-only reference (no sky): the shadowing each technique gives, "
        "soft and the filtering baselines pcf and pcss included (frame time with the constant ambient, and "
        "against hard's).",
        "",
        _direct_table(scene),
        "",
        f"![images, {name}]({figures[f'gi_strip_{name}']})",
        "",
    ]


def _targets(result: dict) -> list[str]:
    scenes = [s for s in result["scenes"] if indirect.default(s) is not None]
    rows, met, costs = [], [], []
    for s in scenes:
        v = indirect.verdicts(s)
        t = v.threshold
        rows.append([s["name"], _f(v.flip), _f(t.value) + (" (extrapolated)" if t.extrapolated else "") if t else "-",
                     f"{_f(t.at_above)} ({t.above} spp)" if t else "-", _verdict(v.flip_ok),
                     f"{_ms(indirect.default(s)['still_ms'])} / {_ms(v.hard['ms'])}" if v.hard else "-",
                     f"{v.cost:.2f}" if v.cost is not None else "-", _verdict(v.cost_ok),
                     _f(v.region) if v.region is not None else "-", _verdict(v.region_ok)])
        met.append((s["name"], v))
    table = _table(["scene", "default: FLIP all", f"Mitsuba {indirect.TARGET_SPP} spp", "Mitsuba, measured above",
                    f"FLIP <= Mitsuba {indirect.TARGET_SPP} spp", "still ms / hard ms", "ratio",
                    f"<= {indirect.TARGET_COST:g}x", "region / truth", f"within {indirect.TARGET_REGION:.0%}"], rows)
    accurate = [n for n, v in met if v.flip_ok]
    missed = [f"{n} ({_f(v.flip)} > {_f(v.threshold.value)})" for n, v in met if v.flip_ok is False]
    cheap = [n for n, v in met if v.cost_ok]
    lines = [f"- **Accuracy**: the default's whole-image FLIP is at most Mitsuba's at {indirect.TARGET_SPP} spp on "
             f"{len(accurate)} of {len(met)} scenes" + (f" ({', '.join(accurate)})" if accurate else "")
             + (f"; it is not on {', '.join(missed)}" if missed else "") + "."]
    above = [n for n, v in met if v.flip_ok_above]
    if met and met[0][1].threshold:
        lines.append(f"  Against the measured {met[0][1].threshold.above} spp instead, a stricter bar: "
                     f"{len(above)} of {len(met)}.")
    lines.append(f"- **Cost**: a converged still image costs at most {indirect.TARGET_COST:g}x a `hard` frame on "
                 f"{len(cheap)} of {len(met)} scenes: " + ", ".join(
                     f"{n} {v.cost:.2f}x" for n, v in met if v.cost is not None) + ".")
    for n, v in met:
        if v.region is not None:
            region = next(s for s in scenes if s["name"] == n)["region"]
            lines.append(f"- **Leak test** ({n}, {region['words']}): {_f(v.region)}x the truth's mean radiance, "
                         f"{'within' if v.region_ok else 'outside'} {indirect.TARGET_REGION:.0%}.")
    return [table, "", *lines]


def _grid_words(scenes: list[dict]) -> str:
    """The GI grid as measured: the default's settings (from --stats) and the options varied around it."""
    from .sweep import GI_OPTIONS

    defaults = [p for p in (indirect.default(s) for s in scenes) if p is not None]
    if not defaults:
        return "- No scene was measured with the default (`--indirect probes`)."
    probes = sorted({p["gi_probes"] for p in defaults})
    rays = sorted({p["gi_rays_per_probe"] for p in defaults})
    tolerances = sorted({p["gi_tolerance"] for p in defaults})
    varied = {}
    for s in scenes:
        for p in indirect.probe_points(s):
            words = p["extra"].split()
            if p["technique"] == "hard" and len(words) == 2 and words[0] in GI_OPTIONS:
                varied.setdefault(words[0], set()).add(float(words[1]))
    seeds = any(p["technique"] == "seed" for s in scenes for p in indirect.probe_points(s))
    return ("- The GI grid: the default (`hard probes`: `xilight render` without options, here "
            f"{_span_numbers(probes)} probes as fitted to each scene, {_span_numbers(rays)} rays each, tolerance "
            f"{_span_numbers([round(t, 6) for t in tolerances])})"
            + (", then one option at a time around it: " + "; ".join(
                f"`{o}` {', '.join(f'{v:g}' for v in sorted(vs))}" for o, vs in varied.items()) if varied else "")
            + ("; and `seed probes` (ξ's shadows with the probes)" if seeds else "") + ".")


def _span_numbers(values: list) -> str:
    return f"{values[0]:g}" if len(values) == 1 else f"{values[0]:g}-{values[-1]:g}"


def _scenes_table(result: dict) -> str:
    rows = []
    for s in result["scenes"]:
        refs = s["references"]
        ref_words = [f"{r['spp']} spp, {r['seconds'] / 60:.1f} min" + (" (cached)" if r["from_cache"] else "")
                     for r in (refs["global"], refs["direct"])]
        probes = sum(p["indirect"] == "probes" for p in s["points"])
        curve = sorted({m["spp"] for m in s["mitsuba"] if m["reference"] == "global"})
        rows.append([f"`{s['name']}`", f"{s['size']} x {s['size']}", _sky(s), *ref_words,
                     f"{len(s['points'])} ({probes} with probes)", ", ".join(map(str, curve))])
    return _table(["scene", "image", "sky", "global reference", "direct reference", "points",
                   "Mitsuba's curve (spp)"], rows)


def render(result: dict, figures: dict[str, str], command: str, data: str) -> str:
    """The Markdown; ``figures`` maps figure names to paths and ``data`` is the data folder,
    both relative to the document."""
    cfg = result["config"]
    scenes = result["scenes"]
    cached = sum(r["seconds"] for s in scenes for r in s["references"].values() if r["from_cache"])
    afresh = (f"; rendering the cached references afresh would add {cached / 60:.0f} min, "
              f"{(result['seconds'] + cached) / 60:.0f} min in all") if cached else ""
    thesis = next((s for s in scenes if s["thesis"]), None)
    names = ", ".join(f"`{s['name']}`" for s in scenes)
    repeats = ", ".join(f"{'phong/hard' if str(n) == '0' else f'N = {n}'}: {cfg['rounds'] * k}"
                        for n, k in cfg["repeats"].items())
    out = [
        "# Speed against error",
        "",
        "<!-- Generated by scripts/make-results.sh from docs/results/sweep.json; edit the generator "
        "(scripts/xilight_eval/report.py), not this file. -->",
        "",
        f"How far xilight's techniques and settings are from a path-traced ground truth of the same scene and "
        f"camera, and what they cost, on {len(scenes)} scenes ({names}). The indirect light computed from the "
        "scene (`--indirect probes`, the default) is held to its targets first; the thesis's techniques with "
        "their constant ambient follow. Every number below comes from one run of",
        "",
        f"```sh\n{command}\n```",
        "",
        f"which took {result['seconds'] / 60:.1f} min here{afresh}. The data are in "
        f"[`{data}/sweep.csv`]({data}/sweep.csv), [`{data}/mitsuba.csv`]({data}/mitsuba.csv) and "
        f"[`{data}/sweep.json`]({data}/sweep.json), which also records every per-pass time.",
        "",
        "## Machine",
        "",
        _machine(result),
        "",
        "Both renderers run on the same CPU here: xilight on Mesa's lavapipe (a Vulkan driver that "
        "rasterizes on the CPU), Mitsuba on Dr.Jit's LLVM backend. The machine was shared with other jobs, "
        "which is why every time is a median. xilight is written for a GPU, where it would run much faster, "
        "and Mitsuba's CPU variant would not, so the equal-time and equal-error ratios describe this machine "
        "only; the errors do not depend on the machine.",
        "",
        "## Scenes and what was measured",
        "",
        _scenes_table(result),
        "",
        "- A point is a technique (`--technique`: how direct light is shadowed), an indirect term (`--indirect "
        "probes`, computed from the scene; `constant`, the thesis's ambient) and further options. Every point is "
        "rendered with the scene's sky, timed, and compared with the **global-illumination** reference (Mitsuba "
        "`path`, unbounded depth, the sky as a `constant` emitter). Each constant-ambient point is also rendered "
        "with `--indirect none` and compared with the **direct-only** reference (`max_depth` 2, no sky: to xilight "
        "the sky is indirect light).",
        _grid_words(scenes),
        f"- Time: the median of the frame times `xilight render --repeat K --stats` reports, over {cfg['rounds']} "
        "rounds through every point of every scene (a busy spell on the shared machine then slows one round of "
        f"every point rather than all frames of a few): by N ({repeats}) and {cfg['rounds'] * cfg['gi_repeats']} "
        "with probes. Each frame is all passes from the shadow maps to the readback; with probes it runs every "
        "probe update to convergence, from scratch. The capture of the probes' rays runs once per render on the "
        "CPU (`capture_ms` of `--stats`), median over the rounds. Mitsuba: wall time of `mi.render` (after one "
        "untimed render that compiles its kernels), median of 3 for up to 16 spp.",
        "- Metrics: RMSE, bias (mean of xilight minus the reference) and relative MSE (epsilon 0.01) on linear "
        "radiance; mean FLIP (LDR, 67 pixels per degree) on the sRGB encodings, clipped to [0, 1] as a PNG is.",
        "- Masks, from ray casting the pixel centres in the reference's scene: **all** = every pixel, background "
        "and lights included (what the targets use); **image** = every pixel showing the scene except emitters "
        "and pixels next to them or to a geometric edge (there a pixel-centre sample and the reference's pixel "
        "average differ for reasons that have nothing to do with lighting). **image** splits into **lit** "
        "(surfaces that see all of the shadowing light), **shadow** (surfaces facing it that do not: **umbra**, "
        "none of it, and **penumbra**, part) and **facing away** from it; a mask a scene does not have (a sun "
        "casts no penumbra) is left out. Visibility is tested against 128 points on an area light.",
        "- Each reference is the mean of two renders with different seeds and half the samples each (Mitsuba's "
        "`multijitter` sampler, box pixel filter); their difference measures the reference's own error without "
        "knowing the truth: RMSE(half₁, half₂)/2 for RMSE, relMSE/4 for relMSE; for FLIP, which is not additive, "
        "the FLIP between the two halves, an upper bound.",
        "",
        "## Indirect light: the targets",
        "",
        f"The default is held to three targets: its whole-image mean FLIP (mask **all**) at most Mitsuba's at "
        f"{indirect.TARGET_SPP} spp on the same scene; a converged still image (frame plus capture) at most "
        f"{indirect.TARGET_COST:g}x a `hard` frame with the constant ambient and the same shadow map, in the same "
        f"run; and where a scene has a region that must stay dark (two_rooms' unlit room), its mean radiance "
        f"within {indirect.TARGET_REGION:.0%} of the truth's. Mitsuba's sampler needs square counts: "
        f"{indirect.TARGET_SPP} spp is interpolated on the log-log curve of FLIP against samples between the "
        "squares either side (4 and 9), and that value decides; the measured 9 spp, a stricter bar, is given "
        "beside it.",
        "",
        *_targets(result),
        "",
        "## Indirect light by scene",
        "",
        "Each plot: mean FLIP and RMSE over the whole image against the time of a still image (log-log); the "
        "default is the large star, orange rings mark the Pareto front (differences below the reference's own "
        "error count as ties), grey is Mitsuba at increasing samples per pixel, the dashed line its FLIP at "
        f"{indirect.TARGET_SPP} spp. Each strip: the reference, the default and the constant ambient, with their "
        "FLIP maps.",
        "",
    ]
    for s in scenes:
        if indirect.default(s) is not None:
            out += _scene_section(s, figures)
        else:
            out += [f"### {s['name']}", "", "Not measured with the indirect light (no default point).", ""]
    if thesis is not None:
        out += _thesis(thesis_view(result, thesis), figures, "The thesis's techniques on the Cornell box")
    return "\n".join(out)
