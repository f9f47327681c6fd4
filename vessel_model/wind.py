"""Wind loads on the hull, written once for ``math``, ``numpy`` and ``casadi``.

Coefficients: Blendermann (1994), in the form given by Fossen (2021),
*Handbook of Marine Craft Hydrodynamics and Motion Control*, 2nd ed.,
sec. 10.1.2. With the relative wind speed ``V_rw`` and the relative wind
angle (Fossen's angle of attack, eq. 10.13)::

    u_rw = u - u_w,   v_rw = v - v_w           (vessel velocity relative to the air, {b})
    V_rw = sqrt(u_rw^2 + v_rw^2),   gamma_rw = -atan2(v_rw, u_rw)
    u_w = V_w cos(beta_w - psi),    v_w = V_w sin(beta_w - psi)    (wind velocity in {b})

``beta_w`` is the direction the air moves *towards*; this module takes the
direction the wind comes *from* (``from_rad``, compass, 0 = from the north),
so ``beta_w = from_rad + pi``. ``gamma_rw = 0`` is a wind on the bow,
``+pi/2`` a wind on the port beam, ``-pi/2`` on the starboard beam, ``pi``
from astern. The loads (q = rho_a V_rw^2 / 2)::

    X = q C_X A_F,   Y = q C_Y A_L,   N = q C_N A_L L_oa
    C_X = -CD_lAF cos(gamma) / den,   C_Y = CD_t sin(gamma) / den
    C_N = (s_L / L_oa - 0.18 (|gamma| - pi/2)) C_Y
    den = 1 - delta/2 (1 - CD_l / CD_t) sin^2(2 gamma),   CD_l = CD_lAF A_F / A_L

``CD_lAF`` is the bow value for |gamma| <= pi/2 and the stern value beyond.
Blendermann states the yaw term for 0 <= gamma <= pi; it is extended to
negative angles with |gamma| so that the load is mirror-symmetric
(Y and N change sign between port and starboard winds, X does not).

The plant adds :func:`wind_load`, the wind wrench *in excess of the
still-air drag* ``wind_wrench(V_w = 0)``: the hull's identified damping
(Pedersen 2019) already contains the air drag of the hull moving through
still air, so without wind the dynamics are exactly those without a wind
model, and at rest (DP) the load equals the plain relative-wind wrench.

Wind parameter vector ``w`` (layout :data:`WIND_PARAM_NAMES`, from
:meth:`WindParams.vector`).
"""
from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

__all__ = ["WindParams", "WIND_PARAM_NAMES", "wind_body_velocity", "relative_wind", "wind_coefficients",
           "wind_wrench", "wind_load", "wind_wrench_at_rest", "casadi_wind_load"]

WIND_PARAM_NAMES = ("air_density_kg_m3", "frontal_area_m2", "lateral_area_m2", "length_overall_m",
                    "lateral_centroid_x_m", "cd_t", "cd_l_af_bow", "cd_l_af_stern", "delta")


