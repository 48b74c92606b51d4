"""fdyn from Python: run scenarios, trim and linearize vehicles, step simulations.

fdyn is a C++ flight-dynamics toolkit; this package calls the same C++ functions as the
``fdyn`` command line, so a result here equals the command line's to the last bit.

Quick tour::

    import fdyn
    r = fdyn.run("data/scenarios/sphere_drop.yaml", overrides={"duration": 20})
    r.columns["V"], r.units["V"]          # ndarray, "m/s"
    r.summary["stop_reason"], r.metrics   # as summary.json

    v = fdyn.load_vehicle("data/vehicles/tiltrotor_paper000.yaml")
    tr = v.trim(speed="130 km/h", nacelle=90)       # fdyn trim
    lm = v.linearize(speed=80, nacelle=0, rigid=True, outputs=["alpha", "V"])
    lm.A, lm.state_names, lm.state_units             # fdyn linearize

    sim = fdyn.Simulation("data/scenarios/sphere_drop.yaml")
    while sim.t < 5:
        sim.step(dt=0.05)                # or sim.step({"elevator": 0.01}, 0.05)
    sim.state, sim.outputs, sim.output_names

    results = fdyn.run_many(["a.yaml", ("b.yaml", {"duration": 3})], threads=2)
    batch = fdyn.BatchSimulation([fdyn.Simulation(f) for f in files], threads=2)

Units: states and inputs are SI (angles in rad); outputs and history columns are in display
units (angles in deg), as in the command line's history.csv. Errors are raised as
:class:`InputError` (a ``ValueError``: bad file, field or argument) and
:class:`NumericalError` (a ``RuntimeError``: divergence, no trim) with the command line's
messages. :mod:`fdyn.env` has a Gymnasium-style environment built from any scenario.
"""
from __future__ import annotations

import json
import os
from typing import Any, Iterable, Mapping, Sequence

import numpy as np

from . import _fdyn
from ._fdyn import InputError, NumericalError

__all__ = ["run", "run_many", "Result", "load_vehicle", "Vehicle", "TrimResult", "LinearModel",
           "Simulation", "BatchSimulation", "InputError", "NumericalError", "__version__"]
__version__ = _fdyn.version

InputError.__module__ = "fdyn"
NumericalError.__module__ = "fdyn"

_ERRORS = {"input": InputError, "numerical": NumericalError, "error": RuntimeError}


def _path(p) -> str:
    return os.fspath(p)


class Result:
    """The result of one scenario run (what ``fdyn run`` writes, in memory).

    Attributes:
        columns: dict name -> ndarray, one per history column ("t", "V", "alpha", ...), in
            the order of history.csv. Units are in :attr:`units`.
        units: dict name -> unit string ("s", "m/s", "deg").
        descriptions: dict name -> description of the column (may be empty).
        data: the whole history as a (rows, columns) ndarray; ``columns`` are views of it.
        headers: the history.csv headers, "name (unit)".
        summary: summary.json as a dict (final values, metrics, stop reason, timing).
        metrics: ``summary["metrics"]``: name -> {value, unit, [limit], pass}.
    """

    def __init__(self, names, units, descriptions, data, summary_json):
        self.data = data
        self.headers = [f"{n} ({u})" for n, u in zip(names, units)]
        self.columns: dict[str, np.ndarray] = {}
        self.units: dict[str, str] = {}
        self.descriptions: dict[str, str] = {}
        for i, (n, u, d) in enumerate(zip(names, units, descriptions)):
            if n not in self.columns:  # a repeated name keeps its first column (all are in `data`)
                self.columns[n] = data[:, i]
                self.units[n] = u
                self.descriptions[n] = d
        self.summary: dict[str, Any] = json.loads(summary_json)

    @property
    def metrics(self) -> dict[str, Any]:
        """The scenario's metrics: name -> {value, unit, limit (if any), pass}."""
        return self.summary.get("metrics", {})

    @property
    def metrics_pass(self) -> bool:
        """True when every metric with a limit is within it (the command line exits 5 if not)."""
        return bool(self.summary.get("metrics_pass", True))

    @property
    def stop_reason(self) -> str:
        return self.summary.get("stop_reason", "")

    @property
    def t(self) -> np.ndarray:
        """Time [s] of each history row."""
        return self.columns["t"]

    def column(self, name: str) -> np.ndarray:
        """A column by name ("alpha") or by header ("alpha (deg)")."""
        if name in self.columns:
            return self.columns[name]
        if name in self.headers:
            return self.data[:, self.headers.index(name)]
        raise KeyError(f"no history column '{name}' (columns: {', '.join(self.columns)})")

    def __repr__(self) -> str:
        s = self.summary.get("scenario", {}).get("name", "?")
        return f"<fdyn.Result {s}: {self.data.shape[0]} rows x {self.data.shape[1]} columns, stop: {self.stop_reason}>"


