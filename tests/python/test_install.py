"""`cmake --install` puts an importable package in a site-packages-style folder under the prefix."""
import os
import subprocess
import sys

import pytest


@pytest.mark.skipif("AIRET_BUILD_DIR" not in os.environ, reason="run by CTest (needs the build)")
def test_installed_package_imports_from_the_prefix(tmp_path):
    prefix = tmp_path / "prefix"
    subprocess.run(["cmake", "--install", os.environ["AIRET_BUILD_DIR"], "--prefix", str(prefix),
                    "--component", "python"], check=True, capture_output=True)
    site = prefix / os.environ["AIRET_PYTHON_INSTALL_DIR"]
    assert (site / "airet" / "__init__.py").exists() and (site / "airet" / "_core.pyi").exists()
    env = dict(os.environ, PYTHONPATH=str(site))
    done = subprocess.run([sys.executable, "-c",
                           "import airet; print(airet.__file__); print(airet.softmax([0.0, 0.0]))"],
                          env=env, capture_output=True, text=True, check=True)
    assert done.stdout.splitlines()[0].startswith(str(site))
    assert "0.5" in done.stdout
