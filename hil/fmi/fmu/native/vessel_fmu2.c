/*
 * FMI 2.0 co-simulation wrapper around the CasADi-generated plant step.
 *
 * The numerics live in vessel_casadi.c, generated from
 * vessel_model.casadi_plant_step (the same dynamics the Python Plant runs);
 * this file only holds the variables, the FMI state machine and the
 * call into the generated function. Value references and start values come
 * from vessel_vr.h, generated from hil.fmu.variables.plant_table.
 *
 * One communication step (fmi2DoStep, step h, 0 < h <= MAX_STEP_S), cut into
 * m = ceil(h / MAX_INTERNAL_STEP_S) equal plant steps of h / m:
 *   m times: [x, f, alpha] <- plant_step(x, f, alpha, f_cmd, alpha_cmd, current, p, h / m[, wind])
 * (the wind inputs wind_speed, wind_from exist when the vessel has wind
 * coefficients: VR_WIND is then defined, two consecutive Reals)
 *   tau                    <- plant_wrench(f, alpha)
 * The outputs only change in fmi2DoStep (no direct feedthrough).
 *
 * Valid values: every Real has the range of hil.fmu.variables.plant_table
 * (VAR_MIN / VAR_MAX, also the min/max of the model description). A value
 * set outside it, or not finite, is refused with fmi2Error and a logged
 * message, and the old value is kept; a step that would leave a state
 * outside its range (or non-finite) is refused the same way and the state
 * stays what it was before the step. The instance stays usable after both.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "vessel_casadi.h"
#include "vessel_vr.h"

typedef enum { ST_INSTANTIATED, ST_INIT, ST_STEP, ST_TERMINATED, ST_ERROR } Phase;

typedef struct {
    double r[N_REAL];
    int n_sub;
    double time;
    Phase phase;
    char *name;
    const fmi2CallbackFunctions *cb;
    fmi2Boolean logging;
    /* CasADi work memory */
    const casadi_real **arg;
    casadi_real **res;
    casadi_int *iw;
    casadi_real *w;
} Comp;

static const double START[N_REAL] = START_VALUES;
static const double VMIN[N_REAL] = VAR_MIN_VALUES;
static const double VMAX[N_REAL] = VAR_MAX_VALUES;
static const char *const VNAME[N_REAL] = VAR_NAMES;
static const char *const VUNIT[N_REAL] = VAR_UNITS;

/* logmsg, fail, range_problem_of, step_size_problem and the FMI functions shared with MotionControl.fmu */
#define FMU2_COMP Comp
#include "fmu2_common.h"

/* outputs from the initial-state parameters (used until the first step) */
static void outputs_from_start(Comp *c) {
    int i;
    for (i = 0; i < 3; i++) c->r[VR_ETA + i] = c->r[VR_ETA0 + i];
    for (i = 0; i < 3; i++) c->r[VR_NU + i] = c->r[VR_NU0 + i];
    c->r[VR_ETA + 2] = atan2(sin(c->r[VR_ETA + 2]), cos(c->r[VR_ETA + 2]));
    for (i = 0; i < N_THR; i++) {
        c->r[VR_THRUST_ACTUAL + i] = 0.0;
        c->r[VR_AZIMUTH_ACTUAL + i] = c->r[VR_AZIMUTH0 + i];
    }
    for (i = 0; i < 3; i++) c->r[VR_TAU + i] = 0.0;
}

/* ---------------------------------------------------------------- common */
fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type type, fmi2String guid,
                              fmi2String resourceLocation, const fmi2CallbackFunctions *functions,
                              fmi2Boolean visible, fmi2Boolean loggingOn) {
    Comp *c;
    casadi_int sz_arg, sz_res, sz_iw, sz_w, a2, r2, i2, w2;
    (void)resourceLocation; (void)visible;
    if (type != fmi2CoSimulation) {
        if (functions && functions->logger)
            functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                              "fmi2Instantiate: only fmi2CoSimulation is supported");
        return NULL;
    }
    if (!guid || strcmp(guid, MODEL_GUID) != 0) {
        if (functions && functions->logger)
            functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                              "fmi2Instantiate: GUID mismatch (expected %s)", MODEL_GUID);
        return NULL;
    }
    c = (Comp *)calloc(1, sizeof(Comp));
    if (!c) return NULL;
    c->name = (char *)malloc(strlen(instanceName ? instanceName : "Vessel") + 1);
    strcpy(c->name, instanceName ? instanceName : "Vessel");
    c->cb = functions;
    c->logging = loggingOn;
    memcpy(c->r, START, sizeof START);
    c->n_sub = N_SUB_BUILT;
    plant_step_work(&sz_arg, &sz_res, &sz_iw, &sz_w);
    plant_wrench_work(&a2, &r2, &i2, &w2);
    if (a2 > sz_arg) sz_arg = a2;
    if (r2 > sz_res) sz_res = r2;
    if (i2 > sz_iw) sz_iw = i2;
    if (w2 > sz_w) sz_w = w2;
    c->arg = (const casadi_real **)calloc(sz_arg + 1, sizeof(casadi_real *));
    c->res = (casadi_real **)calloc(sz_res + 1, sizeof(casadi_real *));
    c->iw = (casadi_int *)calloc(sz_iw + 1, sizeof(casadi_int));
    c->w = (casadi_real *)calloc(sz_w + 1, sizeof(casadi_real));
    outputs_from_start(c);
    c->phase = ST_INSTANTIATED;
    return c;
}

