"""The wheel ships the MJCF and gait tables: a non-editable install finds them."""

import os
import subprocess
import sys
import zipfile
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def test_installed_wheel_finds_its_assets(tmp_path):
    subprocess.run(
        [sys.executable, "-m", "pip", "wheel", str(ROOT), "--no-deps", "--no-build-isolation", "-q", "-w", str(tmp_path)],
        check=True,
        capture_output=True,
    )
    wheel = next(tmp_path.glob("gaitgym-*.whl"))
    names = zipfile.ZipFile(wheel).namelist()
    assert "assets/ankle/ankle.xml" in names and "assets/gait/normative_gait.json" in names
    venv = tmp_path / "venv"
    # no PYTHONPATH: a source tree on it would make pip skip the install and answer the import
    clean = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    subprocess.run([sys.executable, "-m", "venv", str(venv)], check=True)
    pip = [str(venv / "bin" / "python"), "-m", "pip", "install", "-q", "--no-deps", "--no-index", str(wheel)]
    subprocess.run(pip, check=True, capture_output=True, env=clean)
    site = next(venv.glob("lib/python*/site-packages"))
    code = "from assets import asset_path; print(asset_path('ankle', 'ankle.xml')); print(asset_path('gait', 'normative_gait.json'))"
    out = subprocess.run(
        [str(venv / "bin" / "python"), "-c", code], cwd=tmp_path, env=clean, capture_output=True, text=True, check=True
    ).stdout
    paths = [Path(p) for p in out.split()]
    assert all(p.is_file() and site in p.parents for p in paths), paths
