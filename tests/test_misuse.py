"""Misuse: each call below must return fmi2Error (or null from fmi2Instantiate), send an
error line through the logger callback that starts with the function's name and says
what is wrong, and leave the process running. The slaves here are instantiated with
loggingOn = false: error messages are sent regardless.

After an error the instance is in the error state (FMI 2.0, 4.2.4): only getters,
fmi2Reset, FMU states and fmi2FreeInstance are allowed, and fmi2Reset makes it usable."""

import ctypes
import math
import os
import struct
from ctypes import byref, c_double, c_int, c_size_t, c_uint, c_void_p

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    fmi2Discard,
    fmi2DoStepStatus,
    fmi2Error,
    fmi2LastSuccessfulTime,
    fmi2OK,
    fmi2PendingStatus,
    fmi2Terminated,
)

from harness import Log, Q, WRENCH, callbacks_for, expect_error, expect_logged, raw

H = 0.01


# ---- calls out of order ----

def test_do_step_before_initialization(new_slave):
    s = new_slave()
    expect_error(s, "fmi2DoStep", "not allowed in state Instantiated", s.fmu.doStep, 0.0, H)


def test_get_real_in_the_instantiated_state(new_slave):
    s = new_slave()
    expect_error(s, "fmi2GetReal", "not allowed in state Instantiated", s.get, WRENCH)


def test_exit_initialization_without_enter(new_slave):
    s = new_slave()
    s.fmu.setupExperiment(startTime=0.0)
    expect_error(s, "fmi2ExitInitializationMode", "not allowed in state Instantiated", s.fmu.exitInitializationMode)


def test_setup_experiment_in_initialization_mode(new_slave):
    s = new_slave()
    s.fmu.setupExperiment(startTime=0.0)
    s.fmu.enterInitializationMode()
    expect_error(s, "fmi2SetupExperiment", "not allowed in state InitializationMode", s.fmu.setupExperiment)


def test_setup_experiment_after_initialization(slave):
    expect_error(slave, "fmi2SetupExperiment", "not allowed in state StepComplete", slave.fmu.setupExperiment)


def test_setup_experiment_twice_before_initialization_is_allowed(new_slave):
    """FMI 2.0 leaves the instance in Instantiated after fmi2SetupExperiment, so a second
    call is legal; the last one counts."""
    s = new_slave()
    s.fmu.setupExperiment(startTime=0.0)
    s.initialize(start=2.0)
    s.fmu.doStep(2.0, H)
    expect_error(s, "fmi2DoStep", "but the FMU is at t = 2.01", s.fmu.doStep, 0.0, H)


def test_setup_experiment_with_stop_before_start(new_slave):
    s = new_slave()
    expect_error(s, "fmi2SetupExperiment", "invalid experiment: start time 1, stop time 0.5", s.fmu.setupExperiment, None, 1.0, 0.5)


def test_enter_initialization_twice(new_slave):
    s = new_slave()
    s.fmu.enterInitializationMode()
    expect_error(s, "fmi2EnterInitializationMode", "not allowed in state InitializationMode", s.fmu.enterInitializationMode)


def test_terminate_twice(slave):
    slave.fmu.terminate()
    expect_error(slave, "fmi2Terminate", "not allowed in state Terminated", slave.fmu.terminate)


def test_do_step_after_terminate(slave):
    slave.fmu.terminate()
    slave.get(WRENCH)  # reading is still allowed
    expect_error(slave, "fmi2DoStep", "not allowed in state Terminated", slave.fmu.doStep, 0.0, H)


# ---- the communication step ----

@pytest.mark.parametrize("h", [0.0, -0.01, math.nan, math.inf])
def test_do_step_with_a_step_size_that_is_not_positive_and_finite(slave, h):
    expect_error(slave, "fmi2DoStep", f"communication step size {h:g}".replace("nan", "NaN"), slave.fmu.doStep, 0.0, h)


