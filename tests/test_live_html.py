"""Live MuJoCo in the exported book, in a real browser opened from disk with the network off.

Every live demo reaches "ready" with no console error; the browser's FK (MuJoCo's WebAssembly
build, a different MuJoCo version than Python's) agrees with Python's to 1e-12 for every model
in models/; moving a slider changes qpos, the readout and the canvas pixels; the σ readouts of
chapters 6-7 match armbook.jacobian.manipulability; the browser's DLS IK gives Python's
IKSolver answers on 100 seeded targets; without WebGL or without the script the pre-rendered
scrubber stays and the page says so.
"""

from __future__ import annotations

import json
import math
import re
import shutil

import mujoco
import numpy as np
import pytest
from armbook.export import book_notebooks, build_book, page_name
from armbook.ik import IKSolver
from armbook.jacobian import manipulability
from armbook.live import attach_live, demo_call, random_configurations, recorded_inputs
from armbook.models import available_models, load_model
from browser import CHROMIUM_ARGS, require_browser

import nbformat

#: The chapters with live views (by the demo they call, so that renumbering does not matter).
LIVE_PAGES = {}
for _nb in book_notebooks():
    _n = attach_live(nbformat.read(_nb, as_version=4))
    if _n:
        LIVE_PAGES[page_name(_nb)] = _n


def page_of(demo: str) -> str:
    for nb in book_notebooks():
        cells = nbformat.read(nb, as_version=4).cells
        if any(c.cell_type == "code" and (demo_call(c.source) or ("",))[0] == demo for c in cells):
            return page_name(nb)
    raise LookupError(demo)


@pytest.fixture(scope="module")
def book(tmp_path_factory):
    out = tmp_path_factory.mktemp("live-book")
    build_book(out)
    return out


@pytest.fixture(scope="module")
def browser():
    executable = require_browser()
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=executable, args=CHROMIUM_ARGS)
        yield b
        b.close()


@pytest.fixture(scope="module")
def context(browser):
    ctx = browser.new_context(offline=True)
    yield ctx
    ctx.close()


def open_live(context, url, allow=()):
    """The page, once every live view has started (or failed), and the list of problems seen."""
    page = context.new_page()
    problems = []
    page.on("console", lambda m: problems.append(f"console {m.type}: {m.text}") if m.type == "error" else None)
    page.on("pageerror", lambda e: problems.append(f"page error: {e}"))
    page.on("requestfailed", lambda r: problems.append(f"failed request: {r.url}"))
    page.goto(url)
    page.wait_for_load_state("load")
    page.wait_for_function("() => Array.from(document.querySelectorAll('.armbook-live'))"
                           ".every(r => r.dataset.state !== 'pending')", timeout=60_000)
    problems = [p for p in problems if not any(a in p for a in allow)]
    return page, problems


def test_the_book_has_live_views():
    assert sum(LIVE_PAGES.values()) >= 9, LIVE_PAGES
    for demo in ("arm_explorer", "arm6_dh_frames", "mujoco_tip_trace", "arm6_jacobian_demo", "arm6_singularity_explorer",
                 "follow_target", "self_motion_explorer"):
        assert page_of(demo) in LIVE_PAGES


@pytest.mark.parametrize("name", sorted(LIVE_PAGES))
def test_every_live_demo_gets_ready(book, context, name):
    page, problems = open_live(context, (book / name).as_uri())
    states = page.evaluate("Array.from(document.querySelectorAll('.armbook-live')).map(r => "
                           "[r.dataset.state, r.querySelector('.armbook-live-status').textContent])")
    assert len(states) == LIVE_PAGES[name]
    for state, status in states:
        assert state == "ready", status
        assert status.startswith("Live: MuJoCo ")
    folded = page.evaluate("Array.from(document.querySelectorAll('.armbook-fallback')).map(d => d.open)")
    assert folded == [False] * len(states), "the pre-rendered frames fold away once the live view runs"
    assert problems == []
    page.close()


