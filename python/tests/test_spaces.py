"""The numpy-only spaces, and real gymnasium.spaces objects when gymnasium is importable."""
import sys
import types

import numpy as np

import safegym
from safegym import spaces


def test_box_samples_every_kind_of_bound_inside_the_box():
    box = spaces.Box(low=[-1.0, 0.0, -np.inf, -np.inf], high=[1.0, np.inf, 0.0, np.inf], seed=0)
    samples = [box.sample() for _ in range(200)]
    assert all(box.contains(sample) for sample in samples)
    assert box.is_bounded("below") is False and spaces.Box(0, 1, (2,)).is_bounded()


def test_discrete_sample_and_contains():
    discrete = spaces.Discrete(3, seed=0)
    assert {int(discrete.sample()) for _ in range(100)} == {0, 1, 2}
    assert discrete.contains(np.int64(2)) and not discrete.contains(3) and not discrete.contains(1.0)


def test_gymnasium_spaces_are_used_when_gymnasium_is_importable(monkeypatch):
    fake_spaces = types.ModuleType("gymnasium.spaces")
    fake_spaces.Box = type("Box", (spaces.Box,), {})
    fake_spaces.Discrete = type("Discrete", (spaces.Discrete,), {})
    fake = types.ModuleType("gymnasium")
    fake.spaces = fake_spaces
    monkeypatch.setitem(sys.modules, "gymnasium", fake)
    monkeypatch.setitem(sys.modules, "gymnasium.spaces", fake_spaces)
    env = safegym.make("SafetyCartPole-v0")
    assert type(env.action_space) is fake_spaces.Discrete and type(env.observation_space) is fake_spaces.Box


def test_without_gymnasium_the_numpy_spaces_are_used(monkeypatch):
    monkeypatch.setitem(sys.modules, "gymnasium", None)  # import gymnasium then raises ImportError
    env = safegym.make("SafetyCartPoleContinuous-v0")
    assert type(env.action_space) is spaces.Box and env.action_space.dtype == np.float64
