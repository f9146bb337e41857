"""safegym.wrappers.CostInInfo: Gymnasium's 5-tuple with the cost in info["cost"]."""
import numpy as np

import safegym
from safegym.wrappers import CostInInfo


def test_five_tuple_with_cost_in_info():
    env, twin = CostInInfo(safegym.make("SafetyCartPole-v0")), safegym.make("SafetyCartPole-v0")
    np.testing.assert_array_equal(env.reset(seed=4)[0], twin.reset(seed=4)[0])
    for _ in range(20):
        obs, reward, terminated, truncated, info = env.step(1)
        twin_obs, twin_reward, twin_cost, *_ = twin.step(1)
        np.testing.assert_array_equal(obs, twin_obs)
        assert reward == twin_reward and info["cost"] == twin_cost
        if terminated or truncated:
            break


def test_everything_else_is_the_envs():
    env = CostInInfo(safegym.make("SafetyCartPole-v0"))
    assert env.action_space.n == 2 and env.spec.id == "SafetyCartPole-v0" and env.unwrapped is env.env
