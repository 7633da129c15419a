"""The app's server: one viser server, the models every tab shares (a motion prior per robot, a task
policy per robot and task, the reasoning backend), one lock around the simulator, and a ``Tab`` per
connected browser client. ``serve`` starts it; the CLI prints ``App.url`` and waits."""

from __future__ import annotations

import threading
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import viser

from bisail.app.draw import SceneModel
from bisail.app.geometry import geom_meshes
from bisail.core.errors import CheckpointError, ConfigError
from bisail.core.models import MODELS, POLICIES, ROBOTS, policy_folder, prior_folder
from bisail.core.scene import Scene
from bisail.diffusion.policy import PolicyMixture, TaskPolicy, load_task_policy
from bisail.diffusion.prior import MotionPrior
from bisail.embodiment import DualArm
from bisail.modulation import ModulationConfig
from bisail.reasoning.backends import LLMBackend
from bisail.session import Session, task_config
from bisail.tasks import get_task
from bisail.tasks.base import KitchenTask


@dataclass(frozen=True)
class AppSettings:
    """Where the app listens, the scene a new tab opens on (``robot`` among them), the models and the
    search's settings. A robot's prior is ``prior`` for ``robot`` when given, else ``<models>/<robot>-prior``;
    a task's policy is ``<policies>/<task>`` on ALOHA and ``<policies>/<robot>/<task>`` on another robot,
    when it exists (``bisail.core.models``)."""

    task: str = "bowl_shelve"
    variation: str | None = None
    seed: int = 0
    robot: str = "aloha"
    host: str = "127.0.0.1"
    port: int = 8080
    prior: Path | None = None
    models: Path = MODELS
    policies: Path = POLICIES
    config: ModulationConfig | None = None  # None: each task's own (``session.task_config``) with ``changes``
    changes: dict[str, Any] = field(default_factory=dict)  # ModulationConfig changes (``--set``) on those


class App:
    """The running app (see the module docstring). ``backend`` is an ``LLMBackend`` or None (the
    offline reasoner). The task, variation and robot of ``settings`` and the robot's prior are checked
    before the server starts. ``robots`` are the built-in embodiments with a motion prior (the robot
    picker's options: those the kitchen tasks have layouts for, ``core.models.ROBOTS``); another robot's prior
    is loaded when a tab first picks it."""

    def __init__(self, settings: AppSettings, backend: LLMBackend | None = None, verbose: bool = False) -> None:
        get_task(settings.task).variation(settings.variation)  # a bad name fails here, before any port opens
        self.settings, self.backend = settings, backend
        if settings.config is not None and settings.changes:
            raise ConfigError("app settings: give a whole config or changes on the tasks' own, not both")
        self.config = settings.config.validate() if settings.config is not None else None
        ModulationConfig().with_(**settings.changes)  # bad changes fail here, before any port opens
        if settings.robot not in ROBOTS:
            raise ConfigError(f"robot {settings.robot!r}: expected one of {', '.join(ROBOTS)}")
        self._priors: dict[str, MotionPrior] = {}
        self.prior(settings.robot)  # a missing or wrong prior fails here too
        self.robots = tuple(r for r in ROBOTS if r == settings.robot or self._prior_path(r).is_dir())
        self._policies: dict[tuple[str, str], TaskPolicy | PolicyMixture | None] = {}
        self._models: dict[int, SceneModel] = {}
        # one tab simulates at a time: the rounds share the two cores (each has its own MuJoCo state, robot_for)
        self.sim = threading.Lock()
        self.tabs: dict[int, object] = {}
        self.server = viser.ViserServer(host=settings.host, port=settings.port, verbose=verbose)
        self.server.gui.configure_theme(control_width="large", dark_mode=False, show_logo=False)
        self.server.on_client_connect(self._connect)
        self.server.on_client_disconnect(self._disconnect)

    @property
    def url(self) -> str:
        return f"http://{self.settings.host}:{self.server.get_port()}"

    def _connect(self, client: viser.ClientHandle) -> None:
        from bisail.app.tab import Tab

        self.tabs[client.client_id] = Tab(self, client)

    def _disconnect(self, client: viser.ClientHandle) -> None:
        tab = self.tabs.pop(client.client_id, None)
        if tab is not None:
            tab.close()  # type: ignore[attr-defined]

    def stop(self) -> None:
        for tab in list(self.tabs.values()):
            tab.close()  # type: ignore[attr-defined]
        self.server.stop()

    # -- what the tabs share (call with ``sim`` held) ---------------------------------------------------

    def _prior_path(self, robot: str) -> Path:
        s = self.settings
        return s.prior if s.prior is not None and robot == s.robot else prior_folder(robot, s.models)

    def prior(self, robot: str) -> MotionPrior:
        """``robot``'s motion prior (loaded on first use; it must be a prior for ``robot``)."""
        if robot not in self._priors:
            path = self._prior_path(robot)
            prior = MotionPrior.load(path)
            if prior.embodiment != robot:
                raise CheckpointError(f"{path}: a motion prior for {prior.embodiment!r}, not {robot!r}")
            self._priors[robot] = prior
        return self._priors[robot]

    def policy(self, task: str, robot: str = "aloha") -> TaskPolicy | PolicyMixture | None:
        """``task``'s policy on ``robot``, or None without one (the scripted skill, the prior)."""
        if (robot, task) not in self._policies:
            path = policy_folder(task, robot, self.settings.policies)
            policy = load_task_policy(path) if (path / "config.json").is_file() else None
            if policy is not None and policy.task != task:
                raise CheckpointError(f"{path}: a policy for {policy.task!r}, not {task!r}")
            self._policies[robot, task] = policy
        return self._policies[robot, task]

    def session(self, task: KitchenTask, scene: Scene, seed: int) -> Session:
        """A new session on ``scene`` (its own rounds; the models of ``task``'s robot are shared)."""
        robot = task.embodiment
        return Session(task, scene, self.backend, self.prior(robot), self.policy(task.name, robot),
                       config=self.config or task_config(task, self.settings.changes), seed=seed)  # fmt: skip

    def scene_model(self, robot: DualArm) -> SceneModel:
        """What is drawn of ``robot``'s scene model (cached per model)."""
        key = id(robot.model)
        if key not in self._models:
            m = robot.model
            root_mocap = m.body_mocapid[m.body_rootid[m.geom_bodyid]]
            moving = (m.geom_bodyid != 0) & (root_mocap < 0)
            self._models[key] = SceneModel(geom_meshes(robot), np.asarray(moving, dtype=bool))
        return self._models[key]


def serve(settings: AppSettings, backend: LLMBackend | None = None, verbose: bool = False) -> App:
    """Start the app; it serves until ``App.stop`` (or the process ends)."""
    return App(settings, backend, verbose)
