#!/usr/bin/env python3
"""Network partition between two hosts on one machine (Linux network namespaces and a veth pair).

Host A (a private namespace made with `unshare --net`) runs evosun and the worker "near"; host B (a
second namespace) runs the worker "far", each worker with its simulator in process. While far
evaluates a batch, it is paused (SIGSTOP) and the link cut (ip link set down); once the server has
declared far dead and near has finished far's reissued tasks (near starts the next generation), the
link heals and far resumes, so its results come late, for a generation already closed, on any
machine. Checked:
  - far is declared dead no earlier than its heartbeat liveness (heartbeat_ms x liveness) allows,
    and in time (a generous deadline: how soon is a matter of load);
  - its leased tasks are reissued (to near);
  - after healing, far's late results are dropped and counted (stale), never counted twice: the
    ledger accepts exactly one result per task of the run;
  - far rejoins (a Hello after healing, on its surviving connection or a new one);
  - the run's statistics equal those of an undisturbed (inline) run of the same experiment and seed.
Without root, `ip` or `unshare --net` it prints why and exits 77 (ctest: skipped). Everything it
starts lives in namespaces that disappear with its processes; a finally block kills them all.
"""
import argparse
import json
import os
import re
import shutil
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time
from datetime import datetime

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import isee_netns  # noqa: E402  (the two hosts, shared with scripts/chaos --cut-network)
from isee_netns import ADDR_A, SKIP  # noqa: E402

# Tighter than the default (1000 ms x 3) to keep the test short, loose enough for a loaded 2-core
# machine (a worker does not heartbeat while its simulator builds a batch of episodes).
HEARTBEAT_MS = 500
LIVENESS = 3
PORT = 5600
# The smallest batch of far's that the test pauses (4 tasks of 3000 ticks: over half a second
# to act in while it runs, on an idle machine).
MIN_FAR_BATCH = 4


def skip(why):
    print(f"SKIPPED: the partition test cannot run here: {why}", flush=True)
    sys.exit(SKIP)


def preflight():
    why = isee_netns.unavailable()
    if why:
        skip(why)


def write_experiment(path, src, generations):
    nets = os.path.join(src, "experiments", "networks")
    with open(path, "w") as f:
        f.write(f"""robot: aibo
seed: 5
workers: 2
budget: {{generations: {generations}}}
evaluation: {{steps: 3000, fitness: [{{kind: signed_square_sum, channel: x}}]}}
populations:
  - {{name: legs, start: {nets}/leg-empty.json, params: {{target_size: 12, min_size: 2, max_size: 30, p_weight: 0.5, sigma_weight: 0.5}}}}
  - {{name: cpg, start: {nets}/cpg-so2.json, params: {{freeze: full, target_size: 1, min_size: 1, max_size: 2}}}}
blueprint:
  - {{population: legs, instance: rf, substitutions: {{leg: rf}}}}
  - {{population: legs, instance: rh, substitutions: {{leg: rh}}}}
  - {{population: legs, instance: lh, substitutions: {{leg: lh}}}}
  - {{population: legs, instance: lf, substitutions: {{leg: lf}}}}
  - {{population: cpg, instance: cpg}}
""")


def stats(isee, run_dir):
    out = subprocess.run([isee, "stats", run_dir, "--json"], check=True, capture_output=True, text=True).stdout
    return json.loads(out)["generations"]


def log_time(line):
    # spdlog pattern of common/app.cpp: 2026-12-13T17:51:21.123 debug [evosun] ...
    return datetime.strptime(line.split(" ", 1)[0], "%Y-%m-%dT%H:%M:%S.%f").timestamp()


class Failure(Exception):
    pass


def wait_for(find, proc, timeout, what):
    """What `find()` returns once it returns something, looking every 20 ms; a Failure naming
    `what` if `proc` (evosun) exits first or `timeout` seconds pass."""
    deadline = time.time() + timeout
    while True:
        found = find()
        if found:
            return found
        if proc.poll() is not None or time.time() > deadline:
            raise Failure(what)
        time.sleep(0.02)


def check(cond, what):
    if not cond:
        raise Failure(what)
    print(f"ok: {what}", flush=True)