def run(scenario, overrides: Mapping[str, Any] | None = None, out=None) -> Result:
    """Runs a scenario file, as ``fdyn run`` does, and returns its :class:`Result`.

    Args:
        scenario: path of a scenario file (YAML or JSON). Study files are run by the command line.
        overrides: fields of the scenario to change before it is loaded, by dotted path:
            ``{"duration": 2, "initial.position_g": [0, 500, 0], "metrics.0.max": 3}``. Values
            are numbers (in the field's default unit), strings with a unit ("220 km/h"), bools,
            lists or dicts. They are validated exactly as the file's own values.
        out: optional folder to write the command line's files into (history.csv,
            summary.json, report.html, trajectories), atomically.

    Raises:
        InputError: bad file or field (message as the command line's, naming file and field).
        NumericalError: the simulation diverged or left the sane range.
        KeyboardInterrupt: Ctrl-C (the run stops at its next output instant).

    The GIL is released while the simulation runs.
    """
    return Result(*_fdyn.run(_path(scenario), overrides, "" if out is None else _path(out)))


def _job(item):
    if isinstance(item, (str, os.PathLike)):
        return _path(item), None
    if isinstance(item, Mapping):
        return _path(item["scenario"]), item.get("overrides")
    path, ov = item
    return _path(path), ov


def run_many(scenarios: Iterable, threads: int = 0, overrides: Mapping[str, Any] | None = None,
             return_exceptions: bool = False, out=None) -> list:
    """Runs many scenarios in parallel on a C++ thread pool (the GIL is released).

    Args:
        scenarios: items, each a path, a ``(path, overrides)`` pair or a dict
            ``{"scenario": path, "overrides": {...}}``.
        threads: worker threads (0: one per core). Each run is independent; results are
            identical to running the items one after the other with :func:`run`.
        overrides: applied to every item that has none of its own.
        return_exceptions: put the exception of a failed run in its place in the list
            instead of raising the first failure (in list order) after all runs finished.
        out: optional list of folders (one per item) to write the command line's files into.

    Returns:
        A list of :class:`Result` (or exceptions), in the order of ``scenarios``.
    """
    jobs = [_job(s) for s in scenarios]
    files = [j[0] for j in jobs]
    ovs = [j[1] if j[1] is not None else overrides for j in jobs]
    outs = [] if out is None else [_path(o) for o in out]
    if outs and len(outs) != len(files):
        raise InputError(f"run_many: out: expected {len(files)} folders, got {len(outs)}")
    raw = _fdyn.run_many(files, ovs, threads, outs)
    results = []
    for r in raw:
        if len(r) == 2:
            results.append(_ERRORS[r[0]](r[1]))
        else:
            results.append(Result(*r))
    if not return_exceptions:
        for r in results:
            if isinstance(r, Exception):
                raise r
    return results


def _names(signals):
    return [s[0] for s in signals]


def _units(signals):
    return [s[1] for s in signals]


class TrimResult:
    """A trim (as ``fdyn trim``): state ``x`` and inputs ``u`` (SI), status and message.

    Attributes: x, u (ndarrays), converged, within_limits, status ("ok", "power", "stall",
    "controls", "solver_failure"), message, residual, iterations, details (the ``--json``
    output of ``fdyn trim`` as a dict: flight condition, power, rotors, wing).
    """

    def __init__(self, d: dict):
        self.x = d["x"]
        self.u = d["u"]
        self.converged = d["converged"]
        self.within_limits = d["within_limits"]
        self.status = d["status"]
        self.message = d["message"]
        self.residual = d["residual"]
        self.iterations = d["iterations"]
        self.details = json.loads(d["json"])

    def __repr__(self):
        return f"<fdyn.TrimResult {self.status}: {self.message}>"


class LinearModel:
    """A linear model xi_dot = A xi + B u, y = C xi + D u about a trim (as ``fdyn linearize``).

    A, B are in the state/input units (SI); C, D map to the outputs' display units.
    Attributes: A, B, C, D (ndarrays), state_names/state_units, input_names/input_units,
    output_names/output_units, x, u (the trim point, full state), trim (:class:`TrimResult`),
    details (the ``--json`` output: matrices, steps, modes).
    """

    def __init__(self, d: dict):
        self.A, self.B, self.C, self.D = d["A"], d["B"], d["C"], d["D"]
        self.state_names, self.state_units = _names(d["states"]), _units(d["states"])
        self.input_names, self.input_units = _names(d["inputs"]), _units(d["inputs"])
        self.output_names, self.output_units = _names(d["outputs"]), _units(d["outputs"])
        self.x, self.u = d["x"], d["u"]
        self.trim = TrimResult(d["trim"])
        self.details = json.loads(d["json"])

    @property
    def eigenvalues(self) -> np.ndarray:
        return np.linalg.eigvals(self.A)

    def __repr__(self):
        return f"<fdyn.LinearModel {self.A.shape[0]} states, {self.B.shape[1]} inputs, {self.C.shape[0]} outputs>"