void fmi2FreeInstance(fmi2Component comp) {
    Comp *c = (Comp *)comp;
    if (!c) return;
    free(c->arg); free(c->res); free(c->iw); free(c->w); free(c->name);
    free(c);
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp) {
    Comp *c = (Comp *)comp;
    c->phase = ST_INIT;
    outputs_from_start(c);
    return fmi2OK;
}

fmi2Status fmi2ExitInitializationMode(fmi2Component comp) {
    Comp *c = (Comp *)comp;
    outputs_from_start(c);
    c->arg[0] = &c->r[VR_THRUST_ACTUAL];
    c->arg[1] = &c->r[VR_AZIMUTH_ACTUAL];
    c->res[0] = &c->r[VR_TAU];
    if (plant_wrench(c->arg, c->res, c->iw, c->w, 0))
        return fail(c, "fmi2ExitInitializationMode", "wrench evaluation failed");
    c->phase = ST_STEP;
    return fmi2OK;
}

fmi2Status fmi2Terminate(fmi2Component comp) { ((Comp *)comp)->phase = ST_TERMINATED; return fmi2OK; }

fmi2Status fmi2Reset(fmi2Component comp) {
    Comp *c = (Comp *)comp;
    memcpy(c->r, START, sizeof START);
    c->n_sub = N_SUB_BUILT;
    c->time = 0.0;
    outputs_from_start(c);
    c->phase = ST_INSTANTIATED;
    return fmi2OK;
}

/* ------------------------------------------------------------- get / set */
fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    Comp *c = (Comp *)comp;
    size_t i;
    if (c->phase == ST_INIT || c->phase == ST_INSTANTIATED) outputs_from_start(c);
    for (i = 0; i < nvr; i++) {
        if (vr[i] >= N_REAL) {
            char d[64];
            snprintf(d, sizeof d, "no Real variable with value reference %u", (unsigned)vr[i]);
            return fail(c, "fmi2GetReal", d);
        }
        value[i] = c->r[vr[i]];
    }
    return fmi2OK;
}

static int is_settable(Comp *c, fmi2ValueReference vr) {
    if (vr >= VR_THRUST && vr < VR_THRUST + N_THR) return 1;
    if (vr >= VR_AZIMUTH && vr < VR_AZIMUTH + N_THR) return 1;
    if (vr >= VR_CURRENT && vr < VR_CURRENT + 2) return 1;
    if (vr >= VR_HULL && vr < VR_HULL + N_HULL) return 1;
#ifdef VR_WIND
    if (vr >= VR_WIND && vr < VR_WIND + 2) return 1;
#endif
    /* fixed parameters: only before initialisation ends */
    if (vr >= VR_ETA0 && vr < VR_AZIMUTH0 + N_THR)
        return c->phase == ST_INSTANTIATED || c->phase == ST_INIT;
    return 0;
}

/* Why value v is not valid for Real vr (NULL when it is); the text goes to buf. */
static const char *range_problem(fmi2ValueReference vr, double v, char *buf, size_t n) {
    return range_problem_of(VNAME[vr], VUNIT[vr], VMIN[vr], VMAX[vr], v, "", buf, n);
}

/* The hull masses must give a positive definite mass matrix (the sway-yaw block). */
static int mass_matrix_ok(const double *r) {
    double s = 0.5 * (r[VR_M23] + r[VR_M32]);
    return r[VR_M22] * r[VR_M33] - s * s > 0.0;
}

fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    Comp *c = (Comp *)comp;
    size_t i;
    char msg[400];
    for (i = 0; i < nvr; i++) {
        double old;
        if (vr[i] >= N_REAL) {
            snprintf(msg, sizeof msg, "no Real variable with value reference %u", (unsigned)vr[i]);
            return fail(c, "fmi2SetReal", msg);
        }
        if (!is_settable(c, vr[i])) {
            snprintf(msg, sizeof msg, "variable with value reference %u cannot be set now (output or fixed parameter)",
                     (unsigned)vr[i]);
            return fail(c, "fmi2SetReal", msg);
        }
        if (range_problem(vr[i], value[i], msg, sizeof msg)) return fail(c, "fmi2SetReal", msg);
        old = c->r[vr[i]];
        c->r[vr[i]] = value[i];
        if (!mass_matrix_ok(c->r)) {
            c->r[vr[i]] = old;
            snprintf(msg, sizeof msg, "%s = %.17g: the mass matrix would not be positive definite "
                     "(m22 m33 - ((m23 + m32) / 2)^2 <= 0); value not taken", VNAME[vr[i]], value[i]);
            return fail(c, "fmi2SetReal", msg);
        }
    }
    return fmi2OK;
}

