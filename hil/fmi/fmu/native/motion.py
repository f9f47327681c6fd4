"""Build the native ``MotionControl.fmu``: the controller side of the loop in C, no Python inside.

What goes in (:func:`build_native_control`):

1. ``mc_alloc.c``: CasADi code generation of the allocator's own compiled
   step (``AzimuthAllocator._solve_fn``: bounds, the QP solves, the exact
   achieved wrench) with the DAQP conic plugin, which generates C; plus
   the surge controller's steady force ``d11(u) u`` from
   :func:`vessel_model.dynamics.hull_derivatives` and the thruster wrench
   ``B(alpha) f``. Whatever :class:`allocation.AzimuthAllocator` defines
   when the FMU is built is what runs, so the C and the Python allocator
   share one formulation and one solver configuration. DAQP itself is
   linked statically from the ``libdaqpstat.a`` that CasADi's wheel ships.
2. ``mc_rng.h``: numpy's PCG64 + ziggurat normal sampler
   (:mod:`hil.fmi.fmu.native.rng`), so the seeded sensor noise is the same.
3. ``mc_params.h``: every number of the bundled scenario's
   :class:`hil.loop.closed_loop.ClosedLoop` (sensor rates and noise, filter
   noise, controller gains and limits, reference models, design flags, the
   allocator's mode blocks and state, the start order), read from the
   Python objects themselves, and the variable table of
   :func:`hil.fmi.fmu.control.control_table` (value references, ranges).
4. ``motion_fmu2.c`` (this package): the sensors, filter, LOS, autopilots,
   DP (with the wind feed-forward on the ``wind_speed`` / ``wind_from``
   inputs when the scenario turns it on; the load itself is CasADi's C of
   :func:`vessel_model.wind.casadi_wind_load`), mode logic and the FMI 2.0
   wrapper, written once in C.

gcc compiles them into ``binaries/linux64/MotionControl.so`` (libc, libm
and libpthread only); the model description is written from the same
variable table as the Python ``MotionControlPython.fmu``.
"""
from __future__ import annotations

import math
import os
import shutil
import tempfile
from pathlib import Path

from allocation.core import AllocationMode
from allocation.qp import BOUND_TOL, MEMORY_START
from hil.fmi.fmu.control import (
    DEFAULT_SCENARIO,
    MAX_STEP_S,
    MAX_WAYPOINTS,
    SCENARIO_FILE,
    bundle_scenario,
    control_table,
    load_bundled_scenario,
)
from hil.fmi.fmu.native import (
    COMMON_SOURCE,
    BuildError,
    compile_and_package,
    find_compiler,
)
from hil.fmi.fmu.native.rng import C_SOURCE, c_tables, pcg64_state, ziggurat_tables
from hil.fmi.fmu.variables import model_description_xml
from hil.loop.closed_loop import ClosedLoop
from vessel_model.compiled import CompileError, daqp_files
from vessel_model.dynamics import hull_derivatives, thruster_wrench
from vessel_model.wind import casadi_wind_load

__all__ = ["build_native_control", "check_native_control", "CONTROL_SOURCE"]

CONTROL_SOURCE = Path(__file__).with_name("motion_fmu2.c")


def _r(x) -> str:
    x = float(x)
    if math.isinf(x):
        return "INFINITY" if x > 0 else "-INFINITY"
    return repr(x)


def _arr(values) -> str:
    return "{ " + ", ".join(_r(v) for v in values) + " }"


def _mat(m) -> str:
    return "{ " + ", ".join(_arr(row) for row in m) + " }"


