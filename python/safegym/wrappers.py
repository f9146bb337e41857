"""Wrappers that adapt safegym envs to other conventions."""


class CostInInfo:
    """Gymnasium's 5-tuple: step(action) -> (obs, reward, terminated, truncated, info) with the cost in
    info["cost"], as Safety-Gymnasium's "...Gymnasium-v0" twins return it. Everything else is the env's."""

    def __init__(self, env):
        self.env = env

    def step(self, action):
        obs, reward, cost, terminated, truncated, info = self.env.step(action)
        info["cost"] = cost
        return obs, reward, terminated, truncated, info

    def __getattr__(self, name):
        return getattr(self.env, name)

    def __repr__(self):
        return f"<CostInInfo {self.env!r}>"
