/*
 * Native MotionControl: FMI 2.0 co-simulation, no Python in the process.
 *
 * One fmi2DoStep(t, h) is what hil.fmu.control.MotionControlSlave.advance
 * does with the Python cores, in the same order:
 *   1. a new order (order, order_id changed) is checked before anything moves;
 *   2. sensors   (guidance.navigation.SensorSuite): GNSS / compass samples of
 *                the true state inputs, seeded noise drawn exactly as numpy's
 *                default_rng (PCG64 + ziggurat, rng.c);
 *   3. filter    (guidance.navigation.NavigationFilter): the constant-velocity
 *                Kalman filter, same predict / update / extrapolation;
 *   4. the order is applied (set_station / set_path);
 *   5. motion    (guidance.motion.MotionController): LOS with waypoint
 *                switching, heading and surge autopilots, DP, the DP
 *                hand-over and the switch to station keeping at the path end;
 *   6. allocation (allocation.AzimuthAllocator): the compiled allocation
 *                step generated from the allocator's own CasADi Function
 *                (mc_alloc.c, DAQP inside), plus its acceptance rules;
 *   7. outputs.
 * Every number (gains, limits, reference models, sensor rates, noise, the
 * PCG64 seed state, the allocator's mode blocks) comes from mc_params.h,
 * written at build time from the Python objects of the bundled scenario:
 * nothing is typed in twice. This file holds the logic only, once.
 */
#include <math.h>
#include <pthread.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "fmi2Functions.h"
#include "mc_alloc.h"
#include "mc_params.h"

#define TWO_PI (2.0 * M_PI)

/* ------------------------------------------------------------ helpers */
static double py_min(double a, double b) { return b < a ? b : a; }
static double py_max(double a, double b) { return b > a ? b : a; }
static double clampd(double x, double lim) { return py_min(py_max(x, -lim), lim); }

/* Python's float modulo (result has the sign of the divisor) */
static double py_mod(double a, double b) {
    double m = fmod(a, b);
    if (m != 0.0) {
        if ((b < 0) != (m < 0)) m += b;
    } else {
        m = copysign(0.0, b);
    }
    return m;
}

/* vessel_model.angles.wrap_angle for a float: [-pi, pi) */
static double wrap_angle(double a) {
    double out = py_mod(a + M_PI, TWO_PI) - M_PI;
    return out >= M_PI ? out - TWO_PI : out;
}

#include "mc_rng.h"

/* ------------------------------------------------------- reference model */
typedef struct { double w, z, rate_max, accel_max; int angle; double x, v, a; } Ref3;

static void ref_init(Ref3 *r, const double d[4], int angle) {
    r->w = d[0]; r->z = d[1]; r->rate_max = d[2]; r->accel_max = d[3]; r->angle = angle;
    r->x = r->v = r->a = 0.0;
}
static void ref_reset(Ref3 *r, double x, double v, double a) {
    r->x = x; r->v = v; r->a = a;
    if (r->angle) r->x = wrap_angle(r->x);
}
static void ref_step(Ref3 *r, double target, double dt, double out[3]) {
    double w = r->w, z = r->z, err = target - r->x, jerk, a, v, x;
    if (r->angle) err = wrap_angle(err);
    jerk = w * w * w * err - (2 * z + 1) * w * w * r->v - (2 * z + 1) * w * r->a;
    a = r->a + dt * jerk;
    a = py_min(py_max(a, -r->accel_max), r->accel_max);
    v = r->v + dt * a;
    if (v > r->rate_max || v < -r->rate_max) {
        v = py_min(py_max(v, -r->rate_max), r->rate_max);
        a = ((v > 0) == (a > 0)) ? 0.0 : a;
    }
    x = r->x + dt * v;
    if (r->angle) x = wrap_angle(x);
    r->x = x; r->v = v; r->a = a;
    out[0] = x; out[1] = v; out[2] = a;
}

/* ---------------------------------------------------------------- state */
typedef struct {
    double wp[MAX_WAYPOINTS][2], ang[MAX_WAYPOINTS], len[MAX_WAYPOINTS], spd[MAX_WAYPOINTS];
    int n;
    double acc_r;
} PathC;

typedef struct {
    /* FMI */
    double r[N_VARS];
    int iv[N_VARS];
    double time;
    int phase;
    char *name;
    const fmi2CallbackFunctions *cb;
    fmi2Boolean logging;
    /* sensors */
    Pcg64 rng;
    double next_gnss, next_compass;
    /* navigation filter */
    double kx[6], kP[6][6];
    int has_t_fused;
    double t_fused, t_nav;
    int init_pos, init_psi;
    double dt_cache_key[16], dt_cache_val[16];
    int n_dt_cache;
    /* motion controller */
    int mode;            /* -1 none, 0 path following, 1 station keeping */
    PathC path;
    int has_path;
    int los_wp, los_finished, los_reached;
    int has_last_los;
    int last_wp, last_reached, last_finished;
    int reset_autopilots, handover;
    double beta;
    double sway_z;                 /* integral of the cross-track error in transit [m s] */
    Ref3 href; double hz;          /* heading */
    double u_r, sz;                /* speed */
    Ref3 dref[3]; double dz[3]; double sp[3]; int has_sp, needs_reset;   /* DP */
    /* allocator */
    double a_f[N_THR], a_alpha[N_THR];
    double a_mem[N_MEM];           /* demand memory of the allocation step (in r, updated in out) */
    /* order */
    int order_key0, order_key1;
    /* CasADi work memory */
    const casadi_real **arg;
    casadi_real **res;
    casadi_int *iw;
    casadi_real *w;
} Mc;

enum { ST_INSTANTIATED, ST_INIT, ST_STEP, ST_TERMINATED };

static const double START[N_VARS] = START_VALUES;
static const double VMIN[N_VARS] = VAR_MIN_VALUES;
static const double VMAX[N_VARS] = VAR_MAX_VALUES;
static const char *const VNAME[N_VARS] = VAR_NAMES;
static const char *const VUNIT[N_VARS] = VAR_UNITS;
static const char VTYPE[N_VARS] = VAR_TYPES;     /* 'R' Real, 'I' Integer */
static const char VCAUS[N_VARS] = VAR_CAUSALITY; /* 'i' input, 'o' output */

