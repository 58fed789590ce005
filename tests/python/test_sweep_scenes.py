"""The sweep's scene list: every scene with its size, sky, references, curve and points, as the results need."""

import json
import math

import pytest

from xilight_eval import gltf, references, sweep

GI_SCENES = ("cornell_variant", "sun_room", "open_sky", "two_rooms", "leak_sun_hatch")


def _scene(config, name):
    return next(s for s in config.scenes if s.name == name)


def test_the_full_preset_has_every_scene_with_its_size_and_references():
    names = [s.name for s in sweep.FULL.scenes]
    assert names == ["cornell_box", *GI_SCENES]
    for s in sweep.FULL.scenes:
        assert s.file().is_file(), s.path
        gltf.load(s.file())  # the converter reads it
        cornell = s.name == "cornell_box"
        assert s.size == (800 if cornell else 512)
        assert s.reference_spp == ({"global": 800, "direct": 800} if cornell else {"global": 1152, "direct": 288})
        assert s.thesis == cornell
        for name, spp in s.reference_spp.items():
            assert spp % 2 == 0 and math.isqrt(spp // 2) ** 2 == spp // 2, "two halves, each a square"
            curve = s.mitsuba_spp[name]
            assert all(math.isqrt(n) ** 2 == n for n in curve), "multijitter needs squares"
            assert max(curve) <= spp // 8, "the curve stays well below the reference's samples"
        assert s.mitsuba_spp["global"] == (1, 4, 9, 16, 36, 64)


def test_only_open_sky_has_a_sky_and_only_the_global_reference_sees_it():
    make_gi_scenes = sweep._load_scene_script()
    for s in sweep.FULL.scenes:
        expected = tuple(make_gi_scenes.OPEN_SKY) if s.name == "open_sky" else (0.0, 0.0, 0.0)
        assert s.sky == pytest.approx(expected)
        assert s.reference_spec("global").sky == s.sky
        assert s.reference_spec("global").max_depth == references.GLOBAL_ILLUMINATION
        assert s.reference_spec("direct").sky == (0.0, 0.0, 0.0)
        assert s.reference_spec("direct").max_depth == references.DIRECT_ONLY
    sky = _scene(sweep.FULL, "open_sky")
    args = sweep.DEFAULT.settings(sky=sky.sky).args()
    assert args[args.index("--sky") + 1] == "0.25,0.35,0.55"
    assert "--sky" not in sweep.Point("hard").settings("none").args(), "the direct-only companion has no sky"


def test_every_scene_has_the_baselines_the_shadow_techniques_the_default_and_the_gi_grid():
    for s in sweep.FULL.scenes:
        labels = [p.label for p in s.points]
        assert len(labels) == len(set(labels)), f"{s.name}: labels must be unique"
        constant = {p.technique for p in s.points if p.indirect == "constant"}
        assert constant == {"phong", "hard", "seed", "soft", "pcf", "pcss"}
        assert set(sweep.SHADOWS) <= set(s.points), f"{s.name}: soft and the filtering baselines"
        assert sweep.DEFAULT in s.points
        options = {(p.extra[0], p.extra[1]) for p in s.points if p.indirect == "probes" and p.extra}
        assert options == {("--probes", "64"), ("--probes", "216"), ("--probes", "1000"), ("--probe-rays", "64"),
                           ("--probe-rays", "256"), ("--gi-tolerance", "0.05"), ("--gi-tolerance", "0.005")}
        assert sweep.Point("seed", "probes") in s.points
    cornell = _scene(sweep.FULL, "cornell_box")
    assert set(sweep.thesis_grid((15.0, 30.0, 60.0))) <= set(cornell.points)
    assert sum(p.indirect == "constant" for p in cornell.points) == 1 + 3 + 5 * 3 * 3 + len(sweep.SHADOWS)


def test_the_default_is_xilight_render_without_options():
    assert sweep.DEFAULT.settings().args() == ["--technique", "soft", "--indirect", "probes"]
    assert sweep.DEFAULT.label == "soft probes"
    point = sweep.Point("hard", "probes", extra=("--gi-tolerance", "0.005"))
    assert point.label == "hard probes (tolerance 0.005)" and point.file_name == "hard_probes_tolerance_0.005"
    assert point.settings().args()[-2:] == ["--gi-tolerance", "0.005"]
    assert sweep.Point("seed", samples=36, shadow_map=512, radius=30.0).label == "seed N36 SM512 r30"
    assert sweep.Point("seed", samples=36, shadow_map=512, radius=30.0).settings("none").args() == [
        "--technique", "seed", "--samples", "36", "--shadow-map", "512", "--radius", "30.0", "--indirect", "none"]


def test_the_dark_room_lies_beyond_two_rooms_middle_wall():
    s = _scene(sweep.FULL, "two_rooms")
    assert s.region == sweep.DARK_ROOM and s.region.axis == 0
    wall = next(m for m in gltf.load(s.file()).meshes if m.name.startswith("middle_wall"))
    assert wall.positions[:, 0].max() == pytest.approx(s.region.offset)
    leak = _scene(sweep.FULL, "leak_sun_hatch")
    assert leak.region == sweep.LEAK_ROOM and leak.region.axis == 0
    partition = json.loads(leak.file().read_text())["asset"]["extras"]["partition"]
    assert partition["x_b"] == pytest.approx(leak.region.offset)
    assert all(other.region is None for other in sweep.FULL.scenes if other not in (s, leak))


def test_the_ci_preset_exercises_every_path_small():
    assert not sweep.CI.clean_tree and sweep.FULL.clean_tree
    assert len(sweep.CI.scenes) == 2 and all(48 <= s.size <= 64 for s in sweep.CI.scenes)
    assert any(s.thesis for s in sweep.CI.scenes) and any(s.region for s in sweep.CI.scenes)
    points = [p for s in sweep.CI.scenes for p in s.points]
    assert sweep.DEFAULT in points and sweep.Point("seed", "probes") in points
    assert any(p.indirect == "probes" and p.extra for p in points)
    assert {p.technique for p in points if p.indirect == "constant"} == {"phong", "hard", "seed"}
    for s in sweep.CI.scenes:
        assert {4, 9} <= set(s.mitsuba_spp["global"]), "8 spp is interpolated, not extrapolated"


def _ground_truth_script():
    import importlib.util

    path = sweep.xilight_runner.REPO_ROOT / "scripts" / "ground-truth.py"
    spec = importlib.util.spec_from_file_location("ground_truth", path)
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def test_ground_truth_renders_a_sweep_scene_with_the_sweep_settings_and_another_with_the_gi_scenes():
    script = _ground_truth_script()
    for s in sweep.FULL.scenes:
        assert script.sweep_defaults(s.file()) == (s.size, s.reference_spp, s.sky), s.name
    other = sweep.xilight_runner.REPO_ROOT / "scenes" / "hard" / "grazing_80.gltf"
    assert script.sweep_defaults(other) == (512, sweep.GI_SPP, (0.0, 0.0, 0.0))
