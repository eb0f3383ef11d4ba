"""cmake --install puts an importable kicker package beside the configs:
imported from another directory with only PYTHONPATH set, it finds
share/kicker of its prefix and plays. Needs the build directory
(KICKER_BUILD_DIR, set by the CTest test python_pytest)."""

import os
import subprocess
import sys

import pytest

BUILD = os.environ.get("KICKER_BUILD_DIR")
SITE = os.environ.get("KICKER_PYTHON_INSTALL_DIR")


@pytest.mark.skipif(not BUILD or not SITE, reason="run through ctest (KICKER_BUILD_DIR unset)")
def test_the_installed_package_imports_and_plays_from_any_directory(tmp_path):
    prefix = tmp_path / "prefix"
    done = subprocess.run(["cmake", "--install", BUILD, "--prefix", str(prefix)], capture_output=True, text=True)
    assert done.returncode == 0, f"cmake --install failed (is the whole project built?):\n{done.stdout}{done.stderr}"
    env = {k: v for k, v in os.environ.items() if k not in ("KICKER_DATA_DIR", "PYTHONPATH")}
    env["PYTHONPATH"] = str(prefix / SITE)
    code = (
        "import kicker, sys\n"
        "print(kicker.__file__)\n"
        "print(kicker.data_dir())\n"
        "env = kicker.MdpEnv(episode_seconds=5.0)\n"
        "state, info = env.reset(seed=1)\n"
        "print(env.state_name(state), int(info['action_mask'].sum()))\n"
    )
    work = tmp_path / "elsewhere"
    work.mkdir()
    out = subprocess.run([sys.executable, "-c", code], cwd=work, env=env, capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    module, data, played = out.stdout.splitlines()
    assert module.startswith(str(prefix))
    assert os.path.samefile(data, prefix / "share" / "kicker")
    name, allowed = played.split()
    assert int(allowed) > 0
