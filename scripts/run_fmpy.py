#!/usr/bin/env python3
"""The long-term settlement loop, scripted in Python through fmpy's low-level FMU2Slave API.

One fmi2DoStep of passageDuration is one vehicle passage; at its end the FMU applies
cyclesPerPassage (delta N) load cycles of the selected law. This script instantiates
TrackSettlement.fmu, sets the vehicle (a preset from the FMU's resources/vehicles/, every
vehicle parameter of it), the parameters and the law from the command line, steps passage
by passage until the requested number of cycles, writes the statistics per passage to a CSV
(and, with --sleepers, every sleeper's settlement), and plots mean and max settlement
against N with matplotlib.

Examples (after scripts/build-fmu):
    .venv/bin/python scripts/run_fmpy.py                       # case study 1, law 4, 500 000 cycles
    .venv/bin/python scripts/run_fmpy.py --law 3 --cycles 100000 --delta-n 1000
    .venv/bin/python scripts/run_fmpy.py --vehicle freight --speed-kmh 100 --cycles 100000
    .venv/bin/python scripts/run_fmpy.py --set vehicle.speed=22.2 --set vehicle.axleLoad=22500

Speeds are in m/s on the FMU (vehicle.speed = km/h / 3.6); every speed set is printed with
its km/h beside it.
"""
import json
import argparse
import csv
import os
import shutil
import sys
import time

import fmpy
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import FMU2Slave

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))


def parse_args(argv=None):
    p = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--fmu", default=os.path.join(ROOT, "fmu", "TrackSettlement.fmu"), help="the FMU (default: fmu/TrackSettlement.fmu)")
    p.add_argument("--vehicle", metavar="PRESET", help="set every vehicle parameter from the FMU's resources/vehicles/PRESET.json (class91 or freight; default: the FMU's start values)")
    p.add_argument("--speed-kmh", type=float, help="vehicle.speed in km/h (set on the FMU as m/s = km/h / 3.6)")
    p.add_argument("--parameters-out", metavar="FILE", help="write every variable this script set, as read back from the FMU after initialisation, to this JSON file")
    p.add_argument("--law", type=int, help="settlement.law: 0 external, 1 Guerin, 2 Sato, 3 Frohling, 4/5 semi-analytical (default: the FMU's)")
    p.add_argument("--delta-n", type=float, default=5000.0, help="cyclesPerPassage, the load cycles applied per passage (default 5000)")
    p.add_argument("--cycles", type=float, default=500_000.0, help="total load cycles N to reach (default 500000)")
    p.add_argument("--passages", type=int, help="number of passages instead of --cycles")
    p.add_argument("--set", action="append", default=[], metavar="NAME=VALUE", help="set any parameter by its FMU name (repeatable)")
    p.add_argument("--increment", type=float, default=0.0, help="law 0 only: settlementIncrement of every sleeper per passage [m]")
    p.add_argument("--csv", default=os.path.join(ROOT, "out", "fmpy", "settlement.csv"), help="statistics per passage")
    p.add_argument("--sleepers", help="also write every sleeper's settlement per passage to this CSV")
    p.add_argument("--plot", default=os.path.join(ROOT, "out", "fmpy", "settlement.png"), help="plot of mean and max settlement vs N ('' for none)")
    p.add_argument("--quiet", action="store_true")
    return p.parse_args(argv)


