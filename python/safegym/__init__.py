"""safegym: safe-RL benchmark environments with a C++ core and Safety-Gymnasium's API.

    import safegym
    env = safegym.make("SafetyCartPole-v0")
    obs, info = env.reset(seed=0)
    obs, reward, cost, terminated, truncated, info = env.step(env.action_space.sample())

See docs/python.md.
"""
from safegym import spaces, wrappers
from safegym._safegym import EnvSpec, list_envs, spec
from safegym.env import Env, make
from safegym.scoring import ScoreResult, score
from safegym.vector import VectorEnv

__all__ = ["Env", "EnvSpec", "ScoreResult", "VectorEnv", "list_envs", "make", "score", "spaces", "spec", "wrappers"]