def test_do_step_at_the_wrong_current_time(slave):
    slave.fmu.doStep(0.0, H)
    expect_error(slave, "fmi2DoStep", "step starts at t = 0, but the FMU is at t = 0.01", slave.fmu.doStep, 0.0, H)


def test_do_step_past_the_stop_time(new_slave):
    s = new_slave().initialize(stop=1.0)
    s.fmu.doStep(0.0, 0.5)
    expect_error(s, "fmi2DoStep", "goes past the stop time 1", s.fmu.doStep, 0.5, 0.6)


def test_cancel_step(slave):
    expect_error(slave, "fmi2CancelStep", "no asynchronous step is in progress", slave.fmu.cancelStep)


def test_a_model_exchange_function(slave):
    mark = len(slave.log)
    status = raw(slave.fmu, "fmi2SetTime", [c_void_p, c_double], slave.fmu.component, 0.5)
    assert status == fmi2Error
    expect_logged(slave, mark, "fmi2SetTime", "this FMU implements Co-Simulation only")


# ---- null pointers where the standard allows none ----

def test_get_real_with_null_arrays(slave):
    mark = len(slave.log)
    args = [c_void_p, c_void_p, c_size_t, c_void_p]
    assert raw(slave.fmu, "fmi2GetReal", args, slave.fmu.component, None, 3, None) == fmi2Error
    expect_logged(slave, mark, "fmi2GetReal", "vr is a null pointer")


def test_get_real_with_a_null_value_array(slave):
    mark = len(slave.log)
    vrs = (c_uint * 3)(*slave.vr(WRENCH[:3]))
    args = [c_void_p, c_void_p, c_size_t, c_void_p]
    assert raw(slave.fmu, "fmi2GetReal", args, slave.fmu.component, vrs, 3, None) == fmi2Error
    expect_logged(slave, mark, "fmi2GetReal", "value is a null pointer")


def test_empty_arrays_may_be_null(slave):
    args = [c_void_p, c_void_p, c_size_t, c_void_p]
    assert raw(slave.fmu, "fmi2GetReal", args, slave.fmu.component, None, 0, None) == fmi2OK
    assert raw(slave.fmu, "fmi2SetReal", args, slave.fmu.component, None, 0, None) == fmi2OK
    assert slave.log == []


def test_set_real_with_null_arrays(slave):
    mark = len(slave.log)
    args = [c_void_p, c_void_p, c_size_t, c_void_p]
    assert raw(slave.fmu, "fmi2SetReal", args, slave.fmu.component, None, 2, None) == fmi2Error
    expect_logged(slave, mark, "fmi2SetReal", "vr is a null pointer")


def test_get_fmu_state_into_null(slave):
    mark = len(slave.log)
    assert raw(slave.fmu, "fmi2GetFMUstate", [c_void_p, c_void_p], slave.fmu.component, None) == fmi2Error
    expect_logged(slave, mark, "fmi2GetFMUstate", "FMUstate is a null pointer")


def test_get_fmu_state_into_a_garbage_pointer(slave):
    """A non-null *FMUstate asks fmi2GetFMUstate to overwrite that state: one this
    instance never made is refused, not written through."""
    garbage = c_void_p(0x1234)
    mark = len(slave.log)
    assert raw(slave.fmu, "fmi2GetFMUstate", [c_void_p, c_void_p], slave.fmu.component, byref(garbage)) == fmi2Error
    expect_logged(slave, mark, "fmi2GetFMUstate", "FMU state was not created by this instance")


def test_set_fmu_state_null(slave):
    mark = len(slave.log)
    assert raw(slave.fmu, "fmi2SetFMUstate", [c_void_p, c_void_p], slave.fmu.component, None) == fmi2Error
    expect_logged(slave, mark, "fmi2SetFMUstate", "FMU state was not created by this instance")


