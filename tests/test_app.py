"""``bisail app`` in a real browser: the app serves on 127.0.0.1 with the offline backend, headless
Debian Chromium (Playwright for Python, no browser download) opens it, picks a variation, types a
feedback and checks what the page shows — the four ESA-CoT steps, the outcome rows, the scene's nodes
(counted by the app and in the page's own scene tree), playback, Accept / Undo, the history download
— a second tab running its own session at the same time, and hostile input as one error line.

Set ``BISAIL_SCREENSHOT=docs/app.png`` to save the page after the first adaptation."""

import json
import os
import socket
from pathlib import Path

import numpy as np
import pytest

CHROMIUM = "/usr/bin/chromium"
if not Path(CHROMIUM).is_file():
    pytest.skip(f"{CHROMIUM} is missing (make test installs it: apt-get install -y chromium)", allow_module_level=True)
sync_api = pytest.importorskip("playwright.sync_api", reason="playwright (the dev extra) is not installed")

from bisail.app import AppSettings, serve  # noqa: E402
from bisail.cli import main  # noqa: E402
from bisail.modulation import ModulationConfig  # noqa: E402
from bisail.tasks import get_task  # noqa: E402

FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync"]  # fmt: skip
FEEDBACK = "watch out for the lamp, keep the bowl low"  # lamp_above: the scripted skill hits the lamp
STEPS = ("1. User intent", "2. Task context", "3. Embodied augmentation", "4. Adaptation objective")
WAIT_MS = 120_000  # a round on this 2-core machine takes seconds; the first loads the sentence encoder
SMALL = ModulationConfig(population=8, iterations=2)  # a smaller search: the same loop, fewer candidates


def _free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


@pytest.fixture(scope="module")
def app():
    running = serve(AppSettings(task="bowl_shelve", port=_free_port(), config=SMALL))
    yield running
    running.stop()


@pytest.fixture(scope="module")
def browser():
    """One browser context for every tab of the module: its pages share the HTTP cache and the compiled
    viser bundle (a page of its own context each took 2 s more to show its scene here). Each page is
    still its own client, with its own session on the server."""
    with sync_api.sync_playwright() as p:
        chromium = p.chromium.launch(executable_path=CHROMIUM, args=FLAGS, headless=True)
        context = chromium.new_context(viewport={"width": 640, "height": 400}, accept_downloads=True)
        yield context
        context.close()
        chromium.close()


@pytest.fixture(autouse=True)
def _close_pages(request):
    """After each browser test, close the pages it left open (a failed test's too): their tabs end and free
    the server for the next test instead of holding a round or a scene load beside it."""
    yield
    if "browser" in request.fixturenames:
        for page in request.getfixturevalue("browser").pages:
            page.close()


def _open(browser, app):
    # a small page: headless Chromium renders the 3D scene in software on the CPU, every frame, and at 1280 x 800
    # three open pages took most of both cores (a round shown in 18 s against 5 s here; the screenshot enlarges it)
    page = browser.new_page()
    # every action waits as long as a round may take: a fill or click waits for the page to be idle, and a
    # page still taking in its scene's meshes beside another tab's round took more than Playwright's 30 s
    # default in a CI run on a loaded machine
    page.set_default_timeout(WAIT_MS)
    page.goto(app.url)
    page.get_by_text("status: ready").wait_for()
    return page


def _field(page, label: str):
    row = page.locator(".mantine-Flex-root", has=page.get_by_text(label, exact=True))
    return row.locator("input:not([type=hidden])").last


def _pick(page, label: str, option: str) -> None:
    _field(page, label).click()
    page.get_by_role("option", name=option, exact=True).click()


def _say(page, text: str) -> None:
    _field(page, "what should change?").fill(text)
    page.get_by_role("button", name="Adapt", exact=True).click()