def _generate_casadi(loop, folder: Path) -> None:
    import casadi as ca

    alloc = getattr(loop.allocator, "inner", loop.allocator)    # a lost thruster: the allocator on the others
    fn = getattr(alloc, "_solve_fn", None)
    if fn is None or fn.n_in() != 1 or fn.n_out() != 1:
        raise BuildError("allocation.AzimuthAllocator no longer exposes its compiled step as _solve_fn(r) -> out; "
                         "the native MotionControl needs it for code generation")
    if alloc.plugin != "daqp":
        raise BuildError(f"the allocator uses the conic plugin {alloc.plugin!r}; the native MotionControl needs "
                         "'daqp' (the plugin here whose CasADi interface generates C)")
    spd = loop.motion.speed
    u = ca.SX.sym("u")
    xd = hull_derivatives((0.0, 0.0, 0.0, u, 0.0, 0.0), (0.0, 0.0, 0.0), (0.0, 0.0), spd.p, ops=ca)
    steady = ca.Function("mc_steady_force", [u], [-spd.m * xd[3]], ["u"], ["X"])
    n = loop.n_thr
    f, a = ca.SX.sym("f", n), ca.SX.sym("alpha", n)
    wrench = ca.Function("mc_wrench", [f, a], [thruster_wrench(f, a, loop.params.thrusters.positions, ops=ca)],
                         ["f", "alpha"], ["tau"])
    cg = ca.CodeGenerator("mc_alloc.c", {"with_header": True})
    cg.add(fn)
    cg.add(steady)
    cg.add(wrench)
    if getattr(loop.motion.dp, "_w", None) is not None:
        # the DP wind feed-forward: the wind load of vessel_model.wind (the plant's model),
        # mc_wind_load(psi, u, v, speed, from, w) -> tau, w the vessel's wind parameters (mc_params.h)
        wl = casadi_wind_load()
        sym = [ca.SX.sym(wl.name_in(i), wl.size1_in(i)) for i in range(wl.n_in())]
        cg.add(ca.Function("mc_wind_load", sym, wl.call(sym), wl.name_in(), wl.name_out()))
    cg.generate(str(folder) + os.sep)


#: ``mc_alloc.c``/``.h`` of a loop (the allocator's compiled step, the steady surge force, the wrench), for
#: builds that compile ``motion_fmu2.c`` into something other than the FMU (:mod:`hil.fmi.native_loop`).
generate_control_code = _generate_casadi


def _vr_name(base: str) -> str:
    return "VR_" + base.upper()


