"""The legacy make route: 'make yes-user-plantcell' in a LAMMPS src/ copies the package and
writes plantcell_lammps_version.h from the tree's version.h (no compile: that is LAMMPS')."""

import os
import pathlib
import re
import shutil
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]


def lammps_src():
    build = pathlib.Path(os.environ.get("PLANTCELL_BUILD", ROOT / "build"))
    trees = sorted((build / "lammps-source").glob("lammps-*/src"))
    if not trees:
        pytest.skip("no LAMMPS source tree under build/lammps-source")
    return trees[0]


def test_make_yes_user_plantcell(tmp_path):
    src = lammps_src()
    work = tmp_path / "src"
    # a private copy of the src folder (hard links are enough: the package step writes new files)
    subprocess.run(["cp", "-al", str(src), str(work)], check=True)
    shutil.copytree(ROOT / "src" / "USER-PLANTCELL", work / "USER-PLANTCELL")
    out = subprocess.run(["make", "yes-user-plantcell"], cwd=work, capture_output=True, text=True)
    assert out.returncode == 0, out.stdout + out.stderr
    for f in (ROOT / "src" / "USER-PLANTCELL").glob("*.[ch]*"):
        if f.suffix in (".cpp", ".h"):
            assert (work / f.name).read_text() == f.read_text()
    version = (work / "version.h").read_text()
    day, month, year = re.search(r'LAMMPS_VERSION "(\d+) (\w+) (\d+)"', version).groups()
    months = "Jan Feb Mar Apr May Jun Jul Aug Sep Oct Nov Dec".split()
    number = f"{year}{months.index(month) + 1:02d}{int(day):02d}"
    assert f"#define LAMMPS_VERSION_NUMBER {number}" in (work / "plantcell_lammps_version.h").read_text()
    out = subprocess.run(["make", "no-user-plantcell"], cwd=work, capture_output=True, text=True)
    assert out.returncode == 0
    assert not (work / "bond_plantcell_wall.cpp").exists()
    assert not (work / "plantcell_lammps_version.h").exists()
