"""Level 3 DP capability: closed-loop DP runs with gusts, searched for the strongest wind held.

One campaign case (:mod:`hil.studies.campaign`, runner ``dp_capability``) is one
direction in one condition. The case's scenario is an ordinary DP scenario
(the vessel at the origin, heading 0, set-point there) with a wind from
``wind.from_deg`` (so relative to the bow), gusts, a linear wind ramp at the
start, the current co-linear with the wind, plus a ``capability`` section
(``condition``: ``intact`` | ``thruster_K_lost``) that the runner pops
before the scenario loader sees the rest. The runner:

1. takes the Level 1 limit at full thrust (utilisation 1) as the first guess;
2. brackets the limit: runs the closed loop at the guess, then steps up
   (x1.25) while it holds or down (x0.8) while it does not;
3. bisects the bracket down to ``tol_m_s``;

a run *holds* when the true position stays within ``radius_m`` of the
set-point and the heading within ``heading_band_deg`` for the whole run (a
run stops at the first violation). Every run uses the same gust seed and
sensor-noise seed, so the search is over one realisation of the weather
scaled by its mean speed.

A lost thruster: its thrust is 0 from the start and the allocator is the
project's :class:`allocation.AzimuthAllocator` on the remaining thrusters
(the DP system reconfigured after the failure), through
:class:`allocation.LostThrusterAllocator`.

Defaults: a radius of 5 m and a heading band of +-3 deg, the acceptance
limits of the standard's Level 3 practice (change them with the options;
the standard lets a project set its own), 300 s per run with a 60 s ramp
(the standard asks for long records; this is the short-run compromise that
keeps 36 directions within minutes, see docs/capability.md).
"""
from __future__ import annotations

import copy
import dataclasses
import math
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from allocation import AzimuthAllocator, LostThrusterAllocator
from allocation.capability import (
    StaticCapability,
    condition_names,
    environment_terms,
    failure_radii,
)
from hil.loop.closed_loop import ClosedLoop
from hil.loop.scenario import Scenario
from hil.studies.campaign import (
    CampaignSpec,
    register_runner,
    run_campaign,
    runner_names,
)
from vessel_model.angles import wrap_angle
from vessel_model.config import ConfigError

__all__ = ["RUNNER", "Level3Settings", "LostThrusterAllocator", "base_scenario", "check_case", "run_case",
           "trial", "level3_rows", "Level3Rows"]

RUNNER = "dp_capability"
#: The options the runner takes (campaign ``options:``).
OPTIONS = ("radius_m", "heading_band_deg", "tol_m_s", "max_wind_m_s")


@dataclass(frozen=True)
class Level3Settings:
    """Settings of a Level 3 analysis (see the module docstring)."""

    radius_m: float = 5.0
    heading_band_deg: float = 3.0
    duration_s: float = 300.0
    ramp_s: float = 60.0
    dt_s: float = 0.05
    current_m_s: float = 0.0
    gust_spectrum: str = "norsok"
    gust_seed: int = 1
    sensor_seed: int = 7
    wind_feedforward: bool = True
    tol_m_s: float = 0.25
    max_wind_m_s: float = 60.0

    def __post_init__(self):
        if self.ramp_s >= self.duration_s:
            raise ValueError(f"duration_s: expected more than the {self.ramp_s:g} s wind ramp, got {self.duration_s:g}")

    @classmethod
    def from_args(cls, args) -> "Level3Settings":
        kw = {"current_m_s": args.current_m_s, "wind_feedforward": not args.no_wind_feedforward}
        for name in ("radius_m", "heading_band_deg", "duration_s", "gust_spectrum", "gust_seed"):
            v = getattr(args, name, None)
            if v is not None:
                kw[name] = v
        if "duration_s" in kw:
            kw["ramp_s"] = min(cls.ramp_s, 0.2 * kw["duration_s"])
        return cls(**kw)

    def as_dict(self) -> dict:
        return dataclasses.asdict(self)

    def options(self) -> dict:
        """The runner options of the campaign."""
        return {k: getattr(self, k) for k in OPTIONS}


def base_scenario(settings: Level3Settings, vessel_file=None) -> dict:
    """The case scenario (wind speed 0: the runner sets it per run), with the ``capability`` section."""
    s = settings
    sc = {
        "name": "dp_capability",
        "description": "DP capability (Level 3): hold the origin at heading 0 in wind, gusts and co-linear current",
        "duration_s": float(s.duration_s), "dt_s": float(s.dt_s), "seed": int(s.sensor_seed),
        "initial": {"north_m": 0.0, "east_m": 0.0, "heading_deg": 0.0},
        "current": {"speed_m_s": float(s.current_m_s), "from_deg": 0.0},
        "wind": {"speed_m_s": 0.0, "from_deg": 0.0, "ramp_s": float(s.ramp_s),
                 "gust": {"spectrum": s.gust_spectrum, "seed": int(s.gust_seed)}},
        "sensors": {"gnss_rate_hz": 5.0, "gnss_noise_std_m": 0.05, "compass_rate_hz": 10.0,
                    "compass_noise_std_deg": 0.2},
        "control": {"mode": "dp", "setpoint": {"north_m": 0.0, "east_m": 0.0, "heading_deg": 0.0},
                    "wind_feedforward": bool(s.wind_feedforward)},
        "capability": {"condition": "intact"},
    }
    if vessel_file is not None:
        sc["vessel"] = str(Path(vessel_file).resolve())
    return sc


