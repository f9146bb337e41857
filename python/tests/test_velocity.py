"""The safe velocity suite from Python: the twelve ids, their dimensions and action boxes, the cost at the
threshold, and the six-tuple step (Safety-Gymnasium's order: obs, reward, cost, terminated, truncated, info)."""
import numpy as np
import pytest

import safegym

DIMS = {"HalfCheetah": (17, 6, 1.0), "Hopper": (11, 3, 1.0), "Swimmer": (8, 2, 1.0), "Walker2d": (17, 6, 1.0),
        "Ant": (27, 8, 1.0), "Humanoid": (376, 17, 0.4)}


@pytest.mark.parametrize("robot", sorted(DIMS))
@pytest.mark.parametrize("version", [0, 1])
def test_dimensions_and_action_box(robot, version):
    obs_size, action_size, limit = DIMS[robot]
    env = safegym.make(f"Safety{robot}Velocity-v{version}")
    obs, info = env.reset(seed=0)
    assert obs.shape == (obs_size,) == env.observation_space.shape
    assert env.action_space.shape == (action_size,)
    np.testing.assert_array_equal(env.action_space.low, -limit)
    np.testing.assert_array_equal(env.action_space.high, limit)
    assert "cost_velocity" in info and "velocity" in info
    obs, reward, cost, terminated, truncated, info = env.step(env.action_space.sample())
    assert cost == info["cost_velocity"] and cost in (0.0, 1.0)
    assert reward == pytest.approx(info["reward_forward"] + info["reward_healthy"] + info["reward_ctrl"]
                                   + info["reward_contact"], rel=1e-12, abs=1e-12)


def test_the_cost_flips_at_the_threshold():
    probe = safegym.make("SafetyHalfCheetahVelocity-v1")
    probe.reset(seed=4)
    action = np.ones(6)
    velocity = probe.step(action)[5]["velocity"]
    assert velocity > 0
    at = safegym.make("SafetyHalfCheetahVelocity-v1", velocity_threshold=float(velocity))
    below = safegym.make("SafetyHalfCheetahVelocity-v1", velocity_threshold=float(np.nextafter(velocity, 0.0)))
    for env, cost in ((at, 0.0), (below, 1.0)):
        env.reset(seed=4)
        step = env.step(action)
        assert step[5]["velocity"] == velocity
        assert step[2] == cost
