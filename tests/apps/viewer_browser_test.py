#!/usr/bin/env python3
"""The viewer pages (apps/cli/view/) in a real browser: headless Chromium (browser.py).

  viewer_browser_test.py CAPKIT SOURCE_DIR WORK_DIR [--screenshots DIR]

Writes with CAPKIT the pages of a human analysis (upper_limb_7dof), a robot analysis (panda), a
comparison and a sweep over the bundled reach motion into WORK_DIR, then checks each page from its screenshots and its DOM: the canvas is not
blank; the force polytope's colour appears around the hand's projected position and turning its
toggle off removes it; orbiting changes the image; a real mouse over a vertex shows that vertex's
coordinates; the numbers the page shows (every vertex's coordinates, the legend's scales and radii)
equal result.json's; no console error; the page is at most 2 MB. The motion page: the slider at
two times shows the hand at two places with the polytope around it, the clock shows the sweep's
column, the plot is drawn, play runs the time on and pause stops it, at most 5 MB. It prints the load time (the
page's own readyAt, ms after navigation) as a measurement, not as a check. --screenshots DIR also
keeps one small PNG of each page (docs/pictures.md).

Exits 77 (ctest's SKIP_RETURN_CODE) with the reason when chromium, python3-websockets or three.js
(libjs-three) is missing.
"""
import json
import math
import os
import pathlib
import re
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent))
import browser  # noqa: E402

failures, passes = [], 0


def check(condition, what):
    global passes
    if condition:
        passes += 1
        print(f"ok: {what}")
    else:
        failures.append(what)
        print(f"FAILED: {what}")


def run(*args):
    done = subprocess.run([str(a) for a in args], capture_output=True, text=True)
    if done.returncode != 0:
        raise SystemExit(f"{' '.join(map(str, args))} failed ({done.returncode}):\n{done.stdout}{done.stderr}")
    return done.stdout


def numbers(text):
    """The numbers after '=' in the tooltip's lines, e.g. 'x = -12.3 N'."""
    return [float(m) for m in re.findall(r"= (-?[0-9.]+(?:e[-+]?[0-9]+)?)", text)]


def same(a, b, digits=6):
    """Equal to the page's 6 significant digits."""
    return math.isclose(a, b, rel_tol=10 ** (1 - digits), abs_tol=1e-12)


def result_polytopes(result):
    """name -> vertices (dim x k) of every polytope the page draws, from result.json."""
    if result["format"] == "capkit-comparison/1":
        return {f"{k}_force_polytope": result["polytopes"][k]["vertices"] for k in ("human", "robot", "together")}
    return {k: m["vertices"] for k, m in result["metrics"].items() if "vertices" in m}