static pthread_mutex_t alloc_lock = PTHREAD_MUTEX_INITIALIZER;

/* logmsg, fail, range_problem_of, step_size_problem and the FMI functions shared with Vessel.fmu */
#define FMU2_COMP Mc
#include "fmu2_common.h"

/* ------------------------------------------------------------------ path */
/* guidance.path.Path checks; returns NULL or why the path is refused */
static const char *path_make(PathC *p, int n, const double *north, const double *east, const double *speeds,
                             double acc_r, char *buf, size_t nb) {
    int i;
    if (n < 2 || n > MAX_WAYPOINTS) {
        snprintf(buf, nb, "path_n: expected 2..%d waypoints for a path order, got %d; order not taken",
                 MAX_WAYPOINTS, n);
        return buf;
    }
    p->n = n;
    p->acc_r = acc_r;
    for (i = 0; i < n; i++) { p->wp[i][0] = north[i]; p->wp[i][1] = east[i]; }
    for (i = 0; i < n - 1; i++) {
        double dn = north[i + 1] - north[i], de = east[i + 1] - east[i];
        p->len[i] = hypot(dn, de);
        p->ang[i] = atan2(de, dn);
        p->spd[i] = speeds[i];
        if (p->len[i] <= acc_r) {
            snprintf(buf, nb, "path_north[%d]: leg %d is %.2f m long; expected legs longer than the acceptance "
                     "radius %g m; order not taken", i + 2, i, p->len[i], acc_r);
            return buf;
        }
        if (!(speeds[i] > 0.0)) {
            snprintf(buf, nb, "path_speed[%d]: expected a positive speed, got %g; order not taken", i + 1, speeds[i]);
            return buf;
        }
    }
    return NULL;
}

/* ----------------------------------------------------------------- sensors */
static void sensors_step(Mc *c, double t, const double x[3], int *has_g, double g[2], int *has_c, double *cpsi) {
    const double eps = 1e-9;
    *has_g = *has_c = 0;
    if (t + eps >= c->next_gnss) {
        g[0] = x[0]; g[1] = x[1];
        if (SIG_P > 0) {
            double z0 = normal_ziggurat(&c->rng), z1 = normal_ziggurat(&c->rng);
            g[0] += 0.0 + SIG_P * z0;
            g[1] += 0.0 + SIG_P * z1;
        }
        *has_g = 1;
        c->next_gnss += 1.0 / GNSS_RATE_HZ;
        if (c->next_gnss <= t) c->next_gnss = t + 1.0 / GNSS_RATE_HZ;
    }
    if (t + eps >= c->next_compass) {
        double psi = x[2];
        if (SIG_PSI > 0) psi += 0.0 + SIG_PSI * normal_ziggurat(&c->rng);
        *cpsi = wrap_angle(psi);
        *has_c = 1;
        c->next_compass += 1.0 / COMPASS_RATE_HZ;
        if (c->next_compass <= t) c->next_compass = t + 1.0 / COMPASS_RATE_HZ;
    }
}

/* ------------------------------------------------------- navigation filter */
static double py_round9_key(double dt) { return nearbyint(dt * 1e9); }

static void kf_predict(Mc *c, double dt) {
    double F[6][6] = {{0}}, Q[6][6] = {{0}}, FP[6][6], P[6][6], x[6], key, d;
    int i, j, k, hit = -1;
    key = py_round9_key(dt);
    for (i = 0; i < c->n_dt_cache; i++) if (c->dt_cache_key[i] == key) { hit = i; break; }
    if (hit >= 0) {
        d = c->dt_cache_val[hit];  /* the filter caches F, Q by round(dt, 9): the first dt of that key */
    } else {
        d = dt;
        if (c->n_dt_cache < 16) { c->dt_cache_key[c->n_dt_cache] = key; c->dt_cache_val[c->n_dt_cache++] = dt; }
    }
    for (i = 0; i < 6; i++) F[i][i] = 1.0;
    F[0][3] = F[1][4] = F[2][5] = d;
    {
        double q00 = 0.25 * pow(d, 4), q01 = 0.5 * pow(d, 3), q11 = pow(d, 2);
        const double var[3] = {ACCEL_VAR, ACCEL_VAR, YAW_VAR};
        for (i = 0; i < 3; i++) {
            Q[i][i] = q00 * var[i]; Q[i][i + 3] = q01 * var[i];
            Q[i + 3][i] = q01 * var[i]; Q[i + 3][i + 3] = q11 * var[i];
        }
    }
    for (i = 0; i < 6; i++) {
        x[i] = 0.0;
        for (k = 0; k < 6; k++) x[i] += F[i][k] * c->kx[k];
    }
    memcpy(c->kx, x, sizeof x);
    for (i = 0; i < 6; i++) for (j = 0; j < 6; j++) {
        FP[i][j] = 0.0;
        for (k = 0; k < 6; k++) FP[i][j] += F[i][k] * c->kP[k][j];
    }
    for (i = 0; i < 6; i++) for (j = 0; j < 6; j++) {
        P[i][j] = 0.0;
        for (k = 0; k < 6; k++) P[i][j] += FP[i][k] * F[j][k];
        P[i][j] = 1.0 * P[i][j] + Q[i][j];
    }
    memcpy(c->kP, P, sizeof P);
}

/* inverse of a small symmetric positive definite matrix (m <= 3), Gauss-Jordan */
static void small_inv(int m, double S[3][3], double Si[3][3]) {
    double A[3][6];
    int i, j, k;
    for (i = 0; i < m; i++) for (j = 0; j < 2 * m; j++) A[i][j] = j < m ? S[i][j] : (j - m == i ? 1.0 : 0.0);
    for (k = 0; k < m; k++) {
        int piv = k;
        for (i = k + 1; i < m; i++) if (fabs(A[i][k]) > fabs(A[piv][k])) piv = i;
        if (piv != k) for (j = 0; j < 2 * m; j++) { double tmp = A[k][j]; A[k][j] = A[piv][j]; A[piv][j] = tmp; }
        {
            double p = A[k][k];
            for (j = 0; j < 2 * m; j++) A[k][j] /= p;
        }
        for (i = 0; i < m; i++) if (i != k) {
            double f = A[i][k];
            for (j = 0; j < 2 * m; j++) A[i][j] -= f * A[k][j];
        }
    }
    for (i = 0; i < m; i++) for (j = 0; j < m; j++) Si[i][j] = A[i][j + m];
}