fmi2Status fmi2GetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    Comp *c = (Comp *)comp;
    size_t i;
    for (i = 0; i < nvr; i++) {
        if (vr[i] != VR_N_SUB) return fail(c, "fmi2GetInteger", "no such Integer variable");
        value[i] = c->n_sub;
    }
    return fmi2OK;
}

fmi2Status fmi2SetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    Comp *c = (Comp *)comp;
    size_t i;
    for (i = 0; i < nvr; i++) {
        char d[96];
        if (vr[i] != VR_N_SUB) return fail(c, "fmi2SetInteger", "no such Integer variable");
        if (value[i] != N_SUB_BUILT) {
            snprintf(d, sizeof d, "n_sub is fixed at build time to %d (got %d); rebuild with --n-sub",
                     N_SUB_BUILT, (int)value[i]);
            return fail(c, "fmi2SetInteger", d);
        }
        c->n_sub = value[i];
    }
    return fmi2OK;
}

/* ------------------------------------------------------------------ step */
fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real t, fmi2Real h, fmi2Boolean noSetPrior) {
    Comp *c = (Comp *)comp;
    double x[6], xn[6], f[N_THR], a[N_THR], fn[N_THR], an[N_THR], dt;
    char msg[400];
    int i, k, m;
    (void)noSetPrior;
    if (c->phase != ST_STEP) return fail(c, "fmi2DoStep", "called outside step mode");
    if (step_size_problem(h, MAX_STEP_S, msg, sizeof msg)) return fail(c, "fmi2DoStep", msg);
    m = (int)ceil(h / MAX_INTERNAL_STEP_S - 1e-9);
    if (m < 1) m = 1;
    dt = h / m;
    for (i = 0; i < 3; i++) { x[i] = c->r[VR_ETA + i]; x[3 + i] = c->r[VR_NU + i]; }
    memcpy(f, &c->r[VR_THRUST_ACTUAL], sizeof f);
    memcpy(a, &c->r[VR_AZIMUTH_ACTUAL], sizeof a);
    for (k = 0; k < m; k++) {
        c->arg[0] = x;
        c->arg[1] = f;
        c->arg[2] = a;
        c->arg[3] = &c->r[VR_THRUST];
        c->arg[4] = &c->r[VR_AZIMUTH];
        c->arg[5] = &c->r[VR_CURRENT];
        c->arg[6] = &c->r[VR_HULL];
        c->arg[7] = &dt;
#ifdef VR_WIND
        c->arg[8] = &c->r[VR_WIND];
#endif
        c->res[0] = xn;
        c->res[1] = fn;
        c->res[2] = an;
        if (plant_step(c->arg, c->res, c->iw, c->w, 0))
            return fail(c, "fmi2DoStep", "plant step evaluation failed");
        memcpy(x, xn, sizeof x);
        memcpy(f, fn, sizeof f);
        memcpy(a, an, sizeof a);
    }
    /* the new state must be finite and inside the output ranges, else nothing changes */
    for (i = 0; i < 6; i++) {
        fmi2ValueReference vr = (fmi2ValueReference)(i < 3 ? VR_ETA + i : VR_NU + i - 3);
        if (range_problem(vr, x[i], msg, sizeof msg)) {
            char full[480];
            snprintf(full, sizeof full, "step [%g, %g] s refused, the state would leave its valid range "
                     "(unstable hull parameters?): %s; state kept at t = %g s", t, t + h, msg, c->time);
            return fail(c, "fmi2DoStep", full);
        }
    }
    for (i = 0; i < 3; i++) { c->r[VR_ETA + i] = x[i]; c->r[VR_NU + i] = x[3 + i]; }
    memcpy(&c->r[VR_THRUST_ACTUAL], f, sizeof f);
    memcpy(&c->r[VR_AZIMUTH_ACTUAL], a, sizeof a);
    c->arg[0] = &c->r[VR_THRUST_ACTUAL];
    c->arg[1] = &c->r[VR_AZIMUTH_ACTUAL];
    c->res[0] = &c->r[VR_TAU];
    if (plant_wrench(c->arg, c->res, c->iw, c->w, 0)) return fail(c, "fmi2DoStep", "wrench evaluation failed");
    c->time = t + h;
    return fmi2OK;
}
