#!/usr/bin/python3
"""isee dashboard in a real browser while a CURVE-secured farm runs: the page shows the workers and the
ledger, its generation and curves grow while the run goes on, /api/state answers JSON, and
/replay serves the current best's replay. Stops the run and the dashboard cleanly. Also writes
docs/viewing-dashboard.png when --shots is given.

Usage: dashboard_test.py --bin-dir BUILD/bin --source-dir SRC [--shots DIR]"""
import json
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import urllib.request

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import browser  # noqa: E402
from browser import check  # noqa: E402



def wait_line(path, pattern, proc, timeout, what):
    """The first match of `pattern` in the file `path` (a child's log), waiting for it."""
    deadline = time.monotonic() + timeout
    while time.monotonic() < deadline:
        with open(path, errors="replace") as f:
            m = re.search(pattern, f.read())
        if m:
            return m
        if proc.poll() is not None:
            raise AssertionError("%s: the process exited (%s) first; its log:\n%s" % (what, proc.returncode, open(path).read()))
        time.sleep(0.05)
    raise AssertionError("%s: not within %d s; log:\n%s" % (what, timeout, open(path).read()))


def get(url):
    with urllib.request.urlopen(url, timeout=30) as r:
        return r.status, r.read().decode()


def main():
    a = browser.test_args(__doc__)
    isee = os.path.join(a.bin_dir, "isee")
    work = tempfile.mkdtemp(prefix="isee-browser-dashboard-")
    procs = []
    try:
        run_log = os.path.join(work, "run.log")
        # A secured farm (CURVE everywhere): the dashboard must use the operator's keys, as the
        # run's log line tells it to.
        run = subprocess.Popen([isee, "run", os.path.join(a.source_dir, "experiments/demo.yaml"), "--run-dir",
                                os.path.join(work, "run"), "--workers", "2", "--keys", os.path.join(work, "keys")],
                               stdout=subprocess.DEVNULL, stderr=open(run_log, "w"))
        procs.append(run)
        live = wait_line(run_log, r"watch it live: isee dashboard (--server .*?) \(then open", run, 120, "the run's control endpoint")
        flags = live.group(1).split()
        check("--server-key" in flags and "--curve-secret" in flags, "the log line lacks the operator's keys: %s" % flags)
        dash_log = os.path.join(work, "dashboard.log")
        dash = subprocess.Popen([isee, "dashboard"] + flags + ["--http", "127.0.0.1:0", "--poll-ms", "300"],
                                stdout=open(dash_log, "w"), stderr=subprocess.STDOUT)
        procs.append(dash)
        url = wait_line(dash_log, r"dashboard (http://127\.0\.0\.1:\d+/)", dash, 60, "the dashboard's address").group(1)

        driver = browser.open_browser(height=1000)
        try:
            browser.load(driver, url, timeout=120)
            check(browser.errors(driver) == "", "script errors: %s" % browser.errors(driver))
            first = browser.wait_for(driver, "return document.body.dataset.generation;", timeout=120,
                                     what="a generation on the page")
            points = lambda d: d.execute_script("var s = window.IseeDashboard.summary(); return s['fitness:fore_leg'] ? s['fitness:fore_leg'].points : 0;")
            before = points(driver)
            browser.wait_for(driver, lambda d: int(d.execute_script("return document.body.dataset.generation;")) > int(first) + 1
                             and points(d) > before, timeout=180, what="the page to show later generations and longer curves")
            workers = driver.execute_script("return window.IseeDashboard.state.status.workers;")
            check(len(workers) == 2, "the page knows %d workers, the farm has 2" % len(workers))
            for w in workers:
                check(w["state"] in ("busy", "idle") and "tasks_per_s" in w and w["host"], "worker row: %s" % w)
            browser.wait_for(driver, "return window.IseeDashboard.state.status.workers.some(w => w.tasks_per_s > 0);",
                             timeout=120, what="a worker's tasks/s above 0")
            table = driver.execute_script("return document.getElementById('live').innerText;")
            for needle in ("Workers", "Ledger", "tasks/s", "last heard", workers[0]["id"]):
                check(needle in table, "the live section lacks %r" % needle)
            status, text = get(url + "api/state")
            state = json.loads(text)
            check(status == 200 and state["status"]["generation"] >= int(first), "api/state: %s" % text[:300])
            status, text = get(url + "replay")
            check(status == 200 and 'id="isee-replay-data"' in text, "/replay: %s %s" % (status, text[:200]))
            if a.shots:
                os.makedirs(a.shots, exist_ok=True)
                shutil.copy(browser.screenshot(driver, os.path.join(work, "dash.png")), os.path.join(a.shots, "viewing-dashboard.png"))
            check(browser.errors(driver) == "", "script errors: %s" % browser.errors(driver))
            later = driver.execute_script("return document.body.dataset.generation;")
        finally:
            driver.quit()
        run.send_signal(signal.SIGINT)
        check(run.wait(timeout=120) == 0, "the run did not stop cleanly")
        dash.send_signal(signal.SIGTERM)
        check(dash.wait(timeout=60) == 0, "the dashboard did not stop cleanly")
        print("dashboard: generation %s -> %s on the page, 2 workers, /api/state and /replay answer" % (first, later))
    finally:
        for p in procs:
            if p.poll() is None:
                p.kill()
                p.wait()
        shutil.rmtree(work, ignore_errors=True)


if __name__ == "__main__":
    main()
