"""The thesis's techniques on the Cornell box: the section of docs/results.md that reads them as the thesis does.

``thesis_view`` shapes the thesis scene's constant-ambient points for that analysis (the figures
read it too); ``_thesis`` lays the section out, its tables from report_thesis_tables, and
``_summary`` states its findings, each sentence built from the numbers it quotes.
"""

from __future__ import annotations

import statistics
from pathlib import Path

import numpy as np

from .report_format import _by, _f, _ms, _signed, _span
from .report_thesis_tables import (_all_points, _cost, _front, _fronts, _mitsuba_table, _radius, _references,
                                   _regions, _spread, _table_4_2, _versus_mitsuba)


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
