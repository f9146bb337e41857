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
