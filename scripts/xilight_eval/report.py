"""docs/results.md from a sweep: the tables, the figures and what they say, all from sweep.json.

The prose that states a finding is computed from the data, so a regenerated
report cannot keep a stale claim: each sentence is built from the numbers it
quotes. Only Table 4.2's frame rates are typed in, and they are the thesis's.
"""

from __future__ import annotations

import statistics
from pathlib import Path

import numpy as np

from . import compare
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
    m, d, cfg = result["machine"], result["device"], result["config"]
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
        ["image", f"{cfg['size']} x {cfg['size']}"],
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
    return float(np.median([(lambda q: (q[1] - q[0]) / p["ms"])(_quartiles(result, p["label"]))
                            for p in result["points"] if p["frames"] >= 4]))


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
        f"- **Shadows alone** (`--ambient 0` against direct light only). In the penumbra `seed` is better than "
        f"`hard` at {d_penumbra} of {n} settings (best RMSE {_f(best_pen['direct_rmse_penumbra'])}, "
        f"{best_pen['label']}, against {_f(hard['direct_rmse_penumbra'])})"
        + (": ξ softens the shadow's edge towards the area light's penumbra" if 2 * d_penumbra > n else "")
        + f". In the umbra (`hard` RMSE {_f(hard['direct_rmse_umbra'])}) it is "
        f"{umbra_words}: hemisphere samples that reach out of the shadow "
        f"{'add' if best_dumbra['direct_bias_umbra'] > 0 else 'take away'} direct light there (best "
        f"{_f(best_dumbra['direct_rmse_umbra'])}, bias {_signed(best_dumbra['direct_bias_umbra'])}).")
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


