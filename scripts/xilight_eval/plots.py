"""Figures of a sweep: error against time (log-log) with the Pareto front, and image strips.

Everything is drawn from ``sweep.json`` and the EXRs the sweep kept, so the
figures always show the data of the run that produced them. PNGs are
saved optimized, without palette quantization (which bands the smooth
gradients of these images); each stays well under 200 KB.
"""

from __future__ import annotations

import io
import json
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import ticker  # noqa: E402
import numpy as np  # noqa: E402
from PIL import Image  # noqa: E402

from . import compare, indirect, metrics, mitsuba_scene  # noqa: E402
from .sweep import DEFAULT  # noqa: E402

PANELS = [("rmse_image", "RMSE, image"), ("flip_image", "mean FLIP, image"), ("rmse_shadow", "RMSE, shadow")]
TITLES = {"global": "against the global-illumination reference (xilight with the constant ambient)",
          "direct": "against the direct-only reference (xilight with --indirect none)"}
_SM_MARKERS = {512: "s", 1024: "^", 2048: "o"}
_RADIUS_SIZES = {15.0: 22, 30.0: 44, 60.0: 80}


# Most bytes a figure may take: it is committed with the report.
MAX_BYTES = 190_000


def _save(fig, path: Path) -> None:
    """RGB without alpha, zlib at its best: about 15% smaller than matplotlib's RGBA PNG. A figure of noisy
    images that would not fit in MAX_BYTES is drawn again at a lower resolution until it does."""
    path.parent.mkdir(parents=True, exist_ok=True)
    for dpi in (100, 90, 80, 70, 60):
        buffer = io.BytesIO()
        fig.savefig(buffer, format="png", dpi=dpi)
        png = io.BytesIO()
        Image.open(buffer).convert("RGB").save(png, format="png", optimize=True)
        if png.tell() <= MAX_BYTES:
            break
    plt.close(fig)
    path.write_bytes(png.getvalue())


def _log_axes(ax) -> None:
    ax.set_xscale("log")
    ax.set_yscale("log")
    for axis, subs in ((ax.xaxis, (1.0, 3.0)), (ax.yaxis, (1.0, 2.0, 5.0))):
        axis.set_major_locator(ticker.LogLocator(subs=subs))
        axis.set_major_formatter(ticker.FuncFormatter(lambda v, _: f"{v:g}"))
        axis.set_minor_formatter(ticker.NullFormatter())
    ax.grid(True, which="both", alpha=0.25)