@pytest.mark.parametrize("model_name", available_models())
def test_every_model_compiles_and_fk_matches_python(book, context, model_name):
    """MuJoCo's WebAssembly build compiles the model to the same sizes and computes the same FK."""
    page, problems = open_live(context, (book / page_of("arm_explorer")).as_uri())
    model = load_model(model_name)
    sizes = page.evaluate("name => armbookLive.compile(name)", model_name)
    assert sizes == {"nq": model.nq, "nv": model.nv, "nbody": model.nbody, "njnt": model.njnt,
                     "ngeom": model.ngeom, "nsite": model.nsite}
    qs = random_configurations(model, 100, seed=1)
    got = page.evaluate("([name, qs]) => armbookLive.forward(name, qs)", [model_name, qs.tolist()])
    data = mujoco.MjData(model)
    worst = 0.0
    for q, js in zip(qs, got):
        data.qpos[:] = q
        mujoco.mj_kinematics(model, data)
        for field in ("xpos", "xmat", "site_xpos", "site_xmat"):
            worst = max(worst, float(np.abs(np.asarray(js[field]) - getattr(data, field).ravel()).max()))
    assert worst < 1e-12, f"browser FK differs from Python's by {worst:.2e}"
    assert problems == []
    page.close()


def canvas_pixels(page, k):
    return page.evaluate("k => document.querySelectorAll('.armbook-live-canvas')[k].toDataURL('image/png')", k)


def move(page, k, slider, value):
    page.evaluate("""([k, name, v]) => {
        const input = document.querySelectorAll('.armbook-live')[k].querySelector(`input[data-name="${name}"]`);
        input.value = v; input.dispatchEvent(new Event('input'));
    }""", [k, slider, value])
    return page.evaluate("k => armbookLive.demos[k].values()", k)


def test_a_slider_moves_qpos_readout_and_pixels(book, context):
    page, problems = open_live(context, (book / page_of("arm_explorer")).as_uri())
    spec = json.loads(page.evaluate("document.querySelector('.armbook-live').dataset.spec"))
    names = [s["label"] for s in spec["sliders"]]
    assert names == ["j1 [deg]", "j2 [deg]", "j3 [deg]", "j4 [deg]", "j5 [deg]", "j6 [deg]", "gripper [m]"]
    shown = page.evaluate("Array.from(document.querySelectorAll('.armbook-live label')).map(l => l.textContent)")
    assert shown == names, "the sliders carry JupyterLab's names and units"
    before, pixels = page.evaluate("armbookLive.demos[0].values()"), canvas_pixels(page, 0)
    text = page.locator(".armbook-live-readout").inner_text()
    after = move(page, 0, "j2", 30)
    j2 = spec["sliders"][1]["qpos"][0]
    shown_deg = float(page.locator('.armbook-live input[data-name="j2"]').input_value())  # on the slider's step grid
    assert abs(shown_deg - 30) <= 0.25
    assert after["qpos"][j2] == pytest.approx(math.radians(shown_deg), abs=1e-12)
    assert after["qpos"][j2] != before["qpos"][j2]
    assert canvas_pixels(page, 0) != pixels, "the picture changed"
    assert page.locator(".armbook-live-readout").inner_text() != text
    model = load_model("arm6")
    data = mujoco.MjData(model)
    data.qpos[:] = after["qpos"]
    mujoco.mj_kinematics(model, data)
    sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "end_effector")
    assert np.abs(np.array(after["p"]) - data.site_xpos[sid]).max() < 1e-12
    shown_p = [float(v) for v in page.locator(".armbook-live .tcp-p").inner_text().split(",")]
    assert np.abs(np.array(shown_p) - data.site_xpos[sid]).max() <= 5.1e-5, "the readout shows the tool position"
    gripper = move(page, 0, "gripper", 0.03)
    assert [gripper["qpos"][a] for a in spec["sliders"][6]["qpos"]] == [0.03, 0.03], "one slider opens both fingers"
    assert problems == []
    page.close()


