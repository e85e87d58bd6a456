#!/usr/bin/env python3
"""How long the viewer pages take to load in headless Chromium, and how large they are (a
measurement, not a test: docs/pictures.md gives the figures).

  viewer_page_load.py CAPKIT SOURCE_DIR WORK_DIR [--runs N] [PAGE.html ...]

Writes with CAPKIT the pages of the 7-DOF arm at its reference posture and of the panda robot (or
takes the PAGE.html files given), opens each N times (default 7) in a fresh tab of one headless
Chromium (tests/apps/browser.py) and prints, per page, its size and the median and smallest of
  ready: from the navigation's start to the first frame drawn (the page's capkitView.readyAt),
  load:  to the load event's end (performance's navigation entry).
The first opening warms the browser's caches and is not counted.
"""
import pathlib
import statistics
import subprocess
import sys

sys.path.insert(0, str(pathlib.Path(__file__).resolve().parent.parent / "apps"))
import browser  # noqa: E402


def main(argv):
    args, runs = list(argv[1:]), 7
    if "--runs" in args:
        at = args.index("--runs")
        runs = int(args[at + 1])
        del args[at:at + 2]
    if len(args) < 3:
        print(__doc__)
        return 2
    capkit, source, work = pathlib.Path(args[0]), pathlib.Path(args[1]), pathlib.Path(args[2])
    pages = [pathlib.Path(p) for p in args[3:]]
    if not pages:
        for name, model in (("upper_limb_7dof", "data/models/upper_limb_7dof.yaml"), ("panda", "data/robots/panda.urdf")):
            out = work / name
            extra = ["--posture", "reference"] if model.endswith(".yaml") else []
            subprocess.run([str(capkit), "analyse", "--model", str(source / model), *extra, "--out", str(out)],
                           check=True, capture_output=True)
            pages.append(out / "view.html")
    with browser.Browser() as b:
        for page_path in pages:
            ready, load = [], []
            for k in range(runs + 1):
                page = b.open(page_path.resolve().as_uri(), "window.capkitView && capkitView.ready")
                page.wait_for("performance.getEntriesByType('navigation')[0].loadEventEnd > 0")
                if k > 0:
                    ready.append(page.evaluate("capkitView.readyAt"))
                    load.append(page.evaluate("performance.getEntriesByType('navigation')[0].loadEventEnd"))
                b.close(page)
            size = page_path.stat().st_size
            print(f"{page_path}: {size / 1e6:.2f} MB; ready median {statistics.median(ready):.0f} ms "
                  f"(min {min(ready):.0f}), load median {statistics.median(load):.0f} ms (min {min(load):.0f}); "
                  f"{runs} runs")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
