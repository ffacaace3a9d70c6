"""A newcomer's routes through fmpy: scripts/run_fmpy.py with a vehicle preset sets every
vehicle parameter of the preset (as the FMU ships it in resources/vehicles/), read back
through fmpy, with the speed given in km/h and shown beside its m/s."""
import json
import os
import subprocess
import sys
import zipfile

import fmpy

from conftest import ROOT

RUN_FMPY = os.path.join(ROOT, "scripts", "run_fmpy.py")


def vehicle_variables(fmu):
    md = fmpy.read_model_description(fmu)
    return {v.name for v in md.modelVariables
            if v.causality == "parameter" and v.name.split(".")[0] in ("vehicle", "contact")}


def run_fmpy(fmu, tmp_path, *extra):
    out = tmp_path / "read-back.json"
    r = subprocess.run(
        [sys.executable, RUN_FMPY, "--fmu", fmu, "--passages", "1", "--delta-n", "100",
         "--csv", str(tmp_path / "s.csv"), "--plot", "", "--parameters-out", str(out), *extra],
        capture_output=True, text=True,
    )
    assert r.returncode == 0, r.stderr
    return r.stdout, json.load(open(out))


def test_vehicle_preset_sets_every_vehicle_parameter(soft_stiff_fmu, tmp_path):
    with zipfile.ZipFile(soft_stiff_fmu) as z:
        preset = json.loads(z.read("resources/vehicles/freight.json"))
    # The preset covers every vehicle parameter of the FMU.
    assert set(preset) == vehicle_variables(soft_stiff_fmu)
    stdout, got = run_fmpy(soft_stiff_fmu, tmp_path, "--vehicle", "freight", "--speed-kmh", "100")
    want = dict(preset, **{"vehicle.speed": 100 / 3.6})
    for name, value in want.items():
        assert got[name] == value, name
    # The packaged FMU starts as the Class 91: the freight values really were set.
    assert got["vehicle.axleLoad"] == 22500.0 and got["vehicle.unsprungMass"] == 1350.0
    assert "vehicle.speed = 27.7778 m/s (100 km/h)" in stdout, stdout


def test_vehicle_preset_speed_is_the_presets_unless_given(soft_stiff_fmu, tmp_path):
    with zipfile.ZipFile(soft_stiff_fmu) as z:
        preset = json.loads(z.read("resources/vehicles/freight.json"))
    stdout, got = run_fmpy(soft_stiff_fmu, tmp_path, "--vehicle", "freight")
    assert got["vehicle.speed"] == preset["vehicle.speed"]
    assert "(80 km/h)" in stdout, stdout


def test_unknown_vehicle_preset_names_the_presets(soft_stiff_fmu, tmp_path):
    r = subprocess.run([sys.executable, RUN_FMPY, "--fmu", soft_stiff_fmu, "--vehicle", "tgv", "--plot", ""],
                       capture_output=True, text=True)
    assert r.returncode != 0
    assert "resources/vehicles/tgv.json" in r.stderr and "class91, freight" in r.stderr, r.stderr


def test_a_speed_set_in_m_per_s_is_shown_in_km_per_h(soft_stiff_fmu, tmp_path):
    stdout, got = run_fmpy(soft_stiff_fmu, tmp_path, "--set", "vehicle.speed=100")
    assert got["vehicle.speed"] == 100.0
    assert "vehicle.speed = 100 m/s (360 km/h)" in stdout, stdout
