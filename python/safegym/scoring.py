"""safegym.score: the scoring harness (docs/scoring.md) on a Python policy, writing the same result records as
`safegym score`, so Python agents get leaderboard entries (`safegym leaderboard --results DIR`)."""
import collections
import json

from safegym import _safegym
from safegym.env import make

ScoreResult = collections.namedtuple("ScoreResult", ["path", "record"])


def score(policy, env_id, seeds=(0, 1, 2, 3, 4), steps=0, eval_every=10000, eval_episodes=20, cost_limit=None,
          out_dir="results", agent_name="python", agent_config=None):
    """Run the protocol for each seed with policy(obs) -> action and write one record per seed.

    The policy is fixed (it is not trained by the harness): steps=0, the default, evaluates it once with
    eval_episodes episodes; steps > 0 also plays that many training steps with it (they count in the cost rate).
    cost_limit defaults to the env's spec. agent_name and agent_config (a JSON-able dict) name the entry on
    the leaderboard; the record goes to <out_dir>/<agent_name>/<env full id>/seed<N>.json.
    Returns a ScoreResult(path, record) per seed, the record as a dict (fields in docs/results.md).
    """
    if cost_limit is None:
        cost_limit = make(env_id).spec.cost_limit
    config_text = json.dumps({} if agent_config is None else agent_config)
    results = []
    for seed in seeds:
        path, record = _safegym.score_run(policy, env_id, seed, steps, eval_every, eval_episodes, float(cost_limit),
                                          str(out_dir), agent_name, config_text)
        results.append(ScoreResult(path, json.loads(record)))
    return results
