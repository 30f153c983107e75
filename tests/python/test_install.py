"""The installed package: `cmake --install` to a temporary prefix, then the package
imported from there (DELTASEEK_DATA_DIR unset) finds the installed scenes and gives the
Hall B counts."""

import os
import pathlib
import subprocess
import sys

import pytest


def test_installed_package_finds_installed_scenes(tmp_path):
    build = os.environ.get("DELTASEEK_BUILD_DIR")
    if not build:
        pytest.skip("DELTASEEK_BUILD_DIR not set (ctest sets it)")
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", build, "--prefix", str(prefix)], check=True,
                   capture_output=True)
    package = prefix / "lib" / "python3" / "dist-packages"
    assert sorted(p.name for p in (package / "deltaseek").iterdir() if p.suffix != ".so") == \
        ["__init__.py", "__init__.pyi", "_install.py", "py.typed"]
    env = {k: v for k, v in os.environ.items() if k != "DELTASEEK_DATA_DIR"}
    env["PYTHONPATH"] = str(package)
    script = ("import deltaseek, os\n"
              "print(deltaseek.__file__)\n"
              "print(deltaseek.shipped_scenes_dir())\n"
              "e = deltaseek.Engine.from_scene_folder(deltaseek.default_scene_dir())\n"
              "c = e.score_changes(e.candidate_poses().chassis)\n"
              "print(*c.admissible().sum(axis=1))\n")
    out = subprocess.run([sys.executable, "-c", script], check=True, capture_output=True,
                         text=True, env=env, cwd=tmp_path).stdout.splitlines()
    assert pathlib.Path(out[0]).is_relative_to(package)
    assert out[1] == str(prefix / "share" / "deltaseek")
    assert out[2] == "30 23 0 0 10 14 16 29"
    # DELTASEEK_DATA_DIR still wins.
    env["DELTASEEK_DATA_DIR"] = str(tmp_path)
    out = subprocess.run([sys.executable, "-c", "import deltaseek; print(deltaseek.shipped_scenes_dir())"],
                         check=True, capture_output=True, text=True, env=env).stdout
    assert out.strip() == str(tmp_path)
