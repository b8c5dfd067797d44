"""The world of the example simulator: a point mass on a rail, pulled by a spring whose anchor a
crank joint moves. Nothing here knows about ZeroMQ or protobuf: replace this file with your own
environment and keep sim.py.

    crank joint angle q  --(servo, first order, time constant SERVO_TAU_S)-->  follows the command
    spring anchor        a = CRANK_RADIUS_M * sin(q)
    point mass           m * dv/dt = k * (a - x) - c * v

One motor ("crank.cmd"), one sensor ("crank.angle"), observables x (m), v (m/s), t (s). The motor
and sensor are normalised to [-1, 1] the way isee.sim maps joints (docs/protocols/sim.md 3.2):
[-1, 0] maps linearly onto [MIN_RAD, 0] and [0, 1] onto [0, MAX_RAD].

Determinism: every random number of an episode comes from one random.Random seeded with the
Reset seed (Mersenne Twister, identical in every CPython process), drawn in a fixed order.
"""

import math
import random

ROBOT_NAME = "crank-slider"
CONTROL_PERIOD_S = 0.01  # one tick, 100 Hz
MIN_RAD = -1.2  # crank range (asymmetric on purpose: shows the two-sided joint mapping)
MAX_RAD = 0.8
CRANK_RADIUS_M = 0.5
SERVO_TAU_S = 0.05
MASS_KG = 1.0
SPRING_N_PER_M = 40.0
DAMPING_N_S_PER_M = 2.0
RAIL_HALF_LENGTH_M = 12.0  # leaving the rail is a fall (FELL)
DEFAULT_SENSOR_NOISE = 0.01  # sigma in normalised units
DEFAULT_SUBSTEPS = 10
MAX_SUBSTEPS = 1000

# (name, min, max, unit); the wire order of sensors, motors and observables.
SENSORS = [("crank.angle", -1.0, 1.0, "1")]
MOTORS = [("crank.cmd", -1.0, 1.0, "1")]
OBSERVABLES = [
    ("x", -RAIL_HALF_LENGTH_M, RAIL_HALF_LENGTH_M, "m"),
    ("v", -math.inf, math.inf, "m/s"),
    ("t", 0.0, math.inf, "s"),
]

# Reset.randomization fields and their largest accepted value (0 = off; see sim.proto).
RANDOMIZATION_LIMITS = {
    "body_mass": 0.9,  # scale of the mass
    "motor_strength": 0.9,  # scale of the spring stiffness
    "ground_friction": 0.9,  # scale of the damping
    "start_position_m": 10.0,  # offset of the start x
    "start_yaw_rad": math.pi,  # accepted for compatibility; a rail has no heading
    "start_joint_rad": 1.0,  # offset of the start crank angle
}


class ParameterError(ValueError):
    """A Reset field is out of range; `code` is "BAD_PARAMETER" or "NON_FINITE"."""

    def __init__(self, code, text):
        super().__init__(text)
        self.code = code


def joint_from_normalised(u):
    """Normalised command in [-1, 1] -> crank angle in [MIN_RAD, MAX_RAD] (two linear halves)."""
    return -u * MIN_RAD if u < 0.0 else u * MAX_RAD


def normalised_from_joint(q):
    """Crank angle -> normalised value, the inverse of joint_from_normalised."""
    return -q / MIN_RAD if q < 0.0 else q / MAX_RAD


def _check_range(field, value, low, high):
    if not math.isfinite(value):
        raise ParameterError("NON_FINITE", f"{field} is not finite")
    if not low <= value <= high:
        raise ParameterError("BAD_PARAMETER", f"{field} = {value} is outside [{low}, {high}]")


class EpisodeSettings:
    """The validated physics settings of one episode (from a Reset)."""

    def __init__(self, seed, max_steps, randomization, sensor_noise=None, substeps=None):
        for field, limit in RANDOMIZATION_LIMITS.items():
            _check_range(f"randomization.{field}", randomization.get(field, 0.0), 0.0, limit)
        if sensor_noise is not None:
            _check_range("sensor_noise", sensor_noise, 0.0, 1.0)
        if substeps is not None and not 1 <= substeps <= MAX_SUBSTEPS:
            raise ParameterError("BAD_PARAMETER", f"substeps = {substeps} is outside [1, {MAX_SUBSTEPS}]")
        self.seed = seed
        self.max_steps = max_steps
        self.randomization = dict(randomization)
        self.sensor_noise = DEFAULT_SENSOR_NOISE if sensor_noise is None else sensor_noise
        self.substeps = DEFAULT_SUBSTEPS if substeps is None else substeps


class Episode:
    """One running episode. `observe()` gives (sensors, observables, status) of the current step."""

    def __init__(self, settings):
        self.settings = settings
        self.step = 0
        rng = random.Random(settings.seed)
        self._rng = rng

        def scale(field):  # uniform in [1 - r, 1 + r]
            r = settings.randomization.get(field, 0.0)
            return 1.0 + rng.uniform(-r, r)

        def offset(field):  # uniform in [-r, r]
            r = settings.randomization.get(field, 0.0)
            return rng.uniform(-r, r)

        # Fixed draw order: changing it changes every seeded episode.
        self.mass = MASS_KG * scale("body_mass")
        self.spring = SPRING_N_PER_M * scale("motor_strength")
        self.damping = DAMPING_N_S_PER_M * scale("ground_friction")
        self.x = offset("start_position_m")
        self.q = min(max(offset("start_joint_rad"), MIN_RAD), MAX_RAD)
        self.v = 0.0
        self.status = "RUNNING"
        self._sensors = self._read_sensors()

    @property
    def t(self):
        return self.step * CONTROL_PERIOD_S

    @property
    def done(self):
        return self.status != "RUNNING"

    def _read_sensors(self):
        """Noisy, clamped normalised crank angle; one Gaussian draw per tick keeps the stream aligned."""
        noisy = normalised_from_joint(self.q) + self._rng.gauss(0.0, 1.0) * self.settings.sensor_noise
        return [min(max(noisy, -1.0), 1.0)]

    def advance(self, motors):
        """One control period with the given normalised motor vector (already checked finite)."""
        target = joint_from_normalised(min(max(motors[0], -1.0), 1.0))
        dt = CONTROL_PERIOD_S / self.settings.substeps
        for _ in range(self.settings.substeps):
            self.q += (target - self.q) * dt / SERVO_TAU_S
            anchor = CRANK_RADIUS_M * math.sin(self.q)
            accel = (self.spring * (anchor - self.x) - self.damping * self.v) / self.mass
            self.v += accel * dt  # semi-implicit Euler: velocity first, then position
            self.x += self.v * dt
        self.step += 1
        self._sensors = self._read_sensors()
        if not (math.isfinite(self.x) and math.isfinite(self.v)):
            self.status = "DIVERGED"
        elif abs(self.x) > RAIL_HALF_LENGTH_M:
            self.status = "FELL"
        elif self.settings.max_steps and self.step >= self.settings.max_steps:
            self.status = "STEP_LIMIT"

    def observe(self):
        return list(self._sensors), [self.x, self.v, self.t], self.status
