"""gaitgym environments: ``import envs`` registers every id in the ``gaitgym/`` namespace.

``gymnasium.make("gaitgym/BionicAnkle-v0")`` after ``import envs``, or
``gymnasium.make("envs:gaitgym/BionicAnkle-v0")`` without importing it first.
``gymnasium.make_vec("gaitgym/BionicAnkle-v0", num_envs=N)`` gives the batched vector env
(physics on ``mujoco.batch``); ``vectorization_mode="sync"`` the Gymnasium loop.
"""

from gymnasium.envs.registration import register, registry

__all__ = ["ALL_ENV_IDS"]

# id: (single-env entry point, batched vector-env entry point or None)
_ENTRY_POINTS = {
    "gaitgym/BionicAnkle-v0": ("envs.ankle.env:BionicAnkleEnv", "envs.ankle.env:vector_env"),
    "gaitgym/ProsthesisRig-v0": ("envs.prosthesis.env:ProsthesisRigEnv", "envs.prosthesis.env:vector_env"),
    "gaitgym/Biped-v0": ("envs.biped.env:BipedEnv", "envs.biped.env:vector_env"),
    "gaitgym/CompassGait-v0": ("envs.biped.compass_env:CompassGaitEnv", None),
    "gaitgym/PelvisSwingAssist-v0": ("envs.pelvis.env:PelvisSwingAssistEnv", "envs.pelvis.env:vector_env"),
}

ALL_ENV_IDS = tuple(_ENTRY_POINTS)

for _id, (_entry, _vector) in _ENTRY_POINTS.items():
    if _id not in registry:
        register(id=_id, entry_point=_entry, vector_entry_point=_vector)