def test_calls_on_a_null_or_freed_instance_are_refused(new_slave):
    s = new_slave()
    step = [c_void_p, c_double, c_double, c_int]
    assert raw(s.fmu, "fmi2DoStep", step, None, 0.0, H, 1) == fmi2Error
    # Free the instance but keep the library loaded: a dangling component is refused too.
    component = s.fmu.component
    s.fmu.fmi2FreeInstance(component)
    assert raw(s.fmu, "fmi2DoStep", step, component, 0.0, H, 1) == fmi2Error
    s.fmu.fmi2FreeInstance(component)  # freeing twice is harmless
    s.fmu.fmi2FreeInstance(None)
    s.fmu.freeLibrary()
    s.freed = True


# ---- unknown value references ----

def test_unknown_real_value_reference(slave):
    expect_error(slave, "fmi2GetReal", "unknown Real value reference 9999", slave.fmu.getReal, [9999])


def test_set_unknown_real_value_reference(slave):
    expect_error(slave, "fmi2SetReal", "unknown Real value reference 9999", slave.fmu.setReal, [9999], [1.0])


def test_unknown_integer_value_reference(slave):
    expect_error(slave, "fmi2GetInteger", "unknown Integer value reference 99", slave.fmu.getInteger, [99])


def test_unknown_boolean_value_reference(slave):
    expect_error(slave, "fmi2GetBoolean", "unknown Boolean value reference 99", slave.fmu.getBoolean, [99])


# ---- values out of range ----

@pytest.mark.parametrize("x", [math.nan, math.inf, -math.inf], ids=["nan", "inf", "-inf"])
def test_non_finite_input(slave, x):
    text = {math.inf: "inf", -math.inf: "-inf"}.get(x, "NaN")
    expect_error(slave, "fmi2SetReal", f"'tank.a[1]' set to {text}: values must be finite", slave.set, {"tank.a[1]": x})


BAD_PARAMETERS = {
    # name: (parameters, the call that refuses them, what its log line says)
    "fill 1.5": ({"fill": 1.5}, "fmi2SetReal", "'fill' = 1.5"),
    "fill 0": ({"fill": 0.0}, "fmi2ExitInitializationMode", "fill must be in (0, 1] (liquid depth over tank height), got 0"),
    "fill nan": ({"fill": math.nan}, "fmi2SetReal", "'fill' set to NaN"),
    # The declared ranges are what the model represents (a 1 cm to 100 m tank, 1 to
    # 2e4 kg/m3 of liquid): fmi2SetReal refuses the rest.
    "density 0": ({"density": 0.0}, "fmi2SetReal", "'density' = 0 kg/m3 is outside its range [1, 20000]"),
    "density -1": ({"density": -1.0}, "fmi2SetReal", "'density' = -1 kg/m3 is outside its range [1, 20000]"),
    "radius 0": ({"tank.radius": 0.0}, "fmi2SetReal", "'tank.radius' = 0 m is outside its range [0.01, 100]"),
    "box height 0": ({"tank.shape": 3, "tank.height": 0.0}, "fmi2SetReal", "'tank.height' = 0 m is outside its range [0.01, 100]"),
    "shape 7": ({"tank.shape": 7}, "fmi2SetInteger", "'tank.shape' = 7 is not one of its allowed values"),
    "shape 0": ({"tank.shape": 0}, "fmi2SetInteger", "'tank.shape' = 0 is not one of its allowed values"),
    "fidelity 6": ({"fidelity": 6}, "fmi2SetInteger", "'fidelity' = 6 is not one of its allowed values"),
    "ancf tolerance 0": ({"fidelity": 2, "solver.tolerance": 0.0}, "fmi2ExitInitializationMode", "solver.tolerance = 0: need 0 < tolerance <= 1e-2"),
    "ancf tolerance 0.5": ({"fidelity": 2, "solver.tolerance": 0.5}, "fmi2SetReal", "'solver.tolerance' = 0.5 is outside its range [0, 0.01]"),
    "ancf-ffr hourglass -1": ({"fidelity": 3, "liquid.hourglass_penalty": -1.0}, "fmi2SetReal", "'liquid.hourglass_penalty' = -1 Pa is outside its range [0, inf]"),
    "ancf cylinder, 1 element across": ({"fidelity": 2, "mesh.n[2]": 1}, "fmi2ExitInitializationMode", "counts [6, 1, 2] below (1, 2, 1)"),
}