def run(args):
    md = fmpy.read_model_description(args.fmu)
    var = {v.name: v for v in md.modelVariables}
    n = sum(1 for k in var if k.startswith("sleeper[") and k.endswith("].stiffness"))
    unzipdir = fmpy.extract(args.fmu)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier=md.coSimulation.modelIdentifier, instanceName="run_fmpy")
    rows, sleeper_rows = [], []
    try:
        fmu.instantiate()
        fmu.setupExperiment(startTime=0.0)
        fmu.enterInitializationMode()
        settings = {"cyclesPerPassage": args.delta_n}
        if args.vehicle:
            settings.update(vehicle_preset(unzipdir, args.vehicle))
        if args.speed_kmh is not None:
            if any(s.partition("=")[0] == "vehicle.speed" for s in args.set):
                sys.exit("run_fmpy: give --speed-kmh or --set vehicle.speed=M_PER_S, not both")
            settings["vehicle.speed"] = args.speed_kmh / 3.6
        if args.law is not None:
            settings["settlement.law"] = args.law
        for s in args.set:
            name, _, value = s.partition("=")
            if name not in var:
                sys.exit(f"run_fmpy: --set {s}: the FMU has no variable {name!r}")
            settings[name] = value
        if args.increment:
            for i in range(1, n + 1):
                settings[f"sleeper[{i}].settlementIncrement"] = args.increment
        for name, value in settings.items():
            v = var[name]
            if v.type == "Real":
                fmu.setReal([v.valueReference], [float(value)])
            elif v.type == "Integer":
                fmu.setInteger([v.valueReference], [int(value)])
            elif v.type == "Boolean":
                fmu.setBoolean([v.valueReference], [str(value).lower() in ("1", "true")])
        fmu.exitInitializationMode()
        vr = lambda name: var[name].valueReference  # noqa: E731
        read_back = {name: get(fmu, var[name]) for name in settings}
        if not args.quiet:
            print(describe(read_back, args.vehicle))
        if args.parameters_out:
            os.makedirs(os.path.dirname(os.path.abspath(args.parameters_out)), exist_ok=True)
            with open(args.parameters_out, "w") as f:
                json.dump(read_back, f, indent=1, sort_keys=True)
        stats = [vr(k) for k in ("cycles", "settlementMean", "settlementMax", "settlementStd")]
        settle = [vr(f"sleeper[{i}].settlement") for i in range(1, n + 1)]
        passages = args.passages if args.passages is not None else int(round(args.cycles / args.delta_n))
        t = 0.0
        cycles, mean, smax, std = fmu.getReal(stats)
        start = {"passage": 0, "time": t, "cycles": cycles, "mean": mean, "max": smax, "std": std, "failed": 0}
        law = fmu.getInteger([vr("settlement.law")])[0]
        t0 = time.perf_counter()
        for k in range(1, passages + 1):
            duration = fmu.getReal([vr("passageDuration")])[0]
            try:
                fmu.doStep(currentCommunicationPoint=t, communicationStepSize=duration)
            except FMICallException as e:
                print(f"run_fmpy: passage {k}: {e} (a settlement law failed; see the log above)", file=sys.stderr)
                break
            t += duration
            cycles, mean, smax, std = fmu.getReal(stats)
            failed = fmu.getInteger([vr("failedSleepers")])[0]
            rows.append({"passage": k, "time": t, "cycles": cycles, "mean": mean, "max": smax, "std": std, "failed": failed})
            if args.sleepers:
                sleeper_rows.append([k, cycles] + list(fmu.getReal(settle)))
            if not args.quiet and (k % max(1, passages // 10) == 0 or k == passages):
                print(f"passage {k:6d}  N = {cycles:10.0f}  mean {mean * 1e3:8.4f} mm  max {smax * 1e3:8.4f} mm  ({time.perf_counter() - t0:.1f} s)")
        fmu.terminate()
    finally:
        fmu.freeInstance()
        shutil.rmtree(unzipdir, ignore_errors=True)
    write_outputs(args, rows, sleeper_rows, n, law, start)
    return rows


def vehicle_preset(unzipdir, preset):
    """{FMU variable: value} of every vehicle parameter of `preset`, from the FMU itself."""
    d = os.path.join(unzipdir, "resources", "vehicles")
    path = os.path.join(d, f"{preset}.json")
    if not os.path.isfile(path):
        have = sorted(f[:-5] for f in os.listdir(d) if f.endswith(".json")) if os.path.isdir(d) else []
        sys.exit(f"run_fmpy: --vehicle {preset}: the FMU has no resources/vehicles/{preset}.json (presets: {', '.join(have) or 'none'})")
    with open(path) as f:
        return json.load(f)


def get(fmu, v):
    """A variable's value through fmpy, by its type."""
    if v.type == "Real":
        return fmu.getReal([v.valueReference])[0]
    if v.type == "Integer":
        return fmu.getInteger([v.valueReference])[0]
    return bool(fmu.getBoolean([v.valueReference])[0])


def describe(values, preset):
    """One line of what was set, vehicle.speed with its km/h beside it."""
    shown = []
    for name, value in values.items():
        if name == "vehicle.speed":
            shown.append(f"vehicle.speed = {value:.6g} m/s ({value * 3.6:.6g} km/h)")
        elif not name.startswith("sleeper["):
            shown.append(f"{name} = {value:.6g}" if isinstance(value, float) else f"{name} = {value}")
    head = f"vehicle {preset} (every vehicle parameter from the FMU's resources/vehicles/{preset}.json); " if preset else ""
    return head + "set: " + ", ".join(shown)


LAWS = {0: "external", 1: "Guérin", 2: "Sato", 3: "Fröhling", 4: "semi-analytical (closed form)", 5: "semi-analytical (Eq. 8)"}


def write_outputs(args, rows, sleeper_rows, n, law, start):
    """The CSVs hold one row per passage (none for N = 0); the plot starts at N = 0."""
    if args.csv:
        os.makedirs(os.path.dirname(os.path.abspath(args.csv)), exist_ok=True)
        with open(args.csv, "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=["passage", "time", "cycles", "mean", "max", "std", "failed"])
            w.writeheader()
            for r in rows:
                w.writerow({k: repr(v) if isinstance(v, float) else v for k, v in r.items()})
    if args.sleepers:
        os.makedirs(os.path.dirname(os.path.abspath(args.sleepers)), exist_ok=True)
        with open(args.sleepers, "w", newline="") as f:
            w = csv.writer(f)
            w.writerow(["passage", "cycles"] + [f"settlement_{i}" for i in range(1, n + 1)])
            for r in sleeper_rows:
                w.writerow([repr(x) if isinstance(x, float) else x for x in r])
    if args.plot and rows:
        import matplotlib

        matplotlib.use("Agg")
        import matplotlib.pyplot as plt

        curve = [start] + rows
        N = [r["cycles"] for r in curve]
        fig, ax = plt.subplots(figsize=(7, 4.5))
        ax.plot(N, [r["mean"] * 1e3 for r in curve], label="mean")
        ax.plot(N, [r["max"] * 1e3 for r in curve], label="max")
        ax.set_xlabel("load cycles N")
        ax.set_ylabel("settlement [mm]")
        ax.set_title(f"TrackSettlement through fmpy: {n} sleepers, law {law} {LAWS.get(law, '')}, ΔN = {args.delta_n:g}", fontsize=10)
        ax.grid(True, alpha=0.3)
        ax.legend()
        os.makedirs(os.path.dirname(os.path.abspath(args.plot)), exist_ok=True)
        fig.savefig(args.plot, dpi=120, bbox_inches="tight")
        plt.close(fig)
    if not args.quiet:
        print(f"wrote {args.csv}" + (f", {args.sleepers}" if args.sleepers else "") + (f", {args.plot}" if args.plot and rows else ""))


if __name__ == "__main__":
    run(parse_args())