@dataclass(frozen=True)
class WindParams:
    """Projected areas and Blendermann (1994) coefficients of one vessel.

    Attributes
    ----------
    frontal_area_m2, lateral_area_m2 : float
        Frontal (A_F) and lateral (A_L) projected areas above the waterline [m^2].
    length_overall_m : float
        L_oa [m] (the lever of the yaw coefficient).
    lateral_centroid_x_m : float
        s_L: x of the centre of the lateral area, forward of midships [m].
    lateral_centroid_height_m : float
        s_H: height of that centre above the waterline [m] (roll only; kept
        for completeness, unused by the 3-DOF model).
    air_density_kg_m3 : float
        rho_a [kg/m^3].
    coefficients : str
        Name of the coefficient set (reported in outputs).
    cd_t, cd_l_af_bow, cd_l_af_stern, delta : float
        Blendermann's transverse drag coefficient CD_t, longitudinal drag
        coefficients CD_lAF (referred to A_F) for wind from ahead and from
        astern, and the cross-force parameter delta.
    """

    frontal_area_m2: float
    lateral_area_m2: float
    length_overall_m: float
    lateral_centroid_x_m: float = 0.0
    lateral_centroid_height_m: float = 1.0
    air_density_kg_m3: float = 1.225
    coefficients: str = "Blendermann (1994), ferry"
    cd_t: float = 0.90
    cd_l_af_bow: float = 0.45
    cd_l_af_stern: float = 0.50
    delta: float = 0.80

    def __post_init__(self):
        for name in ("frontal_area_m2", "lateral_area_m2", "length_overall_m", "air_density_kg_m3",
                     "cd_t", "cd_l_af_bow", "cd_l_af_stern"):
            v = getattr(self, name)
            if not (isinstance(v, (int, float)) and math.isfinite(v) and v > 0):
                raise ValueError(f"{name}: expected a positive number, got {v!r}")
        if not (0.0 <= self.delta < 1.0):
            raise ValueError(f"delta: expected a number in [0, 1), got {self.delta!r}")
        if not math.isfinite(self.lateral_centroid_x_m) or abs(self.lateral_centroid_x_m) > self.length_overall_m:
            raise ValueError("lateral_centroid_x_m: expected a finite number within +-length_overall_m, "
                             f"got {self.lateral_centroid_x_m!r}")

    def vector(self) -> np.ndarray:
        """Parameter vector ``w``, shape (9,), in the order :data:`WIND_PARAM_NAMES`."""
        return np.array([float(getattr(self, k)) for k in WIND_PARAM_NAMES])

    def as_dict(self) -> dict:
        """All fields (for reports)."""
        from dataclasses import asdict
        return asdict(self)


# --- the ops of the three back-ends -----------------------------------------------
def _atan2(ops, y, x):
    if ops is np:
        return np.arctan2(y, x)
    return ops.atan2(y, x)


def _abs(ops, x):
    if ops is np:
        return np.abs(x)
    return ops.fabs(x)


def _where_le(ops, a, b, if_true, if_false):
    """``if_true`` where ``a <= b``, else ``if_false``."""
    if ops is math:
        return if_true if a <= b else if_false
    if ops is np:
        return np.where(a <= b, if_true, if_false)
    return ops.if_else(a <= b, if_true, if_false)


def wind_body_velocity(psi, speed, from_rad, ops=math):
    """Wind velocity in {b} [m/s]: ``(u_w, v_w)`` for a wind of ``speed`` [m/s]
    coming from the compass direction ``from_rad`` [rad] (0 = from the north),
    vessel heading ``psi`` [rad]. The air moves towards ``from_rad + pi``."""
    d = from_rad - psi
    return -speed * ops.cos(d), -speed * ops.sin(d)


def relative_wind(psi, u, v, speed, from_rad, ops=math):
    """Relative wind: ``(V_rw [m/s], gamma_rw [rad], u_rw, v_rw)``.

    ``gamma_rw = -atan2(v_rw, u_rw)`` in (-pi, pi]: 0 = on the bow,
    +pi/2 = on the port beam, -pi/2 = on the starboard beam.
    """
    uw, vw = wind_body_velocity(psi, speed, from_rad, ops)
    urw = u - uw
    vrw = v - vw
    return ops.sqrt(urw * urw + vrw * vrw), -_atan2(ops, vrw, urw), urw, vrw