def error_vs_time(result: dict, reference: str, path: Path) -> None:
    """One panel per metric: every point, Mitsuba's curve, and the Pareto front of xilight's points."""
    points = result["points"]
    curve = [m for m in result["mitsuba"] if m["reference"] == reference]
    samples = sorted({p["samples"] for p in points if p["technique"] == "seed"})
    colours = dict(zip(samples, plt.cm.viridis(np.linspace(0.0, 0.9, len(samples))), strict=True))
    fig, axes = plt.subplots(1, len(PANELS), figsize=(15, 4.8), constrained_layout=True)
    for ax, (metric, title) in zip(axes, PANELS, strict=True):
        key = f"{reference}_{metric}"
        for p in points:
            if p["technique"] == "seed":
                ax.scatter(p["ms"], p[key], s=_RADIUS_SIZES.get(p["radius"], 40), c=[colours[p["samples"]]],
                           marker=_SM_MARKERS.get(p["shadow_map"], "o"), alpha=0.85, linewidths=0)
            elif p["technique"] == "hard":
                ax.scatter(p["ms"], p[key], s=50, c="black", marker=_SM_MARKERS.get(p["shadow_map"], "o"))
            else:
                ax.scatter(p["ms"], p[key], s=120, c="crimson", marker="*")
        noise = result["references"][reference]["noise"][metric]
        front = compare.pareto_front([p["ms"] for p in points], [p[key] for p in points], noise)
        ax.plot([points[i]["ms"] for i in front], [points[i][key] for i in front], "--", c="tab:orange", lw=1.2,
                zorder=0)
        ax.scatter([points[i]["ms"] for i in front], [points[i][key] for i in front], s=160, facecolors="none",
                   edgecolors="tab:orange", lw=1.5)
        ax.plot([m["ms"] for m in curve], [m[metric] for m in curve], "-x", c="grey", lw=1.2)
        for m in curve:
            ax.annotate(f"{m['spp']}", (m["ms"], m[metric]), fontsize=7, color="grey", xytext=(3, 3),
                        textcoords="offset points")
        ax.axhline(noise, c="grey", ls=":", lw=1)
        _log_axes(ax)
        ax.set_xlabel("ms per frame")
        ax.set_title(title)
    handles = [plt.Line2D([], [], ls="", marker="*", c="crimson", ms=10, label="phong"),
               plt.Line2D([], [], ls="", marker="o", c="black", label="hard")]
    handles += [plt.Line2D([], [], ls="", marker="o", c=colours[n], label=f"seed N={n}") for n in samples]
    handles += [plt.Line2D([], [], ls="", marker=m, c="grey", mfc="none", label=f"shadow map {s}")
                for s, m in _SM_MARKERS.items()]
    handles += [plt.Line2D([], [], ls="", marker="o", c="grey", ms=np.sqrt(a), label=f"r = {r:g}")
                for r, a in _RADIUS_SIZES.items()]
    handles += [plt.Line2D([], [], ls="--", marker="o", mfc="none", c="tab:orange", label="Pareto front (xilight)"),
                plt.Line2D([], [], ls="-", marker="x", c="grey", label="Mitsuba (CPU), spp"),
                plt.Line2D([], [], ls=":", c="grey", label="reference's own noise")]
    fig.legend(handles=handles, loc="outside right center", fontsize=8)
    fig.suptitle(f"Error against time, {TITLES[reference]}.\nxilight: median frame time on the Vulkan device; "
                 "Mitsuba: wall time of a render on the CPU", fontsize=10)
    _save(fig, path)


