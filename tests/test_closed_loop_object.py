"""The closed loop driven with a world that needs no SUMO.

``ClosedLoop`` takes its world, predictor and agent policy by injection. ``IdealWorld`` puts every
agent exactly where it is placed (no car-following, no lane snapping), so what the loop reads back
is what it commanded: the tests check the loop's own bookkeeping (step order, history windows,
collision stop, the step log and the scored result) independently of libsumo. The lane graph is
the bundled default scenario's converted network, read with sumolib alone.
"""

from __future__ import annotations

import numpy as np
import pytest

from p4p_sumo.agents.log_replay import LogReplayPolicy
from p4p_sumo.predictors.constant_velocity import ConstantVelocityPredictor
from p4p_sumo.scenario import STATE_DIM, StateColumn
from p4p_sumo.simulation import closed_loop
from p4p_sumo.simulation.closed_loop import ClosedLoop, run_closed_loop
from p4p_sumo.simulation.options import RunOptions
from p4p_sumo.simulation.runner import prepare_scenario

STEPS = 12


class IdealWorld:
    """A ``closed_loop.World`` that moves agents exactly to the states they are placed at."""

    def __init__(self, calls: list[str] | None = None):
        self.present: set[str] = set()
        self.fallback_placements = 0
        self.specs = {}
        self.calls = calls if calls is not None else []
        self._placed: dict[str, np.ndarray] = {}
        self.states: dict[str, np.ndarray] = {}
        self.closed = False

    def register(self, spec) -> None:
        self.specs[spec.sumo_id] = spec

    def place(self, sumo_id: str, state: np.ndarray) -> None:
        self.calls.append("place")
        self._placed[sumo_id] = np.array(state, dtype=np.float64)

    def release(self, sumo_id: str) -> None:  # an ideal world's own model: stand still
        self._placed[sumo_id] = self.states[sumo_id]

    def remove(self, sumo_id: str) -> None:
        self._placed.pop(sumo_id, None)
        self.states.pop(sumo_id, None)
        self.present.discard(sumo_id)

    def set_signal_states(self, states) -> None:
        pass

    def step(self) -> None:
        self.calls.append("world.step")
        self.states.update(self._placed)
        self.present = set(self.states)
        self._placed = {}

    def read_states(self, sumo_ids):
        out = np.full((len(sumo_ids), STATE_DIM), np.nan)
        ok = np.zeros(len(sumo_ids), dtype=bool)
        for i, sid in enumerate(sumo_ids):
            if sid in self.states:
                out[i], ok[i] = self.states[sid], True
        return out, ok

    def close(self) -> None:
        self.closed = True


class RecordingPredictor(ConstantVelocityPredictor):
    def __init__(self, calls):
        self.calls, self.observations = calls, []

    def compute_predicted_trajectories(self, observation):
        self.calls.append("predict")
        self.observations.append(observation)
        return super().compute_predicted_trajectories(observation)


class RecordingLogPolicy(LogReplayPolicy):
    def __init__(self, calls):
        self.calls = calls

    def compute_agent_states(self, *args, **kwargs):
        self.calls.append("agents")
        return super().compute_agent_states(*args, **kwargs)


@pytest.fixture(scope="module")
def default_scenario():
    return prepare_scenario(None, None)


@pytest.fixture
def no_sumo(monkeypatch):
    """Fail the test if the loop starts a real SUMO world."""
    def refuse(*args, **kwargs):
        raise AssertionError("the loop started SUMO although a world was injected")

    monkeypatch.setattr(closed_loop, "SumoWorld", refuse)


