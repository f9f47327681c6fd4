"""Navigation: simulated GNSS and compass, and a Kalman filter estimating eta and nu.

Sensors (:class:`SensorSuite`) sample the *true* plant state at their own
rates and add white Gaussian noise (seeded; noise-free by default, see
:class:`SensorConfig`). The filter (:class:`NavigationFilter`) is a filterpy
``KalmanFilter`` on a kinematic constant-velocity model in {n}:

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

    def step(self, t: float, dt: float, inputs: dict) -> dict:
        x = inputs["x"]
        eps = 1e-9
        out = {"gnss": None, "compass": None}
        if t + eps >= self._next_gnss:
            p = np.array([x[0], x[1]], dtype=float)
            if self._sig_p > 0:
                p += self.rng.normal(0.0, self._sig_p, 2)
            out["gnss"] = p
            self._next_gnss += 1.0 / self.config.gnss_rate_hz
            if self._next_gnss <= t:      # a step longer than the period: catch up
                self._next_gnss = t + 1.0 / self.config.gnss_rate_hz
        if t + eps >= self._next_compass:
            psi = float(x[2])
            if self._sig_psi > 0:
                psi += float(self.rng.normal(0.0, self._sig_psi))
            out["compass"] = wrap_angle(psi)
            self._next_compass += 1.0 / self.config.compass_rate_hz
            if self._next_compass <= t:
                self._next_compass = t + 1.0 / self.config.compass_rate_hz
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


class NavigationFilter:
    """Constant-velocity Kalman filter (filterpy) estimating eta and nu.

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
    """

    def __init__(self, sensors: SensorConfig | None = None, config: FilterConfig | None = None, eta0=None):
        from filterpy.kalman import KalmanFilter
        self.sensors = sensors if sensors is not None else SensorConfig()
        self.config = config if config is not None else FilterConfig()
        c = self.config
        kf = KalmanFilter(dim_x=6, dim_z=2)
        kf.P = np.diag([100.0, 100.0, 10.0, 1.0, 1.0, 0.1])
        self.kf = kf
        sp = max(self.sensors.gnss_noise_std_m, c.gnss_std_floor_m)
        spsi = math.radians(max(self.sensors.compass_noise_std_deg, c.compass_std_floor_deg))
        self.R_gnss = np.eye(2) * sp * sp
        self.R_compass = np.array([[spsi * spsi]])
        self.H_gnss = np.zeros((2, 6))
        self.H_gnss[0, 0] = self.H_gnss[1, 1] = 1.0
        self.H_compass = np.zeros((1, 6))
        self.H_compass[0, 2] = 1.0
        self.H_both = np.vstack([self.H_gnss, self.H_compass])
        self.R_both = np.diag([sp * sp, sp * sp, spsi * spsi])
        self._models = {}
        self._t_fused = None
        self._t = 0.0
        self._init_pos = eta0 is not None
        self._init_psi = eta0 is not None
        if eta0 is not None:
            kf.x = np.array([eta0[0], eta0[1], eta0[2], 0.0, 0.0, 0.0], dtype=float).reshape(6, 1)
            self._t_fused = 0.0

    def _set_dt(self, dt: float) -> None:
        from filterpy.common import Q_discrete_white_noise
        key = round(dt, 9)
        cached = self._models.get(key)
        if cached is None:
            F = np.eye(6)
            F[0, 3] = F[1, 4] = F[2, 5] = dt
            c = self.config
            q_p = Q_discrete_white_noise(2, dt, c.accel_std_m_s2 ** 2)
            q_y = Q_discrete_white_noise(2, dt, c.yaw_accel_std_rad_s2 ** 2)
            Q = np.zeros((6, 6))
            for i, q in ((0, q_p), (1, q_p), (2, q_y)):
                Q[np.ix_([i, i + 3], [i, i + 3])] = q
            cached = self._models[key] = (F, Q)
        self.kf.F, self.kf.Q = cached

    def step(self, t: float, dt: float, inputs: dict) -> dict:
        """Fuse the measurements present at ``t``; returns :meth:`estimate` at ``t``.

        The filter runs (filterpy ``predict`` over the time since the last
        fusion, then ``update``) only when a measurement arrives; between
        measurements the constant-velocity mean is extrapolated exactly,
        ``s(t) = F(t - t_f) s(t_f)``, which is what per-step predictions
        would give for the mean (the covariance is not needed in between).
        """
        kf = self.kf
        z = inputs.get("gnss")
        zpsi = inputs.get("compass")
        if z is None and zpsi is None:
            self._t = t
            return self.estimate()
        if self._t_fused is not None and t > self._t_fused:
            self._set_dt(t - self._t_fused)
            kf.predict()
        self._t_fused = t
        self._t = t
        if z is not None and not self._init_pos:
            kf.x[0, 0], kf.x[1, 0] = float(z[0]), float(z[1])
            kf.P[0, 0] = kf.P[1, 1] = self.R_gnss[0, 0]
            self._init_pos = True
            z = None
        if zpsi is not None and not self._init_psi:
            kf.x[2, 0] = float(zpsi)
            kf.P[2, 2] = self.R_compass[0, 0]
            self._init_psi = True
            zpsi = None
        if zpsi is not None:
            # Wrapped innovation: bring the measurement within pi of the prediction.
            zpsi = kf.x[2, 0] + wrap_angle(float(zpsi) - kf.x[2, 0])
        if z is not None and zpsi is not None:       # both at once: one 3-D update
            kf.update(np.array([[float(z[0])], [float(z[1])], [zpsi]]), R=self.R_both, H=self.H_both)
        elif z is not None:
            kf.update(np.asarray(z, dtype=float).reshape(2, 1), R=self.R_gnss, H=self.H_gnss)
        elif zpsi is not None:
            kf.update(np.array([[zpsi]]), R=self.R_compass, H=self.H_compass)
        kf.x[2, 0] = wrap_angle(kf.x[2, 0])
        return self.estimate()

    def estimate(self) -> dict:
        """Estimate at the last ``step`` time: ``eta`` (3,) [m, m, rad] in {n}, ``nu`` (3,)
        [m/s, m/s, rad/s] in {b}, ``P_diag`` (6,) the covariance diagonal at the last fusion."""
        n, e, psi, nd, ed, r = self.kf.x[:, 0].tolist()
        h = 0.0 if self._t_fused is None else self._t - self._t_fused
        if h > 0.0:
            n, e, psi = n + h * nd, e + h * ed, wrap_angle(psi + h * r)
        c, s = math.cos(psi), math.sin(psi)
        eta = np.array([n, e, psi])
        nu = np.array([c * nd + s * ed, -s * nd + c * ed, r])
        return {"eta": eta, "nu": nu, "P_diag": self.kf.P.diagonal().copy()}