def _downsample(image: np.ndarray, factor: int) -> np.ndarray:
    """Box average: a smaller image of the same radiance, for the strip."""
    h, w = image.shape[0] // factor * factor, image.shape[1] // factor * factor
    shaped = image[:h, :w].reshape(h // factor, factor, w // factor, factor, *image.shape[2:])
    return shaped.mean(axis=(1, 3))


def strip(result: dict, images: Path, shadow: np.ndarray, reference: str, path: Path, tile: int = 200) -> None:
    """Top row: the reference and each kept technique, as sRGB. Bottom row: the FLIP error maps
    (magma, computed at full size), with the shadow mask under the reference."""
    ref = mitsuba_scene.read_exr(images / f"reference_{reference}.exr")
    factor = max(1, ref.shape[0] // tile)
    tests = [(s["label"], mitsuba_scene.read_exr(images / s[reference])) for s in result["strip"]]
    n = 1 + len(tests)
    fig, axes = plt.subplots(2, n, figsize=(n * 2.1, 4.6), constrained_layout=True)
    axes[0, 0].imshow(metrics.srgb_encode(_downsample(ref, factor)))
    axes[0, 0].set_title(f"Mitsuba, {result['references'][reference]['spp']} spp", fontsize=8)
    axes[1, 0].imshow(_downsample(shadow.astype(float), factor), cmap="gray", vmin=0, vmax=1)
    axes[1, 0].set_title("shadow mask (umbra + penumbra)", fontsize=8)
    measured = {p["label"]: p for p in result["points"]}
    for k, (label, image) in enumerate(tests, start=1):
        error = metrics.flip_map(image, ref)
        axes[0, k].imshow(metrics.srgb_encode(_downsample(image, factor)))
        axes[0, k].set_title(label, fontsize=8)
        axes[1, k].imshow(_downsample(error, factor), cmap="magma", vmin=0, vmax=1)
        axes[1, k].set_title(f"FLIP; mean over the image mask {measured[label][f'{reference}_flip_image']:.3f}",
                             fontsize=7)
    for ax in axes.flat:
        ax.set_axis_off()
    fig.suptitle(f"Images {TITLES[reference]}", fontsize=9)
    _save(fig, path)


_AXIS_COLOURS = {"--probes": "tab:blue", "--probe-rays": "tab:green", "--gi-tolerance": "tab:purple"}
_AXIS_LETTERS = {"--probes": "p", "--probe-rays": "r", "--gi-tolerance": "t"}  # a point's annotation: p64, t0.05
_BASELINE_STYLE = {"phong": ("*", "crimson", 120), "hard": ("s", "black", 50), "seed": ("o", "dimgrey", 50)}


def gi_error_vs_time(scene: dict, path: Path) -> None:
    """One scene's indirect light: FLIP and RMSE over the whole image against still-image time, every probes
    point and the constant-ambient baselines, the Pareto front, Mitsuba's curve and its FLIP at 8 spp."""
    points = indirect.compared(scene)
    curve = indirect.curve(scene)
    fig, axes = plt.subplots(1, 2, figsize=(12, 4.6), constrained_layout=True)
    for ax, (metric, title) in zip(axes, (("flip_all", "mean FLIP, whole image"),
                                          ("rmse_all", "RMSE, whole image")), strict=True):
        key = f"global_{metric}"
        for p in points:
            option = p["extra"].split()[0] if p["extra"] else None
            if p["indirect"] == "constant":
                marker, colour, size = _BASELINE_STYLE[p["technique"]]
            elif p.get("default"):
                marker, colour, size = "*", "gold", 260
            elif p["technique"] == "seed":
                marker, colour, size = "D", "tab:orange", 60
            else:
                marker, colour, size = "o", _AXIS_COLOURS.get(option, "tab:cyan"), 60
            ax.scatter(p["still_ms"], p[key], s=size, c=colour, marker=marker, edgecolors="black", linewidths=0.4,
                       zorder=3)
            if p["indirect"] == "probes" and option:
                ax.annotate(_AXIS_LETTERS.get(option, "") + p["extra"].split()[1], (p["still_ms"], p[key]),
                            fontsize=7, xytext=(4, -8), textcoords="offset points")
        front = indirect.front(scene, metric)
        ax.plot([p["still_ms"] for p in front], [p[key] for p in front], "--", c="tab:orange", lw=1.2, zorder=1)
        ax.scatter([p["still_ms"] for p in front], [p[key] for p in front], s=200, facecolors="none",
                   edgecolors="tab:orange", lw=1.5, zorder=2)
        ax.plot([m["ms"] for m in curve], [m[metric] for m in curve], "-x", c="grey", lw=1.2)
        for m in curve:
            ax.annotate(f"{m['spp']}", (m["ms"], m[metric]), fontsize=7, color="grey", xytext=(3, 3),
                        textcoords="offset points")
        if len(curve) >= 2:
            threshold = indirect.mitsuba_threshold(scene, metric)
            ax.axhline(threshold.value, c="grey", ls="--", lw=1)
        ax.axhline(scene["references"]["global"]["noise"][metric], c="grey", ls=":", lw=1)
        _log_axes(ax)
        ax.set_xlabel("ms per still image (frame + probe capture)")
        ax.set_title(title)
    handles = [plt.Line2D([], [], ls="", marker="*", c="gold", mec="black", ms=14, label=f"default ({DEFAULT.label})")]
    handles += [plt.Line2D([], [], ls="", marker="o", c=c, label=f"{o} ({_AXIS_LETTERS[o]})")
                for o, c in _AXIS_COLOURS.items()]
    handles += [plt.Line2D([], [], ls="", marker="D", c="tab:orange", label="seed probes")]
    handles += [plt.Line2D([], [], ls="", marker=m, c=c, label=f"{t}, constant ambient")
                for t, (m, c, _) in _BASELINE_STYLE.items()]
    handles += [plt.Line2D([], [], ls="--", marker="o", mfc="none", c="tab:orange", label="Pareto front"),
                plt.Line2D([], [], ls="-", marker="x", c="grey", label="Mitsuba (CPU), spp"),
                plt.Line2D([], [], ls="--", c="grey", label=f"Mitsuba at {indirect.TARGET_SPP} spp"),
                plt.Line2D([], [], ls=":", c="grey", label="reference's own noise")]
    fig.legend(handles=handles, loc="outside right center", fontsize=8)
    fig.suptitle(f"{scene['name']}: error against time, against the global-illumination reference.\n"
                 "xilight: median frame on the Vulkan device plus the probes' capture; Mitsuba: wall time on the CPU",
                 fontsize=10)
    _save(fig, path)


def gi_strip(scene: dict, images: Path, masks: dict[str, np.ndarray], path: Path, tile: int = 200) -> None:
    """Top: the global reference, the default and the constant ambient (hard). Bottom: the scene's region
    (else its shadow mask) and the FLIP maps."""
    ref = mitsuba_scene.read_exr(images / "reference_global.exr")
    factor = max(1, ref.shape[0] // tile)
    shown = [p for p in (indirect.default(scene), indirect.baseline(scene, "hard")) if p is not None]
    n = 1 + len(shown)
    fig, axes = plt.subplots(2, n, figsize=(n * 2.3, 4.9), constrained_layout=True)
    axes[0, 0].imshow(metrics.srgb_encode(_downsample(ref, factor)))
    axes[0, 0].set_title(f"Mitsuba, {scene['references']['global']['spp']} spp", fontsize=8)
    region = scene["region"]
    mask, words = (masks[region["name"]], region["name"].replace("_", " ")) if region else (masks["shadow"],
                                                                                           "shadow mask")
    axes[1, 0].imshow(_downsample(mask.astype(float), factor), cmap="gray", vmin=0, vmax=1)
    axes[1, 0].set_title(words, fontsize=8)
    for k, p in enumerate(shown, start=1):
        image = mitsuba_scene.read_exr(images / scene["images"][p["label"]]["global"])
        axes[0, k].imshow(metrics.srgb_encode(_downsample(image, factor)))
        axes[0, k].set_title(p["label"] + (" (default)" if p.get("default") else ""), fontsize=8)
        axes[1, k].imshow(_downsample(metrics.flip_map(image, ref), factor), cmap="magma", vmin=0, vmax=1)
        axes[1, k].set_title(f"FLIP; mean over all {p['global_flip_all']:.3f}", fontsize=7)
    for ax in axes.flat:
        ax.set_axis_off()
    fig.suptitle(f"{scene['name']}: images against global illumination", fontsize=9)
    _save(fig, path)


def all_figures(sweep_dir: Path, out: Path) -> list[Path]:
    """Every figure of the sweep in ``sweep_dir`` into ``out``; returns their paths."""
    from .report_thesis import thesis_view

    result = json.loads((sweep_dir / "sweep.json").read_text())
    paths = []
    for scene in result["scenes"]:
        folder = sweep_dir / scene["name"]
        masks = dict(np.load(folder / "masks.npz"))
        if scene["thesis"]:
            view = thesis_view(result, scene)
            for reference in ("global", "direct"):
                paths.append(out / f"error_vs_ms_{reference}.png")
                error_vs_time(view, reference, paths[-1])
                paths.append(out / f"strip_{reference}.png")
                strip(view, folder / "images", masks["shadow"], reference, paths[-1])
        if indirect.default(scene) is not None:
            paths.append(out / f"gi_error_{scene['name']}.png")
            gi_error_vs_time(scene, paths[-1])
            paths.append(out / f"gi_strip_{scene['name']}.png")
            gi_strip(scene, folder / "images", masks, paths[-1])
    return paths