def test_log_agents_in_an_ideal_world_follow_their_logs(default_scenario, no_sumo):
    scenario, network = default_scenario
    world = IdealWorld()
    output = run_closed_loop(scenario, network, RunOptions(agents="log", max_steps=STEPS), world=world)
    result = output.result
    assert world.closed and result.steps == STEPS and not result.collision
    tracks = scenario.tracks
    ego = tracks.index_of(result.ego_id)
    t0 = scenario.current_time_index
    steps = slice(t0 + 1, t0 + STEPS + 1)
    others = np.array([a for a in range(tracks.num_tracks) if a != ego])
    # Every other agent is where its log says, exactly when its log is valid.
    assert np.array_equal(output.realised_valid[others, steps], tracks.valid[others, steps])
    ok = tracks.valid[others, steps]
    for col in (StateColumn.X, StateColumn.Y, StateColumn.HEADING):
        assert np.array_equal(output.realised_states[others, steps, col][ok], tracks.states[others, steps, col][ok])
    assert result.realism["agent_ade_to_log_m"] == 0.0
    # The ego is where its plan's first state put it, as the step log says.
    for entry in output.step_log:
        xyh = output.realised_states[ego, entry.step, [StateColumn.X, StateColumn.Y, StateColumn.HEADING]]
        assert np.allclose(xyh, entry.ego[:3], atol=1e-3)
    assert result.progress_m > 0.0


def test_one_step_observes_predicts_plans_moves_agents_then_the_world(default_scenario, no_sumo):
    scenario, network = default_scenario
    calls: list[str] = []
    predictor = RecordingPredictor(calls)
    loop = ClosedLoop(scenario, network, RunOptions(agents="log", max_steps=3), world=IdealWorld(calls),
                      predictor=predictor, policy=RecordingLogPolicy(calls))
    t0 = scenario.current_time_index
    assert calls[-1] == "world.step" and "predict" not in calls  # the current step taken in
    calls.clear()
    entry = loop.step()
    assert entry.step == t0 + 1 and loop.last_step == t0 + 1 and not loop.done
    order = [c for i, c in enumerate(calls) if c != "place" or calls[i - 1] != "place"]
    assert order == ["predict", "agents", "place", "world.step"]
    observation = predictor.observations[-1]
    # The predictor saw steps t0-10 .. t0 and the ego's nominal plan of this step.
    assert observation.step == t0 and observation.history.shape[1] == 11
    assert observation.ego_nominal_plan is not None
    assert np.array_equal(observation.history_valid, loop.realised_valid[:, t0 - 10: t0 + 1])
    loop.step(), loop.step()
    assert loop.done
    with pytest.raises(AssertionError):
        loop.step()
    output = loop.finish()
    assert [e.step for e in output.step_log] == [t0 + 1, t0 + 2, t0 + 3]
    assert output.result.to_json()["steps"] == 3


class CrashingWorld(IdealWorld):
    """Puts agent ``intruder`` onto the ego's placed box at step ``at`` of the loop."""

    def __init__(self, ego_id: str, intruder: str, at: int):
        super().__init__()
        self.ego_id, self.intruder, self.at, self.steps = ego_id, intruder, at, 0

    def step(self) -> None:
        if self.steps == self.at:
            state = self._placed[self.ego_id].copy()
            state[StateColumn.LENGTH], state[StateColumn.WIDTH] = 4.0, 1.8
            self._placed[self.intruder] = state
        super().step()
        self.steps += 1


def test_a_collision_ends_the_run_and_names_the_agent(default_scenario, no_sumo):
    scenario, network = default_scenario
    tracks = scenario.tracks
    t0 = scenario.current_time_index
    probe = ClosedLoop(scenario, network, RunOptions(agents="log", max_steps=1), world=IdealWorld())
    ego = probe.ego_i
    probe.close()
    intruder = next(a for a in np.flatnonzero(tracks.valid[:, t0 + 4]) if a != ego)
    world = CrashingWorld(str(int(tracks.ids[ego])), str(int(tracks.ids[intruder])), at=4)  # step 0 takes t0 in
    output = run_closed_loop(scenario, network, RunOptions(agents="log"), world=world)
    result = output.result.to_json()
    assert result["collision"] and result["collision_step"] == t0 + 4
    assert int(tracks.ids[intruder]) in result["collided_with"]
    assert result["steps"] == 4 and output.step_log[-1].to_json()["collision_with"] == result["collided_with"]
    assert world.closed
