"""Classified collisions of a dual-arm robot in its MuJoCo model.

A penetrating contact counts when it touches the robot: between two bodies of one arm (``self``),
of the two arms (``inter_arm``), or of an arm and anything else (``environment``: the table, a
fixture, an object). Two scene objects touching each other are not the robot's collision.
"""

from __future__ import annotations

import copy
from dataclasses import dataclass, field
from functools import cached_property
from typing import Literal

import mujoco
import numpy as np

CollisionKind = Literal["self", "inter_arm", "environment"]


@dataclass(frozen=True)
class Contact:
    """One penetrating contact: its class, the two bodies, and the penetration depth (m, > 0)."""

    kind: CollisionKind
    body1: str
    body2: str
    depth: float


@dataclass(frozen=True)
class Collisions:
    """The contacts of one state, by class."""

    contacts: list[Contact] = field(default_factory=list)

    def of(self, kind: CollisionKind) -> list[Contact]:
        return [c for c in self.contacts if c.kind == kind]

    @property
    def self_collision(self) -> bool:
        return bool(self.of("self"))

    @property
    def inter_arm(self) -> bool:
        return bool(self.of("inter_arm"))

    @property
    def environment(self) -> bool:
        return bool(self.of("environment"))

    @property
    def any(self) -> bool:
        return bool(self.contacts)


class CollisionChecker:
    """Collision queries on one ``MjModel`` / ``MjData`` pair whose two arms hang from the root
    bodies ``roots`` (left, right). It reads and writes ``data`` (qpos, kinematics, contacts)."""

    def __init__(self, model: mujoco.MjModel, data: mujoco.MjData, roots: tuple[int, int]) -> None:
        self.model, self.data, self.roots = model, data, roots
        self._side_of_root = {root: i for i, root in enumerate(roots)}

    def on(self, data: mujoco.MjData) -> CollisionChecker:
        """The same checker (its masks, computed once per model) on another ``MjData`` of the model."""
        other = copy.copy(self)
        other.data = data
        return other

    def classify(self, body1: int, body2: int) -> CollisionKind:
        """The class of a contact between two bodies, at least one of them the robot's."""
        s1 = self._side_of_root.get(int(self.model.body_rootid[body1]))
        s2 = self._side_of_root.get(int(self.model.body_rootid[body2]))
        if s1 is not None and s1 == s2:
            return "self"
        if s1 is not None and s2 is not None:
            return "inter_arm"
        return "environment"

    @cached_property
    def robot_mask(self) -> np.ndarray:
        """``(nbody, nbody)`` bool: a contact between these bodies is the robot's collision."""
        on_robot = np.isin(self.model.body_rootid, list(self.roots))
        return on_robot[:, None] | on_robot[None, :]

    @cached_property
    def single_arm_mask(self) -> np.ndarray:
        """``robot_mask`` without inter-arm pairs: self and environment collisions only."""
        sides = np.full(self.model.nbody, -1)
        for i, root in enumerate(self.roots):
            sides[self.model.body_rootid == root] = i
        inter = (sides[:, None] >= 0) & (sides[None, :] >= 0) & (sides[:, None] != sides[None, :])
        return self.robot_mask & ~inter

    def contacts(self) -> Collisions:
        """The classified penetrating contacts at the state in ``data`` (kinematics already done)."""
        mujoco.mj_collision(self.model, self.data)
        found = []
        for contact in self.data.contact[: self.data.ncon]:
            if contact.dist >= 0:
                continue
            b1, b2 = int(self.model.geom_bodyid[contact.geom1]), int(self.model.geom_bodyid[contact.geom2])
            if not self.robot_mask[b1, b2]:
                continue
            found.append(
                Contact(self.classify(b1, b2), self.model.body(b1).name, self.model.body(b2).name, -float(contact.dist))
            )
        return Collisions(found)

    def colliding(self, mask: np.ndarray) -> bool:
        """Fast path of ``contacts``: is there a penetrating contact between bodies ``mask`` marks?"""
        mujoco.mj_collision(self.model, self.data)
        ncon = self.data.ncon
        if ncon == 0:
            return False
        contact = self.data.contact
        hits = contact.dist[:ncon] < 0
        if not hits.any():
            return False
        bodies = self.model.geom_bodyid[contact.geom[:ncon][hits]]
        return bool(mask[bodies[:, 0], bodies[:, 1]].any())

    def in_collision_qpos(self, qpos: np.ndarray, inter_arm: bool = True, first: bool = False) -> np.ndarray:
        """Full MuJoCo ``qpos (B, model.nq)`` -> ``(B,)`` bool; the hot loop of data generation.
        With ``first``, stop at the first colliding state (later states are reported False)."""
        m, d = self.model, self.data
        mask = self.robot_mask if inter_arm else self.single_arm_mask
        hits = np.zeros(len(qpos), dtype=bool)
        for b in range(len(qpos)):
            d.qpos[:] = qpos[b]
            mujoco.mj_kinematics(m, d)
            hits[b] = self.colliding(mask)
            if first and hits[b]:
                break
        return hits