def check_page(page_path, result_path, name, screenshots):
    result = json.loads(pathlib.Path(result_path).read_text())
    size = page_path.stat().st_size
    check(size <= 2 * 1024 * 1024, f"{name}: the page is {size / 1e6:.2f} MB <= 2 MB")
    with browser.Browser() as b:
        page = b.open(page_path.resolve().as_uri(), "window.capkitView && capkitView.ready")
        print(f"measured: {name}: ready {page.evaluate('capkitView.readyAt'):.0f} ms after navigation, "
              f"{size / 1e6:.2f} MB")
        scene = page.evaluate("capkitView.scene")
        view = page.evaluate("(() => { const r = document.querySelector('#capkit-view canvas').getBoundingClientRect();"
                             " return [r.left, r.top, r.right, r.bottom]; })()")
        shown = page.screenshot(screenshots / f"viewer_{name}.png" if screenshots else None)
        if screenshots:  # the small copy for the documentation
            page.screenshot(screenshots / f"viewer_{name}.png", scale=0.6)
        ink = shown.count(lambda p: p != (255, 255, 255), view)
        area = (view[2] - view[0]) * (view[3] - view[1])
        check(ink > 0.01 * area, f"{name}: the canvas is not blank ({100 * ink / area:.1f} % drawn)")

        force = next(s for s in scene["sets"] if s["name"].endswith("force_polytope"))
        hand = page.evaluate("capkitView.project(capkitView.hand())")
        extent = max(max(abs(x) for x in p) for p in force["points"]) / force["scale"]  # m, from the hand
        corner = page.evaluate(f"capkitView.project([capkitView.hand()[0] + {extent}, capkitView.hand()[1], capkitView.hand()[2]])")
        radius = max(40, 1.3 * math.hypot(corner["x"] - hand["x"], corner["y"] - hand["y"]))
        box = (hand["x"] - radius, hand["y"] - radius, hand["x"] + radius, hand["y"] + radius)
        # The force polytope alone (a comparison's sum covers its parts), then turned off.
        others = [s["name"] for s in scene["sets"] if s["name"] != force["name"] and s["visible"]]
        for other in others:
            page.evaluate(f"capkitView.setVisible('{other}', false)")
        colour = browser.near(force["colour"], 40)
        before = page.screenshot().count(colour, box)
        check(before >= 20, f"{name}: {before} pixels of the {force['label']}'s colour {force['colour']} around the "
                            f"hand's projection ({hand['x']:.0f}, {hand['y']:.0f})")
        page.evaluate(f"document.getElementById('toggle-{force['name']}').click()")
        check(page.evaluate(f"!capkitView.visible('{force['name']}')"), f"{name}: its toggle hides it")
        after = page.screenshot().count(colour, box)
        check(after <= before // 20, f"{name}: turned off, {after} pixels of its colour remain (was {before})")
        page.evaluate(f"document.getElementById('toggle-{force['name']}').click()")
        for other in others:
            page.evaluate(f"capkitView.setVisible('{other}', true)")

        page.evaluate("capkitView.orbit(0.7, -0.2)")
        turned = page.screenshot()
        changed = shown.difference(turned, tuple(int(v) for v in view))
        check(changed > 0.01, f"{name}: orbiting changes {100 * changed:.1f} % of the canvas")

        # The numbers: every vertex's text equals result.json's coordinates; the legend's scales and radii.
        vertices = result_polytopes(result)
        for s in scene["sets"]:
            if s["kind"] != "polytope":
                continue
            expected = vertices[s["name"]]
            texts = page.evaluate(f"capkitView.scene.sets.find(s => s.name === '{s['name']}').values.map("
                                  f"(v, k) => capkitView.vertexText('{s['name']}', k))")
            wrong = [k for k, text in enumerate(texts)
                     if len(numbers(text)) != len(expected) or
                     not all(same(x, expected[i][k]) for i, x in enumerate(numbers(text)))]
            check(len(texts) == len(expected[0]) and not wrong,
                  f"{name}: the {len(texts)} vertices of the {s['label']} show result.json's coordinates"
                  + (f" (wrong: {wrong[:5]})" if wrong else ""))
        legend = page.evaluate("[...document.querySelectorAll('#capkit-legend label')].map(l => l.textContent)")
        for s in scene["sets"]:
            text = next(t for t in legend if t.startswith(s["label"]))
            if s["at_hand"]:
                check(f"{float(s['scale']):g} {s['unit']} per m" in text, f"{name}: the legend states the scale: {text}")
            if s["kind"] == "ellipsoid":
                radii = result["metrics"][s["name"]]["radii"]
                listed = re.search(r"radii (.*) " + re.escape(s["unit"]) + "$", text)
                shown_radii = [float(x) for x in listed.group(1).split(", ")] if listed else []
                check(len(shown_radii) == len(radii) and all(same(a, b) for a, b in zip(shown_radii, radii)),
                      f"{name}: the legend's radii of the {s['label']} equal result.json's")

        # A real mouse over a vertex shows its coordinates.
        page.evaluate("capkitView.orbit(-0.7, 0.2)")
        k = max(range(len(force["points"])), key=lambda j: force["points"][j][0])
        at = page.evaluate(f"capkitView.project([capkitView.hand()[0] + {force['points'][k][0]} / {force['scale']}, "
                           f"capkitView.hand()[1] + {force['points'][k][1]} / {force['scale']}, "
                           f"capkitView.hand()[2] + {force['points'][k][2]} / {force['scale']}])")
        page.mouse("mouseMoved", at["x"], at["y"])
        tip = page.evaluate("document.getElementById('capkit-tip').style.display === 'block' && "
                            "document.getElementById('capkit-tip').textContent")
        check(bool(tip) and "vertex" in tip and force["unit"] in tip, f"{name}: the mouse over a vertex shows {tip!r}")
        page.evaluate("1")  # collects the last console messages
        check(not page.console_errors, f"{name}: no console error {page.console_errors}")
        words = page.evaluate("document.getElementById('capkit-words').textContent")
        check("posture" in words or "human" in words, f"{name}: the page says what it shows")


def check_motion_page(page_path, sweep_path, column, screenshots):
    """The motion page: the slider at two times shows the hand at two places, the polytope follows it,
    play runs the time on, the plot and the clock show the sweep's column."""
    size = page_path.stat().st_size
    check(size <= 5 * 1024 * 1024, f"motion: the page is {size / 1e6:.2f} MB <= 5 MB")
    lines = sweep_path.read_text().splitlines()
    header = lines[0].split(",")
    values = [row.split(",")[header.index(column)] for row in lines[1:]]
    with browser.Browser() as b:
        page = b.open(page_path.resolve().as_uri(), "window.capkitView && capkitView.ready")
        print(f"measured: motion: ready {page.evaluate('capkitView.readyAt'):.0f} ms after navigation, {size / 1e6:.2f} MB")
        scene = page.evaluate("capkitView.scene")
        frames = len(scene["frames"])
        check(frames == len(values), f"motion: {frames} frames, one per row of the sweep")
        force = scene["sets"][0]
        view = page.evaluate("(() => { const r = document.querySelector('#capkit-view canvas').getBoundingClientRect();"
                             " return [r.left, r.top, r.right, r.bottom]; })()")
        places, images = [], []
        for k in (0, frames - 1):  # the slider, moved as a person does (its input event)
            page.evaluate(f"(() => {{ const s = document.getElementById('capkit-time'); s.value = {k};"
                          f" s.dispatchEvent(new Event('input')); }})()")
            check(page.evaluate("capkitView.frame()") == k, f"motion: the slider at {k} shows frame {k}")
            hand = page.evaluate("capkitView.project(capkitView.hand())")
            if screenshots and k == 0:  # the small copy for the documentation
                page.screenshot(screenshots / "viewer_motion.png", scale=0.6)
            image = page.screenshot()
            box = (hand["x"] - 60, hand["y"] - 60, hand["x"] + 60, hand["y"] + 60)
            near_hand = image.count(browser.near(force["colour"], 40), box)
            check(near_hand >= 10, f"motion: at frame {k} the force polytope's colour is around the hand ({near_hand} px)")
            clock = page.evaluate("document.getElementById('capkit-clock').textContent")
            shown = numbers(clock.split(",", 1)[1]) if "," in clock else []
            expected = float(values[k]) if values[k] not in ("", "nan") else None
            check(expected is None or (shown and same(shown[0], expected)),
                  f"motion: the clock shows the sweep's {column} at frame {k}: {clock!r} (CSV: {values[k]})")
            places.append(hand)
            images.append(image)
        moved = math.hypot(places[1]["x"] - places[0]["x"], places[1]["y"] - places[0]["y"])
        check(moved > 20, f"motion: the hand is at two places at two times ({moved:.0f} px apart)")
        check(images[0].difference(images[1], tuple(int(v) for v in view)) > 0.005, "motion: the image changes with the time")
        plot = page.evaluate("(() => { const c = document.getElementById('capkit-plot'); const d = c.getContext('2d')"
                             ".getImageData(0, 0, c.width, c.height).data; let ink = 0;"
                             " for (let i = 0; i < d.length; i += 4) ink += d[i + 3] > 0; return ink; })()")
        check(plot > 200, f"motion: the plot of {column} is drawn ({plot} px)")
        page.evaluate("capkitView.setFrame(0)")
        page.evaluate("document.getElementById('capkit-play').click()")
        page.wait_for("capkitView.frame() > 0", 10)
        page.evaluate("document.getElementById('capkit-play').click()")
        stopped = page.evaluate("capkitView.frame()")
        page.evaluate("new Promise(r => setTimeout(r, 300))")
        check(page.evaluate("capkitView.frame()") == stopped, f"motion: play runs the time on, pause stops it at {stopped}")
        page.evaluate("1")
        check(not page.console_errors, f"motion: no console error {page.console_errors}")


def main(argv):
    if len(argv) not in (4, 6) or (len(argv) == 6 and argv[4] != "--screenshots"):
        print(__doc__)
        return 2
    capkit, source, work = pathlib.Path(argv[1]), pathlib.Path(argv[2]), pathlib.Path(argv[3])
    screenshots = pathlib.Path(argv[5]) if len(argv) == 6 else None
    try:
        browser.Browser()
    except browser.Unavailable as e:
        print(f"SKIPPED: the viewer's browser tests need {e}")
        return 77
    three = pathlib.Path(os.environ.get("CAPKIT_THREE_JS") or "/usr/share/javascript/three") / "three.min.js"
    if not three.exists():
        print(f"SKIPPED: the viewer pages need three.js: {three} is missing (Debian's libjs-three)")
        return 77
    data = source / "data"
    human, robot, pair = work / "human", work / "robot", work / "compare"
    run(capkit, "analyse", "--model", data / "models/upper_limb_7dof.yaml", "--posture", "reference", "--out", human)
    run(capkit, "analyse", "--model", data / "robots/panda.urdf", "--out", robot)
    run(capkit, "compare", "--human", data / "models/upper_limb_7dof.yaml", "--human-rotation", "1 0 0 0 0 -1 0 1 0",
        "--robot", data / "robots/panda.urdf", "--robot-q", "0 -0.785 0 -2.356 0 1.571 0.785",
        "--force", "0 0 40", "--out", pair)
    run(capkit, "view", human / "result.json", "--out", work / "human_again.html")
    check((work / "human_again.html").read_bytes() == (human / "view.html").read_bytes(),
          "capkit view writes the page capkit analyse wrote")
    if screenshots:
        screenshots.mkdir(parents=True, exist_ok=True)
    for name, directory in (("human", human), ("robot", robot), ("compare", pair)):
        check_page(directory / "view.html", directory / "result.json", name, screenshots)
    # The motion page of a sweep over the bundled reach motion.
    sweep = work / "reach.csv"
    if sweep.exists():
        sweep.unlink()
    run(capkit, "sweep", "--model", data / "models/upper_limb_7dof.yaml", "--postures",
        data / "datasets/upper_limb_7dof_reach.mot", "--threads", "2", "--out", sweep)
    run(capkit, "view", sweep, "--column", "force_max_+z_N", "--out", work / "reach.html")
    check_motion_page(work / "reach.html", sweep, "force_max_+z_N", screenshots)
    print(f"{passes} passed, {len(failures)} failed")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
