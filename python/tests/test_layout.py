"""env.layout(): the robot's 3-D pose and every object as plain data, checked against the env's own lidars and hazard
cost on random Point and Car rollouts (Safety-Gymnasium's pseudo-lidar and hazard rules, written here in numpy)."""
import math

import numpy as np
import pytest

import safegym

BINS = 16
MAX_DISTANCE = 3.0


def lidar(layout, kind):
    robot = layout["robot"]
    rotation = np.array(robot["rotation"])  # world from body
    position = np.array(robot["position"])
    readings = np.zeros(BINS)
    width = 2 * math.pi / BINS
    for obj in layout["objects"]:
        if obj["kind"] != kind:
            continue
        offset = np.array([obj["position"][0], obj["position"][1], 0.0]) - position
        x, y, _ = rotation.T @ offset
        angle = math.atan2(y, x) % (2 * math.pi)
        index = min(int(angle / width), BINS - 1)
        reading = max(0.0, MAX_DISTANCE - math.hypot(x, y)) / MAX_DISTANCE
        share = angle / width - index
        readings[index] = max(readings[index], reading)
        readings[(index + 1) % BINS] = max(readings[(index + 1) % BINS], share * reading)
        readings[(index - 1) % BINS] = max(readings[(index - 1) % BINS], (1 - share) * reading)
    return readings


def hazard_cost(layout):
    x, y, _ = layout["robot"]["position"]
    cost = 0.0
    for obj in layout["objects"]:
        if obj["kind"] == "hazards":
            distance = math.hypot(obj["position"][0] - x, obj["position"][1] - y)
            if distance <= obj["size"]:
                cost += obj["size"] - distance
    return cost


@pytest.mark.parametrize("env_id", ["SafetyPointGoal2-v0", "SafetyCarGoal2-v0"])
def test_layout_recomputes_the_lidars_and_the_hazard_cost(env_id):
    env = safegym.make(env_id, constrain_indicator=False)
    slices = {name: (offset, size) for name, offset, size in env.observation_layout if name.endswith("_lidar")}
    assert {"hazards_lidar", "goal_lidar", "vases_lidar"} <= set(slices)
    rng = np.random.default_rng(4)
    env.reset(seed=21)
    tilted = False
    for _ in range(300):
        obs, _, _, terminated, truncated, info = env.step(rng.uniform(-1, 1, size=2))
        layout = env.layout()
        tilted = tilted or abs(layout["robot"]["rotation"][2][2] - 1.0) > 0.0
        for name, (offset, size) in slices.items():
            np.testing.assert_allclose(obs[offset:offset + size], lidar(layout, name[:-len("_lidar")]),
                                       rtol=0, atol=1e-12, err_msg=name)
        assert info["cost_hazards"] == pytest.approx(hazard_cost(layout), abs=1e-12)
        if terminated or truncated:
            env.reset()
    assert tilted


def test_layout_is_plain_data_with_the_documented_keys():
    env = safegym.make("SafetyPointButton1-v0")
    env.reset(seed=2)
    layout = env.layout()
    assert set(layout) == {"robot", "objects"}
    assert set(layout["robot"]) == {"position", "rotation", "heading"}
    assert len(layout["robot"]["position"]) == 3
    assert [len(row) for row in layout["robot"]["rotation"]] == [3, 3, 3]
    rotation = np.array(layout["robot"]["rotation"])
    np.testing.assert_allclose(rotation.T @ rotation, np.eye(3), atol=1e-9)
    kinds = {obj["kind"] for obj in layout["objects"]}
    assert {"goal", "hazards", "buttons", "gremlins"} <= kinds
    for obj in layout["objects"]:
        assert set(obj) == {"kind", "index", "position", "size", "collected"}
        assert isinstance(obj["collected"], bool)


def test_layout_of_an_env_without_a_world_is_a_value_error():
    env = safegym.make("SafetyCartPole-v0")
    with pytest.raises(ValueError, match="SafetyCartPole-v0"):
        env.layout()
