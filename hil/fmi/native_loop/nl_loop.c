/*
 * The closed loop of hil.loop.closed_loop.ClosedLoop in one C call: the native
 * Vessel (vessel_fmu2.c, prefix nlv_) and MotionControl (motion_fmu2.c, prefix
 * nlmc_) compiled into one library and stepped in-process, without an FMI
 * host: per step k (t_k = k dt)
 *   1. the plant outputs at t_k (eta, nu, thrusts, azimuths, wrench);
 *   2. MotionControl's inputs eta, nu <- the true state; nlmc_fmi2DoStep(t_k, dt):
 *      sensors, filter, motion control, allocation;
 *   3. row k of the log from both (a plan of columns made in Python from the
 *      co-simulation's log map, validity flags turning values into NaN);
 *   4. the plant's thrust / azimuth commands <- MotionControl's; nlv_fmi2DoStep.
 * With a wind series (speed, from per step, computed in Python from the scenario's wind field), the
 * wind at t_k is the plant's wind input for step k and, when MotionControl has wind inputs (its DP
 * wind feed-forward), the measured wind of its step k; the log's wind columns (plan source 3).
 * Value references come from Python (hil.fmi.native_loop), so this file
 * knows no variable table. The sensor-noise seed is a run-time value
 * (nl_pcg_state, read by MotionControl's reset at instantiation), and so are
 * the DP gains (MotionControl's DP_KP, DP_KD, DP_KI, DP_Z_MAX, made static
 * variables in the build's copy of motion_fmu2.c and set by nl_set_dp_gains): a tuning trial that
 * changes DP gains does not compile anything.
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "fmi2TypesPlatform.h"
#include "fmi2FunctionTypes.h"

#define NL_EXPORT __attribute__((visibility("default")))

fmi2InstantiateTYPE nlmc_fmi2Instantiate, nlv_fmi2Instantiate;
fmi2FreeInstanceTYPE nlmc_fmi2FreeInstance, nlv_fmi2FreeInstance;
fmi2EnterInitializationModeTYPE nlmc_fmi2EnterInitializationMode, nlv_fmi2EnterInitializationMode;
fmi2ExitInitializationModeTYPE nlmc_fmi2ExitInitializationMode, nlv_fmi2ExitInitializationMode;
fmi2GetRealTYPE nlmc_fmi2GetReal, nlv_fmi2GetReal;
fmi2SetRealTYPE nlmc_fmi2SetReal, nlv_fmi2SetReal;
fmi2DoStepTYPE nlmc_fmi2DoStep, nlv_fmi2DoStep;

/* the DP gains of this run: Kp, Kd, Ki (3x3, row-major), z_max (3) (nl_control.c) */
void nl_set_dp_gains(const double *g);
/* forget the previous run's QP warm start (mc_alloc.c, rewritten by hil.fmi.native_loop.warm_start_conic) */
void nl_alloc_reset(void);

/* the PCG64 state of the sensor noise: state hi, lo, increment hi, lo (see mc_params.h) */
unsigned long long nl_pcg_state[4];

static char nl_msg[512];
static int nl_msg_level;

static void nl_logger(fmi2ComponentEnvironment env, fmi2String name, fmi2Status status, fmi2String category,
                      fmi2String fmt, ...) {
    va_list ap;
    (void)env; (void)category;
    if (status < fmi2Error && nl_msg_level >= fmi2Error) return;   /* keep the first error */
    if ((int)status < nl_msg_level) return;
    nl_msg_level = (int)status;
    va_start(ap, fmt);
    {
        int n = snprintf(nl_msg, sizeof nl_msg, "%s: ", name ? name : "");
        if (n < 0) n = 0;
        if ((size_t)n < sizeof nl_msg) vsnprintf(nl_msg + n, sizeof nl_msg - (size_t)n, fmt, ap);
    }
    va_end(ap);
}

