"""safegym against the real Gymnasium (1.4.0, vendored in ../shared/vendor; ctest puts it on PYTHONPATH): the env
checker on every twin id, the registry, the wrappers, both of Gymnasium's vector classes and safegym.VectorEnv
as a gymnasium.vector.VectorEnv. Skipped, saying why, where Gymnasium is not importable."""
import pickle
import warnings

import numpy as np
import pytest

gymnasium = pytest.importorskip(
    "gymnasium", reason="Gymnasium is not importable (ctest adds ../shared/vendor/gymnasium-1.4.0 when it exists)")
from gymnasium.utils.env_checker import check_env  # noqa: E402

import safegym  # noqa: E402
from conftest import sweep_ids  # noqa: E402

TWIN = "SafetyPointGoal1Gymnasium-v0"


def test_the_four_failures_of_the_issue_now_work():
    env = safegym.make("SafetyPointGoal1-v0")
    assert isinstance(env, gymnasium.Env) and env.render_mode is None
    twin = safegym.make(TWIN)
    check_env(twin, skip_render_check=True)
    gymnasium.wrappers.RecordEpisodeStatistics(twin)
    vector = gymnasium.vector.SyncVectorEnv([lambda: safegym.make(TWIN) for _ in range(2)])
    assert vector.reset(seed=0)[0].shape == (2, 60)
    made = gymnasium.make("safegym/" + TWIN)
    assert made.unwrapped.twin_id == TWIN


@pytest.mark.parametrize("id", [safegym.twin_id(id) for id in sweep_ids()])
def test_check_env_passes_on_every_twin_id_with_its_render_check(id):
    env = safegym.make(id, render_mode="rgb_array")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        check_env(env)
    # Gymnasium's advice, which the reference envs do not follow either: infinite observation bounds, and action
    # boxes other than [-1, 1] (the robots' and pendulums' ctrlrange). No other warning.
    advice = ("infinity", "we recommend using a symmetric and normalized space")
    unexpected = [str(w.message) for w in caught if not any(text in str(w.message) for text in advice)]
    assert unexpected == []


def test_twin_step_is_the_native_step_with_the_cost_in_info():
    native, twin = safegym.make("SafetyPointGoal1-v0"), safegym.make(TWIN)
    np.testing.assert_array_equal(native.reset(seed=5)[0], twin.reset(seed=5)[0])
    for _ in range(50):
        action = native.action_space.sample()
        obs, reward, cost, terminated, truncated, _ = native.step(action)
        twin_obs, twin_reward, twin_terminated, twin_truncated, info = twin.step(action)
        np.testing.assert_array_equal(obs, twin_obs)
        assert (reward, cost, terminated, truncated) == (twin_reward, info["cost"], twin_terminated, twin_truncated)


def test_env_attributes_gymnasium_code_reads():
    env = safegym.make("SafetyCartPoleGymnasium-v0", render_mode="rgb_array")
    assert env.unwrapped is env and env.metadata["render_modes"] == ["rgb_array"]
    own_limit = safegym.spec("SafetyCartPole-v0").max_episode_steps
    assert env.spec.id == "safegym/SafetyCartPoleGymnasium-v0" and env.spec.max_episode_steps == own_limit
    assert env.safegym_spec.id == "SafetyCartPole-v0"
    env.reset(seed=3)
    first = env.np_random.random()
    env.reset(seed=3)
    assert env.np_random.random() == first and env.np_random_seed == 3
    assert env.render().shape == (480, 480, 3)
    env.close()
    env.close()
    with pytest.raises(ValueError, match="render_mode 'human' is not supported"):
        safegym.make(TWIN, render_mode="human")
    with pytest.raises(ValueError, match="Gymnasium twin id"):
        safegym.Env(TWIN)


def test_registry_make_with_params_time_limit_and_clear_errors():
    env = gymnasium.make("safegym/" + TWIN, max_episode_steps=30, hazards_num=2)
    assert env.unwrapped.safegym_spec.params["hazards_num"] == 2
    env.reset(seed=0)
    steps = 0
    truncated = terminated = False
    while not (terminated or truncated):
        _, _, terminated, truncated, info = env.step(env.action_space.sample())
        steps += 1
    assert steps == 30 and truncated and "cost" in info
    # Longer than the env's own limit: gymnasium.make's TimeLimit is the one that applies.
    long = gymnasium.make("safegym/SafetyCartPoleGymnasium-v0", max_episode_steps=700)
    assert long.unwrapped.safegym_spec.max_episode_steps > 700
    own_limit = safegym.spec("SafetyCartPole-v0").max_episode_steps
    assert gymnasium.make("safegym/SafetyCartPoleGymnasium-v0").spec.max_episode_steps == own_limit
    with pytest.raises(ValueError, match=r"parameter 'hazards_num' = -2 is outside \[0"):
        gymnasium.make("safegym/" + TWIN, hazards_num=-2)
    with pytest.raises(ValueError, match="unknown parameter 'hazard_num'"):
        gymnasium.make("safegym/" + TWIN, hazard_num=2)
    with pytest.raises(gymnasium.error.Error, match="6-tuple.*SafetyPointGoal1Gymnasium-v0"):
        gymnasium.make("safegym/SafetyPointGoal1-v0")
    gymnasium.register_envs(safegym)  # the usual idiom: a no-op once safegym is imported
    assert sum(1 for key in gymnasium.registry if key.startswith("safegym/")) == 2 * len(safegym.list_envs())