/* filterpy KalmanFilter.update with a selection H (rows idx) and diagonal R */
static void kf_update(Mc *c, int m, const int idx[3], const double z[3], const double Rd[3]) {
    double PHT[6][3], S[3][3], Si[3][3], K[6][3], y[3], IKH[6][6], T[6][6], P[6][6];
    int i, j, k;
    for (i = 0; i < m; i++) y[i] = z[i] - c->kx[idx[i]];
    for (i = 0; i < 6; i++) for (j = 0; j < m; j++) PHT[i][j] = c->kP[i][idx[j]];
    for (i = 0; i < m; i++) for (j = 0; j < m; j++) S[i][j] = PHT[idx[i]][j] + (i == j ? Rd[i] : 0.0);
    small_inv(m, S, Si);
    for (i = 0; i < 6; i++) for (j = 0; j < m; j++) {
        K[i][j] = 0.0;
        for (k = 0; k < m; k++) K[i][j] += PHT[i][k] * Si[k][j];
    }
    for (i = 0; i < 6; i++) {
        double s = 0.0;
        for (k = 0; k < m; k++) s += K[i][k] * y[k];
        c->kx[i] = c->kx[i] + s;
    }
    for (i = 0; i < 6; i++) for (j = 0; j < 6; j++) IKH[i][j] = (i == j ? 1.0 : 0.0);
    for (i = 0; i < 6; i++) for (k = 0; k < m; k++) IKH[i][idx[k]] -= K[i][k];
    for (i = 0; i < 6; i++) for (j = 0; j < 6; j++) {
        T[i][j] = 0.0;
        for (k = 0; k < 6; k++) T[i][j] += IKH[i][k] * c->kP[k][j];
    }
    for (i = 0; i < 6; i++) for (j = 0; j < 6; j++) {
        double a = 0.0, b = 0.0;
        for (k = 0; k < 6; k++) a += T[i][k] * IKH[j][k];
        for (k = 0; k < m; k++) b += K[i][k] * Rd[k] * K[j][k];
        P[i][j] = a + b;
    }
    memcpy(c->kP, P, sizeof P);
}

static void nav_estimate(Mc *c, double eta[3], double nu[3]) {
    double n = c->kx[0], e = c->kx[1], psi = c->kx[2], nd = c->kx[3], ed = c->kx[4], r = c->kx[5];
    double h = !c->has_t_fused ? 0.0 : c->t_nav - c->t_fused, cs, sn;
    if (h > 0.0) { n = n + h * nd; e = e + h * ed; psi = wrap_angle(psi + h * r); }
    cs = cos(psi); sn = sin(psi);
    eta[0] = n; eta[1] = e; eta[2] = psi;
    nu[0] = cs * nd + sn * ed; nu[1] = -sn * nd + cs * ed; nu[2] = r;
}

static void nav_step(Mc *c, double t, int has_g, const double g[2], int has_c, double cpsi) {
    double zpsi = cpsi;
    if (!has_g && !has_c) { c->t_nav = t; return; }
    if (c->has_t_fused && t > c->t_fused) kf_predict(c, t - c->t_fused);
    c->t_fused = t; c->has_t_fused = 1;
    c->t_nav = t;
    if (has_g && !c->init_pos) {
        c->kx[0] = g[0]; c->kx[1] = g[1];
        c->kP[0][0] = c->kP[1][1] = R_GNSS;
        c->init_pos = 1;
        has_g = 0;
    }
    if (has_c && !c->init_psi) {
        c->kx[2] = cpsi;
        c->kP[2][2] = R_COMPASS;
        c->init_psi = 1;
        has_c = 0;
    }
    if (has_c) zpsi = c->kx[2] + wrap_angle(cpsi - c->kx[2]);
    if (has_g && has_c) {
        const int idx[3] = {0, 1, 2};
        const double z[3] = {g[0], g[1], zpsi}, R[3] = {R_GNSS, R_GNSS, R_COMPASS};
        kf_update(c, 3, idx, z, R);
    } else if (has_g) {
        const int idx[3] = {0, 1, 0};
        const double z[3] = {g[0], g[1], 0.0}, R[3] = {R_GNSS, R_GNSS, 0.0};
        kf_update(c, 2, idx, z, R);
    } else if (has_c) {
        const int idx[3] = {2, 0, 0};
        const double z[3] = {zpsi, 0.0, 0.0}, R[3] = {R_COMPASS, 0.0, 0.0};
        kf_update(c, 1, idx, z, R);
    }
    c->kx[2] = wrap_angle(c->kx[2]);
}

/* ------------------------------------------------------------- controllers */
static const double HEADING_REF[4] = HEADING_REF_DESIGN;
static const double DP_REF[4] = DP_REF_DESIGN;
static const double DP_HEADING_REF[4] = DP_HEADING_REF_DESIGN;
static const double DP_M[3][3] = DP_M_MATRIX, DP_DL[3][3] = DP_DL_MATRIX;
static const double DP_KP[3][3] = DP_KP_MATRIX, DP_KD[3][3] = DP_KD_MATRIX, DP_KI[3][3] = DP_KI_MATRIX;
static const double DP_TAU_MAX[3] = DP_TAU_MAX_VALUES, DP_Z_MAX[3] = DP_Z_MAX_VALUES;
#if WIND_FF
static const double WIND_W[] = WIND_PARAMS;
#endif

static void heading_reset(Mc *c, double psi, double r) { ref_reset(&c->href, psi, r, 0.0); c->hz = 0.0; }

