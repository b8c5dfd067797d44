#!/usr/bin/python3
"""isee replay in a real browser (headless Chromium, software WebGL): no script error; one scene
object per robot body; #isee-state at ?t=1 and ?t=4 holds the trunk position `hinton eval --trace`
recorded at those ticks (to 1e-6 m); screenshots at the two times differ and neither is blank;
playing advances the time. Also writes docs/viewing-replay.png when --shots is given.

Usage: replay_test.py --bin-dir BUILD/bin --source-dir SRC [--shots DIR]"""
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import browser  # noqa: E402
from browser import check  # noqa: E402



def trace_rows(path):
    with open(path, newline="") as f:
        return {int(r["step"]): r for r in csv.DictReader(f)}


def main():
    a = browser.test_args(__doc__)
    gait = os.path.join(a.source_dir, "examples/gaits/evolved.json")
    work = tempfile.mkdtemp(prefix="isee-browser-replay-")
    try:
        page = os.path.join(work, "walk.html")
        trace = os.path.join(work, "trace.csv")
        subprocess.run([os.path.join(a.bin_dir, "isee"), "replay", "--net", gait, "--seconds", "6", "--seed", "1",
                        "--out", page], check=True)
        subprocess.run([os.path.join(a.bin_dir, "hinton"), "eval", "--net", gait, "--steps", "750", "--seed", "1",
                        "--trace", trace], check=True, stdout=subprocess.DEVNULL)
        rows = trace_rows(trace)
        with open(page) as f:
            text = f.read()
        start = text.index('id="isee-replay-data">') + len('id="isee-replay-data">')
        data = json.loads(text[start:text.index("</script>", start)])
        bodies = len(data["bodies"])

        driver = browser.open_browser()
        try:
            shots = {}
            for t, tick in ((1, 125), (4, 500)):
                browser.load(driver, "file://%s?t=%d&view=side" % (page, t), timeout=120)
                check(browser.errors(driver) == "", "script errors at t=%d: %s" % (t, browser.errors(driver)))
                s = browser.wait_for(driver, lambda d: (lambda st: st if st and abs(st["t"] - t) < 1e-9 else None)(browser.state(d)),
                                     timeout=240, what="#isee-state at t=%d" % t)
                check(len(s["bodies"]) == bodies, "state has %d bodies, the robot %d" % (len(s["bodies"]), bodies))
                trunk = s["bodies"][0]
                check(trunk["name"] == "trunk", "first body is %r" % trunk["name"])
                row = rows[tick]
                for axis, value in zip("xyz", trunk["pos"]):
                    check(abs(value - float(row[axis])) <= 1e-6,
                          "t=%d: trunk %s %.9f in the page, %.9f in the trace" % (t, axis, value, float(row[axis])))
                count = driver.execute_script("return window.IseeReplay.scene_body_count();")
                check(count == bodies, "scene holds %s body objects, the robot has %d" % (count, bodies))
                shots[t] = browser.screenshot(driver, os.path.join(work, "t%d.png" % t))
                check(not browser.is_blank(shots[t]), "the screenshot at t=%d is blank" % t)
            diff = browser.differ(shots[1], shots[4])
            check(diff > 0.01, "screenshots at t=1 and t=4 differ in only %.4f of the pixels" % diff)

            # Playing moves time forward; pausing holds one recorded tick.
            driver.execute_script("window.IseeReplay.play();")
            browser.wait_for(driver, lambda d: browser.state(d)["t"] > 4.2, timeout=240, what="playback past t=4.2")
            driver.execute_script("window.IseeReplay.pause();")
            held = browser.state(driver)["t"]
            check(abs(held / data["control_period_s"] - round(held / data["control_period_s"])) < 1e-6,
                  "a paused frame is not a recorded tick: t=%r" % held)
            driver.execute_script("window.IseeReplay.seek(2.4);")  # 300 ticks
            browser.wait_for(driver, lambda d: abs(browser.state(d)["t"] - 300 * data["control_period_s"]) < 1e-9,
                             timeout=120, what="seek to 2.4 s")
            check(browser.errors(driver) == "", "script errors: %s" % browser.errors(driver))
            if a.shots:
                os.makedirs(a.shots, exist_ok=True)
                browser.load(driver, "file://%s?t=4&view=follow" % page, timeout=120)
                browser.wait_for(driver, lambda d: abs(browser.state(d)["t"] - 4) < 1e-9, timeout=240, what="t=4")
                shutil.copy(browser.screenshot(driver, os.path.join(work, "doc.png")), os.path.join(a.shots, "viewing-replay.png"))
        finally:
            driver.quit()
        print("replay: %d bodies, trunk at t=1 and t=4 equal to the trace, screenshots differ by %.3f" % (bodies, diff))
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
