"""tools/examples/es_homing.py runs (a few generations) and writes its figure."""

import os
import subprocess
import sys

from conftest import SOURCE


def test_es_homing_example_runs(tmp_path):
    out = tmp_path / "paths.png"
    done = subprocess.run([sys.executable, str(SOURCE / "tools/examples/es_homing.py"),
                           "--generations", "3", "--out", str(out)], cwd=SOURCE,
                          capture_output=True, text=True, env=dict(os.environ))
    assert done.returncode == 0, done.stderr
    assert "bullet: mean fitness" in done.stdout
    assert out.stat().st_size > 10000