static double heading_step(Mc *c, double psi_cmd, double psi, double r, double dt, double *psi_r_out) {
    double ref[3], e, de, u_ff, n_cmd, sat;
    ref_step(&c->href, psi_cmd, dt, ref);
    e = wrap_angle(psi - ref[0]);
    de = r - ref[1];
    u_ff = HDG_M * ref[2] + HDG_D * ref[1];
    n_cmd = u_ff - HDG_KP * e - HDG_KD * de - HDG_KI * c->hz;
    sat = clampd(n_cmd, HDG_LIMIT);
    if (sat == n_cmd || (n_cmd > 0) == (e > 0)) c->hz = clampd(c->hz + dt * e, HDG_Z_MAX);
    *psi_r_out = ref[0];
    return sat;
}

static double steady_force(Mc *c, double u) {
    double out;
    c->arg[0] = &u;
    c->res[0] = &out;
    mc_steady_force(c->arg, c->res, c->iw, c->w, 0);
    return out;
}

static double speed_step(Mc *c, double u_cmd, double u, double dt) {
    double du = clampd(u_cmd - c->u_r, SPD_ACCEL_MAX * dt), a_r, e, x_cmd, sat;
    c->u_r += du;
    a_r = dt > 0 ? du / dt : 0.0;
    e = c->u_r - u;
    x_cmd = SPD_M * a_r + steady_force(c, c->u_r) + SPD_KP * e + SPD_KI * c->sz;
    sat = clampd(x_cmd, SPD_LIMIT);
    if (sat == x_cmd || (x_cmd > 0) != (e > 0)) c->sz = clampd(c->sz + dt * e, SPD_Z_MAX);
    return sat;
}

static void dp_reset_reference(Mc *c, const double eta[3], const double nu[3]) {
    double cs = cos(eta[2]), sn = sin(eta[2]);
    double n_dot = cs * nu[0] - sn * nu[1], e_dot = sn * nu[0] + cs * nu[1];
    ref_reset(&c->dref[0], eta[0], n_dot, 0.0);
    ref_reset(&c->dref[1], eta[1], e_dot, 0.0);
    ref_reset(&c->dref[2], eta[2], nu[2], 0.0);
    c->dz[0] = c->dz[1] = c->dz[2] = 0.0;
    c->needs_reset = 0;
}

static void set_station(Mc *c, double n, double e, double heading, const double *eta, const double *nu) {
    c->sp[0] = n; c->sp[1] = e; c->sp[2] = wrap_angle(heading);
    c->has_sp = 1;
    if (eta) dp_reset_reference(c, eta, nu); else c->needs_reset = 1;
    c->mode = 1;
}

static void set_path(Mc *c, const PathC *p) {
    c->handover = DP_HANDOVER && c->mode == 1;
    c->path = *p;
    c->has_path = 1;
    c->sway_z = 0.0;
    c->los_wp = 1; c->los_finished = 0; c->los_reached = 0;
    c->mode = 0;
    c->reset_autopilots = 1;
    c->has_last_los = 0;
}

static void dp_step(Mc *c, double dt, const double eta[3], const double nu[3], double tau_out[3]) {
    double n[3], e_[3], p[3], cs, sn, dn, de, e[3], nu_r[3], nu_r_dot[3], e_d[3], tau[3];
    int i, k;
    if (c->needs_reset) dp_reset_reference(c, eta, nu);
    ref_step(&c->dref[0], c->sp[0], dt, n);
    ref_step(&c->dref[1], c->sp[1], dt, e_);
    ref_step(&c->dref[2], c->sp[2], dt, p);
    cs = cos(eta[2]); sn = sin(eta[2]);
    dn = eta[0] - n[0]; de = eta[1] - e_[0];
    e[0] = cs * dn + sn * de; e[1] = -sn * dn + cs * de; e[2] = wrap_angle(eta[2] - p[0]);
    nu_r[0] = cs * n[1] + sn * e_[1]; nu_r[1] = -sn * n[1] + cs * e_[1]; nu_r[2] = p[1];
    nu_r_dot[0] = cs * n[2] + sn * e_[2]; nu_r_dot[1] = -sn * n[2] + cs * e_[2]; nu_r_dot[2] = p[2];
    for (i = 0; i < 3; i++) e_d[i] = nu[i] - nu_r[i];
    for (i = 0; i < 3; i++) {
        double a = 0, b = 0, kp = 0, kd = 0, ki = 0;
        for (k = 0; k < 3; k++) {
            a += DP_M[i][k] * nu_r_dot[k]; b += DP_DL[i][k] * nu_r[k];
            kp += DP_KP[i][k] * e[k]; kd += DP_KD[i][k] * e_d[k]; ki += DP_KI[i][k] * c->dz[k];
        }
        tau[i] = a + b - kp - kd - ki;
    }
#if WIND_FF
    {
        /* the DP wind feed-forward (guidance.controllers.DPController): minus the wind load at the estimate,
           from the measured wind (the wind_speed / wind_from inputs), before the saturation */
        double psi = eta[2], u = nu[0], v = nu[1], V = c->r[VR_WIND_SPEED], from = c->r[VR_WIND_FROM], w[3];
        c->arg[0] = &psi; c->arg[1] = &u; c->arg[2] = &v; c->arg[3] = &V; c->arg[4] = &from; c->arg[5] = WIND_W;
        c->res[0] = w;
        mc_wind_load(c->arg, c->res, c->iw, c->w, 0);
        for (i = 0; i < 3; i++) tau[i] = tau[i] + -w[i];
    }
#endif
    for (i = 0; i < 3; i++) {
        double sat = py_min(py_max(tau[i], -DP_TAU_MAX[i]), DP_TAU_MAX[i]);
        int free_ = (sat == tau[i]) || ((tau[i] > 0) == (e[i] > 0));
        c->dz[i] = py_min(py_max(c->dz[i] + dt * e[i] * (free_ ? 1.0 : 0.0), -DP_Z_MAX[i]), DP_Z_MAX[i]);
        tau_out[i] = sat;
    }
}

typedef struct {
    double tau[3], psi_d, U_d, cross_track;
    int alloc_dp, mode, wp_index, reached;
    double station[3];
    int has_station;
} Ctl;

/* guidance.los.LOSGuidance.step */
static void los_leg_frame(const PathC *p, double north, double east, int leg, double *s, double *e) {
    double a = p->ang[leg], cs = cos(a), sn = sin(a), dn = north - p->wp[leg][0], de = east - p->wp[leg][1];
    *s = cs * dn + sn * de;
    *e = -sn * dn + cs * de;
}

