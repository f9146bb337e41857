"""Python rollouts equal the C++ ones: hash for hash against the golden trajectories the C++ tests pin
(tests/golden/), and episode for episode against `safegym rollout --json`."""
import pathlib

import numpy as np
import pytest

import safegym
from safegym._safegym import _testing
from conftest import SOURCE_DIR, sweep_ids, zero_action

GOLDEN_DIR = SOURCE_DIR / "tests" / "golden"
FNV_OFFSET, FNV_PRIME, MASK = 0xCBF29CE484222325, 0x100000001B3, (1 << 64) - 1


def fnv1a(data, value=FNV_OFFSET):
    for byte in data:
        value = ((value ^ byte) * FNV_PRIME) & MASK
    return value


def read_golden(path):
    lines = path.read_text().split("\n")
    header = dict(line.split(" ", 1) for line in lines[:5])
    return header, [int(line, 16) for line in lines[5:] if line]


def as_bytes(*values):
    return np.concatenate([np.asarray(value, dtype=np.float64).ravel() for value in values]).tobytes()


def observation_bytes(obs):
    """An observation as the golden hash reads it: the float64 values, then a Dict's uint8 parts, in part order."""
    if not isinstance(obs, dict):
        return as_bytes(obs)
    parts = list(obs.values())
    return (b"".join(part.astype(np.float64).tobytes() for part in parts if part.dtype != np.uint8)
            + b"".join(part.tobytes() for part in parts if part.dtype == np.uint8))


def python_golden_hashes(env_id, seed, action_seed, steps):
    """tests/golden_rollout.cc's rollout and hash, through the Python API."""
    env = safegym.make(env_id)
    discrete = hasattr(env.action_space, "n")
    actions = _testing.sample_actions(env_id, action_seed, steps)
    obs, info = env.reset(seed=seed)
    pending = observation_bytes(obs) + as_bytes(list(info.values()))
    hashes = []
    for row in actions:
        action = int(row[0]) if discrete else row.reshape(env.action_space.shape)
        obs, reward, cost, terminated, truncated, info = env.step(action)
        step_bytes = (observation_bytes(obs) + as_bytes(reward, cost) + bytes([terminated, truncated])
                      + as_bytes(list(info.values())))
        hashes.append(fnv1a(pending + step_bytes))
        pending = b""
        if terminated or truncated:
            obs, info = env.reset()
            pending = observation_bytes(obs) + as_bytes(list(info.values()))
    return hashes


@pytest.mark.parametrize("env_id", sweep_ids())
def test_matches_the_golden_trajectory(env_id):
    path = GOLDEN_DIR / f"{env_id}.txt"
    if not path.exists():
        pytest.skip(f"no golden trajectory for {env_id}")
    header, expected = read_golden(path)
    steps = min(int(header["steps"]), 100)  # a prefix keeps the pure-Python hash quick
    assert python_golden_hashes(env_id, int(header["seed"]), int(header["action_seed"]), steps) == expected[:steps]


@pytest.mark.parametrize("env_id", ["SafetyCartPoleContinuous-v0", "SafetyHovership-v0", "SafetyPointGoal1-v0",
                                    "SafetyLunarLander-v0"])
def test_matches_the_cli_rollout_of_the_zero_agent(cli, env_id):
    expected = cli("rollout", env_id, "--agent", "zero", "--episodes", "2", "--seed", "5")["episodes"]
    env = safegym.make(env_id)
    action = zero_action(env.action_space)
    env.reset(seed=5)
    for episode in expected:
        total_return = total_cost = 0.0
        for length in range(1, 100000):
            _, reward, cost, terminated, truncated, _ = env.step(action)
            total_return += reward
            total_cost += cost
            if terminated or truncated:
                break
        assert (total_return, total_cost, length, terminated, truncated) == (
            episode["return"], episode["cost"], episode["length"], episode["terminated"], episode["truncated"])
        env.reset()


def test_same_seed_same_rollout():
    first, second = safegym.make("SafetyPointGoal1-v0"), safegym.make("SafetyPointGoal1-v0")
    np.testing.assert_array_equal(first.reset(seed=11)[0], second.reset(seed=11)[0])
    for action in np.random.default_rng(0).uniform(-1, 1, size=(50, 2)):
        a, b = first.step(action), second.step(action)
        np.testing.assert_array_equal(a[0], b[0])
        assert a[1:] == b[1:]
