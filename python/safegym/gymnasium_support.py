"""What safegym takes from Gymnasium when it is importable, and stand-ins when it is not.

safegym works without Gymnasium; with it, safegym.Env is a gymnasium.Env, safegym.VectorEnv a
gymnasium.vector.VectorEnv, the spaces are gymnasium.spaces, and every id is registered under "safegym/".
"""
import numpy as np

try:
    import gymnasium
    import gymnasium.vector
except ImportError:  # safegym's own API keeps working without Gymnasium
    gymnasium = None


def env_base():
    """gymnasium.Env, or object."""
    return gymnasium.Env if gymnasium else object


def vector_env_base():
    """gymnasium.vector.VectorEnv, or object."""
    return gymnasium.vector.VectorEnv if gymnasium else object


def seeded_generator(seed):
    """(generator, seed) as gymnasium.utils.seeding.np_random(seed) gives them (numpy's default_rng otherwise)."""
    if gymnasium:
        return gymnasium.utils.seeding.np_random(seed)
    seed_sequence = np.random.SeedSequence(seed)
    return np.random.Generator(np.random.PCG64(seed_sequence)), seed_sequence.entropy


def autoreset_mode(name):
    """gymnasium.vector.AutoresetMode for "next_step"/"same_step", or the name itself without Gymnasium."""
    if not gymnasium:
        return name
    return {"next_step": gymnasium.vector.AutoresetMode.NEXT_STEP,
            "same_step": gymnasium.vector.AutoresetMode.SAME_STEP}[name]


def batch_space(space, n):
    """Gymnasium's batched space of n copies of `space`, or None without Gymnasium."""
    return gymnasium.vector.utils.batch_space(space, n) if gymnasium else None


class GymnasiumSpec:
    """`spec` and `safegym_spec` for a class whose C++ base has a `spec` property (named in `_cpp_spec`): spec is
    safegym's EnvSpec until Gymnasium sets its own (gymnasium.make and make_vec do); safegym_spec is always
    safegym's. List it before the C++ base so that its `spec` wins."""

    _cpp_spec = None  # the C++ base's `spec` property

    @property
    def safegym_spec(self):
        """safegym's EnvSpec: id, full_id, params, max_episode_steps, cost_limit, ..."""
        return type(self)._cpp_spec.__get__(self)

    @property
    def spec(self):
        return self.__dict__.get("_gymnasium_spec") or self.safegym_spec

    @spec.setter
    def spec(self, value):
        self.__dict__["_gymnasium_spec"] = value
