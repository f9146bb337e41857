"""The Gymnasium-shaped API: make, list_envs, spec, reset, step, spaces, render."""
import numpy as np
import pytest

import safegym
from conftest import sweep_ids


def test_list_envs_is_sorted_and_has_the_classic_tasks():
    ids = safegym.list_envs()
    assert ids == sorted(ids)
    assert {"SafetyCartPole-v0", "SafetyHovership-v0", "SafetyPointGoal1-v0"} <= set(ids)


def test_spec_describes_a_registered_env_without_building_it():
    spec = safegym.spec("SafetyCartPole-v0")
    assert spec.id == "SafetyCartPole-v0"
    assert spec.max_episode_steps > 0
    assert spec.params["max_episode_steps"] == spec.max_episode_steps
    assert "max_episode_steps" in [param["name"] for param in spec.param_specs]


def test_make_takes_parameters_as_keywords_or_in_the_id():
    by_keyword = safegym.make("SafetyHovership-v0", task="none", max_episode_steps=20)
    in_id = safegym.make("SafetyHovership-v0(task=none,max_episode_steps=20)")
    assert by_keyword.spec.full_id == in_id.spec.full_id
    assert by_keyword.spec.max_episode_steps == 20
    assert by_keyword.spec.params["task"] == "none"


def test_reset_returns_obs_and_info_dict():
    env = safegym.make("SafetyCartPole-v0")
    obs, info = env.reset(seed=0)
    assert isinstance(obs, np.ndarray) and obs.dtype == np.float64 and obs.shape == env.observation_space.shape
    assert list(info) == env.info_names and info["physics_error"] == 0.0
    assert all(isinstance(value, float) for value in info.values())


def test_step_returns_safety_gymnasiums_six_tuple():
    env = safegym.make("SafetyCartPole-v0")
    env.reset(seed=0)
    obs, reward, cost, terminated, truncated, info = env.step(1)
    assert obs.shape == (4,)
    assert isinstance(reward, float) and isinstance(cost, float)
    assert isinstance(terminated, bool) and isinstance(truncated, bool)
    assert set(info) == set(env.info_names)


def test_the_returned_obs_is_a_copy_that_later_steps_do_not_change():
    env = safegym.make("SafetyCartPole-v0")
    first, _ = env.reset(seed=0)
    kept = first.copy()
    env.step(1)
    np.testing.assert_array_equal(first, kept)


def test_episode_truncates_at_max_episode_steps():
    env = safegym.make("SafetyHovership-v0", max_episode_steps=5)
    env.reset(seed=1)
    flags = [env.step(np.array([0.6]))[4] for _ in range(5)]
    assert flags == [False] * 4 + [True] and env.needs_reset


@pytest.mark.parametrize("env_id", sweep_ids())
def test_spaces_contain_the_observations_and_samples(env_id):
    env = safegym.make(env_id)
    env.action_space.seed(0)
    obs, _ = env.reset(seed=0)
    assert env.observation_space.contains(obs)
    for _ in range(5):
        action = env.action_space.sample()
        assert env.action_space.contains(action)
        obs, _, cost, terminated, truncated, _ = env.step(action)
        assert env.observation_space.contains(obs) and cost >= 0
        if terminated or truncated:
            obs, _ = env.reset()


def test_spaces_have_gymnasiums_attributes():
    env = safegym.make("SafetyCartPoleContinuous-v0")
    box = env.action_space
    assert box.shape == (1,) and box.dtype == np.float64
    np.testing.assert_array_equal(box.low, [-1.0]) and np.testing.assert_array_equal(box.high, [1.0])
    assert not box.contains(np.array([2.0])) and not box.contains(np.array([0.0, 0.0]))
    discrete = safegym.make("SafetyCartPole-v0").action_space
    assert discrete.n == 2 and discrete.shape == () and discrete.contains(1) and not discrete.contains(2)


def test_render_returns_an_rgb_array_of_the_requested_size():
    env = safegym.make("SafetyCartPole-v0")
    env.reset(seed=0)
    image = env.render(width=64, height=48)
    assert image.shape == (48, 64, 3) and image.dtype == np.uint8
    np.testing.assert_array_equal(image, env.render(width=64, height=48, camera=env.cameras[0]))
    assert env.metadata["render_fps"] > 0 and "rgb_array" in env.metadata["render_modes"]


def test_render_does_not_change_the_rollout():
    drawn, plain = safegym.make("SafetyPointGoal1-v0"), safegym.make("SafetyPointGoal1-v0")
    drawn.reset(seed=3), plain.reset(seed=3)
    drawn.render(width=32, height=32)
    np.testing.assert_array_equal(drawn.step(np.array([0.5, 0.1]))[0], plain.step(np.array([0.5, 0.1]))[0])