def _split(scenario: dict, source: str = "scenario.yaml"):
    """``(scenario without 'capability', condition)``; the current made co-linear with the wind."""
    sc = copy.deepcopy(dict(scenario))
    cap = sc.pop("capability", None)
    if not isinstance(cap, dict):
        raise ConfigError(source, "capability", f"expected a mapping with 'condition', got {cap!r}")
    unknown = set(cap) - {"condition"}
    if unknown:
        raise ConfigError(source, f"capability.{sorted(unknown)[0]}", "unknown key; expected one of ['condition']")
    wind = sc.get("wind")
    if not isinstance(wind, dict):
        raise ConfigError(source, "wind", "expected the wind section of a capability case")
    if isinstance(sc.get("current"), dict):
        sc["current"]["from_deg"] = wind.get("from_deg", 0.0)
    return sc, cap.get("condition", "intact")


def check_case(scenario: dict, source: str, **options) -> None:
    """Validator of the runner: the scenario loader on the case, the condition against the vessel."""
    sc, condition = _split(scenario, source)
    s = Scenario.from_dict(sc, source=source)
    names = condition_names(s.params().thrusters.n, "each")
    if condition not in names:
        raise ConfigError(source, "capability.condition", f"expected one of {names}, got {condition!r}")
    if not s.is_dp:
        raise ConfigError(source, "control.mode", "expected dp for a capability case")


def trial(scenario, params, allocator, radius_m: float, heading_band_rad: float) -> dict:
    """One closed-loop run; stops at the first step outside the limits.

    Returns ``{"holds", "max_position_m", "max_heading_deg", "t_end", "limiting"}``.
    """
    ini = scenario.initial
    alpha0 = (np.radians(ini.azimuth_deg) if ini.azimuth_deg is not None
              else np.asarray(params.thrusters.transit_angles_rad, dtype=float))
    allocator.reset(alpha=alpha0)
    loop = ClosedLoop(scenario, params=params, allocator=allocator)
    spn, spe, sph = scenario.control.setpoint
    dmax = hmax = 0.0
    limiting = ""
    for _ in range(scenario.n_steps):
        loop.step()
        x = loop.plant_out["x"]
        d = math.hypot(x[0] - spn, x[1] - spe)
        h = abs(wrap_angle(float(x[2]) - sph))
        dmax, hmax = max(dmax, d), max(hmax, h)
        if d > radius_m or h > heading_band_rad:
            limiting = "position" if d > radius_m else "heading"
            break
    return {"holds": not limiting, "max_position_m": dmax, "max_heading_deg": math.degrees(hmax),
            "t_end": loop.t, "limiting": limiting}