def test_moving_the_base_carries_the_arm_and_its_frames_as_python_does(book, context):
    """Chapter 2's base explorer, live: the base sliders write body_pos/body_quat in the page, and
    T_world_base, the TCP in both frames and the pick point in the world agree with
    armbook.base.MovableBase to 1e-12; the picture and the readout follow."""
    from armbook.arm import ArmState
    from armbook.base import MovableBase
    from armbook.frames import invert_transform, transform_point, xyz_yaw_transform
    from armbook.studies.ch02_pose_and_frames import HOVER_KEYFRAME, PICK_POS_BASE

    page, problems = open_live(context, (book / page_of("base_frames_explorer")).as_uri())
    k = page.evaluate("armbookLive.demos.findIndex(d => d && d.spec.base)")
    assert k >= 0, "the base explorer runs live"
    arm = ArmState.load("arm6", keyframe=HOVER_KEYFRAME)
    base = MovableBase(arm.model)
    for x, y, yaw, j1 in ((0.0, 0.0, 0.0, None), (0.25, -0.1, 90.0, 30.0), (-0.4, 0.4, -180.0, -45.0), (0.1, 0.3, 37.0, 0.0)):
        pixels, text = canvas_pixels(page, k), page.locator(".armbook-live-readout").nth(k).inner_text()
        for name, value in (("x", x), ("y", y), ("yaw", yaw)) + ((("j1", j1),) if j1 is not None else ()):
            got = move(page, k, name, value)
        T = xyz_yaw_transform(x, y, 0.0, math.radians(yaw))
        base.place(T)
        q = arm.q
        if j1 is not None:  # the slider's value, on its step grid
            q[0] = math.radians(float(page.locator('.armbook-live input[data-name="j1"]').nth(0).input_value()))
        arm.update(q)
        p_tcp = arm.data.site_xpos[arm.site_id]
        assert np.abs(np.array(got["base"]["R"]).reshape(3, 3) - T[:3, :3]).max() < 1e-12
        assert np.abs(np.array(got["base"]["t"]) - T[:3, 3]).max() < 1e-12
        assert np.abs(np.array(got["p"]) - p_tcp).max() < 1e-12
        assert np.abs(np.array(got["base"]["tcp_base"]) - transform_point(invert_transform(T), p_tcp)).max() < 1e-12
        assert np.abs(np.array(got["base"]["pick_world"]) - transform_point(T, PICK_POS_BASE)).max() < 1e-12
        if (x, y, yaw) != (0.0, 0.0, 0.0):
            assert canvas_pixels(page, k) != pixels, "the picture follows the base"
            assert page.locator(".armbook-live-readout").nth(k).inner_text() != text
    readout = page.locator(".armbook-live-readout").nth(k).inner_text()
    assert "pick in world:" in readout and "T_world_base = [" in readout
    assert problems == []
    page.close()


def test_the_solution_browser_draws_every_analytic_solution_at_the_target(book, context):
    """Chapter 8's solution browser, live: its inputs (the target pose, computed in the notebook)
    come from the stored output; each solution, drawn by MuJoCo in the page, puts the TCP on the
    target, and its joint values are Python's closed form to 1e-12."""
    from armbook.ik_analytic import SphericalWristIK

    page, problems = open_live(context, (book / page_of("solution_browser")).as_uri())
    k = page.evaluate("armbookLive.demos.findIndex(d => d && d.spec.solutions)")
    assert k >= 0, "the solution browser runs live"
    spec = page.evaluate("k => armbookLive.demos[k].spec", k)
    model = load_model("arm6")
    T = np.array(spec["solutions"]["target"])
    stored = [recorded_inputs("".join(o.get("data", {}).get("text/html", "")))
              for nb in book_notebooks() for c in nbformat.read(nb, as_version=4).cells
              if c.cell_type == "code" and "solution_browser(" in c.source for o in c.outputs]
    inputs = next(i for i in stored if i)
    solutions = SphericalWristIK(model, "end_effector").solve(np.array(inputs["T_world_tcp"])).solutions
    assert len(spec["solutions"]["names"]) == len(solutions) == 8
    for i, solution in enumerate(solutions):
        got = move(page, k, "solution", i)
        q = np.array([got["qpos"][a] for a in spec["sliders"][0]["qpos"]])
        assert np.abs(q - solution.q).max() < 1e-12, f"solution {i}"
        assert np.linalg.norm(np.array(got["p"]) - T) < 1e-9, f"solution {i} misses the target"
        readout = page.locator(".armbook-live-readout").nth(k).inner_text()
        assert f"solution {i} of 8" in readout and solution.branch in readout
    assert problems == []
    page.close()


def test_chinese_pages_run_their_live_views_in_chinese(book, context):
    page, problems = open_live(context, (book / "zh" / page_of("arm_explorer")).as_uri())
    status = page.locator(".armbook-live-status").first.inner_text()
    assert status.startswith("实时：MuJoCo "), status
    readout = page.locator(".armbook-live-readout").first.inner_text()
    assert "位置 p = (" in readout and "在世界坐标系中" in readout, readout
    labels = page.evaluate("Array.from(document.querySelectorAll('.armbook-live label')).map(l => l.textContent)")
    assert labels[-1] == "夹爪 [m]", labels
    assert problems == []
    page.close()