/* Run n_steps steps; returns the number of rows written (n_steps when complete), err holds why not. */
NL_EXPORT int nl_run(int n_steps, double dt, const unsigned long long *seed, const double *dp_gains,
                     const char *v_guid, int nvs, const unsigned *vs_vr, const double *vs_val,
                     int nvo, const unsigned *vo_vr,
                     int nvi, const unsigned *vi_vr, const int *vi_src,
                     const char *c_guid, int nci, const unsigned *ci_vr, const int *ci_src,
                     int nco, const unsigned *co_vr,
                     int ncol, const int *p_src, const int *p_idx, const int *p_flag,
                     const double *wind, int nvw, const unsigned *vw_vr, int ncw, const unsigned *cw_vr,
                     double *log, char *err, int nerr) {
    fmi2CallbackFunctions cb = {nl_logger, NULL, NULL, NULL, NULL};
    fmi2Component v = NULL, c = NULL;
    double vo[64], co[128], vi[32], ci[16];
    int k = 0, i;
    nl_msg[0] = 0; nl_msg_level = -1;
    err[0] = 0;
    if (nvo > 64 || nco > 128 || nvi > 32 || nci > 16) { snprintf(err, nerr, "too many variables"); return -1; }
    for (i = 0; i < 4; i++) nl_pcg_state[i] = seed[i];
    nl_set_dp_gains(dp_gains);
    nl_alloc_reset();
    v = nlv_fmi2Instantiate("vessel", fmi2CoSimulation, v_guid, "", &cb, fmi2False, fmi2False);
    c = nlmc_fmi2Instantiate("control", fmi2CoSimulation, c_guid, "", &cb, fmi2False, fmi2False);
    if (!v || !c) { snprintf(err, nerr, "instantiation failed: %s", nl_msg); goto done; }
    if (nlv_fmi2EnterInitializationMode(v) != fmi2OK || nlv_fmi2SetReal(v, vs_vr, nvs, vs_val) != fmi2OK ||
        nlv_fmi2ExitInitializationMode(v) != fmi2OK) {
        snprintf(err, nerr, "vessel initialisation failed: %s", nl_msg); goto done;
    }
    if (nlmc_fmi2EnterInitializationMode(c) != fmi2OK || nlmc_fmi2ExitInitializationMode(c) != fmi2OK) {
        snprintf(err, nerr, "control initialisation failed: %s", nl_msg); goto done;
    }
    for (k = 0; k < n_steps; k++) {
        double t = k * dt, *row = log + (size_t)k * (size_t)ncol;
        if (nlv_fmi2GetReal(v, vo_vr, nvo, vo) != fmi2OK) { snprintf(err, nerr, "vessel outputs: %s", nl_msg); break; }
        const double *w = wind ? wind + 2 * (size_t)k : NULL;      /* the wind at t_k: speed, from */
        for (i = 0; i < nci; i++) ci[i] = vo[ci_src[i]];
        if (w && ncw == 2 && nlmc_fmi2SetReal(c, cw_vr, 2, w) != fmi2OK) {
            snprintf(err, nerr, "MotionControl wind: %s", nl_msg); break;
        }
        if (nlmc_fmi2SetReal(c, ci_vr, nci, ci) != fmi2OK || nlmc_fmi2DoStep(c, t, dt, fmi2True) != fmi2OK ||
            nlmc_fmi2GetReal(c, co_vr, nco, co) != fmi2OK) {
            snprintf(err, nerr, "MotionControl: %s", nl_msg); break;
        }
        for (i = 0; i < ncol; i++) {
            double x;
            switch (p_src[i]) {
            case 0: x = t; break;
            case 1: x = vo[p_idx[i]]; break;
            case 3: x = w ? w[p_idx[i]] : NAN; break;
            default: x = (p_flag[i] >= 0 && co[p_flag[i]] == 0.0) ? NAN : co[p_idx[i]]; break;
            }
            row[i] = x;
        }
        for (i = 0; i < nvi; i++) vi[i] = co[vi_src[i]];
        if ((w && nvw == 2 && nlv_fmi2SetReal(v, vw_vr, 2, w) != fmi2OK) ||
            nlv_fmi2SetReal(v, vi_vr, nvi, vi) != fmi2OK || nlv_fmi2DoStep(v, t, dt, fmi2True) != fmi2OK) {
            snprintf(err, nerr, "Vessel: %s", nl_msg);
            k++;                      /* row k is logged (as the Python loop logs before it advances) */
            break;
        }
    }
done:
    if (c) nlmc_fmi2FreeInstance(c);
    if (v) nlv_fmi2FreeInstance(v);
    return k;
}
