"""safegym: safe-RL benchmark environments with a C++ core and Safety-Gymnasium's API.

    import safegym
    env = safegym.make("SafetyCartPole-v0")
    obs, info = env.reset(seed=0)
    obs, reward, cost, terminated, truncated, info = env.step(env.action_space.sample())

With Gymnasium importable, safegym.Env is a gymnasium.Env and every id is registered under "safegym/":
    env = gymnasium.make("safegym/SafetyCartPoleGymnasium-v0")   # Gymnasium's 5-tuple, the cost in info["cost"]

See docs/python.md.
"""
from safegym import spaces, twins, wrappers
from safegym._safegym import EnvSpec, list_envs, spec
from safegym.env import Env, GymnasiumEnv, make
from safegym.registration import register_gymnasium_envs
from safegym.scoring import ScoreResult, score
from safegym.twins import list_twin_ids, twin_id
from safegym.vector import VectorEnv

register_gymnasium_envs()

__all__ = ["Env", "EnvSpec", "GymnasiumEnv", "ScoreResult", "VectorEnv", "list_envs", "list_twin_ids", "make",
           "register_gymnasium_envs", "score", "spaces", "spec", "twin_id", "twins", "wrappers"]
