"""One browser tab: its own ``Session``, its own GUI (viser's per-client handles) and its own 3D scene.

Everything slow (a scene load, a round, a retry) runs in a worker thread, one at a time per tab, with
the app's simulator lock held while it simulates, so the server stays responsive and two tabs never
share the scene model at once. Whatever fails shows as one line in the page; the tab stays usable.
"""

from __future__ import annotations

import json
import threading
from collections.abc import Callable, Iterator
from contextlib import contextmanager
from typing import TYPE_CHECKING

import numpy as np
import viser

from bisail.app.draw import BEFORE_RGB, CHOSEN_RGB, SceneDrawing, SceneModel
from bisail.app.geometry import geom_poses
from bisail.app.text import escape, objective_markdown, one_line, outcome_markdown, safety_markdown, steps_markdown
from bisail.core.errors import ConfigError
from bisail.core.files import finite_or_null
from bisail.core.motion import decode_from_start
from bisail.session import Limits, Round, Session
from bisail.session.export import trajectory_document
from bisail.tasks import TASKS, get_task
from bisail.tasks.execution import Execution

if TYPE_CHECKING:
    from bisail.app.server import App

NOMINAL = "nominal"
VIEW_OFFSET = np.array([-0.85, -0.5, 0.6])  # m: the camera, from the scene's centre
PLAY_PERIOD = 0.12  # s between two tracked states while playing
Track = tuple[np.ndarray, np.ndarray]  # geom positions (T, G, 3), quaternions (T, G, 4)


