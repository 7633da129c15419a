"""Typed settings of motion-prior data generation (paper Sec. IV-B, "Data Generation")."""

from __future__ import annotations

from dataclasses import asdict, dataclass, field
from typing import Any

from bisail.core.errors import ConfigError


@dataclass(frozen=True)
class DexterityConfig:
    """The dexterity map: a voxel grid over each arm's reachable workspace, IK at each voxel centre
    for a set of end-effector orientations, scored with omega = sqrt(det(J J^T))."""

    voxel: float = 0.05  # m
    directions: int = 16  # Fibonacci-sphere approach directions (the tool z axis)
    rolls: int = 3  # roll angles about the approach direction
    z_min: float = 0.03  # voxel centres at least this far above the table top (m)
    # "table": voxels over the table's footprint (the tasks' workspace; the whole reach when the robot
    # has no table); "reach": everything the arm reaches above z_min.
    region: str = "table"
    table_margin: float = 0.05  # m beyond the table's edges
    forward_samples: int = 40_000  # random configurations that outline the workspace and seed IK
    ik_iters: int = 40
    ik_restarts: int = 0
    ik_stall_window: int = 10
    seed: int = 0

    def validate(self) -> DexterityConfig:
        if not 0.005 <= self.voxel <= 0.5:
            raise ConfigError(f"voxel size {self.voxel} m: expected between 0.005 and 0.5")
        if self.region not in ("table", "reach"):
            raise ConfigError(f"dexterity region '{self.region}': expected 'table' or 'reach'")
        if self.directions < 1 or self.rolls < 1:
            raise ConfigError("dexterity map: expected at least one direction and one roll")
        return self


@dataclass(frozen=True)
class DatagenConfig:
    """Initial poses, goals, pairing, gripper patterns and the collision filter."""

    seed: int = 0
    chunk_size: int = 1000  # valid motions per chunk (the unit of work, of atomic writes and of resume)
    steps: int = 16  # N, the motion horizon
    top_fraction: float = 0.3  # initial poses among this top fraction of voxels by max omega
    best_orientation_prob: float = 0.5  # else a random reachable orientation of that voxel
    radius_min: float = 0.05  # m, goal sphere radii
    radius_max: float = 0.30
    radii: int = 6  # spheres between radius_min and radius_max
    radius_jitter: bool = True  # spread each goal uniformly within its sphere's band, for continuous lengths
    sphere_points: int = 64  # Fibonacci points per sphere
    max_rotation_deg: float = 30.0  # orientation perturbation of goals
    # Via-point motions: this share of candidates goes start -> via -> goal as two joint-space quintics
    # (at rest at the via pose), the via offset drawn like a goal's and the goal offset from the via, so
    # they reach up to twice as far and bend (an arc over something). 0 keeps point-to-point data only.
    via_fraction: float = 0.0
    via_time: tuple[float, float] = (0.3, 0.7)  # the via pose's time, uniform in this share of the motion
    # Multi-via motions: a via motion passes through 1..vias poses (uniform), at rest at each, the
    # segments' durations drawn uniformly in [1, 2] and normalised (one via: at via_time). Each pose
    # is a step from the one before, its length in via_radius (m; None: the goal radii), so a motion
    # can go down, up, across and down again (a cut, a dab, a stroke and back) within one chunk.
    vias: int = 1
    via_radius: tuple[float, float] | None = None
    pairing: tuple[float, float, float] = (1 / 3, 1 / 3, 1 / 3)  # symmetric, mirrored, independent
    gripper: tuple[float, float, float, float] = (0.25, 0.25, 0.25, 0.25)  # open, closed, open->close, close->open
    substeps: int = 2  # collision checks per interval between steps (2: the steps and the midpoints)
    goal_ik_iters: int = 15  # goals lie near the start: IK converges in a few steps or stalls
    dexterity: DexterityConfig = field(default_factory=DexterityConfig)

    def validate(self) -> DatagenConfig:
        if self.chunk_size < 1 or self.steps < 2 or self.substeps < 1:
            raise ConfigError("datagen: expected chunk_size >= 1, steps >= 2 and substeps >= 1")
        if not 0 < self.radius_min <= self.radius_max:
            raise ConfigError(f"goal radii {self.radius_min}..{self.radius_max} m: expected 0 < min <= max")
        if not 0.0 <= self.via_fraction <= 1.0:
            raise ConfigError(f"via_fraction {self.via_fraction}: expected in [0, 1]")
        if not 0.0 < self.via_time[0] <= self.via_time[1] < 1.0:
            raise ConfigError(f"via_time {self.via_time}: expected 0 < first <= second < 1")
        if not 1 <= self.vias <= self.steps // 3:
            raise ConfigError(f"vias {self.vias}: expected between 1 and {self.steps // 3} (a third of the steps)")
        if self.via_radius is not None and not 0 < self.via_radius[0] <= self.via_radius[1]:
            raise ConfigError(f"via_radius {self.via_radius} m: expected 0 < min <= max")
        if not 0 < self.top_fraction <= 1:
            raise ConfigError(f"top_fraction {self.top_fraction}: expected in (0, 1]")
        for name in ("pairing", "gripper"):
            weights = getattr(self, name)
            if min(weights) < 0 or sum(weights) <= 0:
                raise ConfigError(f"{name} weights {weights}: expected non-negative with a positive sum")
        self.dexterity.validate()
        return self

    def to_dict(self) -> dict[str, Any]:
        return asdict(self)

    @classmethod
    def from_dict(cls, data: dict[str, Any]) -> DatagenConfig:
        data = dict(data)
        try:
            dex = DexterityConfig(**data.pop("dexterity", {}))
            for key in ("pairing", "gripper", "via_time", "via_radius"):
                if data.get(key) is not None:
                    data[key] = tuple(data[key])
            return cls(**data, dexterity=dex).validate()
        except TypeError as exc:
            raise ConfigError(f"datagen config: {exc}") from None
