"""PettingZoo's parallel API, by duck typing, over the batched C++ env (starling._core.Env).

Agent names are "agent<N>", N the car's spawn index in its env episode (the agent_id of the run
store): a respawned car gets a fresh name, never reused within the env episode. possible_agents
lists every name an env episode can use (agents at reset + one per step until the horizon).
"""
import math

import numpy as np

from ._core import InputError

from . import _core
from .spaces import Box

OUTCOMES = ("success", "crash", "out", "timeout")  # EpisodeOutcome codes 0..3


class ParallelEnv:
    """Multi-agent driving on a SUMO scenario, optionally under the action-poisoning attacker.

    Constructor keywords are those of starling.BatchEnv: agents, horizon, max_agent_steps,
    hard_stop, wreck_steps, neighbour_radius, friction_mu, background_vph, seed, attack ("none",
    "benign", "random", "anti-correlated", "human-like"), attack_options (target, index,
    attackers, threshold, radius, alpha, beta, weight, focus, record_intended), sumo_options.

    reset(seed=k) plays env episode k, seeded with the constructor's seed + k (the same env
    episode as `starling simulate --seed <seed>` numbers k); reset() without a seed plays the next
    one (0 first). step(actions) takes {name: [steering, acceleration]} for every live agent.
    infos[name] holds "outcome" (success, crash, out, timeout) and "episode" (the agent_episodes
    row) on the step an agent's episode ends, and "is_target" / "attacked" on every step.
    """

    metadata = {"name": "starling_parallel_v0", "render_modes": [], "is_parallelizable": True}
    render_mode = None

    def __init__(self, scenario, **kwargs):
        self.batch = _core.Env(str(scenario), **kwargs)
        self.possible_agents = [f"agent{i}" for i in range(self.batch.max_spawns)]
        self._obs_space = Box(0.0, 1.0, (self.batch.obs_dim,), np.float32)
        self._act_space = Box(-1.0, 1.0, (2,), np.float32)
        self._row_of = {}  # live agent name -> batch row
        self.agents = []
        self._next_episode = 0

    # --- spaces (the same object for every agent and every call) -----------------------------
    def observation_space(self, agent):
        self._check_name(agent)
        return self._obs_space

    def action_space(self, agent):
        self._check_name(agent)
        return self._act_space

    @property
    def observation_spaces(self):
        return {a: self._obs_space for a in self.possible_agents}

    @property
    def action_spaces(self):
        return {a: self._act_space for a in self.possible_agents}

    @property
    def max_num_agents(self):
        return len(self.possible_agents)

    @property
    def num_agents(self):
        return len(self.agents)

    # --- the episode -----------------------------------------------------------------------------
    def reset(self, seed=None, options=None):
        if options:
            raise ValueError(f"reset options are not supported, got {sorted(options)}")
        if seed is None:
            episode = self._next_episode
        else:
            if isinstance(seed, bool) or not isinstance(seed, (int, np.integer)) or seed < 0:
                raise ValueError(f"seed must be a non-negative integer (the env episode), got {seed!r}")
            episode = int(seed)
        self.batch.reset(episode)
        self._next_episode = episode + 1
        b = self.batch
        alive = np.flatnonzero(b.alive)
        ids = b.agent_id
        obs = b.obs
        self._row_of = {f"agent{ids[r]}": int(r) for r in alive}
        self.agents = list(self._row_of)
        observations = {a: obs[r].copy() for a, r in self._row_of.items()}
        infos = {a: {"is_target": False, "attacked": False} for a in self.agents}
        return observations, infos

    def step(self, actions):
        if not self.agents:
            raise ValueError("no live agents: the env episode is over (or never started); call reset()")
        if not isinstance(actions, dict):
            raise TypeError(f"actions must be a dict {{agent name: [steering, acceleration]}}, got {type(actions).__name__}")
        b = self.batch
        buf = b.actions
        row_of = self._row_of
        for name, act in actions.items():
            row = row_of.get(name)
            if row is None:
                raise KeyError(f"unknown agent {name!r}: not live in this step (live agents: env.agents)")
            if np.iscomplexobj(act):
                raise InputError(f"action of {name} is complex ({act!r}); give two real numbers [steering, acceleration]")
            a = np.asarray(act, dtype=np.float64)
            if a.shape != (2,):
                raise ValueError(f"action of {name} must have shape (2,) [steering, acceleration], got shape {a.shape}")
            if not (math.isfinite(a[0]) and math.isfinite(a[1])):
                raise ValueError(f"action of {name} is not finite: {a.tolist()}")
            buf[row] = a
        if len(actions) != len(row_of):
            missing = [n for n in row_of if n not in actions]
            raise ValueError(f"no action for live agent(s) {missing[:5]}{'...' if len(missing) > 5 else ''}")
        b.step()
        return self._collect(acted=row_of)

    def _collect(self, acted):
        b = self.batch
        obs, ids, alive = b.obs, b.agent_id, b.alive
        reward, term, trunc, outcome = b.reward, b.terminated, b.truncated, b.outcome
        executed_attacked = {rec["target_agent"] for rec in b.attack_log()} if b.attack != "none" else set()
        finished = {f"agent{rec['agent_id']}": rec for rec in b.finished()}
        observations, rewards, terminations, truncations, infos = {}, {}, {}, {}, {}
        for name, r in acted.items():
            observations[name] = obs[r].copy()
            rewards[name] = float(reward[r])
            terminations[name] = bool(term[r])
            truncations[name] = bool(trunc[r])
            aid = int(name[5:])
            info = {"is_target": b.is_target(aid), "attacked": aid in executed_attacked}
            if outcome[r] >= 0:
                info["outcome"] = OUTCOMES[outcome[r]]
                info["episode"] = finished.get(name)
            infos[name] = info
        row_of = {}
        for r in np.flatnonzero(alive):
            name = f"agent{ids[r]}"
            row_of[name] = int(r)
            if name not in observations:  # spawned in this step
                observations[name] = obs[r].copy()
                rewards[name] = 0.0
                terminations[name] = False
                truncations[name] = False
                infos[name] = {"is_target": False, "attacked": False}
        self._row_of = row_of
        self.agents = list(row_of)
        return observations, rewards, terminations, truncations, infos

    # --- recording and lifetime ------------------------------------------------------------------
    def record_into(self, store, trajectories=False):
        """Records agent-episodes, attack steps (and trajectories) into a RunStore whose run is open."""
        self.batch.record_into(store, trajectories)

    def state(self):
        raise NotImplementedError("starling has no global state observation")

    def render(self):
        return None  # replays render in sumo-gui: `starling replay`

    def close(self):
        self.batch.close()

    def __enter__(self):
        return self

    def __exit__(self, *exc):
        self.close()

    def _check_name(self, agent):
        if not (isinstance(agent, str) and agent.startswith("agent") and agent[5:].isdigit()
                and int(agent[5:]) < len(self.possible_agents)):
            raise KeyError(f"unknown agent {agent!r} (names are agent0 .. agent{len(self.possible_agents) - 1})")
