#!/usr/bin/python3
"""A complete isee.sim/1 simulator in Python: the starting point for bringing your own environment.

It binds a ZeroMQ ROUTER socket, answers every request the protocol defines (Hello, Reset, Step,
Close) with every error reply the specification lists, and delegates the physics to world.py.
Normative text: docs/protocols/sim.md; schema: proto/sim.proto.

    /usr/bin/python3 examples/python_sim/sim.py --bind 'tcp://127.0.0.1:*'

The first stdout line is "endpoint <bound endpoint>" so launchers can bind port * (any free port).
Logs go to stderr. SIGINT/SIGTERM stop the server (exit status 0).
"""

import argparse
import atexit
import importlib
import logging
import math
import os
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import zmq

import world

PROTOCOL = "isee.sim"
MAJOR = 1
MINOR = 0
HERE = os.path.dirname(os.path.abspath(__file__))
DEFAULT_PROTO = os.path.join(HERE, "..", "..", "proto", "sim.proto")

log = logging.getLogger("python-sim")


def load_schema(pb2_dir, proto_path):
    """Imports sim_pb2 from `pb2_dir`, or generates it with protoc into a temporary directory.

    The generated module is never committed: it belongs to the protoc of the machine it runs on.
    """
    if pb2_dir is None:
        proto_path = os.path.abspath(proto_path)
        if not os.path.isfile(proto_path):
            sys.exit(f"error: schema {proto_path} not found (give --proto or --pb2-dir)")
        pb2_dir = tempfile.mkdtemp(prefix="isee-sim-pb2-")
        atexit.register(shutil.rmtree, pb2_dir, ignore_errors=True)
        command = ["protoc", f"--python_out={pb2_dir}", "-I", os.path.dirname(proto_path), proto_path]
        try:
            subprocess.run(command, check=True)
        except (OSError, subprocess.CalledProcessError) as e:
            sys.exit(f"error: cannot generate the protobuf module ({' '.join(command)}): {e}")
    if not os.path.isfile(os.path.join(pb2_dir, "sim_pb2.py")):
        sys.exit(f"error: {pb2_dir} holds no sim_pb2.py (protoc --python_out={pb2_dir} -I proto proto/sim.proto)")
    sys.path.insert(0, pb2_dir)
    return importlib.import_module("sim_pb2")


class CommandError(Exception):
    """Refuses one command (Result.error) or, at request level, the whole request (Reply.error)."""

    def __init__(self, code, text, episode_id=0, step=0):
        super().__init__(text)
        self.code, self.text, self.episode_id, self.step = code, text, episode_id, step


class Session:
    """What belongs to one connection (one ROUTER routing id): the Hello state and the episodes."""

    def __init__(self):
        self.greeted = False
        self.episodes = {}  # episode_id -> world.Episode
        self.last_seen = time.monotonic()


