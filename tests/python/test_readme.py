"""README.md's commands, run as typed: every fenced block after a `<!-- readme-test -->` line
(shell blocks with bash, Python blocks with the venv's python), in a scratch directory that
sees the checkout's target/, fmu/, scripts/ and .venv/, with fewer cycles than the README
asks for (the only edit: `cycles = 1000000` and `--cycles 100000` made small)."""
import json
import os
import re
import subprocess
import sys

from conftest import ROOT

SMALLER = [("cycles = 1000000", "cycles = 2000"), ("--cycles 100000", "--cycles 10000")]


def readme_blocks():
    text = open(os.path.join(ROOT, "README.md"), encoding="utf-8").read()
    return re.findall(r"^<!-- readme-test -->\n```(\w+)\n(.*?)^```", text, re.S | re.M)


def scratch(tmp_path):
    for name in ("target", "fmu", "scripts", ".venv"):
        os.symlink(os.path.join(ROOT, name), tmp_path / name)
    return tmp_path


def run_block(lang, code, cwd):
    for a, b in SMALLER:
        code = code.replace(a, b)
    cmd = ["bash", "-euo", "pipefail", "-c", code] if lang == "sh" else [sys.executable, "-c", code]
    r = subprocess.run(cmd, cwd=cwd, capture_output=True, text=True)
    assert r.returncode == 0, f"README block failed:\n{code}\nstdout:\n{r.stdout}\nstderr:\n{r.stderr}"
    return r


def test_readme_blocks_are_found():
    blocks = readme_blocks()
    langs = [lang for lang, _ in blocks]
    assert langs.count("sh") >= 2 and "python" in langs, langs
    text = "\n".join(code for _, code in blocks)
    for command in ("tracksettle track", "tracksettle run", "fmpy validate", "fmpy simulate", "--output-file",
                    "run_fmpy.py --vehicle freight --speed-kmh", "simulate_fmu"):
        assert command in text, command
    for a, _ in SMALLER:
        assert a in text, f"{a!r}: the README changed, update SMALLER"


def test_readme_commands_run_as_typed(default_fmu, tmp_path):
    cwd = scratch(tmp_path)
    outputs = [run_block(lang, code, cwd) for lang, code in readme_blocks()]
    # The quickstart: own track, minimal configuration, the FMU for it built by `run`.
    summary = json.load(open(cwd / "out" / "my" / "run" / "summary.json"))
    assert summary["complete"] and summary["cycles"] == 2000.0
    assert summary["config"]["law"]["name"] == "semi-analytical"
    assert (cwd / "out" / "my" / "run" / "TrackSettlement-track.fmu").is_file()
    sleepers = open(cwd / "out" / "my" / "run" / "sleepers.csv").read().splitlines()
    assert len(sleepers) == 1 + 100
    # fmpy: validation, simulate with its CSV, the preset through run_fmpy.py.
    text = "".join(o.stdout for o in outputs)
    assert "No problems found" in text
    assert len(open(cwd / "out" / "fmpy-simulate.csv").read().splitlines()) > 2
    assert "vehicle.speed = 27.7778 m/s (100 km/h)" in text
    # The 20-line script printed its rows.
    assert re.search(r"N =\s+140000", text), text
