"""gaitgym: Gymnasium/MuJoCo environments of gait robots, classical baselines, SB3 training.

``import gaitgym`` registers every id in the ``gaitgym/`` namespace; ``gymnasium.make(
"gaitgym:gaitgym/BionicAnkle-v0")`` imports it on the fly (also in subprocess vector envs), and
rl-baselines3-zoo finds the ids with ``--gym-packages gaitgym``.

The one import name holds the repository's top-level folders as subpackages (``pyproject.toml``
maps them): ``gaitgym.envs`` (registration, shared core, one subpackage per robot),
``gaitgym.assets`` (MJCF models, gait tables), ``gaitgym.policies`` (baselines, SB3 adapter) and
``gaitgym.training`` (CLI, training, evaluation).  Importing this package imports neither torch
nor Stable-Baselines3.
"""

from importlib import metadata as _metadata

from gaitgym.envs import ALL_ENV_IDS

__all__ = ["ALL_ENV_IDS", "__version__"]

__version__ = _metadata.version("gaitgym")