def params_header(loop, table, guid: str, max_step_s: float) -> str:
    """``mc_params.h``: the variables and every constant of ``loop`` (a :class:`hil.loop.closed_loop.ClosedLoop`)."""
    vs = table.variables
    if [v.vr for v in vs] != list(range(len(vs))):
        raise BuildError("the control table must be numbered from 0 without gaps")
    lines = ["/* generated by hil.fmi.fmu.native.motion from the bundled scenario: do not edit */",
             "#ifndef MC_PARAMS_H", "#define MC_PARAMS_H",
             f'#define MODEL_GUID "{guid}"', f"#define N_VARS {len(vs)}", f"#define N_THR {loop.n_thr}",
             f"#define MAX_WAYPOINTS {MAX_WAYPOINTS}", f"#define MAX_STEP_S {_r(max_step_s)}"]
    first = {}
    for v in vs:
        first.setdefault(v.name.split("[")[0], v.vr)
    for base, vr in first.items():
        lines.append(f"#define {_vr_name(base)} {vr}")
    lines.append("#define START_VALUES " + _arr([v.start if v.start is not None else 0.0 for v in vs]))
    lines.append("#define VAR_MIN_VALUES " + _arr([-math.inf if v.min is None else v.min for v in vs]))
    lines.append("#define VAR_MAX_VALUES " + _arr([math.inf if v.max is None else v.max for v in vs]))
    lines.append("#define VAR_NAMES { " + ", ".join(f'"{v.name}"' for v in vs) + " }")
    lines.append("#define VAR_UNITS { " + ", ".join(f'"{v.unit or ""}"' for v in vs) + " }")
    lines.append("#define VAR_TYPES { " + ", ".join("'R'" if v.type == "Real" else "'I'" for v in vs) + " }")
    lines.append("#define VAR_CAUSALITY { " + ", ".join(f"'{v.causality[0]}'" for v in vs) + " }")
    # sensors
    s = loop.sensors
    st, inc = pcg64_state(loop.scenario.seed)
    lines += [f"#define GNSS_RATE_HZ {_r(s.config.gnss_rate_hz)}", f"#define COMPASS_RATE_HZ {_r(s.config.compass_rate_hz)}",
              f"#define SIG_P {_r(s._sig_p)}", f"#define SIG_PSI {_r(s._sig_psi)}",
              f"#define PCG_STATE_HI {st >> 64}ULL", f"#define PCG_STATE_LO {st & ((1 << 64) - 1)}ULL",
              f"#define PCG_INC_HI {inc >> 64}ULL", f"#define PCG_INC_LO {inc & ((1 << 64) - 1)}ULL"]
    # navigation filter
    nav = loop.nav
    if nav._init_pos or nav._init_psi:
        raise BuildError("the navigation filter starts from a given pose; the native block starts from the "
                         "first measurements only")
    fc = nav.config
    lines += [f"#define KF_P0_DIAG {_arr(nav.covariance().diagonal())}", f"#define R_GNSS {_r(nav.R_gnss[0, 0])}",
              f"#define R_COMPASS {_r(nav.R_compass[0, 0])}", f"#define ACCEL_VAR {_r(fc.accel_std_m_s2 ** 2)}",
              f"#define YAW_VAR {_r(fc.yaw_accel_std_rad_s2 ** 2)}"]
    # motion controller
    m = loop.motion
    d = m.design
    h = m.heading
    sp = m.speed
    dp = m.dp

    def ref(r):
        return _arr([r.w, r.z, r.rate_max, r.accel_max])

    lines += [f"#define LOOKAHEAD_M {_r(d.lookahead_m)}", f"#define DESIGN_ACC_R {_r(d.acceptance_radius_m)}",
              f"#define HEADING_REF_DESIGN {ref(h.ref)}", f"#define HDG_M {_r(h.m)}", f"#define HDG_D {_r(h.d)}",
              f"#define HDG_KP {_r(h.kp)}", f"#define HDG_KI {_r(h.ki)}", f"#define HDG_KD {_r(h.kd)}",
              f"#define HDG_LIMIT {_r(h.limit)}", f"#define HDG_Z_MAX {_r(h.z_max)}",
              f"#define SPD_M {_r(sp.m)}", f"#define SPD_KP {_r(sp.kp)}", f"#define SPD_KI {_r(sp.ki)}",
              f"#define SPD_ACCEL_MAX {_r(sp.accel_max)}", f"#define SPD_LIMIT {_r(sp.limit)}",
              f"#define SPD_Z_MAX {_r(sp.z_max)}",
              f"#define DP_REF_DESIGN {ref(dp.ref[0])}", f"#define DP_HEADING_REF_DESIGN {ref(dp.ref[2])}",
              f"#define DP_M_MATRIX {_mat(dp.M)}", f"#define DP_DL_MATRIX {_mat(dp.DL)}",
              f"#define DP_KP_MATRIX {_mat(dp.Kp)}", f"#define DP_KD_MATRIX {_mat(dp.Kd)}",
              f"#define DP_KI_MATRIX {_mat(dp.Ki)}", f"#define DP_TAU_MAX_VALUES {_arr(dp.tau_max)}",
              f"#define DP_Z_MAX_VALUES {_arr(dp.z_max)}",
              f"#define DP_HANDOVER {1 if d.dp_handover else 0}",
              f"#define HANDOVER_SPEED_MAX {_r(m.handover_speed_max)}", f"#define HANDOVER_KP {_r(m.handover_kp)}",
              f"#define HANDOVER_KD {_r(m.handover_kd)}", f"#define HANDOVER_FORCE_MAX {_r(m.handover_force_max)}",
              f"#define CRAB_COMPENSATION {1 if d.crab_compensation else 0}",
              f"#define CRAB_MIN_SPEED {_r(d.crab_min_speed_m_s)}", f"#define CRAB_MAX_RAD {_r(d.crab_max_rad)}",
              f"#define CRAB_FILTER_S {_r(d.crab_filter_s)}", f"#define CRAB_GAIN {_r(d.crab_gain)}",
              f"#define SWAY_DAMPING {_r(d.sway_damping_n_s_m)}", f"#define STEER_MARGIN {_r(d.steer_margin)}",
              f"#define STEER_RATIO {_r(m.steer_ratio)}", f"#define TRANSIT_MIN_SURGE_N {_r(d.transit_min_surge_n)}",
              f"#define CRAB_GAIN_SCHEDULE {1 if d.crab_gain_schedule else 0}",
              f"#define ANOMALY_SPEED {_r(loop.params.speeds.anomaly_m_s)}",
              f"#define TRANSIT_SWAY {0 if d.transit_sway is None else 1}",
              f"#define TRANSIT_SWAY_KP {_r(m.transit_sway_kp)}", f"#define TRANSIT_SWAY_KI {_r(m.transit_sway_ki)}",
              f"#define TRANSIT_SWAY_KD {_r(m.transit_sway_kd)}",
              f"#define TRANSIT_SWAY_SHARE {_r(d.transit_sway_share)}",
              f"#define TRANSIT_LATERAL_RATIO {_r(m.transit_lateral_ratio)}",
              f"#define TRANSIT_SWAY_Z_MAX {_r(m.transit_sway_z_max)}"]
    if getattr(dp, "_w", None) is not None:
        if "wind_speed" not in first:
            raise BuildError("the scenario turns on the DP wind feed-forward but the control table has no "
                             "wind_speed / wind_from inputs")
        lines += ["#define WIND_FF 1", f"#define WIND_PARAMS {_arr(dp._w)}"]
    else:
        lines.append("#define WIND_FF 0")
    if not (h.ref.angle and dp.ref[2].angle and not dp.ref[0].angle and dp.ref[0].w == dp.ref[1].w):
        raise BuildError("unexpected reference-model layout of the motion controller")
    # allocator

    # a lost thruster (allocation.LostThrusterAllocator): the step allocates on the kept thrusters
    # (ALLOC_KEEP); the lost one keeps thrust 0 and its first azimuth
    a = getattr(loop.allocator, "inner", loop.allocator)
    keep = list(getattr(loop.allocator, "keep", range(loop.n_thr)))
    follow = getattr(loop.allocator, "follow_aware", False)
    lay = a._lay
    mode = lay["mode"]
    lines += [f"#define N_ALLOC {len(keep)}", f"#define ALLOC_KEEP {{ {', '.join(map(str, keep))} }}",
              f"#define N_RAW {a.problem.n_raw}", f"#define N_OUT {a.problem.n_out}",
              f"#define RAW_TAU {lay['tau'].start}", f"#define RAW_ALPHA0 {lay['alpha0'].start}",
              f"#define RAW_F0 {lay['f0'].start}", f"#define RAW_STEP {lay['step']}",
              f"#define RAW_MODE {mode.start}", f"#define N_MODE_BLOCK {mode.stop - mode.start}",
              f"#define MODE_BLOCK_DP_VALUES {_arr(a._mode_block[AllocationMode.DP])}",
              f"#define MODE_BLOCK_TRANSIT_VALUES {_arr(a._mode_block[AllocationMode.TRANSIT])}",
              f"#define MODE_BLOCK_FOLLOW_VALUES {_arr(a.mode_block(AllocationMode.DP, follow=follow))}",
              f"#define RATE_MAX {_r(a.rate_max)}", f"#define BOUND_TOL {_r(BOUND_TOL)}",
              f"#define FEAS_TOL2 {_r(a._tol2)}",
              f"#define ALPHA0_VALUES {_arr(loop._plant_inputs['alpha_cmd'])}",
              f"#define RAW_MEM {lay['memory'].start}", f"#define OUT_MEM {lay['memory_out'].start}",
              f"#define N_MEM {lay['memory'].stop - lay['memory'].start}",
              f"#define MEM_START_VALUES {_arr(MEMORY_START)}"]
    if a.problem.n_out != lay["memory_out"].stop or lay["memory_out"].start != 2 * len(keep) + 4:
        raise BuildError("allocator output layout changed: expected [f, alpha, tau, violation, memory]")
    # the start order
    c = loop.scenario.control
    if c.path is not None:
        p = c.path
        if p.n_waypoints > MAX_WAYPOINTS:
            raise BuildError(f"the scenario's path has {p.n_waypoints} waypoints; at most {MAX_WAYPOINTS}")
        lines += ["#define INIT_HAS_PATH 1", f"#define INIT_PATH_N {p.n_waypoints}",
                  f"#define INIT_PATH_NORTH {_arr(p.waypoints[:, 0])}", f"#define INIT_PATH_EAST {_arr(p.waypoints[:, 1])}",
                  f"#define INIT_PATH_SPEED {_arr(p.speeds_m_s)}", f"#define INIT_PATH_ACC_R {_r(p.acceptance_radius)}",
                  "#define INIT_STATION { 0.0, 0.0, 0.0 }"]
    else:
        lines += ["#define INIT_HAS_PATH 0", "#define INIT_PATH_N 0", "#define INIT_PATH_NORTH { 0.0 }",
                  "#define INIT_PATH_EAST { 0.0 }", "#define INIT_PATH_SPEED { 0.0 }", "#define INIT_PATH_ACC_R 1.0",
                  f"#define INIT_STATION {_arr(c.setpoint)}"]
    lines.append("#endif")
    return "\n".join(lines) + "\n"


