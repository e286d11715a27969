import os

os.environ.setdefault("MUJOCO_GL", "egl")

import pytest  # noqa: E402

import gaitgym  # noqa: E402,F401  (registers the ids)


@pytest.fixture(scope="session")
def ankle_model():
    import mujoco

    from gaitgym.assets import asset_path

    return mujoco.MjModel.from_xml_path(str(asset_path("ankle", "ankle.xml")))