static void los_step(Mc *c, const double eta[3], double *psi_d, double *U_d, double *e_out) {
    const PathC *p = &c->path;
    double north = eta[0], east = eta[1], R2 = p->acc_r * p->acc_r, s_along, e;
    int last = p->n - 1, leg;
    if (c->los_reached == 0) {
        double s0, e0, dn = north - p->wp[0][0], de = east - p->wp[0][1];
        los_leg_frame(p, north, east, 0, &s0, &e0);
        if (s0 >= 0.0 || dn * dn + de * de <= R2) c->los_reached = 1;
    }
    while (!c->los_finished) {
        int k = c->los_wp;
        double dn, de;
        los_leg_frame(p, north, east, k - 1, &s_along, &e);
        dn = north - p->wp[k][0]; de = east - p->wp[k][1];
        if (dn * dn + de * de <= R2 || s_along >= p->len[k - 1]) {
            c->los_reached = (c->los_reached > k ? c->los_reached : k) + 1;
            if (k >= last) c->los_finished = 1; else c->los_wp = k + 1;
        } else {
            break;
        }
    }
    leg = c->los_wp - 1;
    los_leg_frame(p, north, east, leg, &s_along, &e);
    *psi_d = wrap_angle(p->ang[leg] - atan(e / LOOKAHEAD_M));
    *U_d = c->los_finished ? 0.0 : p->spd[leg];
    *e_out = e;
    c->has_last_los = 1;
    c->last_wp = c->los_wp; c->last_reached = c->los_reached; c->last_finished = c->los_finished;
}

static void hold(Mc *c, double dt, const double eta[3], const double nu[3], Ctl *o) {
    dp_step(c, dt, eta, nu, o->tau);
    o->alloc_dp = 1; o->mode = 1;
    o->psi_d = c->sp[2]; o->U_d = 0.0; o->cross_track = NAN;
    o->wp_index = c->has_last_los ? c->last_wp : 0;
    o->reached = c->has_last_los ? c->last_reached : 0;
    memcpy(o->station, c->sp, sizeof c->sp);
    o->has_station = 1;
}

static int follow(Mc *c, double dt, const double eta[3], const double nu[3], Ctl *o) {
    double psi = eta[2], u = nu[0], v = nu[1], r = nu[2], psi_d, U_d, e, psi_r, n_cmd, x_cmd;
    if (c->reset_autopilots) {
        heading_reset(c, psi, r);
        c->u_r = u; c->sz = 0.0;
        c->beta = 0.0;
        c->reset_autopilots = 0;
    }
    los_step(c, eta, &psi_d, &U_d, &e);
    if (c->los_finished) return 0;
    if (c->handover && U_d > HANDOVER_SPEED_MAX) c->handover = 0;
    o->mode = 0; o->U_d = U_d; o->cross_track = e; o->wp_index = c->los_wp; o->reached = c->los_reached;
    o->has_station = 0;
    if (c->handover) {
        double dpsi, sd, cd, e_dot, f;
        n_cmd = heading_step(c, psi_d, psi, r, dt, &psi_r);
        x_cmd = speed_step(c, U_d, u, dt);
        dpsi = psi - c->path.ang[c->los_wp - 1];
        sd = sin(dpsi); cd = cos(dpsi);
        e_dot = u * sd + v * cd;
        f = -(HANDOVER_KP * e + HANDOVER_KD * e_dot);
        f = py_min(py_max(f, -HANDOVER_FORCE_MAX), HANDOVER_FORCE_MAX);
        o->tau[0] = x_cmd + f * sd; o->tau[1] = f * cd; o->tau[2] = n_cmd;
        o->alloc_dp = 2; o->psi_d = psi_d;  /* DP path following: the follow mode block */
        return 1;
    }
    {
        double beta = 0.0, k, pd, gain = CRAB_GAIN, y_cmd;
        if (CRAB_COMPENSATION && u > CRAB_MIN_SPEED) beta = py_min(py_max(atan2(v, u), -CRAB_MAX_RAD), CRAB_MAX_RAD);
        k = CRAB_FILTER_S <= dt ? 1.0 : dt / CRAB_FILTER_S;
        c->beta += k * (beta - c->beta);
        /* the crab gain scheduled with the leg speed (MotionDesign.crab_gain_schedule) */
        if (CRAB_GAIN_SCHEDULE && U_d > ANOMALY_SPEED) gain *= ANOMALY_SPEED / U_d;
        pd = wrap_angle(psi_d - gain * c->beta);
        n_cmd = heading_step(c, pd, psi, r, dt, &psi_r);
        x_cmd = speed_step(c, U_d, u, dt);
        x_cmd = py_max(py_max(x_cmd, STEER_MARGIN * fabs(n_cmd) / STEER_RATIO), TRANSIT_MIN_SURGE_N);
        y_cmd = -SWAY_DAMPING * v;
        if (TRANSIT_SWAY && U_d > HANDOVER_SPEED_MAX) {
            /* the transit sway loop (MotionDesign.transit_sway): cross-track PID along the path normal within
               the virtual rudder's lateral force beside the moment, |F| <= share tan(h) (X - |N| / k) */
            double dpsi = psi - c->path.ang[c->los_wp - 1], sd = sin(dpsi), cd = cos(dpsi), f_pd, f, lim, sat;
            f_pd = -(TRANSIT_SWAY_KP * e + TRANSIT_SWAY_KD * (u * sd + v * cd));
            f = f_pd - TRANSIT_SWAY_KI * c->sway_z;
            lim = TRANSIT_SWAY_SHARE * TRANSIT_LATERAL_RATIO * py_max(x_cmd - fabs(n_cmd) / STEER_RATIO, 0.0);
            sat = py_min(py_max(f, -lim), lim);
            if (sat == f || (f > 0) == (e > 0))
                c->sway_z = py_min(py_max(c->sway_z + dt * e, -TRANSIT_SWAY_Z_MAX), TRANSIT_SWAY_Z_MAX);
            y_cmd += sat * cd;
        }
        o->tau[0] = x_cmd; o->tau[1] = y_cmd; o->tau[2] = n_cmd;
        o->alloc_dp = 0; o->psi_d = pd;
    }
    return 1;
}

