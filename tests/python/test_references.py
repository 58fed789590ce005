"""References are cached by scene and settings, and their noise is measured from two halves."""

from xilight_eval import gltf, references


def test_cache_hit_and_miss(cornell_box, tmp_path):
    scene = gltf.load(cornell_box)
    spec = references.ReferenceSpec(16, 16, 8, references.DIRECT_ONLY)
    first = references.reference(scene, spec, tmp_path)
    (entry,) = tmp_path.iterdir()
    stamp = (entry / "reference.json").stat().st_mtime_ns
    again = references.reference(scene, spec, tmp_path)
    assert (entry / "reference.json").stat().st_mtime_ns == stamp  # served from the cache
    assert (again.image == first.image).all()
    assert 0.0 < first.noise_rmse < 1.0
    other = references.reference(scene, references.ReferenceSpec(16, 16, 8, references.GLOBAL_ILLUMINATION),
                                 tmp_path)
    assert len(list(tmp_path.iterdir())) == 2  # other settings, other entry
    assert other.image.mean() > first.image.mean()  # interreflection only adds light