class Simulator:
    """The transport-free protocol logic: one serialised Request in, one serialised Reply out."""

    def __init__(self, pb, max_episodes, max_commands):
        self.pb = pb
        self.max_episodes = max_episodes
        self.max_commands = max_commands
        self.sessions = {}  # routing id -> Session

    # ---- Welcome ------------------------------------------------------------------------------

    def _fill_channels(self, repeated, channels, motors=False):
        for name, low, high, unit in channels:
            c = repeated.add(name=name, min=low, max=high, unit=unit)
            if motors:
                c.min_rad, c.max_rad = world.MIN_RAD, world.MAX_RAD

    def _welcome(self, welcome):
        welcome.protocol, welcome.major, welcome.minor = PROTOCOL, MAJOR, MINOR
        welcome.server = "python-sim 1.0"
        robot = welcome.robot
        robot.robot, robot.mass_kg, robot.control_period_s = world.ROBOT_NAME, world.MASS_KG, world.CONTROL_PERIOD_S
        self._fill_channels(robot.sensors, world.SENSORS)
        self._fill_channels(robot.motors, world.MOTORS, motors=True)
        self._fill_channels(robot.observables, world.OBSERVABLES)
        welcome.max_episodes, welcome.max_commands = self.max_episodes, self.max_commands

    # ---- Requests -----------------------------------------------------------------------------

    def handle(self, key, payload):
        pb = self.pb
        session = self.sessions.setdefault(key, Session())
        session.last_seen = time.monotonic()
        reply = pb.Reply()
        try:
            request = pb.Request.FromString(payload)
        except Exception:  # DecodeError, or anything else a hostile payload provokes in the parser
            return self._refuse(reply, pb.MALFORMED, f"payload of {len(payload)} bytes is not an isee.sim Request")
        reply.request_id = request.request_id
        if request.HasField("hello"):
            if len(request.commands) > 0:
                return self._refuse(reply, pb.MALFORMED, "a Hello request must carry no commands")
            hello = request.hello
            if hello.protocol != PROTOCOL:
                return self._refuse(reply, pb.VERSION_MISMATCH, f"protocol '{hello.protocol}' is not '{PROTOCOL}'")
            if hello.major != MAJOR:
                return self._refuse(reply, pb.VERSION_MISMATCH,
                                    f"{PROTOCOL} major version {hello.major} is not supported "
                                    f"(this simulator speaks {MAJOR}.{MINOR})")
            session.greeted = True  # any minor is accepted: minors only add optional fields
            self._welcome(reply.welcome)
            return reply.SerializeToString()
        if not session.greeted:
            return self._refuse(reply, pb.NO_HELLO, "the first request of a connection must be a Hello")
        if len(request.commands) > self.max_commands:
            return self._refuse(reply, pb.TOO_MANY_COMMANDS,
                                f"request has {len(request.commands)} commands, the limit is {self.max_commands}")
        # One Result per command, in request order; commands run one after the other.
        for index, command in enumerate(request.commands):
            result = reply.results.add()
            try:
                self._execute(session, index, command, result.observation)
            except CommandError as e:
                result.Clear()
                result.error.code, result.error.text = e.code, e.text
                result.error.episode_id, result.error.step = e.episode_id, e.step
        return reply.SerializeToString()

    def _refuse(self, reply, code, text):
        reply.error.code, reply.error.text = code, text
        return reply.SerializeToString()

    def _execute(self, session, index, command, obs):
        kind = command.WhichOneof("command")
        if kind == "reset":
            self._reset(session, command.reset, obs)
        elif kind == "step":
            self._step(session, command.step, obs)
        elif kind == "close":
            self._close(session, command.close, obs)
        else:
            raise CommandError(self.pb.MALFORMED, f"command #{index} is empty")

    def _reset(self, session, reset, obs):
        pb = self.pb
        eid = reset.episode_id
        if eid not in session.episodes and len(session.episodes) >= self.max_episodes:
            raise CommandError(pb.TOO_MANY_EPISODES,
                               f"{len(session.episodes)} episodes are open on this connection, "
                               f"the limit is {self.max_episodes}", eid)
        try:
            settings = self._settings(reset)
        except world.ParameterError as e:
            session.episodes.pop(eid, None)  # a refused Reset leaves the id closed
            raise CommandError(getattr(pb, e.code), f"reset of episode {eid} refused: {e}", eid) from None
        session.episodes[eid] = world.Episode(settings)  # a new id, or a restart of an open one
        self._observe(session.episodes[eid], eid, obs)

    def _settings(self, reset):
        pb = self.pb
        env = reset.environment
        if env.terrain == pb.Environment.BARRIERS:
            raise world.ParameterError("BAD_PARAMETER", "environment.terrain = BARRIERS: this world is a flat rail")
        if env.terrain not in (pb.Environment.TERRAIN_UNSPECIFIED, pb.Environment.FLAT):
            raise world.ParameterError("BAD_PARAMETER", f"environment.terrain = {env.terrain} is unknown")
        for field in ("barrier_height_m", "barrier_depth_m", "barrier_spacing_m", "barrier_first_x_m"):
            if env.HasField(field) and not math.isfinite(getattr(env, field)):  # unused, but must be sane
                raise world.ParameterError("NON_FINITE", f"environment.{field} is not finite")
        randomization = {f: getattr(reset.randomization, f) for f in world.RANDOMIZATION_LIMITS}
        # contact_sensors is accepted and ignored: this world has no contacts.
        return world.EpisodeSettings(
            seed=reset.seed, max_steps=reset.max_steps, randomization=randomization,
            sensor_noise=reset.sensor_noise if reset.HasField("sensor_noise") else None,
            substeps=reset.substeps if reset.HasField("substeps") else None)

    def _step(self, session, step, obs):
        pb = self.pb
        eid, n = step.episode_id, step.step
        episode = session.episodes.get(eid)
        if episode is None:
            raise CommandError(pb.UNKNOWN_EPISODE, f"episode {eid} is not open on this connection", eid, n)
        if len(step.motors) != len(world.MOTORS):
            raise CommandError(pb.BAD_MOTOR_COUNT, f"step has {len(step.motors)} motor values, robot "
                               f"'{world.ROBOT_NAME}' has {len(world.MOTORS)} motors", eid, n)
        for (name, *_), value in zip(world.MOTORS, step.motors):
            if not math.isfinite(value):
                raise CommandError(pb.NON_FINITE, f"motor '{name}' value {value} is not finite", eid, n)
        if n + 1 == episode.step:  # a retransmission: answer the current observation, step nothing
            return self._observe(episode, eid, obs)
        if n != episode.step:
            raise CommandError(pb.STEP_MISMATCH,
                               f"step {n} for episode {eid} whose current step is {episode.step}", eid, n)
        if episode.done:
            raise CommandError(pb.EPISODE_DONE, f"episode {eid} is done at step {episode.step}", eid, n)
        try:
            episode.advance(list(step.motors))
        except Exception as e:  # a fault in the world drops that one episode (INTERNAL)
            del session.episodes[eid]
            log.exception("episode %d failed", eid)
            raise CommandError(pb.INTERNAL, f"episode {eid} failed at step {n} and was dropped: {e}", eid, n) from None
        self._observe(episode, eid, obs)

    def _close(self, session, close, obs):
        eid = close.episode_id
        episode = session.episodes.pop(eid, None)
        if episode is None:
            raise CommandError(self.pb.UNKNOWN_EPISODE, f"episode {eid} is not open on this connection", eid)
        obs.episode_id, obs.step, obs.t = eid, episode.step, episode.t
        obs.done, obs.status = True, self.pb.CLOSED

    def _observe(self, episode, eid, obs):
        sensors, observables, status = episode.observe()
        obs.episode_id, obs.step, obs.t = eid, episode.step, episode.t
        obs.sensors.extend(sensors)
        obs.observables.extend(observables)
        obs.done, obs.status = episode.done, getattr(self.pb, status)

    def reap_idle(self, idle_timeout_s):
        """Forgets connections silent for longer than the timeout (sim.md 2: SHOULD)."""
        now = time.monotonic()
        for key in [k for k, s in self.sessions.items() if now - s.last_seen > idle_timeout_s]:
            del self.sessions[key]
            log.info("dropped an idle connection")