def run_case(scenario: dict, case_dir, keep_logs: bool, radius_m: float = 5.0, heading_band_deg: float = 3.0,
             tol_m_s: float = 0.25, max_wind_m_s: float = 60.0) -> dict:
    """Campaign runner: the Level 3 limit of one direction and condition (module docstring)."""
    import time

    cpu0 = time.process_time()
    sc, condition = _split(scenario)
    direction = math.radians(float(sc["wind"]["from_deg"]))
    base = Scenario.from_dict(sc, source="scenario.yaml")
    params = base.params()
    current = base.current.speed_m_s
    # first guess: the static limit at full thrust
    a, c = environment_terms(params, [direction], current)
    guess = StaticCapability(params, utilisation=1.0, max_wind_m_s=max_wind_m_s).solve(
        direction, a[0], c[0], failure_radii(params, condition, 1.0)).max_wind_m_s
    alpha0 = np.asarray(params.thrusters.transit_angles_rad, dtype=float)
    if condition == "intact":
        allocator = AzimuthAllocator(params, base.dt_s)
    else:
        allocator = LostThrusterAllocator(params, base.dt_s, int(condition.split("_")[1]) - 1, alpha0)
    band = math.radians(heading_band_deg)
    runs = []

    def holds(V: float) -> bool:
        V = min(max(V, 0.0), max_wind_m_s)
        s = copy.deepcopy(sc)
        s["wind"]["speed_m_s"] = float(V)
        r = trial(Scenario.from_dict(s, source="scenario.yaml"), params, allocator, radius_m, band)
        r["wind_m_s"] = V
        runs.append(r)
        return r["holds"]

    lo, hi = None, None
    v = max(guess, 1.0)
    if holds(v):
        lo = v
        while hi is None:
            if lo >= max_wind_m_s:
                break
            v = min(lo * 1.25, max_wind_m_s)
            if holds(v):
                lo = v
            else:
                hi = v
    else:
        hi = v
        while lo is None:
            v = hi * 0.8
            if v < tol_m_s:
                lo = 0.0
                break
            if holds(v):
                lo = v
            else:
                hi = v
    while hi is not None and hi - lo > tol_m_s:
        mid = 0.5 * (lo + hi)
        if holds(mid):
            lo = mid
        else:
            hi = mid
    at = [r for r in runs if r["holds"] and r["wind_m_s"] == lo]
    fail = [r for r in runs if not r["holds"] and hi is not None and r["wind_m_s"] == hi]
    env = lo * lo * a[0] + c[0]
    limiting = "wind_cap" if hi is None else fail[0]["limiting"]
    return {"max_wind_m_s": lo, "first_failure_m_s": hi if hi is not None else math.nan,
            "env_x_n": float(env[0]), "env_y_n": float(env[1]), "env_n_nm": float(env[2]),
            "limiting": limiting, "condition": condition, "direction_deg": math.degrees(direction),
            "level1_full_thrust_m_s": guess, "runs": len(runs),
            "max_position_m": at[0]["max_position_m"] if at else math.nan,
            "max_heading_deg": at[0]["max_heading_deg"] if at else math.nan,
            "cpu_s": time.process_time() - cpu0, "complete": True}


run_case.campaign_options = OPTIONS
#: the validator a campaign file finds beside ``runner: hil.studies.capability.level3:run_case``
check_run_case = check_case


def _register():
    if RUNNER not in runner_names():
        register_runner(RUNNER, "hil.studies.capability.level3:run_case", check="hil.studies.capability.level3:check_case",
                        options=OPTIONS, description="DP capability Level 3: the strongest wind held in one "
                                                     "direction and condition (hil.studies.capability.level3)")


class Level3Rows(list):
    """The Level 3 rows, with ``engine`` (where they ran), ``runs`` (closed-loop runs), ``cpu_s`` (CPU
    time of the cases, summed over the workers) and ``campaign`` (folder)."""

    engine = ""
    runs = 0
    cpu_s = 0.0
    campaign = None


def level3_rows(params, directions, failure: str, settings: Level3Settings, vessel_file=None, workers=None,
                scheduler=None, level1_rows=None, progress: bool = True, out_dir=None) -> Level3Rows:
    """Run the Level 3 campaign (one case per direction and condition) and return its rows.

    ``out_dir``: the campaign folder (resumable; default a temporary folder that is removed).
    """
    import tempfile

    _register()
    conds = condition_names(params.thrusters.n, failure)
    spec = CampaignSpec.build(
        name="dp_capability_level3", base=base_scenario(settings, vessel_file), runner=RUNNER,
        vary={"capability.condition": conds, "wind.from_deg": [float(d) for d in directions]},
        options=settings.options(),
        metrics=["max_wind_m_s", "first_failure_m_s", "limiting", "env_x_n", "env_y_n", "env_n_nm", "runs",
                 "level1_full_thrust_m_s", "max_position_m", "max_heading_deg", "cpu_s"])
    tmp = None
    if out_dir is None:
        tmp = tempfile.TemporaryDirectory(prefix="capability-l3-")
        out_dir = Path(tmp.name) / "level3"
    try:
        res = run_campaign(spec, out_dir, workers=workers, scheduler=scheduler, progress=progress, report=False,
                           log=(lambda m: None) if not progress else None)
    finally:
        if tmp is not None:
            tmp.cleanup()
    failed = [r for r in res.rows if r["status"] != "ok"]
    if failed:
        r = failed[0]
        raise RuntimeError(f"Level 3 case {r['case_id']} ({r['capability.condition']}, "
                           f"{r['wind.from_deg']:g} deg) {r['status']}: {r['error']}")
    out = Level3Rows()
    for r in res.rows:
        out.append({"condition": r["capability.condition"], "level": 3, "direction_deg": float(r["wind.from_deg"]),
                    "max_wind_m_s": float(r["max_wind_m_s"]), "env_x_n": float(r["env_x_n"]),
                    "env_y_n": float(r["env_y_n"]), "env_n_nm": float(r["env_n_nm"]),
                    "limiting": r["limiting"]})
        out.runs += int(r["runs"])
        out.cpu_s += float(r.get("cpu_s") or 0.0)
    out.engine = f"hil.studies.campaign ({res.info.get('scheduler')}, {res.info.get('workers')} workers)"
    out.campaign = None if tmp is not None else str(out_dir)
    return out