@pytest.mark.parametrize("demo", ["arm6_jacobian_demo", "arm6_singularity_explorer"])
def test_sigma_and_manipulability_match_python(book, context, demo):
    page, problems = open_live(context, (book / page_of(demo)).as_uri())
    model = load_model("arm6")
    data = mujoco.MjData(model)
    sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "end_effector")
    n = page.evaluate("armbookLive.demos.length")
    for k in range(n):
        spec = json.loads(page.evaluate("k => document.querySelectorAll('.armbook-live')[k].dataset.spec", k))
        for value in (None, 5.0, -40.0):
            v = page.evaluate("k => armbookLive.demos[k].values()", k) if value is None else move(page, k, "j3", value)
            data.qpos[:] = v["qpos"]
            mujoco.mj_kinematics(model, data)
            mujoco.mj_comPos(model, data)
            jp, jr = np.zeros((3, model.nv)), np.zeros((3, model.nv))
            mujoco.mj_jacSite(model, data, jp, jr, sid)
            dofs = spec["jac_dofs"]
            mp, m6 = manipulability(jp[:, dofs]), manipulability(np.vstack([jp, jr])[:, dofs])
            assert np.abs(np.array(v["sigma_pos"]) - mp.sigma).max() < 1e-12
            assert v["w_pos"] == pytest.approx(mp.w, rel=1e-10, abs=1e-15)
            assert np.abs(np.array(v["sigma6"]) - m6.sigma).max() < 1e-12
        shown = float(page.locator(".armbook-sigma-min").nth(k).inner_text())
        assert shown == pytest.approx(m6.sigma[-1], abs=5.1e-5), "the readout shows σ_min"
    assert problems == []
    page.close()


def test_browser_ik_matches_python_on_100_seeded_targets(book, context):
    """The browser's DLS IK (warm-start-free, from the demo's start q) against armbook.ik.IKSolver."""
    page, problems = open_live(context, (book / page_of("follow_target")).as_uri())
    k = page.evaluate("armbookLive.demos.findIndex(d => d && d.spec.ik)")
    spec = page.evaluate("k => armbookLive.demos[k].spec", k)
    rng = np.random.default_rng(2026)
    targets = np.column_stack([rng.uniform(-0.8, 0.3, 100), rng.uniform(-0.6, 0.6, 100), rng.uniform(-0.1, 0.9, 100)])
    model = load_model("arm6")
    solver = IKSolver(model, "end_effector")
    q0 = np.array([spec["qpos"][a] for a in spec["ik"]["qpos"]])
    got = page.evaluate("([k, ts, q0]) => armbookLive.solveMany(k, ts, q0)", [k, targets.tolist(), q0.tolist()])
    opts = spec["ik"]["options"]
    dq, verdicts = [], 0
    for t, js in zip(targets, got):
        py = solver.solve(t, q0=q0, mode="position", lam=opts["lam"], alpha=opts["alpha"], tol=opts["tol"])
        verdicts += js["success"] == py.success
        assert js["success"] == py.success and js["reason"] == py.reason, (t, js, py.message)
        assert js["iterations"] == py.iterations
        diff = float(np.abs(np.array(js["q"]) - py.q).max())
        dq.append((diff, py.success))
        if py.success:  # the same path to the same answer
            assert diff < 1e-9, f"target {t}: q differs by {diff:.2e} rad"
        else:  # same verdict, reason and iteration count; a stalled walk on an ill-conditioned path
            # (the target outside the reach or cut off by a limit) amplifies round-off, so q is
            # compared loosely and the best residual (the verdict's basis) tightly
            assert diff < 1e-6 and abs(js["residual"] - py.residual) < 1e-9, (t, diff, js["residual"], py.residual)
    print("IK agreement: converged", sum(ok for _, ok in dq), "max |dq|", max([d for d, ok in dq if ok], default=0),
          "; not converged", sum(not ok for _, ok in dq), "max |dq|", max([d for d, ok in dq if not ok], default=0))
    assert 20 < sum(js["success"] for js in got) < 100, "the seeded targets include reachable and unreachable ones"
    # the demo itself: moving the target solves and redraws
    before = page.evaluate("k => armbookLive.demos[k].values().qpos", k)
    after = move(page, k, "x", -0.5)
    assert after["qpos"] != before and after["ik"]["iterations"] >= 1
    assert problems == []
    page.close()