@pytest.mark.parametrize("case", BAD_PARAMETERS)
def test_invalid_parameter(new_slave, case):
    parameters, function, reason = BAD_PARAMETERS[case]
    s = new_slave()
    expect_error(s, function, reason, s.initialize, parameters)


def test_invalid_parameter_is_reported_on_a_read_in_initialization_mode(new_slave):
    s = new_slave()
    s.fmu.setupExperiment()
    s.set({"fill": 0.0})
    s.fmu.enterInitializationMode()
    expect_error(s, "fmi2GetReal", "fill must be in (0, 1]", s.get, ["liquid.mass"])


def test_non_unit_quaternion_at_a_step(slave):
    slave.set(dict(zip(Q, [2.0, 0.0, 0.0, 0.0])))
    expect_error(slave, "fmi2DoStep", "tank.q has norm 2: the orientation must be a unit quaternion", slave.fmu.doStep, 0.0, H)


def test_non_unit_quaternion_at_initialization(new_slave):
    s = new_slave()
    expect_error(s, "fmi2ExitInitializationMode", "tank.q has norm 0", s.initialize, None, dict(zip(Q, [0.0] * 4)))


def test_quaternion_driven_off_the_unit_sphere_by_its_derivative(slave):
    """The check applies to the input extrapolated to the step's end."""
    slave.fmu.setRealInputDerivatives(slave.vr(["tank.q[1]"]), [1], [10.0])
    expect_error(slave, "fmi2DoStep", "tank.q has norm 1.1", slave.fmu.doStep, 0.0, H)


def test_setting_an_output(slave):
    expect_error(slave, "fmi2SetReal", "'wrench.f[1]' (continuous output) cannot be set in state StepComplete", slave.set, {"wrench.f[1]": 1.0})


def test_setting_a_calculated_parameter(new_slave):
    s = new_slave()
    expect_error(s, "fmi2SetReal", "'liquid.mass' (fixed calculatedParameter) cannot be set in state Instantiated", s.set, {"liquid.mass": 1.0})


@pytest.mark.parametrize("name", ["fill", "tank.shape"])
def test_setting_a_fixed_parameter_after_initialization(slave, name):
    expect_error(slave, "fmi2Set", f"'{name}' (fixed parameter) cannot be set in state StepComplete", slave.set, {name: 1})


# ---- derivatives asked for wrongly ----

def test_input_derivative_of_order_three(slave):
    expect_error(slave, "fmi2SetRealInputDerivatives", "derivative order 3 not in 1..=2", slave.fmu.setRealInputDerivatives, slave.vr(["tank.a[1]"]), [3], [1.0])


def test_input_derivative_of_a_parameter(slave):
    expect_error(slave, "fmi2SetRealInputDerivatives", "'fill' is not an input", slave.fmu.setRealInputDerivatives, slave.vr(["fill"]), [1], [1.0])


def test_output_derivative_of_order_three(slave):
    expect_error(slave, "fmi2GetRealOutputDerivatives", "derivative order 3 of 'wrench.f[1]' not in 1..=2 (maxOutputDerivativeOrder)", slave.fmu.getRealOutputDerivatives, slave.vr(["wrench.f[1]"]), [3])


def test_output_derivative_of_an_input(slave):
    expect_error(slave, "fmi2GetRealOutputDerivatives", "'tank.a[1]' is not an output", slave.fmu.getRealOutputDerivatives, slave.vr(["tank.a[1]"]), [1])


def test_directional_derivative_with_a_parameter_as_known(slave):
    expect_error(slave, "fmi2GetDirectionalDerivative", "known 'fill' is not an input", slave.fmu.getDirectionalDerivative, slave.vr(WRENCH), slave.vr(["fill"]), [1.0])


def test_directional_derivative_of_an_input(slave):
    expect_error(slave, "fmi2GetDirectionalDerivative", "unknown 'tank.a[1]' is not an output", slave.fmu.getDirectionalDerivative, slave.vr(["tank.a[1]"]), slave.vr(["tank.a[2]"]), [1.0])


