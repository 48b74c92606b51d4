"""A Gymnasium-style environment built from any fdyn scenario.

``FdynEnv(scenario, observations, actions, reward)`` follows the Gymnasium interface
(``reset(seed=None, options=None) -> obs, info``; ``step(action) -> obs, reward, terminated,
truncated, info``; ``observation_space``, ``action_space``). When the ``gymnasium`` package is
importable the class subclasses ``gymnasium.Env`` and its spaces are ``gymnasium.spaces.Box``;
otherwise it uses :class:`Box`, a small stand-in with the same attributes (low, high, shape,
dtype, sample(), contains()).

Example (python/examples/hover_hold.py)::

    env = FdynEnv("data/scenarios/tiltrotor_case5_hover_climb.yaml",
                  observations=["y_g", "V_y", "theta", "omega_z"],
                  actions=["collective"], reward=lambda obs, act, sim: -(obs[0] - 30) ** 2,
                  controllers=False, dt=0.05, max_time=10)
    obs, info = env.reset(seed=0)
    obs, r, terminated, truncated, info = env.step([0.0])
"""
from __future__ import annotations

from typing import Any, Callable, Mapping, Sequence

import numpy as np

from . import NumericalError, Simulation

try:  # follow Gymnasium when it is installed
    import gymnasium as _gym
    _EnvBase = _gym.Env
except ImportError:  # pragma: no cover - depends on the machine
    _gym = None
    _EnvBase = object

__all__ = ["FdynEnv", "Box"]


class Box:
    """A box in R^n (stand-in for gymnasium.spaces.Box): low, high, shape, dtype, names, units."""

    def __init__(self, low, high, names: Sequence[str] = (), units: Sequence[str] = (), dtype=np.float64):
        self.low = np.asarray(low, dtype=dtype)
        self.high = np.asarray(high, dtype=dtype)
        self.shape = self.low.shape
        self.dtype = np.dtype(dtype)
        self.names = list(names)
        self.units = list(units)
        self._rng = np.random.default_rng()

    def seed(self, seed=None):
        self._rng = np.random.default_rng(seed)

    def sample(self) -> np.ndarray:
        """Uniform in the box where it is bounded, standard normal where it is not."""
        lo, hi = self.low, self.high
        bounded = np.isfinite(lo) & np.isfinite(hi)
        x = self._rng.standard_normal(self.shape)
        x[bounded] = self._rng.uniform(lo[bounded], hi[bounded])
        return x.astype(self.dtype)

    def contains(self, x) -> bool:
        x = np.asarray(x)
        return x.shape == self.shape and bool(np.all(x >= self.low) and np.all(x <= self.high))

    def __repr__(self):
        return f"Box({self.low}, {self.high}, {self.shape}, {self.dtype}; {', '.join(self.names)})"


def _box(low, high, names, units):
    if _gym is not None:
        b = _gym.spaces.Box(np.asarray(low, np.float64), np.asarray(high, np.float64), dtype=np.float64)
        return b
    return Box(low, high, names, units)


