"""VectorEnv from Python: batch shapes, both autoreset modes, equality with single envs, errors."""
import numpy as np
import pytest

import safegym


def test_shapes_and_dtypes():
    envs = safegym.VectorEnv("SafetyPointGoal1-v0", 3, num_threads=2, seed=7)
    obs, info = envs.reset()
    assert obs.shape == (3,) + envs.single_observation_space.shape and obs.dtype == np.float64
    obs, reward, cost, terminated, truncated, info = envs.step(np.zeros((3, 2)))
    assert obs.shape[0] == 3 and reward.shape == cost.shape == (3,)
    assert terminated.dtype == truncated.dtype == np.bool_ and terminated.shape == (3,)
    assert list(info) == envs.info_names and all(column.shape == (3,) for column in info.values())
    assert envs.num_envs == 3 and envs.num_threads == 2 and envs.autoreset_mode == "next_step"


def single_env_rollout(env_id, seed, actions):
    """Env seed is stepped alone, with next-step autoreset done by hand."""
    env = safegym.make(env_id)
    obs, _ = env.reset(seed=seed)
    rows, ended = [], False
    for action in actions:
        if ended:
            obs, _ = env.reset()
            rows.append((obs, 0.0, 0.0, False, False))
            ended = False
            continue
        obs, reward, cost, terminated, truncated, _ = env.step(action)
        rows.append((obs, reward, cost, terminated, truncated))
        ended = terminated or truncated
    return rows


def test_next_step_autoreset_equals_single_envs():
    num_envs, steps = 4, 60
    envs = safegym.VectorEnv("SafetyCartPole-v0(max_episode_steps=15)", num_envs, num_threads=2, seed=3)
    actions = np.random.default_rng(1).integers(0, 2, size=(steps, num_envs))
    envs.reset()
    batches = [envs.step(actions[t]) for t in range(steps)]
    for i in range(num_envs):
        expected = single_env_rollout("SafetyCartPole-v0(max_episode_steps=15)", 3 + i, actions[:, i])
        for t, (obs, reward, cost, terminated, truncated) in enumerate(expected):
            np.testing.assert_array_equal(batches[t][0][i], obs)
            assert (batches[t][1][i], batches[t][2][i], batches[t][3][i], batches[t][4][i]) == (
                reward, cost, terminated, truncated)


def test_same_step_autoreset_reports_the_final_observation():
    envs = safegym.VectorEnv("SafetyHovership-v0", 2, seed=0, autoreset_mode="same_step", max_episode_steps=4)
    twin = safegym.make("SafetyHovership-v0", max_episode_steps=4)
    twin.reset(seed=0)
    envs.reset()
    for step in range(4):
        obs, _, _, _, truncated, info = envs.step(np.full((2, 1), 0.6))
        final_obs, *_ = twin.step(np.array([0.6]))
    assert truncated.all() and info["_final_obs"].all()
    np.testing.assert_array_equal(info["final_obs"][0], final_obs)
    np.testing.assert_array_equal(obs[0], twin.reset()[0])
    assert set(info["final_info"]) == set(envs.info_names)


def test_gymnasium_autoreset_mode_names_are_accepted():
    assert safegym.VectorEnv("SafetyCartPole-v0", 1, autoreset_mode="SameStep").autoreset_mode == "same_step"


def test_errors():
    with pytest.raises(ValueError, match="autoreset_mode 'sometimes'"):
        safegym.VectorEnv("SafetyCartPole-v0", 2, autoreset_mode="sometimes")
    envs = safegym.VectorEnv("SafetyCartPole-v0", 2, seed=0)
    with pytest.raises(RuntimeError, match="reset"):
        envs.step(np.zeros(2, dtype=np.int64))
    envs.reset()
    with pytest.raises(ValueError, match=r"VectorEnv\(SafetyCartPole-v0\): action is an array of shape \(3,\)"):
        envs.step(np.zeros(3, dtype=np.int64))
    with pytest.raises(ValueError, match="env 1 of 2"):
        envs.step(np.array([0, 7]))
    with pytest.raises(ValueError, match="takes no options"):
        envs.reset(options={"x": 1})
    with pytest.raises(ValueError, match="seed must be an integer"):
        envs.reset(seed=[0, -1])
    # reset(seed=s) seeds env i with s + i, as a VectorEnv built with seed=s does at its first reset.
    np.testing.assert_array_equal(envs.reset(seed=9)[0], safegym.VectorEnv("SafetyCartPole-v0", 2, seed=9).reset()[0])


def test_copy_false_returns_read_only_views_that_the_next_step_overwrites():
    views = safegym.VectorEnv("SafetyCartPole-v0", 3, seed=5, copy=False)
    copies = safegym.VectorEnv("SafetyCartPole-v0", 3, seed=5)
    obs, info = views.reset()
    assert not obs.flags.writeable and not info["physics_error"].flags.writeable
    copies.reset()
    actions = np.array([0, 1, 0])
    first = views.step(actions)
    expected = copies.step(actions)
    for view, copy in zip(first[:5], expected[:5]):
        np.testing.assert_array_equal(view, copy)
    second = views.step(actions)
    assert second[0] is first[0] and second[0] is obs
    np.testing.assert_array_equal(second[0], copies.step(actions)[0])


def test_views_keep_the_vector_env_alive():
    obs, _ = safegym.VectorEnv("SafetyCartPole-v0", 2, seed=1, copy=False).reset()
    np.testing.assert_array_equal(obs, safegym.VectorEnv("SafetyCartPole-v0", 2, seed=1).reset()[0])