def wind_coefficients(gamma, w, ops=math, cos_sin=None):
    """Blendermann coefficients ``(C_X, C_Y, C_N)`` at relative angle ``gamma`` [rad].

    ``C_X`` refers to A_F, ``C_Y`` to A_L, ``C_N`` to A_L L_oa (module docstring). ``cos_sin``:
    ``(cos gamma, sin gamma)`` when the caller has them (:func:`wind_wrench` takes them from the relative
    wind's components, without trigonometric calls); ``sin 2 gamma = 2 sin gamma cos gamma``.
    """
    A_F, A_L, L = w[1], w[2], w[3]
    s_L, cd_t, cd_bow, cd_stern, delta = w[4], w[5], w[6], w[7], w[8]
    ag = _abs(ops, gamma)
    cd_laf = _where_le(ops, ag, math.pi / 2, cd_bow, cd_stern)
    cd_l = cd_laf * A_F / A_L
    cg, sg = (ops.cos(gamma), ops.sin(gamma)) if cos_sin is None else cos_sin
    s2 = 2.0 * sg * cg
    den = 1.0 - 0.5 * delta * (1.0 - cd_l / cd_t) * s2 * s2
    cx = -cd_laf * cg / den
    cy = cd_t * sg / den
    cn = (s_L / L - 0.18 * (ag - math.pi / 2)) * cy
    return cx, cy, cn


def wind_wrench(psi, u, v, speed, from_rad, w, ops=math):
    """Wind wrench ``(X [N], Y [N], N [N m])`` in {b} from the relative wind (Fossen eq. 10.10).

    Parameters
    ----------
    psi : float
        Heading [rad].
    u, v : float
        Body-frame velocity over ground [m/s].
    speed : float
        True wind speed [m/s] (>= 0).
    from_rad : float
        Compass direction the wind comes from [rad] (0 = north, pi/2 = east).
    w : sequence, shape (9,)
        :meth:`WindParams.vector`.
    ops : module
        ``math`` (scalars), ``numpy`` (element-wise) or ``casadi``.
    """
    V, gamma, urw, vrw = relative_wind(psi, u, v, speed, from_rad, ops)
    # cos and sin of gamma = -atan2(v_rw, u_rw) from the components (at V = 0: gamma = 0, and q = 0)
    pos = _where_le(ops, V, 0.0, 0.0, 1.0)
    inv = pos / _where_le(ops, V, 0.0, 1.0, V)
    cx, cy, cn = wind_coefficients(gamma, w, ops, (urw * inv + (1.0 - pos), -vrw * inv))
    q = 0.5 * w[0] * V * V
    return q * cx * w[1], q * cy * w[2], q * cn * w[2] * w[3]


def wind_load(psi, u, v, speed, from_rad, w, ops=math):
    """Wind wrench in excess of the still-air drag: ``wind_wrench(V_w) - wind_wrench(0)``.

    What the plant adds to the thruster wrench (module docstring): zero
    without wind; equal to :func:`wind_wrench` at rest.
    """
    X, Y, N = wind_wrench(psi, u, v, speed, from_rad, w, ops)
    X0, Y0, N0 = wind_wrench(psi, u, v, 0.0 * speed, from_rad, w, ops)
    return X - X0, Y - Y0, N - N0


def wind_wrench_at_rest(direction_rad, speed, w) -> np.ndarray:
    """Wind wrench [X, Y, N] on a vessel at rest for a wind from ``direction_rad``
    relative to the bow (0 = from ahead, pi/2 = from starboard), shape (3,) or (3, k)."""
    d = np.asarray(direction_rad, dtype=float)
    return np.array(wind_wrench(np.zeros_like(d), 0.0, 0.0, speed, d, w, ops=np))


def casadi_wind_load():
    """CasADi ``Function('wind_load', [psi, u, v, speed, from_rad, w(9)], [tau(3)])``."""
    import casadi as ca
    names = ("psi", "u", "v", "speed", "from_rad")
    s = [ca.SX.sym(n) for n in names]
    wp = ca.SX.sym("w", len(WIND_PARAM_NAMES))
    out = ca.vertcat(*wind_load(*s, wp, ops=ca))
    return ca.Function("wind_load", [*s, wp], [out],
                       ["psi", "u", "v", "speed", "from_rad", "w"], ["tau"])