class FdynEnv(_EnvBase):
    """An fdyn scenario as a reinforcement-learning / control-design environment.

    Args:
        scenario: scenario file (its vehicle, environment, integrator and initial condition).
        observations: names of vehicle outputs (display units, e.g. "y_g", "theta") or, where
            no output has the name, of states (SI) that make up the observation vector.
        actions: names of vehicle inputs the action sets (SI, angles in rad).
        reward: ``reward(obs, action, sim) -> float`` (default 0).
        terminated: ``terminated(obs, sim) -> bool`` (default never); the episode also ends
            (terminated, ``info["reason"]``) when the scenario's stop condition is met or the
            simulation diverges / leaves the sane range.
        dt: time per step [s] (default: the scenario's output period).
        max_time: episode length [s] after which ``truncated`` is True (default: duration).
        overrides: scenario overrides, as in :func:`fdyn.run`.
        controllers: keep the scenario's controllers (they then overwrite the inputs they own
            at their sample instants); False flies the vehicle on the actions alone.
        relative_actions: the action is added to the initial inputs (e.g. the trim) when True
            (default); it is the absolute input value when False.
        action_low, action_high: bounds of the action space (default unbounded); actions are
            clipped to them.
        reset_noise: ``reset_noise(rng, x0) -> x0`` perturbs the initial state on reset
            (``rng`` is seeded by ``reset(seed=...)``).
    """

    metadata = {"render_modes": []}

    def __init__(self, scenario, observations: Sequence[str], actions: Sequence[str],
                 reward: Callable[[np.ndarray, np.ndarray, Simulation], float] | None = None, *,
                 terminated: Callable[[np.ndarray, Simulation], bool] | None = None,
                 dt: float | None = None, max_time: float | None = None,
                 overrides: Mapping[str, Any] | None = None, controllers: bool = False,
                 relative_actions: bool = True, action_low=None, action_high=None,
                 reset_noise: Callable[[np.random.Generator, np.ndarray], np.ndarray] | None = None):
        self.sim = Simulation(scenario, overrides=overrides, controllers=controllers)
        self.observation_names = list(observations)
        self.action_names = list(actions)
        self._obs_index = []
        units = []
        for n in self.observation_names:
            if n in self.sim.output_names:
                i = self.sim.output_names.index(n)
                self._obs_index.append(("y", i))
                units.append(self.sim.output_units[i])
            elif n in self.sim.state_names:
                i = self.sim.state_names.index(n)
                self._obs_index.append(("x", i))
                units.append(self.sim.state_units[i])
            else:
                from . import InputError
                raise InputError(f"observations: '{n}' is neither an output nor a state of vehicle "
                                 f"(outputs: {', '.join(self.sim.output_names)})")
        self._act_index = []
        for n in self.action_names:
            if n not in self.sim.input_names:
                from . import InputError
                raise InputError(f"actions: unknown input '{n}' (inputs: {', '.join(self.sim.input_names)})")
            self._act_index.append(self.sim.input_names.index(n))
        self.observation_units = units
        self.action_units = [self.sim.input_units[i] for i in self._act_index]
        na = len(self._act_index)
        lo = np.full(na, -np.inf) if action_low is None else np.broadcast_to(np.asarray(action_low, float), (na,))
        hi = np.full(na, np.inf) if action_high is None else np.broadcast_to(np.asarray(action_high, float), (na,))
        self.action_space = _box(lo, hi, self.action_names, self.action_units)
        no = len(self._obs_index)
        self.observation_space = _box(np.full(no, -np.inf), np.full(no, np.inf), self.observation_names, units)
        self.reward_fn = reward
        self.terminated_fn = terminated
        self.dt = self.sim.output_period if dt is None else float(dt)
        self.max_time = (self.sim.t_end - self.sim._core.t0) if max_time is None else float(max_time)
        self.relative_actions = relative_actions
        self.reset_noise = reset_noise
        self._u0 = np.array(self.sim._core.u0)
        self._x0 = np.array(self.sim._core.x0)
        self._t0 = self.sim._core.t0
        self._lo, self._hi = lo, hi
        self.np_random = np.random.default_rng()
        self._done = False

    def _obs(self) -> np.ndarray:
        y = self.sim.outputs
        x = self.sim.state
        return np.array([y[i] if k == "y" else x[i] for k, i in self._obs_index])

    def reset(self, *, seed: int | None = None, options: Mapping[str, Any] | None = None):
        """Starts an episode at the scenario's initial state. Returns (obs, info)."""
        if seed is not None:
            self.np_random = np.random.default_rng(seed)
        x0 = self._x0.copy()
        if self.reset_noise is not None:
            x0 = np.asarray(self.reset_noise(self.np_random, x0), float)
        self.sim.reset(x0=x0, u0=self._u0)
        self._done = False
        return self._obs(), {"t": self.sim.t}

    def step(self, action):
        """Applies the action for dt seconds. Returns (obs, reward, terminated, truncated, info)."""
        if self._done:
            raise RuntimeError("FdynEnv.step: the episode ended; call reset() first")
        a = np.clip(np.asarray(action, float).reshape(-1), self._lo, self._hi)
        if a.shape != (len(self._act_index),):
            from . import InputError
            raise InputError(f"FdynEnv.step: expected {len(self._act_index)} action values, got {a.size}")
        u = self.sim.inputs.copy()
        for k, i in enumerate(self._act_index):
            u[i] = (self._u0[i] + a[k]) if self.relative_actions else a[k]
        info: dict[str, Any] = {}
        terminated = False
        try:
            self.sim.set_inputs(u)
            if not self.sim.step(dt=self.dt):
                terminated, info["reason"] = True, self.sim.stop_reason
        except NumericalError as e:
            terminated, info["reason"] = True, str(e)
        obs = self._obs()
        if not terminated and self.terminated_fn is not None and self.terminated_fn(obs, self.sim):
            terminated, info["reason"] = True, "terminated by the environment's condition"
        reward = float(self.reward_fn(obs, a, self.sim)) if self.reward_fn is not None else 0.0
        truncated = not terminated and self.sim.t - self._t0 >= self.max_time - 1e-9
        info["t"] = self.sim.t
        self._done = terminated or truncated
        return obs, reward, terminated, truncated, info

    def close(self):
        pass