def test_dragging_the_target_solves_ik(book, context):
    page, problems = open_live(context, (book / page_of("follow_target")).as_uri())
    k = page.evaluate("armbookLive.demos.findIndex(d => d && d.spec.ik)")
    canvas = page.locator(".armbook-live-canvas").nth(k)
    canvas.scroll_into_view_if_needed()
    box = canvas.bounding_box()
    target = page.evaluate("k => Array.from(armbookLive.demos[k].target)", k)
    page.mouse.move(box["x"] + box["width"] * 0.45, box["y"] + box["height"] * 0.5)
    page.mouse.down()
    page.mouse.move(box["x"] + box["width"] * 0.55, box["y"] + box["height"] * 0.4, steps=5)
    page.mouse.up()
    moved = page.evaluate("k => Array.from(armbookLive.demos[k].target)", k)
    assert moved != target
    sliders = page.evaluate("k => Array.from(document.querySelectorAll('.armbook-live')[k].querySelectorAll('input')).map(i => Number(i.value))", k)
    assert np.abs(np.array(sliders) - np.array(moved)).max() < 0.0051, "the x, y, z sliders follow the drag"
    assert problems == []
    page.close()


def test_without_webgl_the_scrubber_stays_and_says_so(book, browser):
    name = page_of("arm_explorer")
    b = browser.browser_type.launch(executable_path=require_browser(),
                                    args=[*CHROMIUM_ARGS, "--disable-webgl", "--disable-3d-apis"])
    try:
        page, problems = open_live(b.new_context(offline=True), (book / name).as_uri())
        state = page.evaluate("[document.querySelector('.armbook-live').dataset.state, "
                              "document.querySelector('.armbook-live-status').textContent, "
                              "document.querySelector('.armbook-fallback').open]")
    finally:
        b.close()
    assert state[0] == "failed" and state[1].startswith("Pre-rendered") and "WebGL" in state[1] and state[2] is True
    assert problems == []


def test_without_the_script_the_scrubber_stays_and_says_so(book, context, tmp_path):
    copy = tmp_path / "book"
    shutil.copytree(book, copy)
    (copy / "_static" / "armbook-live.js").unlink()
    name = page_of("arm_explorer")
    page, problems = open_live(context, (copy / name).as_uri(), allow=("armbook-live.js", "ERR_FILE_NOT_FOUND"))
    status = page.locator(".armbook-live-status").first.inner_text()
    assert status.startswith("Pre-rendered") and page.evaluate("document.querySelector('.armbook-fallback').open")
    assert page.locator(".armbook-scrubber img").first.evaluate("i => i.complete && i.naturalWidth > 0")
    assert problems == []
    page.close()


def test_pages_without_live_views_do_not_load_the_bundle(book, context):
    quiet = next(page_name(nb) for nb in book_notebooks() if page_name(nb) not in LIVE_PAGES)
    page, problems = open_live(context, (book / quiet).as_uri())
    assert page.evaluate("typeof window.armbookLive") == "undefined"
    assert not re.search(r"armbook-live\.js", page.evaluate("Array.from(document.scripts).map(s => s.src).join(' ')"))
    assert problems == []
    page.close()


def test_the_latency_benchmark_runs(book, repo):
    """benchmarks/live_latency.py on this book with a few moves (it prints figures; nothing is asserted on them)."""
    import subprocess
    import sys

    out = subprocess.run([sys.executable, str(repo / "benchmarks" / "live_latency.py"), "--moves", "3", "--loads", "1",
                          "--out", str(book)], check=True, capture_output=True, text=True, timeout=600).stdout
    assert out.count("slider to pixels") == 3 and "load to live" in out and "machine load" in out


