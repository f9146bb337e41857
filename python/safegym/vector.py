"""safegym.VectorEnv: num_envs copies of one env stepped by a C++ thread pool, batches as numpy arrays; a
gymnasium.vector.VectorEnv when Gymnasium is importable."""
import numbers

from safegym import _safegym, spaces, twins
from safegym.gymnasium_support import GymnasiumSpec, autoreset_mode, batch_space, vector_env_base

# Gymnasium's AutoresetMode values, accepted beside safegym's names.
_GYMNASIUM_MODE_NAMES = {"NextStep": "next_step", "SameStep": "same_step"}


class VectorEnv(GymnasiumSpec, _safegym.VectorEnv, vector_env_base()):
    """VectorEnv(id, num_envs, num_threads=0, seed=0, autoreset_mode="next_step", copy=True, **params).

    Env i is seeded seed + i by the first reset() (or seed + i of reset(seed=seed), or seed[i] of a list).
    step(actions) takes (num_envs, *action shape) and returns (obs, reward, cost, terminated, truncated, info), each
    with num_envs rows; info maps every info name to a (num_envs,) array. With a twin id ("...Gymnasium-vN") step
    returns Gymnasium's (obs, reward, terminated, truncated, info) with the costs in info["cost"], so vector code
    written for Gymnasium runs unchanged. autoreset_mode is "next_step" or "same_step" (or
    gymnasium.vector.AutoresetMode); see docs/vector_env.md for what each does. copy=False returns read-only views
    of the batch buffers instead of copies: the same arrays at every step, overwritten by the next one (copy what
    you keep).
    """

    _cpp_spec = _safegym.VectorEnv.spec

    def __init__(self, id, num_envs, num_threads=0, seed=0, autoreset_mode="next_step", copy=True,
                 render_mode=None, **params):
        native = twins.native_id(id)
        self.gymnasium_step = native is not None
        mode = getattr(autoreset_mode, "value", autoreset_mode)
        super().__init__(native or id, num_envs, num_threads, seed, _GYMNASIUM_MODE_NAMES.get(mode, mode), copy,
                         params)
        if render_mode is not None:
            raise ValueError(f"VectorEnv({id}): render_mode {render_mode!r}: a VectorEnv does not render; "
                             "render single envs (safegym.make(..., render_mode='rgb_array'))")
        self.render_mode = None
        self.single_observation_space = spaces.from_description(self._observation_space_description)
        self.single_action_space = spaces.from_description(self._action_space_description)
        self.observation_space = batch_space(self.single_observation_space, num_envs)
        self.action_space = batch_space(self.single_action_space, num_envs)
        self.metadata = {"autoreset_mode": self._gymnasium_autoreset_mode(), "render_modes": []}
        self.closed = False

    def _gymnasium_autoreset_mode(self):
        return autoreset_mode(_safegym.VectorEnv.autoreset_mode.__get__(self))

    def reset(self, seed=None, options=None):
        """Reset every env -> (obs, info). seed None continues each env's stream (the first reset seeds env i with
        the constructor's seed + i); an int s seeds env i with s + i; a list gives each env its seed."""
        if options:
            raise ValueError(f"VectorEnv({self.safegym_spec.id}): reset() takes no options, got {options!r}")
        if seed is None:
            return super().reset()
        seeds = [seed + i for i in range(self.num_envs)] if isinstance(seed, numbers.Integral) else list(seed)
        if len(seeds) != self.num_envs or any(s is None for s in seeds):
            raise ValueError(f"VectorEnv({self.safegym_spec.id}): reset(seed=...) needs an int or one int per env "
                             f"({self.num_envs}), got {seed!r}")
        return super().reset(seeds)

    def step(self, actions):
        if not self.gymnasium_step:
            return super().step(actions)
        obs, reward, cost, terminated, truncated, info = super().step(actions)
        info["cost"] = cost
        return obs, reward, terminated, truncated, info

    @property
    def unwrapped(self):
        return self

    def close(self, **kwargs):
        """Nothing to free early: the threads and envs go with the VectorEnv. Calling it twice is fine."""
        self.closed = True

    def __del__(self):
        pass

    def __repr__(self):
        return f"<safegym.VectorEnv {self.safegym_spec.full_id} x {self.num_envs}>"

    __str__ = __repr__