def _until(page, condition, ms: int = WAIT_MS) -> None:
    """Poll a server-side ``condition`` while the page runs, up to ``ms``; fail when it never holds."""
    for _ in range(ms // 100):
        if condition():
            return
        page.wait_for_timeout(100)
    assert condition()


def _nodes(page) -> tuple[int, int]:
    """The app's node count as the page states it, and the top-level nodes of the page's scene tree."""
    stated = int(page.get_by_text("scene nodes:").inner_text().split(":")[1])
    return stated, page.locator('[aria-label^="Edit props for"]').count()


def _rows(page) -> dict[str, list[str]]:
    rows = {}
    for row in page.locator("tr").all():
        cells = [c.inner_text().strip() for c in row.locator("td").all()]
        if cells:
            rows[cells[0]] = cells[1:]
    return rows


def _tab_of(app, text: str):
    found = [t for t in app.tabs.values() if t.session and any(r.feedback == text for r in t.session.rounds)]
    assert len(found) == 1, [t.session.rounds for t in app.tabs.values() if t.session]
    return found[0]


def _screenshot(page, path: str) -> None:
    """The page after a round, tall enough for the round's panels, at mid-motion."""
    page.set_viewport_size({"width": 1400, "height": 1640})
    for close in page.locator(".mantine-Notification-closeButton").all():
        close.click()  # the renderer's "software WebGL" notice of a headless browser
    slider = _field(page, "time step")
    slider.fill("36")
    slider.press("Enter")
    page.wait_for_timeout(2000)  # the meshes reach the renderer
    page.screenshot(path=path)
    page.set_viewport_size({"width": 640, "height": 400})


def test_a_tab_adapts_plays_accepts_undoes_and_downloads(app, browser, tmp_path):
    page = _open(browser, app)
    _pick(page, "variation", "lamp_above")
    page.get_by_text("status: ready: bowl_shelve / lamp_above").wait_for()
    before = _nodes(page)
    _say(page, FEEDBACK)
    page.get_by_text("round 1 done").wait_for()
    tab = _tab_of(app, FEEDBACK)
    r = tab.session.rounds[0]
    for step in STEPS:
        assert page.get_by_text(step).count() == 1, step
    assert page.get_by_text("keep away from the lamp").count() >= 1  # the intent step, as the reasoner said it
    rows = _rows(page)
    assert rows["intent"] == ["no", "yes"] and (r.outcome.base_intent, r.outcome.intent) == (False, True)
    assert rows["task"][1] == ("yes" if r.outcome.task_success else "no")
    assert page.get_by_text("safety: pass (").count() == 1
    after = _nodes(page)
    assert after[0] > before[0] and after[1] > before[1]  # population, the adapted robot and its path
    assert after[0] == tab.draw.count
    if os.environ.get("BISAIL_SCREENSHOT"):
        _screenshot(page, os.environ["BISAIL_SCREENSHOT"])

    # scrubbing poses the adapted robot at another tracked state: the gripper's geoms move
    pos, _ = tab.tracks["/after"]
    g = int(np.argmax(np.linalg.norm(pos[-1] - pos[0], axis=-1)))
    slider = _field(page, "time step")
    slider.fill(str(len(pos) - 1))
    slider.press("Enter")
    _until(page, lambda: int(tab.state.value) == len(pos) - 1)
    node = tab.draw.nodes[f"/after/{g}"]
    assert np.allclose(node.position, pos[-1, g]) and np.linalg.norm(pos[-1, g] - pos[0, g]) > 0.05

    page.get_by_role("button", name="Accept", exact=True).click()
    page.get_by_text("status: accepted round 1").wait_for()
    assert tab.session.accepted == [r]
    page.get_by_role("button", name="Undo", exact=True).click()
    page.get_by_text("status: undone: the next feedback adapts the unadapted skill").wait_for()
    assert tab.session.accepted == [] and tab.session.current is tab.session.original
    assert page.get_by_text(STEPS[0]).count() == 0
    assert _nodes(page) == before

    with page.expect_download() as download:
        page.get_by_role("button", name="session history (JSON)", exact=True).click()
    history = json.loads(Path(download.value.path()).read_text())
    assert history["variation"] == "lamp_above" and history["accepted"] == []
    assert [x["feedback"] for x in history["rounds"]] == [FEEDBACK]
    page.close()


def test_hostile_input_is_one_line_and_two_tabs_then_run_their_own_sessions_at_once(app, browser):
    first, second = _open(browser, app), _open(browser, app)
    # hostile input in the first tab: one error line each, nothing run, no markup injected
    _say(first, "   ")
    first.get_by_text("bisail: error: feedback: expected what the person says").wait_for()
    _say(first, "zxqv blorp <script>alert(1)</script> ###")
    first.get_by_text("bisail: error: offline reasoning:").wait_for()
    first.get_by_role("button", name="Undo", exact=True).click()
    first.get_by_text("bisail: error: undo: nothing to undo").wait_for()
    first.get_by_role("button", name="accepted motion (joint trajectory JSON)", exact=True).click()
    first.get_by_text("bisail: error: download: nothing accepted yet").wait_for()
    assert first.locator("script", has_text="alert(1)").count() == 0
    # the same tab still adapts, beside a second tab's round at the same time
    _say(first, "lift the bowl higher")
    _say(second, "move the bowl to the left")
    for page in (first, second):
        page.get_by_text("round 1 done").wait_for()
    assert first.get_by_text("bisail: error").count() == 0
    a, b = _tab_of(app, "lift the bowl higher"), _tab_of(app, "move the bowl to the left")
    assert a is not b and a.session is not b.session
    assert len(a.session.rounds) == len(b.session.rounds) == 1
    assert first.get_by_text("higher").count() >= 1 and second.get_by_text("left", exact=False).count() >= 1
    assert a.session.rounds[0].objective != b.session.rounds[0].objective
    first.close()
    second.close()


def test_the_robot_picker_loads_the_franka_with_its_own_models_and_adapts_there(app, browser):
    assert app.robots == ("aloha", "dual_panda")  # the built-in robots, each with a shipped prior
    page = _open(browser, app)
    aloha = _nodes(page)
    _pick(page, "robot", "dual_panda")
    page.get_by_text("status: ready: bowl_shelve / nominal on dual_panda").wait_for()
    tab = next(t for t in app.tabs.values() if t.session and t.session.task.embodiment == "dual_panda")
    session = tab.session
    assert session.prior.embodiment == "dual_panda" and session.prior is app.prior("dual_panda")
    assert session.policy is not None and session.policy.task == "bowl_shelve"
    assert session.policy is app.policy("bowl_shelve", "dual_panda") is not app.policy("bowl_shelve")
    # the Franka's scene: its own meshes (the page's tree changes with them) and its layout 20 cm forward
    franka = _nodes(page)
    assert franka[0] == tab.draw.count and franka != aloha
    bowl = session.scene.objects["bowl"].pos
    assert bowl[0] - get_task("bowl_shelve").scene(0).objects["bowl"].pos[0] == pytest.approx(0.2)
    _say(page, "lift the bowl higher")
    page.get_by_text("round 1 done").wait_for()
    r = session.rounds[0]
    assert r.execution is not None and r.execution.q.shape[-1] == 2 * 7  # two 7-joint Panda arms (ALOHA: 2 x 6)
    # the gate's verdict on the Franka's motion, as the page shows it (a pass, or the candidate executed instead)
    assert page.get_by_text(r.selection.line()).count() == 1
    assert _rows(page)["task"]  # the outcome table
    page.close()


def test_cli_app_refuses_a_bad_variation_before_serving(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["app", "--variation", "no_such_variation", "--port", str(_free_port())])
    assert exit_.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert len(err) == 1
    assert err[0].startswith("bisail: error: task 'bowl_shelve': unknown variation 'no_such_variation'")


def test_cli_app_refuses_a_prior_of_another_robot_before_serving(capsys):
    with pytest.raises(SystemExit) as exit_:
        main(["app", "--robot", "dual_panda", "--prior", "models/aloha-prior", "--port", str(_free_port())])
    assert exit_.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err == ["bisail: error: models/aloha-prior: a motion prior for 'aloha', not 'dual_panda'"]


def test_app_settings_refuse_a_whole_config_and_changes_at_once():
    from bisail.app.server import App
    from bisail.core.errors import ConfigError

    # changes are applied on each task's own config; with a whole config given they would be lost unsaid
    with pytest.raises(ConfigError, match="not both"):
        App(AppSettings(task="bowl_shelve", port=_free_port(), config=SMALL, changes={"mu": 3}))
