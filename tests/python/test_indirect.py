"""Reading a scene's indirect-light results: Mitsuba at 8 spp, the baselines, the targets, on known numbers."""

import math

import pytest

from xilight_eval import indirect


def _curve(counts, error=lambda n: 0.3 * n ** -0.5):
    return [{"reference": "global", "spp": n, "ms": 10.0 * n, "flip_all": error(n), "rmse_all": 2 * error(n)}
            for n in counts] + [{"reference": "direct", "spp": 4, "ms": 1.0, "flip_all": 1.0, "rmse_all": 1.0}]


def _point(label, technique="hard", indirect_="probes", ms=100.0, flip=0.1, extra="", default=False, **more):
    return {"label": label, "technique": technique, "indirect": indirect_, "ms": ms, "still_ms": ms + more.pop(
        "gi_capture_ms", 0.0), "global_flip_all": flip, "global_rmse_all": flip, "extra": extra, "default": default,
        "shadow_map_used": 2048, "samples_used": 36, "radius_used": 28.0, **more}


def _scene(points, counts=(1, 4, 9, 16)):
    return {"points": points, "mitsuba": _curve(counts),
            "references": {"global": {"noise": {"flip_all": 0.001, "rmse_all": 0.001}}}}


def test_mitsuba_at_8_spp_is_interpolated_between_4_and_9_on_the_log_log_curve():
    t = indirect.mitsuba_threshold(_scene([]))
    assert t.value == pytest.approx(0.3 * 8 ** -0.5)  # exact on a power law
    assert (t.below, t.above, t.spp) == (4, 9, 8) and not t.extrapolated
    assert t.at_above == pytest.approx(0.1)  # 9 spp as measured: a stricter bar
    # Not a power law: still the straight line between the two neighbours in log-log.
    scene = {"mitsuba": [{"reference": "global", "spp": n, "flip_all": e} for n, e in ((1, 0.2), (4, 0.1), (9, 0.05))]}
    expected = 0.1 * (0.05 / 0.1) ** (math.log(8 / 4) / math.log(9 / 4))
    assert indirect.mitsuba_threshold(scene).value == pytest.approx(expected)


def test_without_9_spp_the_threshold_is_marked_extrapolated():
    t = indirect.mitsuba_threshold(_scene([], counts=(1, 4)))
    assert t.extrapolated and t.value == pytest.approx(0.3 * 8 ** -0.5) and t.above == 4


def test_the_verdicts_of_a_scene():
    default = _point("hard probes", ms=250.0, flip=0.103, default=True, gi_capture_ms=50.0, global_region_ratio=1.2)
    hard = _point("hard SM2048", indirect_="constant", ms=100.0, flip=0.4, global_region_ratio=10.0)
    other_hard = _point("hard SM512", indirect_="constant", ms=50.0, flip=0.4, shadow_map_used=512)
    v = indirect.verdicts(_scene([other_hard, hard, default]))
    assert v.hard is hard, "the cost baseline is hard with the default's shadow map"
    assert v.cost == pytest.approx(3.0) and v.cost_ok  # (250 + 50) / 100
    assert v.flip == 0.103 and v.flip_ok and not v.flip_ok_above  # 0.106 at 8 spp, 0.1 at 9
    assert v.region == 1.2 and v.region_ok
    worse = indirect.verdicts(_scene([hard, {**default, "still_ms": 301.0, "global_region_ratio": 0.7}]))
    assert not worse.cost_ok and not worse.region_ok
    assert indirect.verdicts(_scene([hard])) == indirect.Verdicts()  # no default: nothing to judge


def test_the_seed_baseline_is_the_closest_to_xilight_defaults():
    default = _point("hard probes", default=True)
    seeds = [_point(f"seed r{r}", technique="seed", indirect_="constant", radius_used=r, samples_used=n)
             for r, n in ((15.0, 36), (30.0, 72), (30.0, 36), (60.0, 36))]
    assert indirect.baseline(_scene(seeds + [default]), "seed")["label"] == "seed r30.0"
    assert [p["label"] for p in indirect.compared(_scene(seeds + [default]))] == ["seed r30.0", "hard probes"]


def test_the_axes_vary_one_option_around_the_default():
    default = _point("hard probes", default=True, gi_probes=512, gi_rays_per_probe=256)
    few = _point("hard probes (64 probes)", extra="--probes 64", gi_probes=64, gi_rays_per_probe=256)
    many = _point("hard probes (1000 probes)", extra="--probes 1000", gi_probes=1000, gi_rays_per_probe=256)
    rays = _point("hard probes (64 rays)", extra="--probe-rays 64", gi_probes=512, gi_rays_per_probe=64)
    seed = _point("seed probes", technique="seed", gi_probes=512, gi_rays_per_probe=256)
    axes = indirect.axes(_scene([default, many, few, rays, seed]))
    assert list(axes) == ["--probes", "--probe-rays"]
    assert [p["label"] for p in axes["--probes"]] == [few["label"], default["label"], many["label"]]
    assert [p["label"] for p in axes["--probe-rays"]] == [rays["label"], default["label"]]


def test_the_front_counts_still_time():
    default = _point("hard probes", ms=100.0, flip=0.1, default=True, gi_capture_ms=300.0)
    cheap = _point("hard probes (64 probes)", ms=200.0, flip=0.1, extra="--probes 64", gi_capture_ms=10.0)
    front = indirect.front(_scene([default, cheap]))
    assert [p["label"] for p in front] == ["hard probes (64 probes)"], "equal FLIP, less still time"
