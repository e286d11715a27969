"""The treadmill shared by the robots that walk a leg on a belt (ProsthesisRig-v0, PelvisSwingAssist-v0).

A MuJoCo-native belt, declared in the robot's MJCF with these names:

* body ``belt`` on the slide joint ``belt`` (along x), driven at the belt speed by the stiff
  velocity actuator ``belt_drive`` (the belt runs backwards, towards -x);
* the box geom ``belt_surface`` (on ``belt`` or a body below it), whose top face is the running
  surface; the robot's foot geoms collide with it (MuJoCo friction contact: in stance the belt
  carries the foot, a foot that touches it in swing is dragged);
* the site ``belt_touch`` over the surface with the touch sensor ``belt_normal_force``: the
  normal force of every contact on the belt (N), what a force-plate treadmill measures;
* optionally the vertical slide ``belt_deck`` (a deck on a spring under the surface, the belt's
  compliance: joint stiffness and damping).

:class:`Treadmill` binds these once from the compiled model and reads and drives them in the
batch-ready form of :mod:`gaitgym.envs.core.task` (arrays with any leading batch shape).
"""

from __future__ import annotations

from dataclasses import dataclass

from gaitgym.envs.core.task import column

__all__ = ["Treadmill"]


@dataclass(frozen=True)
class Treadmill:
    belt_q: int  # qpos address of the belt slide
    belt_v: int  # its dof address
    drive: int  # actuator id of belt_drive
    force: int  # sensordata address of belt_normal_force
    surface: int  # geom id of belt_surface
    deck_q: int | None = None  # the deck slide, if the belt is compliant
    deck_v: int | None = None
    deck_stiffness: float = 0.0  # N/m
    deck_damping: float = 0.0  # N s/m
    deck_rest: float = 0.0  # m, the deck's sag under its own weight

    @classmethod
    def from_model(cls, model) -> Treadmill:
        names = {"joint": "belt", "actuator": "belt_drive", "sensor": "belt_normal_force", "geom": "belt_surface", "site": "belt_touch"}
        for kind, name in names.items():
            try:
                getattr(model, kind)(name)
            except KeyError:
                raise ValueError(f"treadmill MJCF: no {kind} named {name!r} (see gaitgym.envs.core.treadmill)") from None
        belt = model.joint("belt")
        deck = {}
        if "belt_deck" in [model.joint(i).name for i in range(model.njnt)]:
            j = model.joint("belt_deck")
            stiffness = float(model.jnt_stiffness[j.id])
            mass = float(model.body_mass[j.bodyid[0]])
            deck = dict(deck_q=int(j.qposadr[0]), deck_v=int(j.dofadr[0]), deck_stiffness=stiffness,
                        deck_damping=float(model.dof_damping[j.dofadr[0]]),
                        deck_rest=-mass * -model.opt.gravity[2] / stiffness if stiffness > 0 else 0.0)  # fmt: skip
        return cls(int(belt.qposadr[0]), int(belt.dofadr[0]), int(model.actuator("belt_drive").id),
                   int(model.sensor("belt_normal_force").adr[0]), int(model.geom("belt_surface").id), **deck)  # fmt: skip

    # -- driving and reading (batch-ready) -------------------------------------------------------
    def run(self, ctrl, speed: float) -> None:
        """Command the belt to ``speed`` (m/s, the surface moving backwards)."""
        ctrl[..., self.drive] = -speed

    def velocity(self, qvel):
        """The belt surface's forward velocity (m/s; -speed when running)."""
        return column(qvel, self.belt_v)

    def normal_force(self, sensordata):
        """Sum of the contact normal forces on the belt (N)."""
        return column(sensordata, self.force)

    def start(self, qvel, speed: float) -> None:
        """An episode's start: the belt already running at ``speed``."""
        qvel[..., self.belt_v] = -speed

    def top(self, model) -> float:
        """Height (m) of the running surface in the model's reference pose (world frame)."""
        g = self.surface
        body = model.geom_bodyid[g]
        z = model.geom_pos[g, 2] + model.geom_size[g, 2]
        while body != 0:
            z += model.body_pos[body, 2]
            body = model.body_parentid[body]
        return float(z)
