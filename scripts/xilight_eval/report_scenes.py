"""The per-scene sections of docs/results.md: the indirect light against its targets, and the direct light.

``_targets`` holds every scene's default to the three targets of indirect.py, a table and a
sentence per target; ``_scene_section`` is one scene's section: its probes points and baselines
against global illumination, Mitsuba's curve, what the numbers say, and every shadowing
technique's direct light against the direct-only reference.
"""

from __future__ import annotations

from . import compare, indirect
from .report_format import _extrapolated, _f, _ms, _signed, _table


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