def test_directional_derivative_with_a_nan_seed(slave):
    expect_error(slave, "fmi2GetDirectionalDerivative", "seed for 'tank.a[2]' is NaN", slave.fmu.getDirectionalDerivative, slave.vr(WRENCH), slave.vr(["tank.a[2]"]), [math.nan])


def test_unknown_log_category(slave):
    expect_error(slave, "fmi2SetDebugLogging", "unknown log category 'logEverything'", slave.fmu.setDebugLogging, True, ["logEverything"])


def test_a_percent_sign_in_a_message_is_not_a_format(slave):
    """Messages go to the variadic logger as "%s" plus the text, so a '%' from the caller
    (here in a category name) is printed, not read as a format (which would crash)."""
    name = "%s%s%s%n%n"
    line = expect_error(slave, "fmi2SetDebugLogging", f"unknown log category '{name}'", slave.fmu.setDebugLogging, True, [name])
    assert line.category == "logStatusError"


# ---- status queries without an answer ----

def test_status_kinds_that_do_not_exist_give_discard(new_slave):
    """fmi2Get*Status returns fmi2Discard for a status kind it cannot provide (FMI 2.0,
    4.2.3): no step is ever pending, so only fmi2DoStepStatus, fmi2LastSuccessfulTime and
    fmi2Terminated have answers."""
    s = new_slave(logging_on=True).initialize()
    s.fmu.doStep(0.0, H)
    assert s.fmu.getStatus(fmi2DoStepStatus) == fmi2OK
    assert s.fmu.getRealStatus(fmi2LastSuccessfulTime) == H
    assert s.fmu.getBooleanStatus(fmi2Terminated) is False
    for query in (s.fmu.getIntegerStatus, s.fmu.getStringStatus):
        with pytest.raises(FMICallException) as e:
            query(fmi2PendingStatus)
        assert e.value.status == fmi2Discard
    with pytest.raises(FMICallException) as e:
        s.fmu.getStatus(fmi2PendingStatus)
    assert e.value.status == fmi2Discard
    assert [line.category for line in s.log] == ["logStatusDiscard"] * 3
    s.fmu.doStep(H, H)  # a Discard from a status query is no error: the instance runs on


# ---- foreign FMU states ----

def fnv1a64(data: bytes) -> int:
    h = 0xCBF29CE484222325
    for b in data:
        h = ((h ^ b) * 0x100000001B3) & 0xFFFFFFFFFFFFFFFF
    return h


def resealed(data: bytes) -> bytes:
    """`data` with its trailing FNV-1a checksum recomputed (the format of
    fmi2/src/slave/state.rs), so that a deliberate edit gets past the checksum."""
    body = data[:-8]
    return body + struct.pack("<Q", fnv1a64(body))


@pytest.fixture
def serialized(slave):
    slave.fmu.doStep(0.0, H)
    data = slave.fmu.serializeFMUstate(slave.fmu.getFMUstate())
    assert resealed(data) == data  # the checksum is what this test thinks it is
    return slave, data


def test_random_bytes_as_a_state(serialized):
    slave, data = serialized
    junk = os.urandom(len(data))
    expect_error(slave, "fmi2DeSerializeFMUstate", "not a tankslosh FMU state (wrong magic bytes)", slave.fmu.deSerializeFMUstate, junk)


def test_truncated_state(serialized):
    slave, data = serialized
    expect_error(slave, "fmi2DeSerializeFMUstate", f"truncated or has trailing bytes ({len(data) - 1} bytes", slave.fmu.deSerializeFMUstate, data[:-1])


def test_state_with_one_flipped_byte(serialized):
    slave, data = serialized
    i = len(data) // 2
    flipped = data[:i] + bytes([data[i] ^ 0x01]) + data[i + 1:]
    expect_error(slave, "fmi2DeSerializeFMUstate", "checksum mismatch", slave.fmu.deSerializeFMUstate, flipped)


