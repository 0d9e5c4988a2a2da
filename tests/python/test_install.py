"""`cmake --install` puts the package where /usr/bin/python3 finds it (staged with DESTDIR)."""

import os
import pathlib
import shutil
import subprocess
import sys

import pytest


def test_install_puts_an_importable_package_on_the_interpreters_path(tmp_path):
    binary = os.environ.get("EVOBALL_BINARY_DIR")
    site = os.environ.get("EVOBALL_PYTHON_SITE")
    if not binary or not site or not shutil.which("cmake"):
        pytest.skip("ctest sets EVOBALL_BINARY_DIR and EVOBALL_PYTHON_SITE")
    env = dict(os.environ, DESTDIR=str(tmp_path))
    subprocess.run(["cmake", "--install", binary, "--component", "Unspecified"], env=env,
                   check=True, capture_output=True)
    staged = pathlib.Path(str(tmp_path) + site)
    assert (staged / "evoball" / "__init__.py").exists()
    assert list((staged / "evoball").glob("_core*.so"))
    # the install directory is one the interpreter searches (for the default /usr/local prefix)
    if site.startswith("/usr/local/"):
        assert site in sys.path
    probe = ("import evoball; assert evoball.__file__.startswith(%r); print(evoball.__version__)"
             % str(staged))
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(staged)
    out = subprocess.run([sys.executable, "-c", probe], env=env, cwd=tmp_path, check=True,
                         capture_output=True, text=True)
    assert out.stdout.strip().count(".") == 2
