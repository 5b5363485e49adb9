"""`master set-start IN.fmu OUT.fmu name=value ...`: a copy of an FMU with other start
values, for importers that cannot set some variables. libcosim (libcosimpy 0.0.6, an
importer that is not ours) ignores Enumeration variables ("FMI 2.0 Enumeration
variable type not supported, variable with name fidelity will be ignored"), so its
users reached neither `fidelity` nor `tank.shape`; a copy with `fidelity = ancf` baked
in runs the ANCF liquid there. Our FMUs take their defaults from their own
modelDescription.xml at fmi2Instantiate, so the copy is an FMU whose description and
behaviour agree, as the standard asks.

Needs target/fmu/fluid.fmu (scripts/build-fmus); builds the master."""

from __future__ import annotations

import subprocess
import zipfile
from pathlib import Path

import fmpy
import pytest
from fmpy.fmi2 import FMU2Slave

from harness import FMU_PATH, Log, callbacks_for
from test_third_party import master  # noqa: F401 (fixture)

DESCRIPTION = "modelDescription.xml"


def set_start(master, out: Path, *assignments, source=FMU_PATH):
    return subprocess.run([str(master), "set-start", str(source), str(out), *assignments],
                          capture_output=True, text=True)


@pytest.fixture(scope="module")
def ancf_copy(master, tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("copy") / "fluid_ancf.fmu"
    done = set_start(master, out, "fidelity=ancf", "solver.step=0.01")
    assert done.returncode == 0, done.stderr
    assert f"wrote {out} with fidelity = ancf, solver.step = 0.01" in done.stdout
    return out


def libcosim_run(fmu: Path, seconds: float):
    """fluid.fmu alone in libcosim, 10 ms steps: (solver.steps, liquid.min_det_j,
    wrench.f[3]) at the end, and whether `fidelity` was visible to libcosim."""
    from libcosimpy.CosimExecution import CosimExecution
    from libcosimpy.CosimObserver import CosimObserver
    from libcosimpy.CosimSlave import CosimLocalSlave

    ex = CosimExecution.from_step_size(step_size=10_000_000)  # ns
    index = ex.add_local_slave(local_slave=CosimLocalSlave(fmu_path=str(fmu), instance_name="fluid"))
    observer = CosimObserver.create_last_value()
    ex.add_observer(observer=observer)
    refs = {v.name.decode(): v.reference for v in ex.slave_variables(slave_index=index)}
    assert ex.simulate_until(target_time=int(seconds * 1e9))
    steps = observer.last_integer_values(slave_index=index, variable_references=[refs["solver.steps"]])[0]
    det, fz = observer.last_real_values(slave_index=index, variable_references=[refs["liquid.min_det_j"], refs["wrench.f[3]"]])
    return steps, det, fz, "fidelity" in refs


def test_libcosim_runs_the_fidelity_baked_into_a_copy(ancf_copy):
    """The original runs rigid in libcosim (no solver steps, det J = 1); the copy the
    ANCF liquid (5 steps of 10 ms in 50 ms, det J below 1), carrying the same weight to
    1e-4 (measured 6.6e-5: the contact's penetration). libcosim sees no `fidelity`."""
    steps, det, fz, visible = libcosim_run(FMU_PATH, 0.05)
    assert (steps, det, visible) == (0, 1.0, False)
    steps_ancf, det_ancf, fz_ancf, _ = libcosim_run(ancf_copy, 0.05)
    assert steps_ancf == 5 and det_ancf < 1.0, (steps_ancf, det_ancf)
    assert abs(fz_ancf / fz - 1.0) < 1e-4


def test_the_copy_differs_only_in_the_start_values(ancf_copy):
    """Every other entry byte for byte, in the same order; the description only in the
    two start attributes; fmpy reads the new defaults and validates the copy."""
    with zipfile.ZipFile(FMU_PATH) as a, zipfile.ZipFile(ancf_copy) as b:
        assert a.namelist() == b.namelist()
        for name in a.namelist():
            if name != DESCRIPTION:
                assert a.read(name) == b.read(name), name
        old, new = a.read(DESCRIPTION).decode(), b.read(DESCRIPTION).decode()
    changed = [(x, y) for x, y in zip(old.splitlines(), new.splitlines()) if x != y]
    assert len(changed) == 2 and len(old.splitlines()) == len(new.splitlines())
    assert all(x.replace('start="1"', 'start="2"') == y or x.replace('start="0.002"', 'start="0.01"') == y
               for x, y in changed), changed
    md = fmpy.read_model_description(str(ancf_copy))
    starts = {v.name: v.start for v in md.modelVariables}
    assert starts["fidelity"] == "2" and starts["solver.step"] == "0.01"
    assert fmpy.validation.validate_fmu(str(ancf_copy)) == []


def test_the_copy_starts_and_resets_to_its_new_defaults(ancf_copy, tmp_path):
    """fmi2Reset goes back to the description's defaults, not to the built-in ones."""
    md = fmpy.read_model_description(str(ancf_copy))
    s = FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(str(ancf_copy), unzipdir=str(tmp_path / "u")),
                  modelIdentifier="fluid", instanceName="copy")
    s.instantiate()
    vr = next(v.valueReference for v in md.modelVariables if v.name == "fidelity")

    def fidelity():  # values are readable from initialization mode on
        s.setupExperiment(startTime=0.0)
        s.enterInitializationMode()
        return s.getInteger([vr])

    s.setInteger([vr], [3])
    assert fidelity() == [3]
    s.reset()
    assert fidelity() == [2]
    s.freeInstance()


