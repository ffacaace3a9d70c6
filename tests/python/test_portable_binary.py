"""The binary inside the FMU (binaries/linux64/TrackSettlement.so of fmu/TrackSettlement.fmu,
as scripts/build-fmu builds it) loads on old Linux and exports the FMI 2.0 CS functions only:
1. the newest glibc symbol version it needs is at most 2.17 (RHEL/CentOS 7, Ubuntu 18.04);
2. its exported (defined, global, visible) dynamic symbols are exactly the fmi2 Co-Simulation
   functions of the one list, crates/fmu/src/fmi2_cs_functions.txt;
3. a panic inside it is still caught (it is linked with Zig's unwinder, not libgcc_s).
1 and 2 read the file with binutils' readelf; the library is not loaded for them."""
import os
import re
import subprocess
import sys
import zipfile

import pytest

from conftest import ROOT

FUNCTIONS_FILE = os.path.join(ROOT, "crates", "fmu", "src", "fmi2_cs_functions.txt")
BINARY = "binaries/linux64/TrackSettlement.so"
MAX_GLIBC = (2, 17)


def fmi2_cs_functions():
    with open(FUNCTIONS_FILE) as f:
        names = [line.strip() for line in f]
    return {n for n in names if n and not n.startswith("#")}


@pytest.fixture(scope="module")
def binary(default_fmu, tmp_path_factory):
    d = tmp_path_factory.mktemp("binary")
    with zipfile.ZipFile(default_fmu) as z:
        return z.extract(BINARY, d)


def readelf(*args):
    return subprocess.run(["readelf", "--wide", *args], check=True, capture_output=True,
                          text=True).stdout


def glibc_versions_needed(path):
    """The GLIBC_* versions of the version-needs section (.gnu.version_r): what the dynamic
    loader demands of the system's glibc before it loads the library."""
    text = readelf("--version-info", path)
    _, sep, needs = text.partition("Version needs section")
    assert sep, f"{path} has no version-needs section:\n{text}"
    names = set(re.findall(r"Name: (GLIBC_\S+)", needs))
    assert names, f"{path} needs no GLIBC version at all:\n{needs}"
    bad = sorted(n for n in names if not re.fullmatch(r"GLIBC_\d+(\.\d+)+", n))
    assert not bad, f"{path} needs glibc-internal versions {bad} (no stable ABI)"
    return sorted(tuple(int(x) for x in n[len("GLIBC_"):].split(".")) for n in names)


def exported_symbols(path):
    """{name: type} of the dynamic symbols other objects can bind to: defined (not UND),
    global or weak, default or protected visibility."""
    out = {}
    for line in readelf("--dyn-syms", path).splitlines():
        f = line.split()
        # Num: Value Size Type Bind Vis Ndx Name
        if len(f) < 8 or not f[0].rstrip(":").isdigit():
            continue
        typ, bind, vis, ndx, name = f[3], f[4], f[5], f[6], f[7]
        if ndx == "UND" or bind == "LOCAL" or vis not in ("DEFAULT", "PROTECTED"):
            continue
        out[name.split("@")[0]] = typ
    return out


def test_the_list_is_the_34_functions():
    assert len(fmi2_cs_functions()) == 34


def test_the_binary_needs_glibc_2_17_at_most(binary):
    versions = glibc_versions_needed(binary)
    newest = versions[-1]
    assert newest <= MAX_GLIBC, (
        f"{BINARY} needs GLIBC_{'.'.join(map(str, newest))} "
        f"(all: {['.'.join(map(str, v)) for v in versions]}); it must load on glibc "
        f"{'.'.join(map(str, MAX_GLIBC))}: build it with scripts/build-fmu (cargo zigbuild)")


def test_the_binary_exports_exactly_the_fmi2_cs_functions(binary):
    have = exported_symbols(binary)
    want = fmi2_cs_functions()
    extra = sorted(set(have) - want)
    missing = sorted(want - set(have))
    assert not extra and not missing, f"exported but not FMI 2.0 CS: {extra}; missing: {missing}"
    not_functions = {n: t for n, t in have.items() if t != "FUNC"}
    assert not not_functions, f"exported, but not as functions: {not_functions}"


# Instantiates the library through ctypes with a resources/model.json whose run-in sleeper
# count does not fit an FMI Integer: the variable table panics on it, fmi2Instantiate must
# catch the panic, log it and return NULL. Run in a child process: an uncaught panic aborts.
INSTANTIATE = r"""
import ctypes, re, sys
so, res, md = sys.argv[1:4]
lib = ctypes.CDLL(so)
LOGGER = ctypes.CFUNCTYPE(None, ctypes.c_void_p, ctypes.c_char_p, ctypes.c_int,
                          ctypes.c_char_p, ctypes.c_char_p, ctypes.c_char_p)
@LOGGER
def logger(env, name, status, category, fmt, message):
    print(f"status {status}: {message.decode()}", flush=True)
class Callbacks(ctypes.Structure):
    _fields_ = [("logger", LOGGER), ("allocate", ctypes.c_void_p), ("free", ctypes.c_void_p),
                ("step_finished", ctypes.c_void_p), ("env", ctypes.c_void_p)]
callbacks = Callbacks(logger, None, None, None, None)
lib.fmi2Instantiate.restype = ctypes.c_void_p
guid = re.search(r'guid="([^"]+)"', open(md).read()).group(1)
c = lib.fmi2Instantiate(b"portable", 1, guid.encode(), ("file://" + res).encode(),
                        ctypes.byref(callbacks), 0, 0)
print("returned", "NULL" if c is None else "an instance", flush=True)
"""


def test_a_panic_in_the_binary_is_caught(default_fmu, tmp_path):
    with zipfile.ZipFile(default_fmu) as z:
        z.extractall(tmp_path)
    config = tmp_path / "resources" / "model.json"
    broken, n = re.subn(r'"run_in_sleepers":\s*\d+', '"run_in_sleepers": 3000000000',
                        config.read_text())
    assert n == 1, "resources/model.json has no run_in_sleepers"
    config.write_text(broken)
    run = subprocess.run(
        [sys.executable, "-c", INSTANTIATE, str(tmp_path / BINARY), str(tmp_path / "resources"),
         str(tmp_path / "modelDescription.xml")],
        capture_output=True, text=True, env={**os.environ, "RUST_BACKTRACE": "0"})
    assert run.returncode == 0, f"the process died (exit {run.returncode}):\n{run.stdout}\n{run.stderr}"
    assert "returned NULL" in run.stdout, run.stdout
    assert "fmi2Instantiate: internal error (solver.runInSleepers = 3000000000" in run.stdout, run.stdout
