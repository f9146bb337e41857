"""safegym.Env: the C++ env with Gymnasium's space objects and metadata beside it.

reset() and step() are the C++ methods themselves (no Python frame per step).
"""
from safegym import _safegym, spaces


class Env(_safegym.Env):
    """One environment. reset(seed=None, options=None) -> (obs, info);
    step(action) -> (obs, reward, cost, terminated, truncated, info);
    render(width=480, height=480, camera=None) -> uint8 array (height, width, 3)."""

    def __init__(self, id, **params):
        super().__init__(id, params)
        self.observation_space = spaces.from_description(self._observation_space_description)
        self.action_space = spaces.from_description(self._action_space_description)
        self.metadata = {"render_modes": ["rgb_array"], "render_fps": self.render_fps, "cameras": self.cameras}

    @property
    def unwrapped(self):
        return self

    def close(self):
        """Nothing to do: the env's resources are freed with it."""

    def __enter__(self):
        return self

    def __exit__(self, *exc_info):
        self.close()

    def __repr__(self):
        return f"<safegym.Env {self.spec.full_id}>"


def make(id, **params):
    """Build an env from a registered id, "Name-vN" or "Name-vN(key=value,...)", and parameters as keywords."""
    return Env(id, **params)
