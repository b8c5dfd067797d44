#!/usr/bin/python3
"""isee report in a real browser: a short run's report shows every population's curves (one point
per generation), the throughput chart, the best controller's results and its embedded 3-D replay,
with no script error. Also writes docs/viewing-report.png when --shots is given.

Usage: report_test.py --bin-dir BUILD/bin --source-dir SRC [--shots DIR]"""
import os
import shutil
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import browser  # noqa: E402
from browser import check  # noqa: E402



def main():
    a = browser.test_args(__doc__)
    isee = os.path.join(a.bin_dir, "isee")
    work = tempfile.mkdtemp(prefix="isee-browser-report-")
    try:
        run = os.path.join(work, "run")
        subprocess.run([isee, "run", os.path.join(a.source_dir, "experiments/demo.yaml"), "--run-dir", run,
                        "--generations", "3", "--inline", "--workers", "2"], check=True)
        page = os.path.join(work, "report.html")
        subprocess.run([isee, "report", run, "--out", page, "--seconds", "4", "--robust", "1"], check=True)
        driver = browser.open_browser(height=1000)
        try:
            browser.load(driver, "file://" + page, timeout=120)
            browser.wait_for(driver, "return document.body.dataset.iseeReportReady === '1';", timeout=60, what="the report")
            check(browser.errors(driver) == "", "script errors: %s" % browser.errors(driver))
            summary = driver.execute_script("return window.IseeReport.summary();")
            for pop in ("fore_leg", "hind_leg", "cpg"):
                for kind in ("fitness", "size"):
                    key = "%s:%s" % (kind, pop)
                    check(key in summary, "no %s chart for population %s (charts: %s)" % (kind, pop, sorted(summary)))
                    check(summary[key]["points"] == 3, "%s has %s points, the run 3 generations" % (key, summary[key]["points"]))
            check(summary["throughput"]["points"] == 3, "throughput chart: %s" % summary["throughput"])
            text = driver.execute_script("return document.getElementById('best').innerText;")
            for needle in ("isee speed:", "isee gait:", "Generation 2"):
                check(needle in text, "the best controller's section lacks %r: %s" % (needle, text[:400]))
            cells = driver.execute_script("return document.querySelectorAll('#robust-map svg rect.cell').length;")
            check(cells == 7 * 5, "the robustness map has %s cells, not 7 strengths x 5 frictions" % cells)
            count = driver.execute_script("return window.IseeReplay.scene_body_count();")
            check(count == 9, "the embedded replay shows %s bodies, the Aibo has 9" % count)
            check(driver.execute_script("return document.querySelectorAll('#replay-section canvas').length;") >= 1,
                  "no canvas in the embedded replay")
            shot = browser.screenshot(driver, os.path.join(work, "report.png"))
            check(not browser.is_blank(shot), "the report screenshot is blank")
            if a.shots:
                os.makedirs(a.shots, exist_ok=True)
                shutil.copy(shot, os.path.join(a.shots, "viewing-report.png"))
        finally:
            driver.quit()
        print("report: %d charts, best section and embedded replay present" % len(summary))
    finally:
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