class Tab:
    """The GUI, session and scene of one client (see the module docstring)."""

    def __init__(self, app: App, client: viser.ClientHandle) -> None:
        self.app, self.client = app, client
        self.draw = SceneDrawing(client.scene)
        self.session: Session | None = None
        self.shown: Round | None = None  # the round on display (not yet undone)
        self.model: SceneModel | None = None
        self.tracks: dict[str, Track] = {}  # robot tag (/before, /after) -> its geoms along the motion
        self._work = threading.Lock()  # one slow job at a time in this tab
        self._closed = threading.Event()
        self._syncing = False  # pickers set by the tab itself, not by the person
        self._build_gui()
        self.run(self._load, "loading the scene")
        threading.Thread(target=self._play_loop, name=f"bisail-play-{client.client_id}", daemon=True).start()

    def close(self) -> None:
        self._closed.set()

    # -- the GUI --------------------------------------------------------------------------------------

    def _build_gui(self) -> None:
        gui, s = self.client.gui, self.app.settings
        gui.add_markdown("**bisail** — say what should change; watch the robot before and after.")
        with gui.add_folder("Scene"):
            self.task = gui.add_dropdown("task", tuple(TASKS), initial_value=s.task)
            self.robot = gui.add_dropdown("robot", self.app.robots, initial_value=s.robot)
            self.variation = gui.add_dropdown("variation", self._variations(s.task),
                                              initial_value=s.variation or NOMINAL)  # fmt: skip
            self.seed = gui.add_number("seed", initial_value=s.seed, min=0, step=1)
            self.show_marks = gui.add_checkbox("keypoints and regions", initial_value=True)
            self.show_population = gui.add_checkbox("candidate population", initial_value=True)
            self.scene_info = gui.add_markdown("")
        with gui.add_folder("Talk"):
            self.feedback = gui.add_text("what should change?", initial_value="")
            self.submit = gui.add_button("Adapt", hint="reason -> modulate -> safety gate -> execute -> reflect")
            self.status = gui.add_markdown("status: starting")
            self.error = gui.add_markdown("")
        with gui.add_folder("Motion"):
            self.state = gui.add_slider("time step", min=0, max=1, step=1, initial_value=0)
            self.play = gui.add_checkbox("play", initial_value=False)
            self.legend = gui.add_markdown("")
        with gui.add_folder("Round"):
            self.accept = gui.add_button("Accept", hint="the next feedback builds on this motion")
            self.undo = gui.add_button("Undo", hint="back to the motion before this round (or the last acceptance)")
            self.retry = gui.add_button("Try again", hint="a reflection round on the refined objective")
            self.steps = gui.add_markdown("")
            self.objective = gui.add_markdown("")
            self.safety = gui.add_markdown("")
            self.outcome = gui.add_markdown("")
        with gui.add_folder("Download"):
            self.get_history = gui.add_button("session history (JSON)")
            self.get_motion = gui.add_button("accepted motion (joint trajectory JSON)")
        self._wire()

    def _wire(self) -> None:
        self.task.on_update(lambda _: self._picked(task_changed=True))
        self.variation.on_update(lambda _: self._picked())
        self.robot.on_update(lambda _: self._picked())
        self.seed.on_update(lambda _: self._picked())
        self.show_marks.on_update(lambda _: self.draw.set_marks_visible(self.show_marks.value))
        self.show_population.on_update(lambda _: self._population_visible())
        self.state.on_update(lambda _: self._pose(int(self.state.value)))
        self.submit.on_click(lambda _: self.run(lambda: self._round(self._say), "reasoning and modulating"))
        self.retry.on_click(lambda _: self.run(lambda: self._round(self._retry), "a reflection round"))
        self.accept.on_click(lambda _: self.run(self._accept, "accepting"))
        self.undo.on_click(lambda _: self.run(self._undo, "undoing"))
        self.get_history.on_click(lambda _: self.run(self._send_history, "preparing the history"))
        self.get_motion.on_click(lambda _: self.run(self._send_motion, "preparing the motion"))

    @staticmethod
    def _variations(task: str) -> tuple[str, ...]:
        return (NOMINAL, *get_task(task).variations)

    def _picked(self, task_changed: bool = False) -> None:
        if self._syncing:
            return
        if task_changed:
            self._syncing = True
            try:
                self.variation.options = self._variations(self.task.value)
                self.variation.value = NOMINAL
            finally:
                self._syncing = False
        self.run(self._load, "loading the scene")

    # -- running work ---------------------------------------------------------------------------------

    def run(self, job: Callable[[], None], doing: str) -> None:
        """Run ``job`` in a worker thread, or say that this tab is busy."""
        if not self._work.acquire(blocking=False):
            self._fail("busy: wait for the current step to finish")
            return
        self.error.content = ""
        self._say_status(f"{doing}…")
        threading.Thread(target=self._worker, args=(job, doing), daemon=True).start()

    def _worker(self, job: Callable[[], None], doing: str) -> None:
        try:
            job()
        except Exception as exc:  # any failure, the backend's included, is one line in the page
            self._fail(one_line(exc))
            self._say_status(f"{doing}: failed")
        finally:
            self._work.release()

    def _say_status(self, text: str) -> None:
        self.status.content = f"status: {escape(text)}"

    def _fail(self, line: str) -> None:
        self.error.content = f"**{escape(line)}**"

    @contextmanager
    def _simulating(self) -> Iterator[None]:
        """Hold the app's simulator lock, saying so in the page while another tab holds it."""
        if not self.app.sim.acquire(blocking=False):
            self._say_status("waiting for another tab's simulation…")
            self.app.sim.acquire()
        try:
            yield
        finally:
            self.app.sim.release()

    # -- the scene ------------------------------------------------------------------------------------

    def _load(self) -> None:
        task = get_task(self.task.value, self.robot.value)
        variation = None if self.variation.value == NOMINAL else self.variation.value
        seed = int(self.seed.value)
        if seed < 0:
            raise ConfigError(f"seed {seed}: expected an integer >= 0")
        with self._simulating():
            scene = task.scene(seed, variation)
            session = self.app.session(task, scene, seed)
            robot = task.robot_for(scene)
            model = self.app.scene_model(robot)
            start = geom_poses(robot, scene.start.q, scene.start.grip)
            execution = task.execute(session.original, scene)
            track = geom_poses(robot, execution.q[0], execution.grip[0])
        self.session, self.shown, self.model = session, None, model
        with self.client.atomic():
            self.draw.clear()
            self.draw.draw_static(model, start[0][0], start[1][0])
            self.draw.draw_marks(scene, self.show_marks.value)
        self._show_motions({"/before": track}, {"/before": (execution.pos[0], "skill")})
        self._aim(scene)
        self._clear_round()
        self.legend.content = "solid robot and orange path: the motion a new feedback adapts"
        self._say_status(
            f"ready: {task.name} / {variation or NOMINAL} on {task.embodiment}, seed {seed} — say what should change"
        )

    def _aim(self, scene) -> None:
        """Look at the scene from the person's side of the table (front view, from above)."""
        points = [o.pos for o in scene.objects.values()] + list(scene.start.pos)
        center = np.mean(points, axis=0)
        self.client.scene.set_up_direction("+z")
        self.client.camera.position = tuple(center + VIEW_OFFSET)
        self.client.camera.look_at = tuple(center)

    def _show_motions(self, tracks: dict[str, Track], paths: dict[str, tuple[np.ndarray, str]]) -> None:
        """Draw the robots of ``tracks`` (``/before`` faint when an ``/after`` is drawn) and their
        end-effector ``paths`` ``(T, 2, 3)`` with labels; the slider spans the tracked states."""
        assert self.model is not None
        with self.client.atomic():
            for tag in ("/before", "/after", "/path_before", "/path_after"):
                self.draw.remove(tag)
            for tag in tracks:
                self.draw.draw_robot(tag, self.model, ghost=tag == "/before" and "/after" in tracks)
            for tag, (path, label) in paths.items():
                after = tag == "/after" or len(paths) == 1
                self.draw.draw_path(f"/path{tag.replace('/', '_')}", path, CHOSEN_RGB if after else BEFORE_RGB, label)
        self.tracks = tracks
        steps = next(iter(tracks.values()))[0].shape[0]
        self.state.max = steps - 1
        self.state.value = min(int(self.state.value), steps - 1)
        self._pose(int(self.state.value))
        self._count()

    def _pose(self, t: int) -> None:
        with self.client.atomic():
            for tag, (pos, quat) in list(self.tracks.items()):
                k = min(t, len(pos) - 1)
                self.draw.pose_robot(tag, pos[k], quat[k])

    def _count(self) -> None:
        self.scene_info.content = f"scene nodes: {self.draw.count}"

    def _population_visible(self) -> None:
        if "/population" in self.draw.nodes:
            self.draw.nodes["/population"].visible = self.show_population.value

    def _play_loop(self) -> None:
        while not self._closed.wait(PLAY_PERIOD):
            if self.play.value and self.tracks:
                self.state.value = (int(self.state.value) + 1) % (int(self.state.max) + 1)

    # -- rounds ---------------------------------------------------------------------------------------

    def _active(self) -> Session:
        if self.session is None:
            raise ConfigError("the scene is not loaded yet")
        return self.session

    def _say(self) -> Round:
        return self._active().say(self.feedback.value)

    def _retry(self) -> Round:
        return self._active().retry()

    def _round(self, step: Callable[[], Round]) -> None:
        with self._simulating():
            r = step()
            robot = self._active().task.robot_for(self._active().scene)
            tracks, paths = self._round_tracks(r, robot)
        self.shown = r
        self._show_round(r, tracks, paths)

    def _round_tracks(self, r: Round, robot) -> tuple[dict[str, Track], dict[str, tuple[np.ndarray, str]]]:
        """The robots and paths of a round: before (the motion it adapts) and, when something was
        executed, after."""
        ex = r.execution
        if ex is None:  # nothing passed the gate: the motion it adapts stays on display
            return self.tracks, {}
        tracks = {"/before": geom_poses(robot, ex.q[1], ex.grip[1]), "/after": geom_poses(robot, ex.q[0], ex.grip[0])}
        after = "adapted" if r.selection.source == "adapted" else r.selection.source
        return tracks, {"/before": (ex.pos[1], "before"), "/after": (ex.pos[0], f"{after} (round {r.index + 1})")}

    def _show_round(self, r: Round, tracks: dict[str, Track], paths: dict[str, tuple[np.ndarray, str]]) -> None:
        session = self._active()
        self.steps.content = "**ESA-CoT**\n\n" + steps_markdown(r)
        self.objective.content = "**Objective**\n\n" + objective_markdown(r.objective)
        self.safety.content = safety_markdown(r)
        self.outcome.content = outcome_markdown(r)
        cand = decode_from_start(r.adaptation.candidates.double(), session.scene.start).pos.numpy()
        with self.client.atomic():
            self.draw.remove("/population")
            self.draw.draw_population(cand, r.adaptation.candidate_rewards.double().numpy(),
                                      self.show_population.value)  # fmt: skip
        if paths:
            self._show_motions(tracks, paths)
            self.legend.content = ("faint grey robot and path: before; solid robot, orange path: after; thin lines: "
                                   "the candidates, yellow = highest reward")  # fmt: skip
            self._say_status(f"round {r.index + 1} done: Accept, Undo or Try again")
        else:
            self._count()
            self._fail("safety gate: no motion passes, nothing was executed — " + r.selection.line())
            self._say_status(f"round {r.index + 1}: stopped by the safety gate")

    def _clear_round(self) -> None:
        for md in (self.steps, self.objective, self.safety, self.outcome):
            md.content = ""
        self.draw.remove("/population")
        self._count()

    def _accept(self) -> None:
        r = self._active().accept()
        self.shown = r
        self._say_status(f"accepted round {r.index + 1}: the next feedback builds on it")

    def _undo(self) -> None:
        """Withdraw what is on display: an unaccepted round goes back to the motion it adapted; else
        the last acceptance is withdrawn."""
        session = self._active()
        if self.shown is None and not session.accepted:
            raise ConfigError("undo: nothing to undo (no round on display, nothing accepted)")
        if self.shown is None or self.shown.accepted:
            session.undo()
        self.shown = None
        with self._simulating():
            current, label = self._current_execution(session)
            robot = session.task.robot_for(session.scene)
            track = geom_poses(robot, current.q[0], current.grip[0])
        self._clear_round()
        self._show_motions({"/before": track}, {"/before": (current.pos[0], label)})
        self.legend.content = "solid robot and orange path: the motion a new feedback adapts"
        self._say_status(f"undone: the next feedback adapts {label}")

    @staticmethod
    def _current_execution(session: Session) -> tuple[Execution, str]:
        """The execution of the motion the next round adapts, and what it is."""
        if session.accepted:
            r = session.accepted[-1]
            assert r.execution is not None
            return r.execution, f"round {r.index + 1} (accepted)"
        return session.task.execute(session.original, session.scene), "the unadapted skill"

    # -- downloads ------------------------------------------------------------------------------------

    def _send_history(self) -> None:
        history = finite_or_null(self._active().history())
        self.client.send_file_download("bisail-history.json", json.dumps(history, indent=1).encode(),
                                       save_immediately=True)  # fmt: skip
        self._say_status("sent the session history")

    def _send_motion(self) -> None:
        session = self._active()
        if not session.accepted:
            raise ConfigError("download: nothing accepted yet (Accept a round first)")
        r = session.accepted[-1]
        assert r.selection.verdict is not None and r.selection.trajectory is not None
        robot = session.task.robot_for(session.scene)
        meta = {"robot": robot.name, "task": session.task.name, "variation": session.scene.meta.variation,
                "seed": session.seed, "feedback": r.feedback,
                "source": f"bisail app, round {r.index + 1}: the {r.selection.source} motion"}  # fmt: skip
        doc = trajectory_document(r.selection.trajectory, Limits.of(robot), r.selection.verdict, meta)
        self.client.send_file_download("bisail-motion.json", json.dumps(finite_or_null(doc), indent=1).encode(),
                                       save_immediately=True)  # fmt: skip
        self._say_status(f"sent round {r.index + 1}'s motion")
