"""Fixtures for the fmpy tests: the default FMU and small custom-track FMUs, all built from
the current sources (scripts/build-fmu: cargo build --release, the FMU's binary for glibc 2.17
with cargo zigbuild, the packager), so the FMU and the native `tracksettle native-run` side
always come from the same sources."""
import os
import shutil
import subprocess
import zipfile

import pytest

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
DATA = os.path.join(ROOT, "tests", "python", "data")
TRACKSETTLE = os.path.join(ROOT, "target", "release", "tracksettle")
DEFAULT_FMU = os.path.join(ROOT, "fmu", "TrackSettlement.fmu")


@pytest.fixture(scope="session")
def built():
    """Build once per session (a no-op when up to date); TRACKSETTLE_NO_BUILD=1 skips it."""
    if not os.environ.get("TRACKSETTLE_NO_BUILD"):
        subprocess.run(["bash", os.path.join(ROOT, "scripts", "build-fmu")], check=True, cwd=ROOT)
    assert os.path.isfile(DEFAULT_FMU), "scripts/build-fmu did not write fmu/TrackSettlement.fmu"
    return DEFAULT_FMU


@pytest.fixture(scope="session")
def default_fmu(built):
    return built


def package(track, out, *extra):
    """An FMU of `track`, with the same binary as the default FMU (scripts/build-fmu)."""
    subprocess.run(
        ["bash", os.path.join(ROOT, "scripts", "build-fmu"), "--track", track, "-o", out, *extra],
        check=True, cwd=ROOT, stdout=subprocess.DEVNULL,
    )
    return out


@pytest.fixture(scope="session")
def soft_stiff_fmu(built, tmp_path_factory):
    """12 sleepers: 1-6 soft (60 MN/m), 7-12 stiff (130 MN/m)."""
    d = tmp_path_factory.mktemp("soft_stiff")
    return package(os.path.join(DATA, "soft_stiff.csv"), str(d / "SoftStiff.fmu"))


@pytest.fixture(scope="session")
def soft_stiff_config(soft_stiff_fmu, tmp_path_factory):
    """The FMU's resources/model.json, for the native run (same defaults, no FMU involved)."""
    d = tmp_path_factory.mktemp("soft_stiff_config")
    with zipfile.ZipFile(soft_stiff_fmu) as z:
        z.extract("resources/model.json", d)
    return str(d / "resources" / "model.json")
