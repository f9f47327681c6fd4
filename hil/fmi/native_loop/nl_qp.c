/*
 * The allocation QP of the compiled loop, solved in its dual (hil.fmi.native_loop).
 *
 *     min  0.5 z' diag(h) z + g' z    s.t.  A z = b,  l <= z <= u        (h > 0; A: 3 x n)
 *
 * is the QP every linearisation of allocation.problem.QPProblem poses: a diagonal Hessian (thrust,
 * azimuth change and slack weights), the three wrench rows as equalities (m = 3) and box bounds. Its dual
 * is a concave, piecewise quadratic function of the three equality multipliers alone,
 *
 *     phi(lam) = min_{l <= z <= u}  0.5 z' diag(h) z + (g + A' lam)' z - lam' b,
 *
 * minimised in z one variable at a time: z_i(lam) = clip(-(g_i + a_i' lam) / h_i, l_i, u_i). Its
 * gradient is the equality residual A z(lam) - b and, on the set F of variables strictly inside their
 * bounds, its Hessian is -A_F diag(1/h_F) A_F'. Newton's method on lam (a semismooth Newton method) with
 * an exact line search (the dual along a direction is a concave piecewise quadratic: its breakpoints are
 * walked) ends when the equality residual is round-off: on the final set of clipped variables the dual is
 * quadratic and the last Newton step lands on its maximiser, the KKT point of the QP (the active set of an
 * exact active-set solver, the same solution to round-off). A strictly
 * convex QP has one solution: DAQP, which the Python loop's allocator calls, finds the same point.
 *
 * Multipliers in CasADi's convention (H z + g + A' lam_a + lam_x = 0; lam_x > 0 on an upper bound).
 * The start is the multipliers of the previous solve (nl_qp_reset forgets them: a run starts cold, so two
 * runs of one scenario are identical). nl_qp_solve returns 0, and the caller solves the QP with DAQP
 * instead, for a problem outside this form (a Hessian that is not diagonal, positive and finite, an
 * inequality row, non-finite data), one the method does not finish in NLQP_MAX_IT steps, and one whose
 * free columns do not span the rows (its multipliers are not unique; which of them DAQP picks decides the
 * next linearisation's curvature in the Python loop). The state is per process (static): one run at a time.
 */
#include <math.h>
#include <string.h>

#define NLQP_M 3                        /* the wrench rows: the only row count taken here */
#define NLQP_MAX_N 64
#define NLQP_MAX_IT 60
/* the Newton matrix's shift: 1e-12 of its trace and, when a row has (nearly) no free column, this share of
 * the curvature each row would have were every variable free (so that row's step is scaled like the
 * variables it may free, not by the round-off shift) */
#define NLQP_SHIFT_REL 1e-9
/* the free columns span the three rows when det M_F > this times the product of its diagonal */
#define NLQP_RANK_TOL 1e-9

static double nlqp_lam[NLQP_M];
static int nlqp_have = 0;               /* a stored start (0: none) */
static long nlqp_solves = 0, nlqp_iters = 0, nlqp_rejected = 0, nlqp_degenerate = 0;

void nl_qp_reset(void) { nlqp_have = 0; memset(nlqp_lam, 0, sizeof nlqp_lam); }

/* solves, Newton iterations, problems handed back to DAQP, and of those the ones whose multipliers are
 * not unique, since the library was loaded */
__attribute__((visibility("default"))) void nl_qp_counts(long *out) {
    out[0] = nlqp_solves; out[1] = nlqp_iters; out[2] = nlqp_rejected + nlqp_degenerate; out[3] = nlqp_degenerate;
}

/* z(lam), its clip state (-1 lower, 0 free, +1 upper, 2 fixed), v (the unclipped z) and the equality
 * residual r = A z - b, with r[3] the size of its terms (max over the rows of |b| + sum |a_ji z_i|: what
 * round-off is relative to); returns 1 when some state differs from prev (0 when prev is NULL) */