def test_state_of_another_fmu(serialized, md):
    slave, data = serialized
    at = data.index(md.guid.encode()) + 1  # the first hex digit, after '{'
    digit = b"0" if data[at:at + 1] != b"0" else b"1"
    other_guid = data[:at] + digit + data[at + 1:]  # another GUID of the same length
    expect_error(slave, "fmi2DeSerializeFMUstate", "checksum mismatch", slave.fmu.deSerializeFMUstate, other_guid)
    slave.fmu.reset()
    # With the checksum made right, the GUID check itself refuses it.
    expect_error(slave, "fmi2DeSerializeFMUstate", f"belongs to FMU {{{digit.decode()}{md.guid[2:]}, not to this one ({md.guid})",
                 slave.fmu.deSerializeFMUstate, resealed(other_guid))


def test_state_of_another_format_version(serialized):
    slave, data = serialized
    edited = data[:8] + struct.pack("<I", 2) + data[12:]
    expect_error(slave, "fmi2DeSerializeFMUstate", "format version 2, this FMU reads version 1", slave.fmu.deSerializeFMUstate, resealed(edited))


def test_state_whose_parameters_no_longer_configure(serialized):
    """A state whose parameters are edited to ones that do not configure (fill = 2, the
    checksum resealed): refused at fmi2DeSerializeFMUstate, saying why. It was restored
    with the model unconfigured (the error swallowed), and the next step failed with
    "model used before configuration"."""
    slave, data = serialized
    # The payload (fmi2/src/slave/snapshots.rs): GUID, phase, 3 times, 2 flags, the Reals.
    reals = 20 + 8 + struct.unpack("<Q", data[20:28])[0] + 1 + 24 + 2 + 8
    at = reals + 8 * slave.vr(["fill"])[0]
    assert struct.unpack("<d", data[at:at + 8])[0] == 0.5  # the default fill
    edited = data[:at] + struct.pack("<d", 2.0) + data[at + 8:]
    expect_error(slave, "fmi2DeSerializeFMUstate", "its parameters do not configure the model: fill",
                 slave.fmu.deSerializeFMUstate, resealed(edited))


def test_state_of_another_instance(slave, new_slave):
    other = new_slave(name="other").initialize()
    state = other.fmu.getFMUstate()
    expect_error(slave, "fmi2SetFMUstate", "FMU state was not created by this instance", slave.fmu.setFMUstate, state)


def test_freed_state(slave):
    state = slave.fmu.getFMUstate()
    kept = c_void_p(state.value)
    slave.fmu.freeFMUstate(state)
    assert state.value is None  # fmi2FreeFMUstate nulls the caller's pointer
    expect_error(slave, "fmi2SetFMUstate", "was already freed", slave.fmu.setFMUstate, kept)


def test_serialize_into_a_buffer_of_the_wrong_size(slave):
    state = slave.fmu.getFMUstate()
    size = c_size_t()
    slave.fmu.fmi2SerializedFMUstateSize(slave.fmu.component, state, byref(size))
    buffer = ctypes.create_string_buffer(size.value - 1)
    expect_error(slave, "fmi2SerializeFMUstate", f"buffer of {size.value - 1} bytes, the state needs {size.value}",
                 slave.fmu.fmi2SerializeFMUstate, slave.fmu.component, state, buffer, size.value - 1)


# ---- fmi2Instantiate ----

@pytest.fixture
def loaded(md, unzipdir):
    """The library loaded by an FMU2Slave that is not instantiated, and a log for it."""
    fmu = FMU2Slave(guid=md.guid, unzipDirectory=unzipdir, modelIdentifier="fluid", instanceName="fluid")
    log = Log()
    callbacks = callbacks_for(log)
    yield fmu, log, callbacks
    fmu.freeLibrary()


