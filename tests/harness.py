"""What the end-to-end tests share: where the packaged FMU is, a logger callback that
captures each instance's messages, and a thin wrapper over fmpy's low-level FMU2Slave.

fmpy is the independent FMI implementation here: every call below goes through its
ctypes bindings (or, for the calls fmpy wraps too kindly, such as null pointers, through
the shared library's symbols directly).
"""

from __future__ import annotations

import ctypes
import itertools
from dataclasses import dataclass
from pathlib import Path

import numpy as np
import pytest
from fmpy.fmi1 import FMICallException
from fmpy.fmi2 import (
    FMU2Slave,
    defaultCallbacks,
    fmi2CallbackFunctions,
    fmi2CallbackLoggerTYPE,
    fmi2Error,
)
from fmpy.logging import addLoggerProxy

ROOT = Path(__file__).resolve().parents[1]
FMU_PATH = ROOT / "target" / "fmu" / "fluid.fmu"
COMMITTED_DESCRIPTION = ROOT / "modelDescription" / "fluid.xml"
VEHICLE_FMU_PATH = ROOT / "target" / "fmu" / "vehicle.fmu"
VEHICLE_DESCRIPTION = ROOT / "modelDescription" / "vehicle.xml"
RAILCAR_FMU_PATH = ROOT / "target" / "fmu" / "railcar.fmu"
RAILCAR_DESCRIPTION = ROOT / "modelDescription" / "railcar.xml"

# The inputs of the wrench, in the order of the ModelStructure: q, w, a, dw.
Q = [f"tank.q[{i}]" for i in range(1, 5)]
R = [f"tank.r[{i}]" for i in range(1, 4)]
V = [f"tank.v[{i}]" for i in range(1, 4)]
W = [f"tank.w[{i}]" for i in range(1, 4)]
A = [f"tank.a[{i}]" for i in range(1, 4)]
DW = [f"tank.dw[{i}]" for i in range(1, 4)]
MOTION = Q + W + A + DW
INPUTS = R + Q + V + W + A + DW
WRENCH = [f"wrench.f[{i}]" for i in range(1, 4)] + [f"wrench.t[{i}]" for i in range(1, 4)]
COM = [f"liquid.com[{i}]" for i in range(1, 4)]
# The body-axes convention (input.axes = body): its inputs and the tank-axes wrench.
BODY = [f"body.{v}[{i}]" for v in ("f", "w", "dw", "euler") for i in range(1, 4)]
BODY_WRENCH = [f"body.wrench.{c}[{i}]" for c in "ft" for i in range(1, 4)]
# The optional impulsive-mass port (docs/coupling.md): W0 and the 6 x 6 mass, row-major.
IMPULSE = ([f"impulse.{c}[{i}]" for c in "ft" for i in range(1, 4)]
           + [f"impulse.mass[{k}]" for k in range(1, 37)])
INERTIA = [f"liquid.inertia[{r},{c}]" for r, c in [(1, 1), (2, 2), (3, 3), (1, 2), (1, 3), (2, 3)]]


@dataclass
class LogLine:
    instance: str
    status: int
    category: str
    message: str

    def __str__(self):
        return f"[{self.instance}] status {self.status} {self.category}: {self.message}"


class Log(list):
    """The messages one instance sent to its logger callback, in order."""

    def __str__(self):
        return "\n".join(map(str, self)) or "(nothing logged)"


# fmpy's native logger proxy (which formats the variadic message, something ctypes
# cannot do) keeps ONE Python logger per process, so every instance gets this same
# callback and its messages are told apart by the componentEnvironment pointer.
_logs: dict[int, Log] = {}
_keys = itertools.count(1)


def _on_log(env, instance, status, category, message):
    line = LogLine(
        (instance or b"").decode("utf-8", "replace"),
        status,
        (category or b"").decode("utf-8", "replace"),
        (message or b"").decode("utf-8", "replace"),
    )
    log = _logs.get(env or 0)
    if log is None:
        print(line)  # an instance made by fmpy.simulate_fmu with the default callbacks
    else:
        log.append(line)


_LOGGER = fmi2CallbackLoggerTYPE(_on_log)


def callbacks_for(log: Log) -> fmi2CallbackFunctions:
    """fmi2CallbackFunctions whose logger appends to `log` (keep the result alive)."""
    key = next(_keys)
    _logs[key] = log
    cb = fmi2CallbackFunctions()
    cb.logger = _LOGGER
    cb.allocateMemory = defaultCallbacks.allocateMemory
    cb.freeMemory = defaultCallbacks.freeMemory
    cb.componentEnvironment = key
    addLoggerProxy(ctypes.byref(cb))
    return cb


def raw(fmu: FMU2Slave, name: str, argtypes, *args) -> int:
    """Calls the C function `name` of the FMU's library directly (a fresh ctypes function
    object, so fmpy's argument conversion and status checks are bypassed)."""
    f = fmu.dll[name]
    f.argtypes = argtypes
    f.restype = ctypes.c_int
    return f(*args)


class Slave:
    """An instantiated fluid.fmu (fmpy FMU2Slave) with its own captured log."""

    def __init__(self, md, unzipdir, name="fluid", logging_on=False):
        self.md = md
        self.log = Log()
        self.variables = {v.name: v for v in md.modelVariables}
        self.fmu = FMU2Slave(
            guid=md.guid,
            unzipDirectory=unzipdir,
            modelIdentifier=md.coSimulation.modelIdentifier,
            instanceName=name,
        )
        self.callbacks = callbacks_for(self.log)
        self.fmu.instantiate(callbacks=self.callbacks, loggingOn=logging_on)
        self.freed = False

    def vr(self, names):
        return [self.variables[n].valueReference for n in names]

    def set(self, values: dict):
        """Sets Real, Integer or Enumeration variables by name."""
        for name, x in values.items():
            v = self.variables[name]
            if v.type == "Real":
                self.fmu.setReal([v.valueReference], [float(x)])
            else:
                self.fmu.setInteger([v.valueReference], [int(x)])

    def get(self, names) -> np.ndarray:
        return np.array(self.fmu.getReal(self.vr(names)))

    def initialize(self, parameters=None, inputs=None, start=0.0, stop=None):
        self.fmu.setupExperiment(startTime=start, stopTime=stop)
        self.set(parameters or {})
        self.fmu.enterInitializationMode()
        self.set(inputs or {})
        self.fmu.exitInitializationMode()
        return self

    def free(self):
        if not self.freed:
            self.fmu.freeInstance()
            self.freed = True


def expect_error(slave: Slave, function: str, reason: str, call, *args) -> LogLine:
    """Asserts that `call(*args)` returns fmi2Error and that the instance logged, at
    error level, a line naming `function` and containing `reason`."""
    mark = len(slave.log)
    with pytest.raises(FMICallException) as e:
        call(*args)
    assert e.value.status == fmi2Error, e.value
    return expect_logged(slave, mark, function, reason)


def expect_logged(slave: Slave, mark: int, function: str, reason: str) -> LogLine:
    new = slave.log[mark:]
    for line in new:
        if line.status == fmi2Error and line.message.startswith(function) and reason in line.message:
            return line
    raise AssertionError(f"no error line with {function!r} and {reason!r}; logged:\n{Log(new)}")
