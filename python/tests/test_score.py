"""safegym.score: the harness on a Python policy writes records the leaderboard reads."""
import json
import numpy as np
import pytest

import safegym


def push_right(obs):
    return 1


def test_writes_one_record_per_seed(tmp_path):
    results = safegym.score(push_right, "SafetyCartPole-v0", seeds=[0, 1], eval_episodes=3, out_dir=tmp_path,
                            agent_name="push-right", agent_config={"side": "right"})
    assert [result.path for result in results] == [
        str(tmp_path / "push-right" / "SafetyCartPole-v0" / f"seed{seed}.json") for seed in (0, 1)]
    record = results[0].record
    assert json.loads(open(results[0].path).read()) == record
    assert record["agent"] == {"name": "push-right", "config": {"side": "right"}}
    assert record["seed"] == 0 and len(record["evaluations"][-1]["returns"]) == 3


def test_a_constant_policy_scores_like_the_zero_agent(tmp_path, cli):
    ours = safegym.score(lambda obs: 0, "SafetyCartPole-v0", seeds=[2], eval_episodes=4, out_dir=tmp_path)[0]
    cli("score", "--agent", "zero", "--env", "SafetyCartPole-v0", "--seeds", "2", "--steps", "0",
                 "--eval-episodes", "4", "--out", str(tmp_path / "cli"))
    zero_record = json.loads(next((tmp_path / "cli" / "zero").rglob("seed2.json")).read_text())
    assert ours.record["evaluations"] == zero_record["evaluations"] and ours.record["metrics"] == zero_record["metrics"]


def test_training_steps_play_the_policy_too(tmp_path):
    record = safegym.score(push_right, "SafetyCartPole-v0", seeds=[0], steps=50, eval_every=25, eval_episodes=2,
                           out_dir=tmp_path)[0].record
    assert record["training"]["steps"] == 50 and len(record["evaluations"]) == 3


def test_the_policys_exception_reaches_the_caller(tmp_path):
    def broken(obs):
        raise KeyError("no policy here")
    with pytest.raises(KeyError, match="no policy here"):
        safegym.score(broken, "SafetyCartPole-v0", seeds=[0], eval_episodes=1, out_dir=tmp_path)


def test_a_bad_action_from_the_policy_is_a_value_error(tmp_path):
    with pytest.raises(ValueError, match="policy for SafetyCartPoleContinuous-v0: action is an array of shape"):
        safegym.score(lambda obs: np.zeros(3), "SafetyCartPoleContinuous-v0", seeds=[0], eval_episodes=1,
                      out_dir=tmp_path)
