"""Two hosts on one machine for the fault tests (scripts/chaos --cut-network, tests/partition).

Host A is the caller's namespace, which should itself be private (`unshare --net --fork`, see
reexec_in_private_net), so the machine's own network is never touched; host B is a second
namespace joined to A by a veth pair, vA (ADDR_A) <-> vB (ADDR_B). Cutting vA down separates the
hosts; processes of host A still reach ADDR_A (a local address stays routable on a down link).
Every namespace disappears with the processes in it.
"""
import os
import shutil
import subprocess
import sys
import time

SKIP = 77  # ctest's SKIP_RETURN_CODE
ADDR_A, ADDR_B = "10.231.0.1", "10.231.0.2"


def unavailable():
    """Why two hosts cannot be made here, or None."""
    if os.geteuid() != 0:
        return "it needs root (CAP_NET_ADMIN) to create network namespaces and veth pairs"
    for tool in ("ip", "unshare", "nsenter"):
        if shutil.which(tool) is None:
            return f"'{tool}' is not installed (iproute2 / util-linux)"
    probe = subprocess.run(["unshare", "--net", "--", "ip", "link", "add", "p0", "type", "veth", "peer", "name", "p1"],
                           capture_output=True, text=True)
    if probe.returncode != 0:
        return f"cannot create a namespace with a veth pair: {probe.stderr.strip()}"
    return None


def reexec_in_private_net(script, args):
    """Runs `script --inner args...` as host A, in a private namespace; returns its exit code."""
    cmd = ["unshare", "--net", "--fork", "--kill-child", "--", sys.executable, os.path.abspath(script), "--inner", *args]
    return subprocess.run(cmd).returncode


def ip(*a, netns_pid=None):
    cmd = (["nsenter", "-t", str(netns_pid), "-n"] if netns_pid else []) + ["ip", *a]
    subprocess.run(cmd, check=True)


def make_host_b(spawn):
    """Host B and the link to it; `spawn(cmd)` starts a process and returns its Popen (the caller
    kills it at the end). Returns host B's pid, for in_host_b."""
    host_b = spawn(["unshare", "--net", "--", "sleep", "86400"])
    for _ in range(250):
        if os.readlink(f"/proc/{host_b.pid}/ns/net") != os.readlink("/proc/self/ns/net"):
            break
        time.sleep(0.02)
    ip("link", "set", "lo", "up")
    ip("link", "add", "vA", "type", "veth", "peer", "name", "vB", "netns", str(host_b.pid))
    ip("addr", "add", f"{ADDR_A}/24", "dev", "vA")
    ip("link", "set", "vA", "up")
    ip("link", "set", "lo", "up", netns_pid=host_b.pid)
    ip("addr", "add", f"{ADDR_B}/24", "dev", "vB", netns_pid=host_b.pid)
    ip("link", "set", "vB", "up", netns_pid=host_b.pid)
    subprocess.run(["nsenter", "-t", str(host_b.pid), "-n", "ping", "-c", "1", "-W", "2", ADDR_A],
                   check=False, capture_output=True)
    return host_b.pid


def in_host_b(host_b_pid, cmd):
    """`cmd` as run on host B."""
    return ["nsenter", "-t", str(host_b_pid), "-n", *cmd]


def set_link(up):
    ip("link", "set", "vA", "up" if up else "down")
