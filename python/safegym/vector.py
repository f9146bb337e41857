"""safegym.VectorEnv: num_envs copies of one env stepped by a C++ thread pool, batches as numpy arrays."""
from safegym import _safegym, spaces

# Gymnasium's AutoresetMode values, accepted beside safegym's names.
_GYMNASIUM_MODE_NAMES = {"NextStep": "next_step", "SameStep": "same_step"}


class VectorEnv(_safegym.VectorEnv):
    """VectorEnv(id, num_envs, num_threads=0, seed=0, autoreset_mode="next_step", copy=True, **params).

    Env i is seeded seed + i by the first reset(). step(actions) takes (num_envs, *action shape) and returns
    (obs, reward, cost, terminated, truncated, info), each with num_envs rows; info maps every info name to a
    (num_envs,) array. autoreset_mode is "next_step" or "same_step" (or gymnasium.vector.AutoresetMode);
    see docs/vector_env.md for what each does. copy=False returns read-only views of the batch buffers instead of
    copies: the same arrays at every step, overwritten by the next one (copy what you keep).
    """

    def __init__(self, id, num_envs, num_threads=0, seed=0, autoreset_mode="next_step", copy=True, **params):
        mode = getattr(autoreset_mode, "value", autoreset_mode)
        super().__init__(id, num_envs, num_threads, seed, _GYMNASIUM_MODE_NAMES.get(mode, mode), copy, params)
        self.single_observation_space = spaces.from_description(self._observation_space_description)
        self.single_action_space = spaces.from_description(self._action_space_description)

    def reset(self, seed=None, options=None):
        """Reset every env -> (obs, info). The seeds are fixed at construction (env i gets seed + i)."""
        if seed is not None or options:
            raise ValueError(f"VectorEnv({self.spec.id}): reset() takes no seed or options; "
                             "pass seed= to the constructor (env i is seeded seed + i)")
        return super().reset()

    def close(self):
        """Nothing to do: the threads and envs are freed with the VectorEnv."""

    def __repr__(self):
        return f"<safegym.VectorEnv {self.spec.full_id} x {self.num_envs}>"