def check_native_control(scenario) -> None:
    """What the native MotionControl cannot run for ``scenario``, refused (BuildError) before anything is built.

    The same checks as :func:`build_native_control` (the closed loop's controller and allocator laid out
    into ``mc_params.h``), without a compiler and without writing a file.
    """
    loop = ClosedLoop(scenario)
    params_header(loop, control_table(scenario, loop.n_thr), "", MAX_STEP_S)


def build_native_control(out_dir, scenario_file=None, cc: str | None = None,
                         model_identifier: str = "MotionControl") -> Path:
    """Build ``out_dir/MotionControl.fmu`` (native, FMI 2.0 co-simulation, linux64) for ``scenario_file``.

    Parameters
    ----------
    scenario_file : path, optional
        Scenario bundled (its sensors, seed, control step, tuning and start
        order are compiled in); default ``scenarios/los_transit.yaml``.

    Raises
    ------
    BuildError
        No compiler, no DAQP in the CasADi installation, or compilation failed.
    """
    cc = find_compiler(cc)
    try:
        daqp, daqp_include = daqp_files()
    except CompileError as exc:
        raise BuildError(str(exc)) from None
    out_dir = Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    scenario_file = Path(scenario_file) if scenario_file else DEFAULT_SCENARIO
    with tempfile.TemporaryDirectory(prefix="motion_fmu_") as tmp:
        tmp = Path(tmp)
        res = tmp / "res"
        res.mkdir()
        bundle_scenario(scenario_file, res / SCENARIO_FILE)
        scenario = load_bundled_scenario(res, {})
        loop = ClosedLoop(scenario)
        table = control_table(scenario, loop.n_thr, model_identifier)
        src = tmp / "sources"
        src.mkdir()
        _generate_casadi(loop, src)
        (src / "mc_rng.h").write_text("/* numpy default_rng normal: PCG64 + ziggurat (hil.fmi.fmu.native.rng) */\n"
                                      + c_tables(ziggurat_tables()) + C_SOURCE)
        shutil.copy2(CONTROL_SOURCE, src / CONTROL_SOURCE.name)
        shutil.copy2(COMMON_SOURCE, src / COMMON_SOURCE.name)
        # the GUID names what is compiled in (numbers, generated code, wrapper), not only the variables
        import hashlib
        import uuid

        digest = hashlib.sha256(params_header(loop, table, "", MAX_STEP_S).encode())
        for f in ("mc_alloc.c", "mc_rng.h", COMMON_SOURCE.name, CONTROL_SOURCE.name):
            digest.update((src / f).read_bytes())
        guid = "{" + str(uuid.uuid5(uuid.NAMESPACE_URL, f"{model_identifier}:{digest.hexdigest()}")) + "}"
        xml, guid = model_description_xml(table, model_identifier, guid, default_step=scenario.dt_s,
                                          generation_tool="semantic-lookout (native MotionControl)")
        (src / "mc_params.h").write_text(params_header(loop, table, guid, MAX_STEP_S))
        return compile_and_package(tmp, src, xml, out_dir, model_identifier, cc,
                                   flags=["-std=gnu99", "-DCASADI_SYMBOL_EXPORT="],
                                   extra_includes=[f"-I{daqp_include}"],
                                   inputs=[src / CONTROL_SOURCE.name, src / "mc_alloc.c", daqp],
                                   libs=["-lm", "-lpthread"], resources=[(res / SCENARIO_FILE, SCENARIO_FILE)])