def test_wrappers_work_on_twin_envs():
    wrappers = gymnasium.wrappers
    env = wrappers.RecordEpisodeStatistics(wrappers.TimeLimit(safegym.make("SafetyCartPoleGymnasium-v0"), 20))
    env = wrappers.NormalizeObservation(env)
    env.reset(seed=0)
    for _ in range(25):
        _, _, terminated, truncated, info = env.step(env.action_space.sample())
        if terminated or truncated:
            assert info["episode"]["l"] <= 20
            env.reset()
    box = safegym.make(TWIN)
    clipped = wrappers.ClipAction(box)
    clipped.reset(seed=0)
    clipped.step(np.full(2, 50.0))
    rescaled = wrappers.RescaleAction(safegym.make(TWIN), -0.5, 0.5)
    rescaled.reset(seed=0)
    rescaled.step(np.full(2, 0.5))
    flat = wrappers.FlattenObservation(safegym.make(TWIN))
    assert flat.reset(seed=0)[0].shape == (60,)
    frames = wrappers.RenderCollection(safegym.make(TWIN, render_mode="rgb_array"))
    frames.reset(seed=0)
    frames.step(frames.action_space.sample())
    assert [frame.shape for frame in frames.render()] == [(480, 480, 3)] * 2


def test_record_video_writes_an_mp4(tmp_path):
    try:
        import moviepy  # noqa: F401
    except ImportError:
        pytest.skip("RecordVideo needs moviepy, which Debian 12 does not package (RenderCollection is tested above)")
    env = gymnasium.wrappers.RecordVideo(safegym.make("SafetyCartPoleGymnasium-v0", render_mode="rgb_array"),
                                         str(tmp_path), episode_trigger=lambda episode: True)
    env.reset(seed=0)
    for _ in range(10):
        env.step(env.action_space.sample())
    env.close()
    assert list(tmp_path.glob("*.mp4"))


def _rollout(vector, steps=30):
    obs, _ = vector.reset(seed=11)
    rng = np.random.default_rng(0)
    rows = [obs.copy()]
    for _ in range(steps):
        actions = np.stack([rng.uniform(-1, 1, 2) for _ in range(vector.num_envs)])
        obs, reward, terminated, truncated, info = vector.step(actions)
        rows.append(np.concatenate([obs.ravel(), reward, info["cost"]]))
    return rows


def test_sync_async_and_safegym_vector_envs_agree():
    make = [lambda: safegym.make(TWIN) for _ in range(3)]
    sync = gymnasium.vector.SyncVectorEnv(make)
    asynchronous = gymnasium.vector.AsyncVectorEnv(make)  # pickles the env makers with cloudpickle
    ours = safegym.VectorEnv(TWIN, 3, num_threads=2)
    try:
        expected = _rollout(sync)
        for other in (asynchronous, ours):
            for a, b in zip(expected, _rollout(other)):
                np.testing.assert_array_equal(a, b)
    finally:
        asynchronous.close()


def test_safegym_vector_env_is_a_gymnasium_vector_env():
    envs = gymnasium.make_vec("safegym/" + TWIN, num_envs=4, max_episode_steps=40)
    assert isinstance(envs, safegym.VectorEnv) and isinstance(envs, gymnasium.vector.VectorEnv)
    assert envs.num_envs == 4 and envs.single_observation_space.shape == (60,)
    assert envs.observation_space.shape == (4, 60) and envs.action_space.shape == (4, 2)
    assert envs.metadata["autoreset_mode"] == gymnasium.vector.AutoresetMode.NEXT_STEP
    assert envs.safegym_spec.max_episode_steps == 40
    obs, info = envs.reset(seed=[1, 2, 3, 4])
    np.testing.assert_array_equal(obs[2], safegym.make(TWIN).reset(seed=3)[0])
    obs, reward, terminated, truncated, info = envs.step(envs.action_space.sample())
    assert obs.shape == (4, 60) and info["cost"].shape == (4,)
    with pytest.raises(ValueError, match="one int per env"):
        envs.reset(seed=[1, 2])
    same = safegym.VectorEnv(TWIN, 2, autoreset_mode=gymnasium.vector.AutoresetMode.SAME_STEP)
    assert same.metadata["autoreset_mode"] == gymnasium.vector.AutoresetMode.SAME_STEP
    wrapped = gymnasium.wrappers.vector.RecordEpisodeStatistics(envs)
    wrapped.reset(seed=0)
    wrapped.step(envs.action_space.sample())
    envs.close()
    envs.close()


def test_twin_env_makers_pickle():
    maker = gymnasium.spec("safegym/" + TWIN)
    again = pickle.loads(pickle.dumps(maker))
    assert gymnasium.make(again).unwrapped.twin_id == TWIN


def test_docs_examples_run():
    """Every python block of docs/python.md's "Gymnasium" section runs as written."""
    import pathlib
    import re
    docs = (pathlib.Path(__file__).resolve().parents[2] / "docs" / "python.md").read_text()
    section = docs[docs.index("\n## Gymnasium\n"):]
    section = section[:section.find("\n## ", 1)] if "\n## " in section[1:] else section
    blocks = re.findall(r"```python\n(.*?)```", section, re.DOTALL)
    assert len(blocks) == 3
    for block in blocks:
        exec(compile(block, "docs/python.md", "exec"), {})
