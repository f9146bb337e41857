"""Gymnasium twin ids, as Safety-Gymnasium names them: "SafetyPointGoal1-v0" -> "SafetyPointGoal1Gymnasium-v0".

A twin is the same env with Gymnasium's 5-tuple, step(action) -> (obs, reward, terminated, truncated, info), the
cost in info["cost"]. Parameters in the id carry over: "SafetyPointGoal1Gymnasium-v0(hazards_num=2)".
"""
import re

from safegym import _safegym

_TWIN = re.compile(r"^(?P<name>[^()]*?)Gymnasium(?P<version>-v\d+)(?P<params>\(.*\))?$", re.DOTALL)
_NATIVE = re.compile(r"^(?P<name>[^()]*?)(?P<version>-v\d+)(?P<params>\(.*\))?$", re.DOTALL)


def native_id(id):
    """The safegym id a twin id stands for ("X-v0" for "XGymnasium-v0", parameters kept), or None if `id` is not a
    twin id."""
    match = _TWIN.match(id) if isinstance(id, str) else None
    if not match:
        return None
    return match["name"] + match["version"] + (match["params"] or "")


def twin_id(id):
    """The Gymnasium twin of a safegym id: "SafetyPointGoal1-v0" -> "SafetyPointGoal1Gymnasium-v0"."""
    match = _NATIVE.match(id)
    if not match or native_id(id) is not None:
        raise ValueError(f"'{id}' is not a safegym id of the form Name-vN or Name-vN(params)")
    return match["name"] + "Gymnasium" + match["version"] + (match["params"] or "")


def list_twin_ids():
    """The twin id of every registered env, in list_envs() order."""
    return [twin_id(id) for id in _safegym.list_envs()]
