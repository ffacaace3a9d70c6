"""The FMU under masters that round time their own way (docs/fmu.md, "Time keeping"):
libcosim (through libcosimpy) truncates step sizes to whole nanoseconds, fmpy.simulate_fmu
computes t = start + k*h. Every step must finish the passage it reaches: after step k,
`passages` is k, never k - 1."""
import fmpy
from fmpy.fmi2 import FMU2Slave
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
from libcosimpy.CosimObserver import CosimObserver
from libcosimpy.CosimSlave import CosimLocalSlave


log_output_level(CosimLogLevel.WARNING)


def refs(path):
    md = fmpy.read_model_description(path)
    return md, {v.name: v.valueReference for v in md.modelVariables}


def exact_passages(path, passages, settings=None, start=0.0):
    """passageDuration, and the settlement after `passages` steps of exactly passageDuration
    (the project's own master's way)."""
    md, vr = refs(path)
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(path),
                    modelIdentifier="TrackSettlement", instanceName="exact")
    fmu.instantiate()
    fmu.setupExperiment(startTime=start)
    fmu.enterInitializationMode()
    for name, value in (settings or {}).items():
        fmu.setReal([vr[name]], [value])
    fmu.exitInitializationMode()
    d = fmu.getReal([vr["passageDuration"]])[0]
    t = start
    for _ in range(passages):
        fmu.doStep(currentCommunicationPoint=t, communicationStepSize=d)
        t += d
    settlement = [vr[v.name] for v in md.modelVariables if v.name.endswith("].settlement")]
    out = fmu.getReal(settlement)
    fmu.terminate()
    fmu.freeInstance()
    return d, out


def libcosim_ns_truncated(path, passages):
    """libcosim with the passage duration as its step size (truncated to whole ns): the
    passages after each step and the final settlement."""
    md, vr = refs(path)
    d, _ = exact_passages(path, 0)
    h_ns = int(d * 1e9)  # libcosim's truncation
    execution = CosimExecution.from_step_size(h_ns)
    slave = execution.add_local_slave(CosimLocalSlave(fmu_path=path, instance_name="track"))
    observer = CosimObserver.create_last_value()
    execution.add_observer(observer)
    counts = []
    for _ in range(passages):
        assert execution.step(1)
        counts.append(observer.last_integer_values(slave, [vr["passages"]])[0])
    settlement = [vr[v.name] for v in md.modelVariables if v.name.endswith("].settlement")]
    return d, h_ns, counts, observer.last_real_values(slave, settlement)


def test_libcosim_nanosecond_truncated_steps_finish_every_passage(default_fmu):
    d, h_ns, counts, settlement = libcosim_ns_truncated(default_fmu, 100)
    assert d - h_ns * 1e-9 > 0, "libcosim's step is shorter than the passage"
    assert counts == list(range(1, 101)), "a passage left unfinished"
    _, exact = exact_passages(default_fmu, 100)
    assert settlement == exact, "the same passages, bit for bit"


def fmpy_passage_grid(path, passages, start):
    """fmpy.simulate_fmu with output_interval = passageDuration; `passages` per output row."""
    settings = {"solver.timeStep": 5e-3}  # 210 internal steps a passage: a quick test
    d, _ = exact_passages(path, 0, settings, start)
    result = fmpy.simulate_fmu(path, start_time=start, stop_time=start + passages * d,
                               output_interval=d, start_values=settings, output=["passages"])
    return list(result["passages"])


def test_fmpy_simulate_fmu_over_ten_thousand_passages_finishes_every_passage(default_fmu):
    # A start time of 2e5 s makes the drift of a running sum against fmpy's start + k*h show
    # well within 10 000 passages.
    rows = fmpy_passage_grid(default_fmu, 10_000, start=2.0e5)
    assert len(rows) == 10_001
    lagging = [k for k, p in enumerate(rows) if p != k]
    assert lagging == [], f"passages lag from output row {lagging[:1]}"


def test_libcosim_run_with_continue_run_reaches_its_stop_time_with_the_failure_flagged(default_fmu):
    # sigma_u so low that every sleeper fails at the end of the first passage.
    md, vr = refs(default_fmu)
    d, _ = exact_passages(default_fmu, 0)
    h_ns = int(d * 1e9)

    def run(continue_run):
        execution = CosimExecution.from_step_size(h_ns)
        slave = execution.add_local_slave(CosimLocalSlave(fmu_path=default_fmu, instance_name="track"))
        execution.real_initial_value(slave, vr["settlement.semi.sigmaT0"], 0.0)
        execution.real_initial_value(slave, vr["settlement.semi.sigmaU"], 1e3)
        execution.boolean_initial_value(slave, vr["failure.continueRun"], continue_run)
        observer = CosimObserver.create_last_value()
        execution.add_observer(observer)
        ok = execution.simulate_until(5 * h_ns)
        return ok, execution.status().current_time, observer, slave

    ok, now, observer, slave = run(True)
    assert ok and now == 5 * h_ns, "reaches its stop time"
    assert observer.last_integer_values(slave, [vr["passages"]]) == [5]
    assert observer.last_boolean_values(slave, [vr["trackFailed"]]) == [True]
    assert observer.last_integer_values(slave, [vr["failedSleepers"]])[0] > 0
    # Without the parameter libcosim stops at the failure (fmi2Discard, fmi2Terminated).
    ok, now, _, _ = run(False)
    assert not ok and now < 5 * h_ns
