"""gaitgym environments: ``import envs`` registers every id in the ``gaitgym/`` namespace.

``gymnasium.make("gaitgym/BionicAnkle-v0")`` after ``import envs``, or
``gymnasium.make("envs:gaitgym/BionicAnkle-v0")`` without importing it first.
"""

from gymnasium.envs.registration import register, registry

__all__ = ["ALL_ENV_IDS"]

_ENTRY_POINTS = {
    "gaitgym/BionicAnkle-v0": "envs.ankle.env:BionicAnkleEnv",
}

ALL_ENV_IDS = tuple(_ENTRY_POINTS)

for _id, _entry in _ENTRY_POINTS.items():
    if _id not in registry:
        register(id=_id, entry_point=_entry)
