"""Navigation: simulated GNSS and compass, and a Kalman filter estimating eta and nu.

Sensors (:class:`SensorSuite`) sample the *true* plant state at their own
rates and add white Gaussian noise (seeded; noise-free by default, see
:class:`SensorConfig`). The filter (:class:`NavigationFilter`) is a
Kalman filter on a kinematic constant-velocity model in {n} (the equations
of filterpy's ``KalmanFilter``, run per axis on floats; see the class):

    state  s = [N, E, psi, N_dot, E_dot, r]
    s_{k+1} = F s_k + w,   F = [[I, dt I], [0, I]],
    w ~ white acceleration (Q from filterpy's Q_discrete_white_noise per axis),
    GNSS    z = [N, E] + v_p,   compass  z = psi + v_psi.

The heading innovation is wrapped (the measurement is moved to within pi of
the prediction before the update) and the estimated heading is wrapped
after it. Body velocities are derived: ``nu = [R(psi)^T [N_dot, E_dot], r]``.
Guidance and DP use this estimate only; the closed-loop log keeps both the
estimate and the truth.
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from vessel_model import wrap_angle
from vessel_model.config import ConfigError

__all__ = ["SensorConfig", "SensorSuite", "NavigationFilter", "FilterConfig"]


@dataclass(frozen=True)
class SensorConfig:
    """Sensor rates and noise (the scenario's ``sensors:`` section).

    Attributes
    ----------
    gnss_rate_hz : float
        GNSS position fix rate [Hz].
    gnss_noise_std_m : float
        Standard deviation of each horizontal position component [m].
    compass_rate_hz : float
        Compass (heading) rate [Hz].
    compass_noise_std_deg : float
        Standard deviation of the heading [deg].
    """

    gnss_rate_hz: float = 5.0
    gnss_noise_std_m: float = 0.0
    compass_rate_hz: float = 10.0
    compass_noise_std_deg: float = 0.0

    def __post_init__(self):
        for name in ("gnss_rate_hz", "compass_rate_hz"):
            if not getattr(self, name) > 0:
                raise ConfigError(None, f"sensors.{name}", f"expected a positive rate, got {getattr(self, name)!r}")
        for name in ("gnss_noise_std_m", "compass_noise_std_deg"):
            if not getattr(self, name) >= 0:
                raise ConfigError(None, f"sensors.{name}", f"expected a number >= 0, got {getattr(self, name)!r}")


class SensorSuite:
    """GNSS + compass sampling the true state (pure core, seeded).

    ``step(t, dt, {"x": (6,)})`` returns ``{"gnss": (2,) or None,
    "compass": float or None}``: a sensor gives a sample at t = 0 and then
    every 1/rate seconds (on the first control step at or after its time).
    """

    def __init__(self, config: SensorConfig | None = None, seed: int = 0):
        self.config = config if config is not None else SensorConfig()
        self.rng = np.random.default_rng(seed)
        self._next_gnss = 0.0
        self._next_compass = 0.0
        self._sig_p = float(self.config.gnss_noise_std_m)
        self._sig_psi = math.radians(self.config.compass_noise_std_deg)
        self._period_gnss = 1.0 / self.config.gnss_rate_hz
        self._period_compass = 1.0 / self.config.compass_rate_hz

    def step(self, t: float, dt: float, inputs: dict) -> dict:
        x = inputs["x"]
        eps = 1e-9
        out = {"gnss": None, "compass": None}
        if t + eps >= self._next_gnss:
            p = np.array(x[:2], dtype=float)
            if self._sig_p > 0:
                p += self.rng.normal(0.0, self._sig_p, 2)
            out["gnss"] = p
            self._next_gnss += self._period_gnss
            if self._next_gnss <= t:      # a step longer than the period: catch up
                self._next_gnss = t + self._period_gnss
        if t + eps >= self._next_compass:
            psi = float(x[2])
            if self._sig_psi > 0:
                psi += float(self.rng.normal(0.0, self._sig_psi))
            out["compass"] = wrap_angle(psi)
            self._next_compass += self._period_compass
            if self._next_compass <= t:
                self._next_compass = t + self._period_compass
        return out


@dataclass(frozen=True)
class FilterConfig:
    """Process and measurement noise of :class:`NavigationFilter`.

    Attributes
    ----------
    accel_std_m_s2 : float
        White-acceleration process noise of N and E [m/s^2].
    yaw_accel_std_rad_s2 : float
        White angular-acceleration process noise of psi [rad/s^2].
    gnss_std_floor_m, compass_std_floor_deg : float
        Smallest measurement standard deviation assumed (noise-free sensors
        still need a positive R).
    """

    accel_std_m_s2: float = 0.15
    yaw_accel_std_rad_s2: float = 0.03
    gnss_std_floor_m: float = 0.01
    compass_std_floor_deg: float = 0.05


#: Initial covariance diagonal of :class:`NavigationFilter` (N, E, psi, N_dot, E_dot, r).
P0_DIAG = (100.0, 100.0, 10.0, 1.0, 1.0, 0.1)


class NavigationFilter:
    """Constant-velocity Kalman filter estimating eta and nu.

    Parameters
    ----------
    sensors : SensorConfig
        Gives the measurement noise R (with the floors of ``config``).
    config : FilterConfig, optional
    eta0 : array_like, shape (3,), optional
        Initial pose guess; by default the first measurements initialise it.

    Notes
    -----
    ``step(t, dt, {"gnss": (2,) | None, "compass": float | None})`` fuses
    the measurements present at ``t`` (predicting from the last fusion) and
    returns ``{"eta": (3,), "nu": (3,), "P_diag": (6,)}`` at ``t``.

    The six-state filter is three independent two-state filters: F, Q and H
    pair each of N, E, psi with its own rate only, R is diagonal and P starts
    diagonal, so P stays block-diagonal in the pairs (N, N_dot), (E, E_dot),
    (psi, r) and a GNSS + compass update is three scalar updates. The filter
    runs them on Python floats: the same equations as filterpy's
    ``KalmanFilter`` (``predict``: P = F P F' + Q; ``update``: K = P H' S^-1,
    Joseph form P = (I - K H) P (I - K H)' + K R K'), at a fifth of the cost
    per step; ``tests/test_guidance_navigation.py`` checks it against the
    six-state filterpy filter. :meth:`covariance` gives the full 6 x 6 P.
    """

    def __init__(self, sensors: SensorConfig | None = None, config: FilterConfig | None = None, eta0=None):
        self.sensors = sensors if sensors is not None else SensorConfig()
        self.config = config if config is not None else FilterConfig()
        c = self.config
        sp = max(self.sensors.gnss_noise_std_m, c.gnss_std_floor_m)
        spsi = math.radians(max(self.sensors.compass_noise_std_deg, c.compass_std_floor_deg))
        self.R_gnss = np.eye(2) * sp * sp
        self.R_compass = np.array([[spsi * spsi]])
        self._r = (sp * sp, sp * sp, spsi * spsi)
        # per axis i: position x[i], rate v[i], covariance [[a, b], [b, d]]
        self.x = [0.0, 0.0, 0.0]
        self.v = [0.0, 0.0, 0.0]
        self.a = list(P0_DIAG[:3])
        self.b = [0.0, 0.0, 0.0]
        self.d = list(P0_DIAG[3:])
        self._q = {}
        self._q_dt = None             # the last dt predicted over and its Q (the dict lookup skipped)
        self._q_last = None
        self._p_diag = None           # P_diag of the estimate, kept until P changes (copied out)
        self._t_fused = None
        self._t = 0.0
        self._init_pos = eta0 is not None
        self._init_psi = eta0 is not None
        if eta0 is not None:
            self.x = [float(eta0[0]), float(eta0[1]), float(eta0[2])]
            self._t_fused = 0.0

    def _process_noise(self, dt: float):
        """Q of the pair (position, rate) per axis: ``var [[dt^4/4, dt^3/2], [dt^3/2, dt^2]]`` (filterpy's
        ``Q_discrete_white_noise(2, dt, var)``, the reference of the tests), as (q11, q12, q22)."""
        key = round(dt, 9)
        q = self._q.get(key)
        if q is None:
            c = self.config
            q = self._q[key] = tuple((0.25 * dt ** 4 * v, 0.5 * dt ** 3 * v, dt ** 2 * v)
                                     for v in (c.accel_std_m_s2 ** 2, c.accel_std_m_s2 ** 2,
                                               c.yaw_accel_std_rad_s2 ** 2))
        return q

    def _predict(self, dt: float) -> None:
        x, v, a, b, d = self.x, self.v, self.a, self.b, self.d
        if dt != self._q_dt:
            self._q_dt, self._q_last = dt, self._process_noise(dt)
        for i, (q11, q12, q22) in enumerate(self._q_last):
            x[i] = x[i] + dt * v[i]
            ab = a[i] + dt * b[i]
            bd = b[i] + dt * d[i]
            a[i] = ab + dt * bd + q11
            b[i] = bd + q12
            d[i] = d[i] + q22
        self._p_diag = None

    def _update(self, i: int, z: float) -> None:
        """Scalar update of axis ``i`` with a measurement ``z`` of its position (Joseph form)."""
        A, B, D, x, v = self.a, self.b, self.d, self.x, self.v
        a, b, d, r = A[i], B[i], D[i], self._r[i]
        si = 1.0 / (a + r)
        k1, k2 = a * si, b * si
        y = z - x[i]
        x[i] += k1 * y
        v[i] += k2 * y
        m = 1.0 - k1
        ma, mb = m * a, m * b                      # first row of (I - K H) P
        na, nb = b - k2 * a, d - k2 * b            # second row
        A[i] = ma * m + k1 * r * k1
        B[i] = (mb - ma * k2) + k1 * r * k2
        D[i] = (nb - na * k2) + k2 * r * k2
        self._p_diag = None

    def step(self, t: float, dt: float, inputs: dict) -> dict:
        """Fuse the measurements present at ``t``; returns :meth:`estimate` at ``t``.

        The filter runs (a prediction over the time since the last fusion,
        then the update) only when a measurement arrives; between
        measurements the constant-velocity mean is extrapolated exactly,
        ``s(t) = F(t - t_f) s(t_f)``, which is what per-step predictions
        would give for the mean (the covariance is not needed in between).
        """
        z = inputs.get("gnss")
        zpsi = inputs.get("compass")
        if z is None and zpsi is None:
            self._t = t
            return self.estimate()
        if self._t_fused is not None and t > self._t_fused:
            self._predict(t - self._t_fused)
        self._t_fused = t
        self._t = t
        x = self.x
        if z is not None and not self._init_pos:
            x[0], x[1] = float(z[0]), float(z[1])
            self.a[0] = self.a[1] = self._r[0]
            self._p_diag = None
            self._init_pos = True
            z = None
        if zpsi is not None and not self._init_psi:
            x[2] = float(zpsi)
            self.a[2] = self._r[2]
            self._p_diag = None
            self._init_psi = True
            zpsi = None
        if z is not None:
            self._update(0, float(z[0]))
            self._update(1, float(z[1]))
        if zpsi is not None:
            # Wrapped innovation: bring the measurement within pi of the prediction.
            self._update(2, x[2] + wrap_angle(float(zpsi) - x[2]))
        x[2] = wrap_angle(x[2])
        return self.estimate()

    def covariance(self) -> np.ndarray:
        """The full 6 x 6 covariance at the last fusion (order N, E, psi, N_dot, E_dot, r)."""
        P = np.zeros((6, 6))
        for i in range(3):
            P[i, i], P[i, i + 3], P[i + 3, i], P[i + 3, i + 3] = self.a[i], self.b[i], self.b[i], self.d[i]
        return P

    def estimate(self) -> dict:
        """Estimate at the last ``step`` time: ``eta`` (3,) [m, m, rad] in {n}, ``nu`` (3,)
        [m/s, m/s, rad/s] in {b}, ``P_diag`` (6,) the covariance diagonal at the last fusion."""
        (n, e, psi), (nd, ed, r) = self.x, self.v
        h = 0.0 if self._t_fused is None else self._t - self._t_fused
        if h > 0.0:
            n, e, psi = n + h * nd, e + h * ed, wrap_angle(psi + h * r)
        c, s = math.cos(psi), math.sin(psi)
        eta = np.array([n, e, psi])
        nu = np.array([c * nd + s * ed, -s * nd + c * ed, r])
        if self._p_diag is None:
            self._p_diag = np.array(self.a + self.d)
        return {"eta": eta, "nu": nu, "P_diag": self._p_diag.copy()}