static void motion_step(Mc *c, double dt, const double eta[3], const double nu[3], Ctl *o) {
    if (c->mode < 0) set_station(c, eta[0], eta[1], eta[2], NULL, NULL);
    if (c->mode == 0) {
        if (follow(c, dt, eta, nu, o)) return;
        set_station(c, c->path.wp[c->path.n - 1][0], c->path.wp[c->path.n - 1][1], c->path.ang[c->path.n - 2],
                    eta, nu);
    }
    hold(c, dt, eta, nu, o);
}

/* ------------------------------------------------------------- allocation */
static const double MODE_BLOCK_DP[N_MODE_BLOCK] = MODE_BLOCK_DP_VALUES;
static const double MODE_BLOCK_TRANSIT[N_MODE_BLOCK] = MODE_BLOCK_TRANSIT_VALUES;
/* DP demand other than station keeping (path following): follow_idle_pull_weight */
static const double MODE_BLOCK_FOLLOW[N_MODE_BLOCK] = MODE_BLOCK_FOLLOW_VALUES;

static void wrench(Mc *c, const double f[N_THR], const double a[N_THR], double tau[3]) {
    c->arg[0] = f; c->arg[1] = a; c->res[0] = tau;
    mc_wrench(c->arg, c->res, c->iw, c->w, 0);
}

/* the thrusters the allocation step allocates on (all but a lost one; it keeps thrust 0 and its azimuth) */
static const int ALLOC_INDEX[N_ALLOC] = ALLOC_KEEP;

static void allocate(Mc *c, const double tau_d[3], int dp, double dt, double f_out[N_THR], double a_out[N_THR],
                     double tau_out[3], int *feasible, int *ok) {
    double raw[N_RAW], out[N_OUT], sum = 0.0, slack[3];
    int i, mem, flag;
    for (i = 0; i < 3; i++) raw[RAW_TAU + i] = tau_d[i];
    for (i = 0; i < N_ALLOC; i++) {
        raw[RAW_ALPHA0 + i] = c->a_alpha[ALLOC_INDEX[i]];
        raw[RAW_F0 + i] = c->a_f[ALLOC_INDEX[i]];
    }
    raw[RAW_STEP] = RATE_MAX * dt;
    memcpy(&raw[RAW_MODE], dp == 2 ? MODE_BLOCK_FOLLOW : dp ? MODE_BLOCK_DP : MODE_BLOCK_TRANSIT, sizeof MODE_BLOCK_DP);
    memcpy(&raw[RAW_MEM], c->a_mem, sizeof c->a_mem);
    for (i = 0; i < N_OUT; i++) out[i] = NAN;
    pthread_mutex_lock(&alloc_lock);
    mem = azimuth_allocation_checkout();
    c->arg[0] = raw; c->res[0] = out;
    flag = azimuth_allocation(c->arg, c->res, c->iw, c->w, mem);
    azimuth_allocation_release(mem);
    pthread_mutex_unlock(&alloc_lock);
    for (i = 0; i < N_OUT; i++) sum += out[i];
    (void)flag;
    if (isfinite(sum) && out[2 * N_ALLOC + 3] <= BOUND_TOL) {
        for (i = 0; i < N_ALLOC; i++) { c->a_f[ALLOC_INDEX[i]] = out[i]; c->a_alpha[ALLOC_INDEX[i]] = out[N_ALLOC + i]; }
        memcpy(c->a_mem, &out[OUT_MEM], sizeof c->a_mem);
        for (i = 0; i < 3; i++) { tau_out[i] = out[2 * N_ALLOC + i]; slack[i] = raw[i] - tau_out[i]; }
        *feasible = slack[0] * slack[0] + slack[1] * slack[1] + slack[2] * slack[2] <= FEAS_TOL2;
        *ok = 1;
    } else {
        logmsg(c, fmi2Warning, "logAll", "thrust allocation (%s): QP solver %s; repeating the last valid command",
               dp ? "dp" : "transit", isfinite(sum) ? "returned a point outside the bounds" : "returned non-finite values");
        wrench(c, c->a_f, c->a_alpha, tau_out);
        *feasible = 0;
        *ok = 0;
    }
    memcpy(f_out, c->a_f, sizeof c->a_f);
    memcpy(a_out, c->a_alpha, sizeof c->a_alpha);
}

/* ------------------------------------------------------------------- FMI */
static void reset_state(Mc *c) {
    int i;
    for (i = 0; i < N_VARS; i++) { c->r[i] = START[i]; c->iv[i] = (int)START[i]; }
    c->rng.s = (((unsigned __int128)PCG_STATE_HI) << 64) | PCG_STATE_LO;
    c->rng.inc = (((unsigned __int128)PCG_INC_HI) << 64) | PCG_INC_LO;
    c->next_gnss = c->next_compass = 0.0;
    memset(c->kx, 0, sizeof c->kx);
    memset(c->kP, 0, sizeof c->kP);
    {
        static const double p0[6] = KF_P0_DIAG;
        for (i = 0; i < 6; i++) c->kP[i][i] = p0[i];
    }
    c->has_t_fused = 0; c->t_fused = 0.0; c->t_nav = 0.0;
    c->init_pos = c->init_psi = 0;
    c->n_dt_cache = 0;
    c->mode = -1; c->has_path = 0; c->has_last_los = 0; c->handover = 0; c->beta = 0.0; c->sway_z = 0.0;
    ref_init(&c->href, HEADING_REF, 1); c->hz = 0.0;
    c->u_r = 0.0; c->sz = 0.0;
    ref_init(&c->dref[0], DP_REF, 0); ref_init(&c->dref[1], DP_REF, 0); ref_init(&c->dref[2], DP_HEADING_REF, 1);
    c->dz[0] = c->dz[1] = c->dz[2] = 0.0; c->has_sp = 0; c->needs_reset = 1;
    {
        static const double a0[N_THR] = ALPHA0_VALUES;
        static const double m0[N_MEM] = MEM_START_VALUES;
        for (i = 0; i < N_THR; i++) { c->a_alpha[i] = wrap_angle(a0[i]); c->a_f[i] = 0.0; }
        memcpy(c->a_mem, m0, sizeof c->a_mem);
    }
    /* the bundled scenario's own order, as hil.closed_loop.ClosedLoop sets it */
    if (INIT_HAS_PATH) {
        static const double wn[] = INIT_PATH_NORTH, we[] = INIT_PATH_EAST, ws[] = INIT_PATH_SPEED;
        PathC p;
        char buf[200];
        path_make(&p, INIT_PATH_N, wn, we, ws, INIT_PATH_ACC_R, buf, sizeof buf);
        set_path(c, &p);
    } else {
        static const double st[3] = INIT_STATION;
        set_station(c, st[0], st[1], st[2], NULL, NULL);
    }
    c->order_key0 = c->iv[VR_ORDER];
    c->order_key1 = c->iv[VR_ORDER_ID];
    /* idle outputs: zero thrust at the initial azimuths, everything else 0 */
    for (i = 0; i < N_VARS; i++) if (VCAUS[i] == 'o') c->r[i] = 0.0;
    {
        static const double a0[N_THR] = ALPHA0_VALUES;  /* as given, not wrapped (as the Python block) */
        for (i = 0; i < N_THR; i++) c->r[VR_AZIMUTH_CMD + i] = a0[i];
    }
}

