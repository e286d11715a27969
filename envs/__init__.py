"""gaitgym environments: importing ``gaitgym`` (or ``gaitgym.envs``) registers every id in the
``gaitgym/`` namespace.

``gymnasium.make("gaitgym/BionicAnkle-v0")`` after ``import gaitgym``, or
``gymnasium.make("gaitgym:gaitgym/BionicAnkle-v0")`` without importing it first.
``gymnasium.make_vec("gaitgym/BionicAnkle-v0", num_envs=N)`` gives the batched vector env
(physics on ``mujoco.batch``, Gymnasium's next-step autoreset); ``vectorization_mode="sync"``
Gymnasium's own loop.  CompassGait-v0 (analytic, event-driven) has no batched form: ``make_vec``
gives Gymnasium's sync vector env for it.
"""

from gymnasium.envs.registration import register, registry

__all__ = ["ALL_ENV_IDS"]

# id: (single-env entry point, batched vector-env entry point or None)
_ENTRY_POINTS = {
    "gaitgym/BionicAnkle-v0": ("gaitgym.envs.ankle.env:BionicAnkleEnv", "gaitgym.envs.ankle.env:vector_env"),
    "gaitgym/ProsthesisRig-v0": ("gaitgym.envs.prosthesis.env:ProsthesisRigEnv", "gaitgym.envs.prosthesis.env:vector_env"),
    "gaitgym/Biped-v0": ("gaitgym.envs.biped.env:BipedEnv", "gaitgym.envs.biped.env:vector_env"),
    "gaitgym/CompassGait-v0": ("gaitgym.envs.biped.compass_env:CompassGaitEnv", None),
    "gaitgym/PelvisSwingAssist-v0": ("gaitgym.envs.pelvis.env:PelvisSwingAssistEnv", "gaitgym.envs.pelvis.env:vector_env"),
}

ALL_ENV_IDS = tuple(_ENTRY_POINTS)

for _id, (_entry, _vector) in _ENTRY_POINTS.items():
    if _id not in registry:
        register(id=_id, entry_point=_entry, vector_entry_point=_vector)