static int nlqp_eval(int n, const double *hinv, const double *g, const double *A, const double *b,
                     const double *l, const double *u, const double *lam, double *z, double *v,
                     signed char *st, const signed char *prev, double *r) {
    double r0 = -b[0], r1 = -b[1], r2 = -b[2], s0 = fabs(b[0]), s1 = fabs(b[1]), s2 = fabs(b[2]);
    int i, changed = 0;
    for (i = 0; i < n; i++) {               /* without branches: the clip states change unpredictably */
        const double *a = A + 3 * i;
        double vi = -(g[i] + a[0] * lam[0] + a[1] * lam[1] + a[2] * lam[2]) * hinv[i];
        double lo = l[i], hi = u[i], zi = vi > lo ? vi : lo;
        int below = vi <= lo, above = vi >= hi;
        signed char si = (signed char)(lo == hi ? 2 : above - below);
        zi = zi < hi ? zi : hi;
        v[i] = vi; z[i] = zi; st[i] = si;
        changed |= prev != NULL && prev[i] != si;
        r0 += a[0] * zi; r1 += a[1] * zi; r2 += a[2] * zi;
        s0 += fabs(a[0] * zi); s1 += fabs(a[1] * zi); s2 += fabs(a[2] * zi);
    }
    r[0] = r0; r[1] = r1; r[2] = r2;
    r[3] = s0 > s1 ? (s0 > s2 ? s0 : s2) : (s1 > s2 ? s1 : s2);
    return changed;
}

/* The maximiser along lam + t d (t >= 0) of the dual, exactly: its slope in t is piecewise linear and
 * falls by a_i^2 / h_i (a = A' d) over the stretch where variable i is free; walk the breakpoints.
 * v: the unclipped z at t = 0. Returns t, or -1 when the slope never reaches zero (an infeasible QP). */
static double nlqp_line(int n, const double *hinv, const double *l, const double *u, const double *v,
                        const double *a, double slope) {
    double tb[2 * NLQP_MAX_N], dk[2 * NLQP_MAX_N], kappa = 0.0, t = 0.0;
    int ne = 0, i, j;
    for (i = 0; i < n; i++) {
        double w = a[i] * hinv[i], k = a[i] * w, t0, t1;
        if (l[i] == u[i] || k == 0.0) continue;
        /* free for t in (t0, t1): l < v - t w < u */
        if (w > 0.0) { t0 = (v[i] - u[i]) / w; t1 = (v[i] - l[i]) / w; }
        else { t0 = (v[i] - l[i]) / w; t1 = (v[i] - u[i]) / w; }
        if (t1 <= 0.0) continue;
        if (t0 <= 0.0) kappa += k;
        else { tb[ne] = t0; dk[ne++] = k; }
        if (isfinite(t1)) { tb[ne] = t1; dk[ne++] = -k; }
    }
    for (i = 1; i < ne; i++) {                   /* insertion sort of the breakpoints */
        double x = tb[i], y = dk[i];
        for (j = i - 1; j >= 0 && tb[j] > x; j--) { tb[j + 1] = tb[j]; dk[j + 1] = dk[j]; }
        tb[j + 1] = x; dk[j + 1] = y;
    }
    for (i = 0; i <= ne; i++) {
        double tn = i < ne ? tb[i] : INFINITY;
        if (kappa > 0.0 && slope - kappa * (tn - t) <= 0.0) return t + slope / kappa;
        if (i == ne) break;
        slope -= kappa * (tn - t);
        t = tn;
        kappa += dk[i];
        if (kappa < 0.0) kappa = 0.0;
    }
    return -1.0;
}

/* d = M^-1 r by the Cholesky factor of M (lower triangle m..); 0 when M is not positive definite */
static int nlqp_chol3(double m00, double m10, double m11, double m20, double m21, double m22, const double *r,
                      double *d) {
    double l00, l10, l20, l11, l21, l22, y0, y1, y2;
    if (!(m00 > 0.0)) return 0;
    l00 = sqrt(m00); l10 = m10 / l00; l20 = m20 / l00;
    l11 = m11 - l10 * l10;
    if (!(l11 > 0.0)) return 0;
    l11 = sqrt(l11); l21 = (m21 - l20 * l10) / l11;
    l22 = m22 - l20 * l20 - l21 * l21;
    if (!(l22 > 0.0)) return 0;
    l22 = sqrt(l22);
    y0 = r[0] / l00; y1 = (r[1] - l10 * y0) / l11; y2 = (r[2] - l20 * y0 - l21 * y1) / l22;
    d[2] = y2 / l22; d[1] = (y1 - l21 * d[2]) / l11; d[0] = (y0 - l10 * d[1] - l20 * d[2]) / l00;
    return 1;
}

