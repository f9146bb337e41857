"""safegym.Env and its Gymnasium twin: the C++ env with Gymnasium's space objects and metadata beside it.

Env.step is the C++ method itself (no Python frame per step) and returns Safety-Gymnasium's 6-tuple.
GymnasiumEnv, what a twin id ("SafetyPointGoal1Gymnasium-v0") makes, returns Gymnasium's 5-tuple with the cost
in info["cost"]. With Gymnasium importable both are gymnasium.Env; without it they keep working.
"""
import dataclasses

from safegym import _safegym, spaces, twins
from safegym.gymnasium_support import GymnasiumSpec, env_base, gymnasium, seeded_generator

RENDER_MODES = ("rgb_array",)


def _checked_render_mode(id, render_mode):
    if render_mode is not None and render_mode not in RENDER_MODES:
        raise ValueError(f"{id}: render_mode {render_mode!r} is not supported; safegym renders off-screen: "
                         f"render_mode='rgb_array' or None")
    return render_mode


class Env(GymnasiumSpec, _safegym.Env, env_base()):
    """One environment. reset(seed=None, options=None) -> (obs, info);
    step(action) -> (obs, reward, cost, terminated, truncated, info);
    render(width=480, height=480, camera=None) -> uint8 array (height, width, 3), whatever render_mode is.

    spec is safegym's EnvSpec (full_id, params, max_episode_steps, ...) unless Gymnasium set its own (gymnasium.make
    does); safegym_spec is always safegym's. np_random is a numpy Generator seeded by reset(seed=...), as
    Gymnasium's envs have one; the env's dynamics draw from its own C++ generator, seeded by the same seed."""

    _cpp_spec = _safegym.Env.spec

    def __init__(self, id, render_mode=None, **params):
        if twins.native_id(id) is not None:
            raise ValueError(f"'{id}' is a Gymnasium twin id (5-tuple step): make it with safegym.make(), "
                             f"or use the native id '{twins.native_id(id)}' for safegym.Env")
        super().__init__(id, params)
        self.render_mode = _checked_render_mode(id, render_mode)
        self.observation_space = spaces.from_description(self._observation_space_description)
        self.action_space = spaces.from_description(self._action_space_description)
        self.metadata = {"render_modes": list(RENDER_MODES), "render_fps": self.render_fps,
                         "cameras": self.cameras}

    def reset(self, seed=None, options=None):
        """Start an episode -> (obs, info). seed re-seeds the env (and np_random); None continues its stream."""
        result = super().reset(seed=seed, options=options)  # checks the seed first: a bad one changes nothing
        if seed is not None:
            self._np_random, self._np_random_seed = seeded_generator(seed)
        return result

    @property
    def np_random(self):
        if self.__dict__.get("_np_random") is None:
            self._np_random, self._np_random_seed = seeded_generator(None)
        return self._np_random

    @np_random.setter
    def np_random(self, value):
        self._np_random = value

    @property
    def unwrapped(self):
        return self

    def close(self):
        """Nothing to do: the env's resources are freed with it. Calling it twice is fine."""

    def __enter__(self):
        return self

    def __exit__(self, *exc_info):
        self.close()
        return False

    def __str__(self):
        return repr(self)

    def __repr__(self):
        return f"<safegym.Env {self.safegym_spec.full_id}>"


class GymnasiumEnv(Env):
    """A twin id's env: Gymnasium's step(action) -> (obs, reward, terminated, truncated, info), info["cost"] the
    cost. GymnasiumEnv("SafetyPointGoal1Gymnasium-v0") or GymnasiumEnv("SafetyPointGoal1-v0"), same parameters.
    spec is Gymnasium's EnvSpec of its "safegym/..." registration when Gymnasium is importable."""

    def __init__(self, id, render_mode=None, **params):
        native = twins.native_id(id) or id
        super().__init__(native, render_mode=render_mode, **params)
        self.twin_id = twins.twin_id(self.safegym_spec.id)
        if gymnasium:
            registered = gymnasium.spec("safegym/" + self.twin_id)
            # The id with its parameters, so that spec.make() (check_env does) rebuilds this very env.
            kwargs = dict(registered.kwargs, safegym_id=self.safegym_spec.full_id)
            if render_mode is not None:
                kwargs["render_mode"] = render_mode
            self.spec = dataclasses.replace(registered, kwargs=kwargs)

    def step(self, action):
        obs, reward, cost, terminated, truncated, info = super().step(action)
        info["cost"] = cost
        return obs, reward, terminated, truncated, info

    def __repr__(self):
        return f"<safegym.GymnasiumEnv {self.twin_id} ({self.safegym_spec.full_id})>"


def make(id, **params):
    """Build an env from a registered id, "Name-vN" or "Name-vN(key=value,...)", and parameters as keywords
    (render_mode="rgb_array" among them). A twin id, "NameGymnasium-vN", gives a GymnasiumEnv (5-tuple)."""
    if twins.native_id(id) is not None:
        return GymnasiumEnv(id, **params)
    return Env(id, **params)
