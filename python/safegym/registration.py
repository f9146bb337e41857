"""safegym's ids in Gymnasium's registry, under the "safegym/" namespace (done by `import safegym`).

    env = gymnasium.make("safegym/SafetyPointGoal1Gymnasium-v0", max_episode_steps=500, hazards_num=2)
    envs = gymnasium.make_vec("safegym/SafetyPointGoal1Gymnasium-v0", num_envs=8)  # a safegym.VectorEnv

Every twin id ("...Gymnasium-vN", Gymnasium's 5-tuple) is registered with the env's own time limit as
max_episode_steps, which gymnasium.make applies with its TimeLimit wrapper, as for Gymnasium's own envs (the env
inside then has no limit of its own, so any max_episode_steps works). Parameters are keywords, checked by the C++
core with its messages. The native ids ("safegym/SafetyPointGoal1-v0") are registered too, but making one through
gymnasium.make raises an error that says why (its 6-tuple step breaks every wrapper gymnasium.make adds) and what
to use instead.
"""
from safegym import _safegym, twins
from safegym.gymnasium_support import gymnasium

NAMESPACE = "safegym"
_NO_TIME_LIMIT = 2**31 - 1  # the largest max_episode_steps the core accepts


def _without_own_time_limit(safegym_id, params):
    """params with the env's own limit lifted, unless the caller set one (gymnasium.make's TimeLimit applies)."""
    if "max_episode_steps" in params or "max_episode_steps" in safegym_id:
        return params
    return dict(params, max_episode_steps=_NO_TIME_LIMIT)


def make_twin(safegym_id, render_mode=None, **params):
    """gymnasium.make's entry point of a twin id: a GymnasiumEnv of `safegym_id` (a native id)."""
    from safegym.env import GymnasiumEnv
    return GymnasiumEnv(safegym_id, render_mode=render_mode, **_without_own_time_limit(safegym_id, params))


def make_twin_vector(safegym_id, num_envs=1, **params):
    """gymnasium.make_vec's vector entry point of a twin id: a safegym.VectorEnv in Gymnasium's 5-tuple form.
    max_episode_steps (gymnasium.make_vec passes the registered one) is the core's own time limit here."""
    from safegym.vector import VectorEnv
    return VectorEnv(twins.twin_id(safegym_id), num_envs, **params)


def refuse_native(safegym_id, **params):
    raise gymnasium.error.Error(
        f"{NAMESPACE}/{safegym_id} is safegym's native env, whose step returns Safety-Gymnasium's 6-tuple "
        f"(obs, reward, cost, terminated, truncated, info), which the wrappers gymnasium.make adds cannot unpack. "
        f"Use gymnasium.make('{NAMESPACE}/{twins.twin_id(safegym_id)}') for Gymnasium's 5-tuple with the cost in "
        f"info['cost'], or safegym.make('{safegym_id}') for the 6-tuple.")


def register_gymnasium_envs():
    """Register every id under "safegym/" (twins and natives); does nothing without Gymnasium or if done."""
    if gymnasium is None:
        return
    for safegym_id in _safegym.list_envs():
        twin = twins.twin_id(safegym_id)
        if f"{NAMESPACE}/{twin}" in gymnasium.registry:
            continue
        spec = _safegym.spec(safegym_id)
        gymnasium.register(id=f"{NAMESPACE}/{twin}", entry_point=make_twin,
                           vector_entry_point=make_twin_vector, kwargs={"safegym_id": safegym_id},
                           max_episode_steps=spec.max_episode_steps, order_enforce=True)
        gymnasium.register(id=f"{NAMESPACE}/{safegym_id}", entry_point=refuse_native,
                           kwargs={"safegym_id": safegym_id}, disable_env_checker=True, order_enforce=False)