@pytest.mark.parametrize("assignment, words", [
    ("fidelity=cfd", 'fidelity: "cfd" is not an item of Fidelity (rigid, ancf, ancf-ffr, quasi-static, pendulum)'),
    ("fill=2", "fill: 2 is outside its declared range [0, 1]"),
    ("fill=nan", "fill: NaN is not a finite number"),
    ("fidelity=9", "fidelity: 9 is not an item of Fidelity (rigid = 1, ancf = 2, ancf-ffr = 3, quasi-static = 4, pendulum = 5)"),
    ("mesh.n[1]=1.5", "mesh.n[1]: expected an integer (Integer), found float"),
    ("liquid.mass=2", "liquid.mass has causality calculatedParameter"),
    ("wrench.f[1]=1", "wrench.f[1] has causality output"),
    ("densty=900", 'no variable "densty" in model "tankslosh.fluid"'),
    ("density", '"density" is not name=value'),
])
def test_bad_values_are_refused_and_nothing_is_written(master, tmp_path, assignment, words):
    out = tmp_path / "copy.fmu"
    done = set_start(master, out, assignment)
    assert done.returncode == 1 and words in done.stderr, done.stderr
    assert not out.exists()


def test_an_edited_start_that_does_not_hold_refuses_to_instantiate(tmp_path):
    """A description edited by hand past set-start's checks (fill = 2): the FMU does
    not start from it silently; fmi2Instantiate fails, saying which start and why."""
    bad = tmp_path / "bad.fmu"
    with zipfile.ZipFile(FMU_PATH) as a, zipfile.ZipFile(bad, "w") as b:
        for item in a.infolist():
            data = a.read(item)
            if item.filename == DESCRIPTION:
                text = data.decode()
                at = text.index('name="fill"')
                start = text.index('start="0.5"', at)
                data = (text[:start] + 'start="2"' + text[start + len('start="0.5"'):]).encode()
            b.writestr(item, data)
    md = fmpy.read_model_description(str(bad))
    log = Log()
    s = FMU2Slave(guid=md.guid, unzipDirectory=fmpy.extract(str(bad), unzipdir=str(tmp_path / "u")),
                  modelIdentifier="fluid", instanceName="bad")
    callbacks = callbacks_for(log)
    with pytest.raises(Exception, match="Failed to instantiate"):
        s.instantiate(callbacks=callbacks)
    assert any("modelDescription.xml start of 'fill'" in x.message and "outside its range" in x.message
               for x in log), str(log)