class Vehicle:
    """A vehicle loaded from its file (immutable; share it between simulations and threads).

    Attributes: file, name, type, state_names/state_units (SI), input_names/input_units (SI),
    output_names/output_units (display units, the standard 16 columns first).
    """

    def __init__(self, core):
        self._core = core
        self.file = core.file
        self.name = core.name
        self.type = core.type
        self.state_names, self.state_units = _names(core.states), _units(core.states)
        self.input_names, self.input_units = _names(core.inputs), _units(core.inputs)
        self.output_names, self.output_units = _names(core.outputs), _units(core.outputs)

    def default_input(self) -> np.ndarray:
        """The inputs a scenario uses when it sets none."""
        return self._core.default_input()

    def derivatives(self, x, u, t: float = 0.0) -> np.ndarray:
        """xdot = f(t, x, u) in still ISA air."""
        return self._core.derivatives(np.asarray(x, float), np.asarray(u, float), t)

    def output(self, x, u, t: float = 0.0) -> np.ndarray:
        """y = h(t, x, u) (display units) in still ISA air."""
        return self._core.output(np.asarray(x, float), np.asarray(u, float), t)

    def trim(self, load_form: str = "", **conditions) -> TrimResult:
        """Steady-flight trim, as ``fdyn trim`` (still air, ISA).

        Conditions (numbers in the default unit, or strings with a unit): speed [m/s]
        ("130 km/h"), nacelle [deg] (90 helicopter, 0 airplane), height [m], climb_rate [m/s],
        bank [deg] (coordinated turn), heading [deg], sideslip [deg]. ``load_form``:
        "individual_blades" or "revolution_average" ("" keeps the file's).

        Returns the :class:`TrimResult` also when no trim exists within the limits (then
        ``within_limits`` is False and ``message`` names the limit, as the command line's
        exit code 3). Raises InputError for a bad condition or a vehicle type without trim.
        """
        return TrimResult(self._core.trim(load_form, conditions))

    def linearize(self, outputs: Sequence[str] = (), rigid: bool = False, step: float = 6.0554544523933395e-06,
                  **conditions) -> LinearModel:
        """Trims (revolution-average rotors), then A, B, C, D by central differences, as
        ``fdyn linearize``. Conditions as :meth:`trim`; ``outputs``: output names for C, D;
        ``rigid``: residualize the rotor and drive-train states; ``step``: relative difference
        step. Raises NumericalError when the trim does not converge."""
        return LinearModel(self._core.linearize(conditions, list(outputs), rigid, step))

    def __repr__(self):
        return f"<fdyn.Vehicle {self.name} ({self.type}): {len(self.state_names)} states, {len(self.input_names)} inputs>"


def load_vehicle(path) -> Vehicle:
    """Loads a vehicle file (any type; InputError naming file and field on bad input)."""
    return Vehicle(_fdyn.load_vehicle(_path(path)))


