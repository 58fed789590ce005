"""The full preset records the commit it measured: it refuses a tree with changes, the ci preset does not, and
the report publishes into docs/ only a full run on a clean commit."""

import importlib.util
import subprocess

import pytest

from xilight_eval import sweep, xilight_runner


@pytest.fixture
def repo(tmp_path):
    def git(*args):
        subprocess.run(["git", "-C", str(tmp_path), *args], check=True, capture_output=True)

    git("init", "-q")
    (tmp_path / ".gitignore").write_text("/build/\n")
    (tmp_path / "scene.gltf").write_text("{}\n")
    git("add", ".")
    git("-c", "user.name=t", "-c", "user.email=t@t", "commit", "-q", "-m", "scene")
    return tmp_path


def test_a_clean_tree_passes(repo):
    (repo / "build").mkdir()
    (repo / "build" / "references.exr").write_text("ignored output\n")
    assert sweep.tree_changes(repo) == []
    sweep.require_clean_tree(sweep.FULL, repo)


@pytest.mark.parametrize("change", ["edit", "untracked", "staged"])
def test_the_full_preset_refuses_a_tree_with_changes(repo, change):
    if change == "edit":
        (repo / "scene.gltf").write_text("{\"changed\": 1}\n")
    elif change == "untracked":
        (repo / "new_scene.gltf").write_text("{}\n")
    else:
        (repo / "staged.txt").write_text("x\n")
        subprocess.run(["git", "-C", str(repo), "add", "staged.txt"], check=True)
    with pytest.raises(sweep.DirtyTree) as refused:
        sweep.require_clean_tree(sweep.FULL, repo)
    message = str(refused.value)
    assert "full preset" in message and "Commit them" in message and "git stash -u" in message
    assert ("scene.gltf" if change == "edit" else "new_scene.gltf" if change == "untracked" else "staged.txt") \
        in message
    sweep.require_clean_tree(sweep.CI, repo)  # ci runs on any tree


def test_outside_a_checkout_nothing_names_the_tree(tmp_path):
    assert sweep.tree_changes(tmp_path / "nowhere")


def test_only_a_clean_full_run_is_published():
    path = xilight_runner.REPO_ROOT / "scripts" / "report.py"
    spec = importlib.util.spec_from_file_location("report_script", path)
    script = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(script)
    full = {"format": sweep.FORMAT, "config": {"name": "full"}, "machine": {"commit": "abc1234", "clean": True}}
    assert script.publishable(full) is None
    assert "ci preset" in script.publishable({**full, "config": {"name": "ci"}})
    dirty = {**full, "machine": {"commit": "abc1234+uncommitted changes", "clean": False}}
    assert "changes" in script.publishable(dirty)
    assert "format" in script.publishable({**full, "format": 1})