/* The dual Hessian's lower triangle on the free columns, M = A_F diag(1/h_F) A_F' (m[0..5]: 00 10 11 20 21 22) */
static void nlqp_hessian(int n, const double *hinv, const double *A, const signed char *st, double *mm) {
    double m00 = 0, m10 = 0, m11 = 0, m20 = 0, m21 = 0, m22 = 0;
    int i;
    for (i = 0; i < n; i++) {
        const double *c = A + 3 * i;
        if (st[i] == 0) {
            double w = hinv[i], w0 = w * c[0], w1 = w * c[1], w2 = w * c[2];
            m00 += w0 * c[0]; m10 += w1 * c[0]; m11 += w1 * c[1];
            m20 += w2 * c[0]; m21 += w2 * c[1]; m22 += w2 * c[2];
        }
    }
    mm[0] = m00; mm[1] = m10; mm[2] = m11; mm[3] = m20; mm[4] = m21; mm[5] = m22;
}

/* Solve the QP above: 1 with x (and lam_a, lam_x, *f when not NULL) set; 0 when it is not of this form or
 * not solved here (nothing written but the stored start). A is dense and column-major (3 rows): column i
 * at A + 3 i. */
int nl_qp_solve(int n, int m, const double *h, const double *g, const double *A, const double *b,
                const double *l, const double *u, double *x, double *lam_a, double *lam_x, double *f) {
    double lam[NLQP_M], hinv[NLQP_MAX_N], za[NLQP_MAX_N], va[NLQP_MAX_N], zb[NLQP_MAX_N], vb[NLQP_MAX_N];
    double a[NLQP_MAX_N], r[NLQP_M + 1], rt[NLQP_M + 1], mm[6];
    signed char sa[NLQP_MAX_N], sb[NLQP_MAX_N];
    double *z = za, *v = va, *zt = zb, *vt = vb;       /* the iterate and the trial (swapped, not copied) */
    signed char *st = sa, *stt = sb;
    double hmin = INFINITY;
    int i, it, done = 0, bad = 0, have_m = 0;     /* have_m: mm is the Hessian of the current clip state */
    if (n > NLQP_MAX_N || m != NLQP_M) { nlqp_rejected++; return 0; }
    for (i = 0; i < n; i++) {                      /* positive finite weights, finite g, ordered bounds */
        bad |= !(h[i] > 0.0) | !(h[i] < INFINITY) | !(l[i] <= u[i]) | !(fabs(g[i]) < INFINITY);
        hinv[i] = 1.0 / h[i];
        hmin = h[i] < hmin ? h[i] : hmin;
    }
    for (i = 0; i < NLQP_M; i++) bad |= !(fabs(b[i]) < INFINITY);
    if (bad) { nlqp_rejected++; return 0; }
    for (i = 0; i < NLQP_M; i++) lam[i] = nlqp_have ? nlqp_lam[i] : 0.0;
    nlqp_solves++;
    nlqp_eval(n, hinv, g, A, b, l, u, lam, z, v, st, NULL, r);
    for (it = 0; it < NLQP_MAX_IT; it++) {
        double m00, m10, m11, m20, m21, m22, q0, q1, q2;
        double shift, c00, c10, c20, c11, c21, c22, det, idet, d[3], slope, t, trial[3];
        double tol = 1e-13 * (1.0 + r[3]);      /* the equality residual of a solution: round-off */
        if (fabs(r[0]) <= tol && fabs(r[1]) <= tol && fabs(r[2]) <= tol) { done = 1; break; }
        nlqp_iters++;
        if (!have_m) { nlqp_hessian(n, hinv, A, st, mm); have_m = 1; }
        m00 = mm[0]; m10 = mm[1]; m11 = mm[2]; m20 = mm[3]; m21 = mm[4]; m22 = mm[5];
        /* a shift keeps the factor defined when fewer than 3 free columns span the rows (it changes the
         * path, not the point the iteration ends at; NLQP_SHIFT_REL) */
        shift = 1e-12 * (m00 + m11 + m22 > 0.0 ? m00 + m11 + m22 : 1.0 / hmin);
        q0 = q1 = q2 = 0.0;
        {
            double mx = m00 > m11 ? m00 : m11;
            mx = m22 > mx ? m22 : mx;
            if (m00 < 1e-6 * mx || m11 < 1e-6 * mx || m22 < 1e-6 * mx) {
                /* a row nearly without free columns: the curvature each row would have were every
                 * variable free, scaled down */
                for (i = 0; i < n; i++) {
                    const double *c = A + 3 * i;
                    double w = st[i] == 2 ? 0.0 : hinv[i];
                    q0 += w * c[0] * c[0]; q1 += w * c[1] * c[1]; q2 += w * c[2] * c[2];
                }
                q0 *= NLQP_SHIFT_REL; q1 *= NLQP_SHIFT_REL; q2 *= NLQP_SHIFT_REL;
            }
        }
        m00 += shift + q0; m11 += shift + q1; m22 += shift + q2;
        /* the Newton step d = M^-1 r of the 3 x 3 dual Hessian: by its adjugate (one division) when M is
         * well conditioned, else by its Cholesky factor (0 when M is not positive definite) */
        c00 = m11 * m22 - m21 * m21; c10 = m20 * m21 - m10 * m22; c20 = m10 * m21 - m11 * m20;
        det = m00 * c00 + m10 * c10 + m20 * c20;
        if (det > 1e-6 * m00 * m11 * m22) {
            c11 = m00 * m22 - m20 * m20; c21 = m10 * m20 - m00 * m21; c22 = m00 * m11 - m10 * m10;
            idet = 1.0 / det;
            d[0] = (c00 * r[0] + c10 * r[1] + c20 * r[2]) * idet;
            d[1] = (c10 * r[0] + c11 * r[1] + c21 * r[2]) * idet;
            d[2] = (c20 * r[0] + c21 * r[1] + c22 * r[2]) * idet;
        } else if (!nlqp_chol3(m00, m10, m11, m20, m21, m22, r, d)) break;
        slope = r[0] * d[0] + r[1] * d[1] + r[2] * d[2];
        if (!(slope > 0.0)) break;
        /* the full step first: when it keeps every variable's clip state, it is the maximiser on the line
         * (and the Hessian stays that of the state) */
        for (i = 0; i < NLQP_M; i++) trial[i] = lam[i] + d[i];
        if (!nlqp_eval(n, hinv, g, A, b, l, u, trial, zt, vt, stt, st, rt)) {
            double *pz = z, *pv = v;
            signed char *ps = st;
            z = zt; v = vt; st = stt; zt = pz; vt = pv; stt = ps;
            memcpy(lam, trial, sizeof lam);
            memcpy(r, rt, sizeof r);      /* with its scale, r[3] */
            continue;
        }
        for (i = 0; i < n; i++) {
            const double *c = A + 3 * i;
            a[i] = c[0] * d[0] + c[1] * d[1] + c[2] * d[2];
        }
        t = nlqp_line(n, hinv, l, u, v, a, slope);
        if (!(t > 0.0)) break;
        for (i = 0; i < NLQP_M; i++) lam[i] += t * d[i];
        nlqp_eval(n, hinv, g, A, b, l, u, lam, z, v, st, NULL, r);
        have_m = 0;
    }
    if (!done) { nlqp_rejected++; nlqp_have = 0; return 0; }
    /* the free columns must span the rows: else the equality multipliers are not unique (a face of them
     * fits), the next linearisation's curvature depends on which one, and DAQP's choice is the one the
     * Python loop makes: DAQP solves it */
    if (!have_m) nlqp_hessian(n, hinv, A, st, mm);
    {
        double det = mm[0] * (mm[2] * mm[5] - mm[4] * mm[4]) + mm[1] * (mm[3] * mm[4] - mm[1] * mm[5])
                     + mm[3] * (mm[1] * mm[4] - mm[2] * mm[3]);
        if (!(det > NLQP_RANK_TOL * mm[0] * mm[2] * mm[5])) { nlqp_degenerate++; nlqp_have = 0; return 0; }
    }
    memcpy(x, z, sizeof(double) * (size_t)n);
    if (lam_x)
        for (i = 0; i < n; i++) lam_x[i] = st[i] == 0 ? 0.0 : (v[i] - z[i]) * h[i];    /* -(h z + g + A' lam) */
    if (f) {
        double cost = 0.0;
        for (i = 0; i < n; i++) cost += (0.5 * h[i] * z[i] + g[i]) * z[i];
        *f = cost;
    }
    for (i = 0; i < NLQP_M; i++) nlqp_lam[i] = lam[i];
    if (lam_a) memcpy(lam_a, lam, sizeof lam);
    nlqp_have = 1;
    return 1;
}