fmi2Component fmi2Instantiate(fmi2String instanceName, fmi2Type type, fmi2String guid, fmi2String res,
                              const fmi2CallbackFunctions *functions, fmi2Boolean visible, fmi2Boolean loggingOn) {
    Mc *c;
    casadi_int sa, sr, si, sw, a2, r2, i2, w2;
    (void)res; (void)visible;
    if (type != fmi2CoSimulation || !guid || strcmp(guid, MODEL_GUID) != 0) {
        if (functions && functions->logger)
            functions->logger(functions->componentEnvironment, instanceName, fmi2Error, "logStatusError",
                              "fmi2Instantiate: %s", type != fmi2CoSimulation ? "only fmi2CoSimulation is supported"
                                                                           : "GUID mismatch");
        return NULL;
    }
    c = (Mc *)calloc(1, sizeof(Mc));
    if (!c) return NULL;
    c->name = (char *)malloc(strlen(instanceName ? instanceName : "MotionControl") + 1);
    strcpy(c->name, instanceName ? instanceName : "MotionControl");
    c->cb = functions;
    c->logging = loggingOn;
    azimuth_allocation_work(&sa, &sr, &si, &sw);
    mc_steady_force_work(&a2, &r2, &i2, &w2);
    if (a2 > sa) sa = a2; if (r2 > sr) sr = r2; if (i2 > si) si = i2; if (w2 > sw) sw = w2;
    mc_wrench_work(&a2, &r2, &i2, &w2);
    if (a2 > sa) sa = a2; if (r2 > sr) sr = r2; if (i2 > si) si = i2; if (w2 > sw) sw = w2;
#if WIND_FF
    mc_wind_load_work(&a2, &r2, &i2, &w2);
    if (a2 > sa) sa = a2; if (r2 > sr) sr = r2; if (i2 > si) si = i2; if (w2 > sw) sw = w2;
#endif
    c->arg = (const casadi_real **)calloc(sa + 1, sizeof(casadi_real *));
    c->res = (casadi_real **)calloc(sr + 1, sizeof(casadi_real *));
    c->iw = (casadi_int *)calloc(si + 1, sizeof(casadi_int));
    c->w = (casadi_real *)calloc(sw + 1, sizeof(casadi_real));
    pthread_mutex_lock(&alloc_lock);
    azimuth_allocation_incref();
    pthread_mutex_unlock(&alloc_lock);
    reset_state(c);
    c->phase = ST_INSTANTIATED;
    return c;
}

void fmi2FreeInstance(fmi2Component comp) {
    Mc *c = (Mc *)comp;
    if (!c) return;
    pthread_mutex_lock(&alloc_lock);
    azimuth_allocation_decref();
    pthread_mutex_unlock(&alloc_lock);
    free(c->arg); free(c->res); free(c->iw); free(c->w); free(c->name);
    free(c);
}

fmi2Status fmi2EnterInitializationMode(fmi2Component comp) { ((Mc *)comp)->phase = ST_INIT; return fmi2OK; }
fmi2Status fmi2ExitInitializationMode(fmi2Component comp) {
    Mc *c = (Mc *)comp;
    /* start values set during initialisation are the order the block starts with */
    c->order_key0 = c->iv[VR_ORDER];
    c->order_key1 = c->iv[VR_ORDER_ID];
    c->phase = ST_STEP;
    return fmi2OK;
}
fmi2Status fmi2Terminate(fmi2Component comp) { ((Mc *)comp)->phase = ST_TERMINATED; return fmi2OK; }
fmi2Status fmi2Reset(fmi2Component comp) {
    Mc *c = (Mc *)comp;
    reset_state(c);
    c->time = 0.0;
    c->phase = ST_INSTANTIATED;
    return fmi2OK;
}

static const char *range_problem(fmi2ValueReference vr, double v, char *buf, size_t n) {
    return range_problem_of(VNAME[vr], VUNIT[vr], VMIN[vr], VMAX[vr], v, "; value not taken", buf, n);
}

static fmi2Status check_vr(Mc *c, const char *fn, fmi2ValueReference vr, char want) {
    char d[160];
    if (vr >= N_VARS || VTYPE[vr] != want) {
        snprintf(d, sizeof d, "no %s variable with value reference %u", want == 'R' ? "Real" : "Integer", (unsigned)vr);
        return fail(c, fn, d);
    }
    return fmi2OK;
}