class Simulation:
    """A simulation advanced step by step, to close a loop in Python.

    ``Simulation(scenario_path, overrides=None, controllers=True)`` starts from the scenario's
    initial condition (trim included) with its environment, integrator and, unless
    ``controllers=False``, its controllers and input schedule (which then set the inputs at
    their sample instants). ``Simulation(vehicle, x0=None, u0=None, initial=None,
    environment=None, integrator=None)`` flies a :class:`Vehicle` alone; ``initial``,
    ``environment`` and ``integrator`` are dicts with the scenario file's fields, e.g.
    ``initial={"position_g": [0, 100, 0], "velocity_b": [50, 0, 0]}``,
    ``integrator={"method": "rk4", "step": 0.002}``.

    Stepping ``dt = 1 / output_rate`` from the start with no input changes reproduces
    ``fdyn run`` to round-off (:meth:`advance_to` at the run's output instants: bit for bit).
    """

    def __init__(self, source, overrides: Mapping[str, Any] | None = None, controllers: bool = True, *,
                 x0=None, u0=None, initial=None, environment=None, integrator=None):
        if isinstance(source, Vehicle):
            self._core = _fdyn.simulation_from_vehicle(source._core, None if x0 is None else np.asarray(x0, float),
                                                       None if u0 is None else np.asarray(u0, float),
                                                       initial, environment, integrator)
        else:
            self._core = _fdyn.simulation_from_scenario(_path(source), overrides, controllers)
            if x0 is not None or u0 is not None:
                self.reset(x0=x0, u0=u0)
        self.name = self._core.name
        self.state_names, self.state_units = _names(self._core.state_signals), _units(self._core.state_signals)
        self.input_names, self.input_units = _names(self._core.input_signals), _units(self._core.input_signals)
        self.output_names, self.output_units = _names(self._core.output_signals), _units(self._core.output_signals)

    # ---- time and values ----
    @property
    def t(self) -> float:
        """Current time [s]."""
        return self._core.t

    @property
    def t_end(self) -> float:
        """The scenario's end time [s] (t0 + duration; 0 for a vehicle alone)."""
        return self._core.t0 + self._core.duration

    @property
    def output_period(self) -> float:
        """The scenario's output period [s] (1 / output_rate)."""
        return self._core.output_period

    @property
    def state(self) -> np.ndarray:
        """The state vector x (SI; names in state_names)."""
        return self._core.state

    @property
    def inputs(self) -> np.ndarray:
        """The inputs u now held (SI; names in input_names)."""
        return self._core.inputs

    @property
    def outputs(self) -> np.ndarray:
        """The vehicle outputs y at the current time (display units; names in output_names)."""
        return self._core.outputs

    def output(self, name: str) -> float:
        """One output by name."""
        return float(self.outputs[self.output_names.index(name)])

    @property
    def controller_outputs(self) -> dict:
        """The controllers' extra history columns (commands, modes) now, by name."""
        return self._core.controller_outputs

    @property
    def stopped(self) -> bool:
        """True once the scenario's stop condition (stop_when) was met."""
        return self._core.stopped

    @property
    def stop_reason(self) -> str:
        return self._core.stop_reason

    # ---- stepping ----
    def reset(self, x0=None, u0=None, t0: float | None = None) -> None:
        """Back to the initial state (or x0/u0/t0 given), controllers re-initialised."""
        self._core.reset(None if x0 is None else np.asarray(x0, float), None if u0 is None else np.asarray(u0, float), t0)

    def set_inputs(self, inputs) -> None:
        """Sets the inputs: a full vector (SI) or a dict name -> value (others kept)."""
        self._core.set_inputs(inputs if isinstance(inputs, Mapping) else np.asarray(inputs, float))

    def step(self, inputs=None, dt: float | None = None) -> bool:
        """Sets ``inputs`` (vector or dict, optional) and advances by ``dt`` seconds (default:
        the output period). Returns False once the scenario's stop condition is met.
        Raises NumericalError on divergence (message names time and variable)."""
        if inputs is not None:
            self.set_inputs(inputs)
        return self._core.advance_to(self._core.t + (self.output_period if dt is None else dt))

    def advance_to(self, t: float) -> bool:
        """Advances to absolute time t [s] (controllers sampled on the way)."""
        return self._core.advance_to(t)

    def __repr__(self):
        return f"<fdyn.Simulation {self.name} at t = {self.t:g} s>"


class BatchSimulation:
    """N simulations stepped together on a C++ thread pool (the GIL is released).

    ``BatchSimulation([Simulation(...), ...], threads=0)``: every simulation needs the same
    numbers of states, inputs and outputs (e.g. the same scenario with different overrides).
    ``step(inputs, dt)`` takes an (N, n_inputs) array (or None: keep the inputs) and returns
    a bool array, False where a simulation met its stop condition. ``states`` (N, n_states),
    ``outputs`` (N, n_outputs) and ``t`` (N,) are ndarrays. A failure raises the first error
    (lowest index) with "simulation i:" before the message.
    """

    def __init__(self, simulations: Sequence[Simulation], threads: int = 0):
        self.simulations = list(simulations)
        self._core = _fdyn.Batch([s._core for s in self.simulations], threads)
        first = self.simulations[0]
        self.state_names, self.input_names, self.output_names = first.state_names, first.input_names, first.output_names

    @property
    def threads(self) -> int:
        return self._core.threads

    def __len__(self):
        return len(self.simulations)

    def step(self, inputs=None, dt: float | None = None) -> np.ndarray:
        return self._core.step(inputs, self.simulations[0].output_period if dt is None else dt)

    def reset(self) -> None:
        """Every simulation back to its initial state."""
        self._core.reset()

    @property
    def t(self) -> np.ndarray:
        return self._core.t

    @property
    def states(self) -> np.ndarray:
        return self._core.states

    @property
    def outputs(self) -> np.ndarray:
        return self._core.outputs