def instantiate(fmu, callbacks, name=b"fluid", fmu_type=1, guid=None):
    f = fmu.dll["fmi2Instantiate"]
    f.argtypes = [ctypes.c_char_p, c_int, ctypes.c_char_p, ctypes.c_char_p, c_void_p, c_int, c_int]
    f.restype = c_void_p
    functions = None if callbacks is None else ctypes.addressof(callbacks)
    return f(name, fmu_type, (guid or fmu.guid).encode(), b"file:///nowhere", functions, 0, 0)


def logged(log, text):
    return [line for line in log if line.status == fmi2Error and line.message.startswith("fmi2Instantiate") and text in line.message]


def test_instantiate_with_a_wrong_guid(loaded):
    fmu, log, callbacks = loaded
    assert instantiate(fmu, callbacks, guid="{00000000-0000-0000-0000-000000000000}") is None
    assert logged(log, "{00000000-0000-0000-0000-000000000000}") and logged(log, "does not match this FMU's")
    # fmpy's own instantiate says so too.
    fmu.guid = "{00000000-0000-0000-0000-000000000000}"
    with pytest.raises(Exception, match="Failed to instantiate"):
        fmu.instantiate(callbacks=callbacks)


def test_instantiate_as_model_exchange(loaded):
    fmu, log, callbacks = loaded
    assert instantiate(fmu, callbacks, fmu_type=0) is None
    assert logged(log, "this FMU supports Co-Simulation only (fmuType 0)")


def test_instantiate_without_a_name(loaded):
    fmu, log, callbacks = loaded
    assert instantiate(fmu, callbacks, name=b"") is None
    assert logged(log, "instanceName must be a non-empty string")


def test_instantiate_without_callbacks(loaded):
    fmu, log, _ = loaded
    assert instantiate(fmu, None) is None  # nothing to log with; no crash either


def test_instantiate_rightly_after_refusals(loaded):
    fmu, log, callbacks = loaded
    assert instantiate(fmu, callbacks, fmu_type=0) is None
    component = instantiate(fmu, callbacks)
    assert component is not None
    fmu.fmi2FreeInstance(component)


# ---- after an error ----

def test_the_error_state_allows_only_reads_states_reset_and_free(slave):
    expect_error(slave, "fmi2GetReal", "unknown Real value reference 9999", slave.fmu.getReal, [9999])
    before = slave.get(WRENCH)  # reads are allowed
    state = slave.fmu.getFMUstate()  # so are FMU states
    expect_error(slave, "fmi2DoStep", "not allowed in state Error", slave.fmu.doStep, 0.0, H)
    expect_error(slave, "fmi2SetReal", "cannot be set in state Error", slave.set, {"tank.a[1]": 1.0})
    expect_error(slave, "fmi2Terminate", "not allowed in state Error", slave.fmu.terminate)
    assert np.array_equal(slave.get(WRENCH), before)
    slave.fmu.freeFMUstate(state)


def test_reset_after_an_error_makes_the_instance_run_again(new_slave):
    fresh = new_slave(name="fresh").initialize()
    fresh.fmu.doStep(0.0, H)
    expected = fresh.get(WRENCH + ["liquid.mass"])

    s = new_slave()
    expect_error(s, "fmi2ExitInitializationMode", "fill must be in (0, 1]", s.initialize, {"fill": 0.0})
    s.fmu.reset()
    s.initialize()  # the start values are back: fill 0.5
    s.fmu.doStep(0.0, H)
    assert np.array_equal(s.get(WRENCH + ["liquid.mass"]), expected)


def test_set_state_taken_before_an_error_recovers(slave):
    slave.fmu.doStep(0.0, H)
    state = slave.fmu.getFMUstate()
    expect_error(slave, "fmi2DoStep", "step starts at t = 5", slave.fmu.doStep, 5.0, H)
    slave.fmu.setFMUstate(state)
    slave.fmu.doStep(H, H)


def test_free_after_an_error(new_slave):
    s = new_slave()
    expect_error(s, "fmi2DoStep", "not allowed in state Instantiated", s.fmu.doStep, 0.0, H)
    s.fmu.getFMUstate()  # a state left unfreed is freed with the instance
    s.free()