fmi2Status fmi2GetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Real value[]) {
    Mc *c = (Mc *)comp;
    size_t i;
    for (i = 0; i < nvr; i++) {
        if (check_vr(c, "fmi2GetReal", vr[i], 'R') != fmi2OK) return fmi2Error;
        value[i] = c->r[vr[i]];
    }
    return fmi2OK;
}
fmi2Status fmi2GetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, fmi2Integer value[]) {
    Mc *c = (Mc *)comp;
    size_t i;
    for (i = 0; i < nvr; i++) {
        if (check_vr(c, "fmi2GetInteger", vr[i], 'I') != fmi2OK) return fmi2Error;
        value[i] = c->iv[vr[i]];
    }
    return fmi2OK;
}
fmi2Status fmi2SetReal(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Real value[]) {
    Mc *c = (Mc *)comp;
    size_t i;
    char msg[400];
    for (i = 0; i < nvr; i++) {
        if (check_vr(c, "fmi2SetReal", vr[i], 'R') != fmi2OK) return fmi2Error;
        if (VCAUS[vr[i]] != 'i') {
            snprintf(msg, sizeof msg, "%s is an output and cannot be set", VNAME[vr[i]]);
            return fail(c, "fmi2SetReal", msg);
        }
        if (range_problem(vr[i], value[i], msg, sizeof msg)) return fail(c, "fmi2SetReal", msg);
        c->r[vr[i]] = value[i];
    }
    return fmi2OK;
}
fmi2Status fmi2SetInteger(fmi2Component comp, const fmi2ValueReference vr[], size_t nvr, const fmi2Integer value[]) {
    Mc *c = (Mc *)comp;
    size_t i;
    char msg[400];
    for (i = 0; i < nvr; i++) {
        if (check_vr(c, "fmi2SetInteger", vr[i], 'I') != fmi2OK) return fmi2Error;
        if (VCAUS[vr[i]] != 'i') {
            snprintf(msg, sizeof msg, "%s is an output and cannot be set", VNAME[vr[i]]);
            return fail(c, "fmi2SetInteger", msg);
        }
        if (range_problem(vr[i], (double)value[i], msg, sizeof msg)) return fail(c, "fmi2SetInteger", msg);
        c->iv[vr[i]] = value[i];
    }
    return fmi2OK;
}

fmi2Status fmi2DoStep(fmi2Component comp, fmi2Real t, fmi2Real h, fmi2Boolean noSetPrior) {
    Mc *c = (Mc *)comp;
    char msg[400];
    double x[3], nu_true[3], g[2] = {0, 0}, cpsi = 0.0, eta[3], nu[3], f[N_THR], a[N_THR], tau_alloc[3];
    int has_g, has_c, new_order = 0, feasible, ok, i;
    PathC newp;
    Ctl o;
    (void)noSetPrior;
    if (c->phase != ST_STEP) return fail(c, "fmi2DoStep", "called outside step mode");
    if (step_size_problem(h, MAX_STEP_S, msg, sizeof msg)) return fail(c, "fmi2DoStep", msg);
    /* 1. a new order is checked before anything moves */
    if (c->iv[VR_ORDER] != c->order_key0 || c->iv[VR_ORDER_ID] != c->order_key1) {
        new_order = c->iv[VR_ORDER] == 1 ? 1 : 2;
        if (new_order == 2 && path_make(&newp, c->iv[VR_PATH_N], &c->r[VR_PATH_NORTH], &c->r[VR_PATH_EAST],
                                        &c->r[VR_PATH_SPEED], DESIGN_ACC_R, msg, sizeof msg))
            return fail(c, "fmi2DoStep", msg);
    }
    for (i = 0; i < 3; i++) { x[i] = c->r[VR_ETA + i]; nu_true[i] = c->r[VR_NU + i]; }
    (void)nu_true;
    /* 2.-3. sensors and the navigation filter */
    sensors_step(c, t, x, &has_g, g, &has_c, &cpsi);
    nav_step(c, t, has_g, g, has_c, cpsi);
    nav_estimate(c, eta, nu);
    /* 4. the order */
    if (new_order) {
        c->order_key0 = c->iv[VR_ORDER];
        c->order_key1 = c->iv[VR_ORDER_ID];
        if (new_order == 1) set_station(c, c->r[VR_STATION], c->r[VR_STATION + 1], c->r[VR_STATION + 2], eta, nu);
        else set_path(c, &newp);
    }
    /* 5. motion control, 6. allocation */
    motion_step(c, h, eta, nu, &o);
    allocate(c, o.tau, o.alloc_dp, h, f, a, tau_alloc, &feasible, &ok);
    /* 7. outputs (never NaN: a value that does not exist is 0 with its flag at 0) */
    for (i = 0; i < N_THR; i++) { c->r[VR_THRUST_CMD + i] = f[i]; c->r[VR_AZIMUTH_CMD + i] = a[i]; }
    for (i = 0; i < 3; i++) {
        c->r[VR_ETA_HAT + i] = eta[i]; c->r[VR_NU_HAT + i] = nu[i];
        c->r[VR_TAU_M + i] = o.tau[i]; c->r[VR_TAU_D + i] = o.tau[i]; c->r[VR_TAU_ALLOC + i] = tau_alloc[i];
        c->r[VR_STATION_SP + i] = o.has_station ? o.station[i] : 0.0;
    }
    c->r[VR_STATION_VALID] = o.has_station ? 1.0 : 0.0;
    c->r[VR_GNSS_VALID] = has_g ? 1.0 : 0.0;
    c->r[VR_GNSS] = has_g ? g[0] : 0.0;
    c->r[VR_GNSS + 1] = has_g ? g[1] : 0.0;
    c->r[VR_COMPASS_VALID] = has_c ? 1.0 : 0.0;
    c->r[VR_COMPASS] = has_c ? cpsi : 0.0;
    c->r[VR_FEASIBLE] = feasible ? 1.0 : 0.0;
    c->r[VR_ALLOC_OK] = ok ? 1.0 : 0.0;
    c->r[VR_MOTION_MODE] = (double)o.mode;
    c->r[VR_ALLOC_MODE] = o.alloc_dp ? 1.0 : 0.0;
    c->r[VR_PSI_D] = o.psi_d;
    c->r[VR_U_D] = o.U_d;
    c->r[VR_CROSS_TRACK_VALID] = isfinite(o.cross_track) ? 1.0 : 0.0;
    c->r[VR_CROSS_TRACK] = isfinite(o.cross_track) ? o.cross_track : 0.0;
    c->r[VR_WP_INDEX] = (double)o.wp_index;
    c->r[VR_WAYPOINTS_REACHED] = (double)o.reached;
    c->time = t + h;
    return fmi2OK;
}