def test_self_motion_path_is_drawn_live_with_the_tip_held(book, context):
    """Chapter 9: the s slider walks the path armbook.self_motion integrates; MuJoCo in the page
    finds the tip where it was held."""
    from armbook.arm import ArmState
    from armbook.self_motion import SelfMotion
    from armbook.studies.ch09_redundancy import SELF_MOTION_DIRECTION

    page, problems = open_live(context, (book / page_of("self_motion_explorer")).as_uri())
    k = page.evaluate("armbookLive.demos.findIndex(d => d && d.spec.hold)")
    arm = ArmState.load("planar_3link", "tip", keyframe="folded")
    path = SelfMotion(arm.model, "tip", plane="xz").path(arm.q, SELF_MOTION_DIRECTION, h=0.02, s_max=2 * math.pi)
    for i in (0, len(path.s) // 3, len(path.s) - 1):
        v = move(page, k, "s", i)
        spec = page.evaluate("k => armbookLive.demos[k].spec", k)
        q = [v["qpos"][a] for a in spec["sliders"][0]["qpos"]]
        assert np.abs(np.array(q) - path.Q[i]).max() < 1e-12
        assert math.dist(v["p"], spec["hold"]["p"]) < 1e-6, "the tip stays where it was held"
        assert float(page.locator(".armbook-drift").nth(0).inner_text()) < 1e-6
    assert problems == []
    page.close()


def test_explore_walk_traces_every_step(book, context):
    """Chapter 4: the explore slider walks the raster path; each configuration passed joins the trace."""
    page, problems = open_live(context, (book / page_of("mujoco_tip_trace")).as_uri())
    k = page.evaluate("armbookLive.demos.findIndex(d => d && d.spec.trace)")
    n0 = page.evaluate("k => armbookLive.demos[k].trace.n", k)
    pixels = canvas_pixels(page, k)
    move(page, k, "explore", 120)
    assert page.evaluate("k => armbookLive.demos[k].trace.n", k) == n0 + 120
    assert canvas_pixels(page, k) != pixels
    shown = page.evaluate("k => Array.from(document.querySelectorAll('.armbook-live')[k].querySelectorAll('output')).map(o => o.textContent)", k)
    assert shown[0] != "0.0" or shown[1] != "0.0", "the joint sliders follow the walk"
    assert problems == []
    page.close()


def test_demos_that_stay_pre_rendered_say_why(book):
    from armbook.live import PRE_RENDERED, called_demo

    seen = set()
    for nb in book_notebooks():
        cells = nbformat.read(nb, as_version=4).cells
        names = {called_demo(c.source) for c in cells if c.cell_type == "code"} & set(PRE_RENDERED)
        text = (book / page_name(nb)).read_text(encoding="utf-8")
        for name in names:
            assert "Pre-rendered only (no live view in the book: " + PRE_RENDERED[name].split(",")[0] in text.replace("&#x27;", "'"), name
        seen |= names
    assert len(seen) >= 5, seen


def test_live_specs_come_from_the_stored_cell_alone():
    """A demo call with literal arguments gets a live view; one whose (needed) arguments are
    computed in the notebook stays pre-rendered and says why; the reader's own functions
    (fk=, projector=) do not stop a live view."""
    from armbook.live import demo_call

    def notebook(source):
        nb = nbformat.v4.new_notebook()
        out = nbformat.v4.new_output("display_data", data={"text/html": '<div class="armbook-scrubber">frames</div>'})
        nb.cells.append(nbformat.v4.new_code_cell(source, outputs=[out]))
        return nb

    live = notebook("explorer = arm_explorer(keyframe='ready', opening=0.02)\nexplorer.offline('j1', [0, 1])")
    assert attach_live(live) == 1
    page = live.cells[0].outputs[0].data["text/html"]
    spec = json.loads(__import__("html").unescape(re.search(r'data-spec="([^"]*)"', page).group(1)))
    assert spec["model"] == "arm6" and [s["name"] for s in spec["sliders"]][-1] == "gripper"
    assert spec["sliders"][-1]["value"] == 0.02 and "armbook-scrubber" in page
    computed = notebook("explorer = arm_explorer(keyframe=KEY)")
    assert attach_live(computed) == 0
    assert "Pre-rendered only" in computed.cells[0].outputs[0].data["text/html"]
    assert "keyframe" in computed.cells[0].outputs[0].data["text/html"]
    own = notebook("demo = arm6_dh_frames(fk=my_fk)")
    assert attach_live(own) == 1
    assert demo_call("x = 1 +") is None and demo_call("print('no demo here')") is None
