"""Errors cross as ValueError / RuntimeError with the core's messages; malformed actions are named clearly."""
import numpy as np
import pytest

import safegym


def test_unknown_id_names_the_closest_ids():
    with pytest.raises(ValueError, match="unknown env id 'SafetyCartPol-v0'.*SafetyCartPole-v0"):
        safegym.make("SafetyCartPol-v0")


def test_unknown_parameter_lists_the_valid_keys():
    with pytest.raises(ValueError, match="unknown parameter 'foo'; valid keys: max_episode_steps"):
        safegym.make("SafetyCartPole-v0", foo=1)


def test_parameter_of_an_unsupported_type_is_named():
    with pytest.raises(ValueError, match="parameter 'max_episode_steps' is a list"):
        safegym.make("SafetyCartPole-v0", max_episode_steps=[1])


def test_step_before_reset_is_a_runtime_error():
    with pytest.raises(RuntimeError, match=r"SafetyCartPole-v0: step\(\) called before reset\(\)"):
        safegym.make("SafetyCartPole-v0").step(0)


def test_step_after_the_end_is_a_runtime_error():
    env = safegym.make("SafetyHovership-v0", max_episode_steps=1)
    env.reset(seed=0)
    env.step(np.array([0.6]))
    with pytest.raises(RuntimeError, match="SafetyHovership-v0"):
        env.step(np.array([0.6]))


@pytest.mark.parametrize("action, given", [
    (0.5, "dtype float64"),
    (np.array([1]), r"shape \(1,\)"),
    ("left", "dtype <U4"),
])
def test_discrete_action_of_a_wrong_dtype_or_shape(action, given):
    env = safegym.make("SafetyCartPole-v0")
    env.reset(seed=0)
    with pytest.raises(ValueError, match=f"SafetyCartPole-v0: action is an array of {given}.*Discrete\\(2\\)"):
        env.step(action)


@pytest.mark.parametrize("action, given", [
    (np.zeros((1, 1)), r"shape \(1,1\)"),
    (np.array([True]), "dtype bool"),
    (0.5, r"shape \(\)"),
])
def test_box_action_of_a_wrong_dtype_or_shape(action, given):
    env = safegym.make("SafetyCartPoleContinuous-v0")
    env.reset(seed=0)
    with pytest.raises(ValueError, match=f"action is an array of {given}.*expected a float or integer array of shape"):
        env.step(action)


def test_box_action_of_another_real_dtype_is_converted():
    env = safegym.make("SafetyCartPoleContinuous-v0")
    env.reset(seed=0)
    assert env.step(np.array([0.5], dtype=np.float32))[0].shape == (4,)
    assert env.step([1])[0].shape == (4,)


def test_action_values_are_checked_by_the_core_and_change_nothing():
    env = safegym.make("SafetyCartPole-v0")
    env.reset(seed=0)
    with pytest.raises(ValueError, match="SafetyCartPole-v0: action 5 is not a valid index"):
        env.step(5)
    continuous = safegym.make("SafetyCartPoleContinuous-v0")
    continuous.reset(seed=0)
    with pytest.raises(ValueError, match="nan"):
        continuous.step(np.array([np.nan]))
    assert env.elapsed_steps == 0 and continuous.elapsed_steps == 0


def test_bad_seed_and_options():
    env = safegym.make("SafetyCartPole-v0")
    with pytest.raises(ValueError, match=r"seed must be an integer in \[0, 2\*\*64\), got -1"):
        env.reset(seed=-1)
    with pytest.raises(ValueError, match="reset\\(\\) takes no options"):
        env.reset(seed=0, options={"x": 1})


def test_render_errors_name_the_valid_values():
    env = safegym.make("SafetyCartPole-v0")
    env.reset(seed=0)
    with pytest.raises(ValueError, match="side"):
        env.render(camera="nowhere")
    with pytest.raises(ValueError, match="16"):
        env.render(width=2, height=2)


@pytest.mark.parametrize("value", [np.inf, -np.inf, np.nan, 1e308 * 10])
def test_non_finite_box_actions_are_refused_and_change_nothing(value):
    env = safegym.make("SafetyPointGoal1-v0")
    obs, _ = env.reset(seed=0)
    with pytest.raises(ValueError, match="SafetyPointGoal1-v0: action"):
        env.step(np.array([value, 0.0]))
    assert env.elapsed_steps == 0
    np.testing.assert_array_equal(env.reset(seed=0)[0], obs)


def test_huge_or_misshapen_action_arrays_are_refused_without_a_copy():
    env = safegym.make("SafetyPointGoal1-v0")
    env.reset(seed=0)
    # A view of 10**12 doubles over one byte of memory: reading it would crash, so only its shape may be looked at.
    huge = np.lib.stride_tricks.as_strided(np.zeros(1), shape=(10**12,), strides=(0,))
    with pytest.raises(ValueError, match=r"action is an array of shape \(1000000000000,\)"):
        env.step(huge)
    envs = safegym.VectorEnv("SafetyPointGoal1-v0", 2, seed=0)
    envs.reset()
    with pytest.raises(ValueError, match=r"action is an array of shape \(1000000000000,2\)"):
        envs.step(np.lib.stride_tricks.as_strided(np.zeros(1), shape=(10**12, 2), strides=(0, 0)))
    with pytest.raises(ValueError, match="action is an array of dtype object"):
        envs.step(np.array([[object(), 1.0], [1.0, 1.0]], dtype=object))
    assert env.elapsed_steps == 0


def run_in_threads(work, threads):
    """Run work() on `threads` threads at once; fail on a stuck thread or on any exception raised in one."""
    import threading
    errors = []

    def guarded():
        try:
            work()
        except Exception as error:  # a failure in a thread must fail the test
            errors.append(error)

    workers = [threading.Thread(target=guarded) for _ in range(threads)]
    for worker in workers:
        worker.start()
    for worker in workers:
        worker.join(timeout=120)
    assert not any(worker.is_alive() for worker in workers), "a thread is stuck: calls on one env overlapped"
    assert errors == []


def test_calls_from_several_threads_on_one_env_run_one_at_a_time():
    env = safegym.make("SafetyPointGoal1-v0", max_episode_steps=100000)
    env.reset(seed=3)
    twin = safegym.make("SafetyPointGoal1-v0", max_episode_steps=100000)
    twin.reset(seed=3)
    steps_per_thread, threads = 300, 4

    def work():
        for _ in range(steps_per_thread):
            obs = env.step(np.array([0.5, 0.25]))[0]
            assert np.isfinite(obs).all()
            env.layout()
            assert env.elapsed_steps <= steps_per_thread * threads

    run_in_threads(work, threads)
    assert env.elapsed_steps == steps_per_thread * threads
    # The same constant action from one thread, as many times: the same state (no step was lost or torn).
    for _ in range(steps_per_thread * threads):
        expected = twin.step(np.array([0.5, 0.25]))[0]
    np.testing.assert_array_equal(env.step(np.array([0.5, 0.25]))[0], twin.step(np.array([0.5, 0.25]))[0])
    assert expected.shape == (60,)


def test_calls_from_several_threads_on_one_vector_env_run_one_at_a_time():
    envs = safegym.VectorEnv("SafetyCartPoleContinuous-v0", 4, num_threads=2, seed=1)
    envs.reset()

    def work():
        for _ in range(200):
            obs = envs.step(np.zeros((4, 1)))[0]
            assert obs.shape == (4, 4) and np.isfinite(obs).all()

    run_in_threads(work, 4)
