"""The golden tolerance (docs/ci.md) still catches what a golden is there to catch.

Each case renders or edits an image the way a regression would change it and
runs `xilight diff` with the tolerance that xilight_add_golden_test applies by
default; every regression must fail (exit 2), and the differences the policy
is meant to let through must pass. The renders use the goldens' own settings
and the golden tests' code generation (GALLIUM_OVERRIDE_CPU_CAPS, set by the
caller as the golden tests set it), under the validation layers with
synchronization validation (--validate: any message fails the render).

Usage: test_tolerance.py XILIGHT SOURCE_DIR WORK_DIR TOLERANCE
"""

import json
import os
import re
import shlex
import subprocess
import sys
from pathlib import Path

import numpy as np

xilight, source, work = sys.argv[1], Path(sys.argv[2]), Path(sys.argv[3])
tolerance = shlex.split(sys.argv[4])
sys.path.insert(0, str(source / "scripts"))
from test_models.png import png_bytes, png_decode  # noqa: E402

work.mkdir(parents=True, exist_ok=True)
box = source / "scenes" / "cornell_box.gltf"
golden_args = ["--size", "256x256", "--shadow-map", "1024"]  # tests/golden/CMakeLists.txt's
# The Cornell box (scripts/make_cornell_box.py): the emitter's centre, 548.8
# above the floor, and the tall block, 330 high, whose shadow is the largest.
light, light_height, block_height = np.array([278.0, 548.8, 279.5]), 548.8, 330.0
passes = failures = 0


def check(what, ok, detail=""):
    global passes, failures
    print(f"{'ok  ' if ok else 'FAIL'} {what}{': ' + detail if detail else ''}")
    passes, failures = passes + ok, failures + (not ok)


def render(name, *args, scene=box):
    out = work / f"{name}.png"
    run = subprocess.run([xilight, "render", str(scene), "-o", str(out), *golden_args, *args, "-v", "--validate"],
                         capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"FAIL: rendering {name} exited {run.returncode}: {run.stderr.strip()[-400:]}")
    return out, run.stderr


def read(path):
    return png_decode(Path(path).read_bytes())


def write(name, pixels):
    out = work / f"{name}.png"
    out.write_bytes(png_bytes(pixels))
    return out


def verdict(golden, actual):
    """xilight diff's exit code under the tolerance, and its metrics."""
    run = subprocess.run([xilight, "diff", str(golden), str(actual), *tolerance, "--json", "-"],
                         capture_output=True, text=True)
    metrics = json.loads(run.stdout)["metrics"] if run.stdout.strip() else {}
    psnr = metrics.get("psnr")
    summary = (f"{metrics.get('failing_pixels')} pixels over --fail ({metrics.get('failing_percent', 0):.3f}%), "
               f"PSNR {'inf' if psnr is None else f'{psnr:.1f}'} dB, exit {run.returncode}")
    return run.returncode, summary


def expect(what, golden, actual, fails):
    code, summary = verdict(golden, actual)
    check(what, code == 2 if fails else code in (0, 1), summary)


# A shadow moved by one shadow-map texel. Moving the light sideways by d moves
# the tall block's shadow on the floor by d * h / (H - h); a texel there is the
# texel size at unit distance (xilight -v) times H. The emitter and the shading
# move with the light too, so the pixels where phong (no shadows) changes are
# put back: what is left is what the shadow's move alone changes.
_, log = render("phong", "--technique", "phong", "--indirect", "constant")
phong = read(work / "phong.png")
for technique in ["hard", "seed", "soft"]:
    base, log = render(technique, "--technique", technique, "--indirect", "constant")
    texel = float(re.search(r"texels ([0-9.e+-]+) across at unit distance", log).group(1))
    move = texel * light_height * (light_height - block_height) / block_height
    position = ",".join(f"{c:g}" for c in light + [move, 0.0, 0.0])
    moved, _ = render(f"{technique}_moved", "--technique", technique, "--indirect", "constant",
                      "--light-position", position)
    render("phong_moved", "--technique", "phong", "--indirect", "constant", "--light-position", position)
    not_shadow = np.any(read(work / "phong_moved.png") != phong, axis=2)
    shadow_only = np.where(not_shadow[:, :, None], read(base), read(moved))
    expect(f"{technique}: the tall block's shadow moved by one {texel * light_height:.3g}-unit texel fails",
           base, write(f"{technique}_shadow_moved", shadow_only), fails=True)

# A colour off by 2/255 over 1% of the image (a 26x26 square on the back
# wall, far from black and white) fails; by 1/255 over the same square, the
# rounding a CPU may differ by, passes.
golden = source / "tests" / "golden" / "cornell_box_hard.png"
pixels = read(golden).astype(np.int16)
y, x = 100, 115
assert pixels[y:y + 26, x:x + 26].min() >= 16 and pixels[y:y + 26, x:x + 26].max() <= 239
for step, fails in [(2, True), (1, False)]:
    edited = pixels.copy()
    edited[y:y + 26, x:x + 26] += step
    expect(f"{step}/255 over 1% of the image {'fails' if fails else 'passes'}", golden,
           write(f"off_by_{step}", edited.astype(np.uint8)), fails=fails)

# A texture flipped upside down (KHR_texture_transform on the base colour) fails.
model = source / "scenes" / "models" / "textured_box.gltf"
document = json.loads(model.read_text())
document.setdefault("extensionsUsed", []).append("KHR_texture_transform")
for material in document["materials"]:
    material["pbrMetallicRoughness"]["baseColorTexture"]["extensions"] = {
        "KHR_texture_transform": {"offset": [0.0, 1.0], "scale": [1.0, -1.0]}}
flipped_scene = work / "textured_box_flipped.gltf"
flipped_scene.write_text(json.dumps(document))
golden_args = ["--size", "192x192", "--shadow-map", "1024"]
model_golden = source / "tests" / "golden" / "model_textured_box.png"
expect("the textured box as it is passes", model_golden, render("textured_box", scene=model)[0], fails=False)
expect("the textured box with its texture flipped fails", model_golden,
       render("textured_box_flipped", scene=flipped_scene)[0], fails=True)

print(f"{passes} passed, {failures} failed")
sys.exit(1 if failures else 0)