def split_frames(frames):
    """ROUTER frames -> (envelope to send back, payload or None when the layout is wrong).

    A DEALER sends [id][payload]; a REQ sends [id][empty][payload] and must get its envelope back.
    """
    if len(frames) == 2:
        return frames[:1], frames[1]
    if len(frames) == 3 and frames[1] == b"":
        return frames[:2], frames[2]
    return frames[:1], None


def serve(args):
    pb = load_schema(args.pb2_dir, args.proto)
    simulator = Simulator(pb, args.max_episodes, args.max_commands)
    context = zmq.Context()
    router = context.socket(zmq.ROUTER)
    router.setsockopt(zmq.LINGER, 0)
    router.setsockopt(zmq.MAXMSGSIZE, args.max_message_bytes)  # larger messages drop the connection
    router.setsockopt(zmq.ROUTER_MANDATORY, 1)  # a reply to a vanished client raises instead of vanishing
    try:
        router.bind(args.bind)
    except zmq.ZMQError as e:
        sys.exit(f"error: cannot bind '{args.bind}': {e}")
    endpoint = router.getsockopt_string(zmq.LAST_ENDPOINT)
    print(f"endpoint {endpoint}", flush=True)
    log.info("serving %s on %s", world.ROBOT_NAME, endpoint)

    stopping = []
    for sig in (signal.SIGINT, signal.SIGTERM):
        signal.signal(sig, lambda *_: stopping.append(True))
    last_reap = time.monotonic()
    while not stopping:
        try:
            if not router.poll(100):
                continue
            frames = router.recv_multipart()
        except zmq.ZMQError as e:
            if e.errno == zmq.EINTR:
                continue  # a signal: the loop condition sees it
            raise
        if len(frames) < 2:
            continue  # nothing to answer to
        envelope, payload = split_frames(frames)
        if payload is None:
            log.warning("request with %d frames refused", len(frames))
            payload = b"\xff\xff\xff"  # not a Request: answered as MALFORMED
        reply = simulator.handle(frames[0], payload)
        try:
            router.send_multipart(envelope + [reply])
        except zmq.ZMQError as e:
            log.debug("reply dropped: %s", e)
        if time.monotonic() - last_reap > 10.0:
            simulator.reap_idle(args.idle_timeout_s)
            last_reap = time.monotonic()
    router.close()
    context.term()
    log.info("stopped")
    return 0


def main():
    parser = argparse.ArgumentParser(description="Example isee.sim/1 simulator: a crank-driven point mass on a rail")
    parser.add_argument("--bind", default="tcp://127.0.0.1:5556",
                        help="endpoint to bind: tcp://HOST:PORT, tcp://HOST:* (any free port) or ipc://PATH")
    parser.add_argument("--pb2-dir", help="directory holding sim_pb2.py (default: generate it with protoc at startup)")
    parser.add_argument("--proto", default=DEFAULT_PROTO, help="sim.proto to generate from (default: %(default)s)")
    parser.add_argument("--max-episodes", type=int, default=64, help="open episodes per connection")
    parser.add_argument("--max-commands", type=int, default=256, help="commands per request")
    parser.add_argument("--max-message-bytes", type=int, default=64 << 20, help="largest accepted request")
    parser.add_argument("--idle-timeout-s", type=float, default=600.0, help="forget silent connections after this")
    parser.add_argument("--log-level", default="info", choices=["debug", "info", "warning", "error"])
    args = parser.parse_args()
    for name, value in (("--max-episodes", args.max_episodes), ("--max-commands", args.max_commands),
                        ("--max-message-bytes", args.max_message_bytes), ("--idle-timeout-s", args.idle_timeout_s)):
        if value <= 0:
            parser.error(f"{name} must be positive, got {value}")
    logging.basicConfig(stream=sys.stderr, level=args.log_level.upper(),
                        format="%(asctime)s %(levelname)s [python-sim] %(message)s")
    return serve(args)


if __name__ == "__main__":
    sys.exit(main())