def render(result: dict, figures: dict[str, str], command: str, data: str) -> str:
    """The Markdown; ``figures`` maps figure names to paths and ``data`` is the data folder,
    both relative to the document."""
    cfg = result["config"]
    seeds = _by(result["points"], technique="seed")
    radii = sorted({p["radius"] for p in seeds})
    samples = sorted({p["samples"] for p in seeds})
    sizes = sorted({p["shadow_map"] for p in seeds})
    refs = result["references"]
    versus_table, versus_lines = _versus_mitsuba(result)
    global_table, global_lines = _regions(result, "global")
    direct_table, direct_lines = _regions(result, "direct")
    frames = ", ".join(f"{'phong/hard' if n == '0' else 'N = ' + n}: {cfg['rounds'] * k}"
                       for n, k in cfg["repeats"].items())
    cached = sum(info["seconds"] for info in refs.values() if info["from_cache"])
    afresh = (f"; rendering the references afresh adds {cached / 60:.1f} min, "
              f"{(result['seconds'] + cached) / 60:.0f} min in all") if cached else ""
    ref_time = ", ".join(
        f"{name} {info['spp']} spp in {info['seconds'] / 60:.1f} min" + (" (from the cache)" if info["from_cache"]
                                                                          else "")
        for name, info in refs.items())
    out = [
        "# Speed against error",
        "",
        "<!-- Generated by scripts/make-results.sh from docs/results/sweep.json; edit the generator "
        "(scripts/xilight_eval/report.py), not this file. -->",
        "",
        "How far each of xilight's techniques and settings is from a path-traced ground truth of the same "
        "scene and camera, and what it costs (issue 4). Every number below comes from one run of",
        "",
        f"```sh\n{command}\n```",
        "",
        f"which took {result['seconds'] / 60:.1f} min here (references: {ref_time}{afresh}). The data are in "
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
        "## What was measured",
        "",
        f"- Scene `{Path(result['scene']).name}`, {cfg['size']} x {cfg['size']}. Points: `phong`; `hard` with "
        f"shadow maps {', '.join(map(str, sizes))}; `seed` with N in {', '.join(map(str, samples))}, the same "
        f"shadow maps and radius r in {', '.join(f'{r:g}' for r in radii)} scene units (mm; the thesis used 30, "
        "xilight's default is 28): "
        f"{len(result['points'])} points.",
        "- Each point is rendered twice. With xilight's default ambient (derived from the scene, "
        "docs/method.md) it is timed and compared with the **global-illumination** reference (Mitsuba `path`, "
        "unbounded depth). With `--ambient 0` it is compared with the **direct-only** reference (`max_depth` 2): "
        "that isolates the shadows, i.e. how well each technique reproduces the area light's penumbra.",
        f"- Time: the median of the frame times that `xilight render --repeat K --stats` reports, over "
        f"{cfg['rounds']} rounds through the whole grid (a busy spell on the shared machine then slows one round "
        f"of every point rather than all frames of a few), so by N ({frames}) frames; each frame is all passes "
        "from both shadow maps to the readback. The last table gives each point's quartiles and the 1-minute "
        f"load average while it was timed ({result['machine']['cpus']} cores): the interquartile range is "
        f"typically {_spread(result):.0%} of the median, so smaller differences in time are not resolved. "
        "Mitsuba: wall time of "
        "`mi.render` (after one untimed render that compiles its kernels), median of 3 for up to 16 spp.",
        "- Metrics: RMSE and relative MSE (epsilon 0.01) on linear radiance; mean FLIP (LDR, 67 pixels per "
        "degree) on the sRGB encodings, clipped to [0, 1] as a PNG is.",
        f"- Masks, from ray casting the pixel centres in the reference's scene: **image** = every pixel showing "
        f"the scene except the light and pixels next to it or to a geometric edge "
        f"({result['mask_pixels']['image']} of {result['mask_pixels']['total']} pixels; there a pixel-centre "
        "sample and the reference's pixel average differ for reasons that have nothing to do with lighting, "
        "and the light's radiance of 18 would dominate every mean). It splits into **lit** = surfaces that see "
        f"all of the light ({result['mask_pixels']['lit']} pixels), **shadow** = surfaces facing the light that "
        f"do not see all of it ({result['mask_pixels']['shadow']}: **umbra**, none of it, "
        f"{result['mask_pixels']['umbra']}, and **penumbra**, part, {result['mask_pixels']['penumbra']}) and "
        f"**facing away** from the light ({result['mask_pixels']['away']}). Visibility is tested against 128 "
        "points on the light.",
        "",
        "## The references and their own noise",
        "",
        "Each reference is the mean of two renders with different seeds and half the samples each "
        "(Mitsuba's `multijitter` sampler, box pixel filter). Their difference measures the reference's own "
        "error without knowing the truth: RMSE(half₁, half₂)/2 for RMSE, relMSE/4 for relMSE. FLIP is not "
        "additive; its entry is the FLIP between the two halves, an upper bound. The sample counts were "
        "chosen so that this noise stays well below the smallest error measured:",
        "",
        _references(result),
        "",
        "## Error against time",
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
        *_fronts(result),
        "",
        "## Table 4.2, with time and error",
        "",
        "The thesis's frame rates (its OpenGL implementation on a GeForce GT 630M) next to this run's at r = 30. "
        "RMSE GI and FLIP GI: whole image, default ambient, against global illumination. RMSE direct, shadow: "
        "`--ambient 0` against the direct-only reference, in the shadow mask.",
        "",
        _table_4_2(result),
        "",
        "Cost per hemisphere sample (least squares over N at r = 30): " + "; ".join(_cost(result)) +
        ". The thesis's GPU needed about 0.44-0.77 ms per sample per frame.",
        "",
        "## Against Mitsuba at equal time and equal error",
        "",
        "For each point on a Pareto front, Mitsuba's error in the same time and Mitsuba's time to the same "
        "error, interpolated on its log-log curve (extrapolated along the end segment outside the measured "
        "sample counts, and marked so).",
        "",
        versus_table,
        "",
        "Mitsuba's curve:",
        "",
        _mitsuba_table(result),
        "",
        "## What the numbers say",
        "",
        *_summary(result),
        *versus_lines,
        "",
        "### By region",
        "",
        "Against global illumination, with xilight's default ambient, by region. Bias is the mean of "
        "xilight minus the reference (positive: too bright), in linear radiance:",
        "",
        global_table,
        "",
        *global_lines,
        "",
        "Shadows alone: `--ambient 0` against the direct-only reference:",
        "",
        direct_table,
        "",
        *direct_lines,
        "",
        "Mean RMSE of all `seed` points by radius: " + "; ".join(_radius(result)) + ".",
        "",
        "## Images",
        "",
        f"![images against global illumination]({figures['strip_global']})",
        "",
        f"![images against direct light]({figures['strip_direct']})",
        "",
        "Top: Mitsuba's reference and xilight's images (sRGB, reduced 4x). Bottom: FLIP error maps "
        "(black: none, yellow: large), computed at full size, and the shadow mask.",
        "",
        "## All points",
        "",
        _all_points(result),
        "",
    ]
    return "\n".join(out)