def inner(args):
    """Runs inside `unshare --net --fork`: this namespace is host A."""
    bins, src = args.bin_dir, args.source_dir
    evosun, hinton, isee = (os.path.join(bins, b) for b in ("evosun", "hinton", "isee"))
    work = tempfile.mkdtemp(prefix="isee-partition-")
    procs = []

    def spawn(cmd, log):
        p = subprocess.Popen(cmd, stdout=subprocess.PIPE if log is None else open(log, "w"),
                             stderr=subprocess.STDOUT if log is None else subprocess.STDOUT, start_new_session=True)
        procs.append(p)
        return p

    try:
        exp = os.path.join(work, "exp.yaml")
        write_experiment(exp, src, args.generations)

        # The undisturbed reference: the same experiment and seed evaluated in process.
        ref = os.path.join(work, "ref")
        subprocess.run([isee, "run", exp, "--run-dir", ref, "--inline", "--workers", "2", "--log-level", "warn"],
                       check=True)

        # Host B and the link A <-> B.
        host_b = isee_netns.make_host_b(lambda cmd: spawn(cmd, os.devnull))

        run_dir = os.path.join(work, "run")
        server_log = os.path.join(work, "evosun.log")
        server = spawn([evosun, "--config", exp, "--run-dir", run_dir, "--bind", f"tcp://{ADDR_A}:{PORT}",
                        "--heartbeat-ms", str(HEARTBEAT_MS), "--liveness", str(LIVENESS), "--log-level", "debug"],
                       server_log)
        endpoint = f"tcp://{ADDR_A}:{PORT}"
        # far holds most of a generation (capacity 16 against 4), so its batch outlasts the cut.
        near_log = os.path.join(work, "near.log")
        spawn([hinton, "worker", "--server", endpoint, "--id", "near", "--capacity", "4", "--threads", "1",
               "--log-level", "debug"], near_log)
        far_log = os.path.join(work, "far.log")
        far = spawn(isee_netns.in_host_b(host_b, [hinton, "worker", "--server", endpoint, "--id", "far",
                                                  "--capacity", "16", "--threads", "1", "--log-level", "debug"]),
                    far_log)

        # The race to force: far must still hold its results when the server declares it dead and
        # the link heals, or there are no late results to judge. Both sides judge silence by the
        # same clock (heartbeat x liveness), and how long far's batch takes is a matter of load,
        # so the test controls it: once far logs a batch of a generation after the first, far is
        # paused (SIGSTOP, mid-batch) and the link cut; far resumes only after the heal. It then
        # finishes the batch and sends its results on the connection that survived.
        def far_batch():
            for m in re.finditer(r"evaluating (\d+) task\(s\) of generation (\d+)", open(far_log).read()):
                if int(m.group(1)) >= MIN_FAR_BATCH and int(m.group(2)) >= 1:
                    return m
            return None
        batch = wait_for(far_batch, server, 180,
                         f"far evaluated no batch of {MIN_FAR_BATCH} or more tasks after generation 0 (see {far_log})")
        os.killpg(far.pid, signal.SIGSTOP)
        isee_netns.set_link(False)
        cut = time.time()
        print(f"far paused and the link cut while far evaluates {batch.group(1)} tasks of generation "
              f"{batch.group(2)}", flush=True)
        wait_for(lambda: "worker_left: far" in open(server_log).read(), server, 60,
                 f"evosun did not declare far dead (see {server_log})")
        # far's results must come late whatever the load: had far resumed while near still worked
        # through far's reissued tasks, far's results for the tasks near had not yet answered would
        # be accepted (rightly: each task counts once, from whoever answers first), and on a busy
        # host all of them were. So far stays paused until near evaluates the next generation: far's
        # generation is closed, and each of its results is stale. The run's later generations (it
        # needs at least two after far's) keep the server up while far finishes its batch.
        later = int(batch.group(2)) + 1
        if later > args.generations - 2:
            raise Failure(f"far's batch of generation {batch.group(2)} leaves fewer than two generations of "
                          f"the {args.generations} to run after it")
        wait_for(lambda: re.search(rf"evaluating \d+ task\(s\) of generation {later}\b", open(near_log).read()),
                 server, 180, f"near did not start generation {later} after far's death (see {near_log})")
        time.sleep(args.heal_after_dead_s)
        isee_netns.set_link(True)
        os.killpg(far.pid, signal.SIGCONT)
        healed = time.time()
        print(f"link healed after {healed - cut:.2f} s", flush=True)

        if server.wait(timeout=180) != 0:
            raise Failure("evosun failed (see " + server_log + ")")
        log = open(server_log).read().splitlines()

        for l in log:  # the membership timeline, for whoever reads a failure
            if re.search(r"worker_(left|join|rejoin)", l):
                print(f"  {log_time(l) - cut:+.3f} s  {l.split('] ', 1)[-1]}", flush=True)
        liveness_s = HEARTBEAT_MS * LIVENESS / 1000
        dead = [l for l in log if "worker_left: far: silent for" in l and log_time(l) > cut]
        check(len(dead) >= 1, "far is declared dead")
        dead_after = log_time(dead[0]) - cut
        print(f"far declared dead {dead_after:.3f} s after the cut (liveness {liveness_s:.1f} s)", flush=True)
        # Its last heartbeat came up to one interval before the cut, so the protocol forbids a
        # verdict earlier than liveness - one heartbeat. How soon after that the server notices is
        # a matter of load (it looks every 100 ms when it gets the CPU): the bound above is a
        # generous deadline, not a timing claim (the measured delay is printed).
        check(dead_after >= liveness_s - HEARTBEAT_MS / 1000 - 0.05,
              f"far is declared dead no earlier than its heartbeat liveness allows ({dead_after:.3f} s)")
        check(dead_after <= liveness_s + 10, f"far is declared dead in time ({dead_after:.3f} s after the cut)")
        reissued = [l for l in log if "task_reissued" in l and "of worker far" in l]
        check(len(reissued) >= 1, f"far's tasks are reissued ({len(reissued)})")
        # Declared dead, far was forgotten: its Hello after healing is a join again.
        rejoin = [l for l in log if re.search(r"worker_(re)?join: far", l) and log_time(l) > healed - 0.05]
        check(len(rejoin) >= 1, "far rejoins after healing")
        ledger = [l for l in log if "ledger:" in l]
        check(len(ledger) == 1, "evosun reports its ledger")
        n = {k: int(v) for v, k in re.findall(r"(\d+) (results|duplicates|stale|reissued|worker deaths)", ledger[0])}
        with sqlite3.connect(os.path.join(run_dir, "run.db")) as c:
            tasks = c.execute("SELECT sum(evaluations) FROM generations").fetchone()[0]
        print(f"{ledger[0].split('ledger: ', 1)[1]}; the run had {tasks} tasks", flush=True)
        check(n["results"] == tasks, "every task's result is counted exactly once")
        check(n["stale"] >= 1, "far's late results are dropped and counted as stale")
        check(n["worker deaths"] >= 1, "the ledger counts far's death")
        check(stats(isee, run_dir) == stats(isee, ref), "the statistics equal the undisturbed run's")
        return 0
    except Failure as e:
        print(f"FAILED: {e}; logs in {work}", flush=True)
        work = None  # keep the logs
        return 1
    finally:
        for p in procs:
            try:
                os.killpg(p.pid, signal.SIGKILL)
            except ProcessLookupError:
                pass
            p.wait()
        if work:
            shutil.rmtree(work, ignore_errors=True)


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--bin-dir", required=True)
    ap.add_argument("--source-dir", required=True)
    ap.add_argument("--generations", type=int, default=5)
    ap.add_argument("--heal-after-dead-s", type=float, default=0.1,
                    help="how long the link stays down after far is declared dead")
    ap.add_argument("--inner", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()
    for b in ("evosun", "hinton", "isee"):
        if not os.access(os.path.join(args.bin_dir, b), os.X_OK):
            print(f"FAILED: {b} is not built in {args.bin_dir}")
            return 1
    if args.inner:
        return inner(args)
    preflight()
    # Host A is a private namespace too: the machine's own network is never touched, and every
    # namespace disappears with the processes in it.
    return isee_netns.reexec_in_private_net(__file__, [
        "--bin-dir", args.bin_dir, "--source-dir", args.source_dir, "--generations", str(args.generations),
        "--heal-after-dead-s", str(args.heal_after_dead_s)])


if __name__ == "__main__":
    sys.exit(main())
