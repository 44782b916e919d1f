/* sphere_meridian.c: the exact-boundary rule for the tension-only fibre integral.
 *
 * Directions are parametrised by great half-circles through K ("meridians"):
 * M(T, p) = cos T K + sin T e(p), e(p) = cos p e1' + sin p e2', T in [0, pi], and by the
 * antipodal symmetry of every even integrand p in [0, pi) covers the sphere twice over.
 * Along a meridian
 *     I4 - 1 = M.DM = c0 + R cos(2T - delta),
 * so its tension set is one interval (mod pi) with closed-form ends, and as the density
 * depends on T only, the Theta integral over it is closed-form too (differences of
 * erf / Dawson antiderivatives at the two ends, below); a fixed order (sphere_order, used
 * for convergence studies and as the independent reference) integrates it by Gauss-Legendre
 * instead.  The only non-smoothness left is in p, where a meridian becomes tangent to the
 * cone I4 = 1 (its tension interval appears or vanishes like sqrt(p - p*)).  That happens
 * where h(p) = D_Ke^2 - D_KK D_ee changes sign, and h is a pure second harmonic in p: its
 * roots are closed-form too.  The p-range is split there: arcs where every meridian is
 * entirely in tension are integrated exactly (closed-form trigonometric integrals of the
 * full-meridian moments), arcs entirely in compression contribute nothing, and the mixed
 * arc gets Clenshaw-Curtis rules after the substitution p = p_a + L (1 - cos(pi t))/2,
 * which turns the sqrt end behaviour into a smooth one.  Without roots the mixed range is
 * periodic and the trapezoid rule is spectrally accurate.  An exact double root of h (simple
 * shear in a plane containing K) gets two sinh-mapped halves instead (arc_sinh).
 */
#include "density.h"
#include "fastmath.h"
#include "gauss.h"
#include "sphere.h"
#include <math.h>
#include <string.h>

/* The Theta integrals in closed form.  With u = cos T, v = sin T, the meridian integrand
 * rho sin T sin^n T cos^(4-n) T is w(u) (1 - u^2)^(n/2) u^(4-n) (-du/dT) for even n and
 * w~(v) v^(n+1) (1 - v^2)^((3-n)/2) dv/dT for odd n, both polynomials in u (v) times a
 * Gaussian in u (v): rho = norm exp(-A v^2) = norm exp(A (u^2 - 1)) for a = 2b = A > 0,
 * rho = norm exp(-A u^2) = norm exp(A (v^2 - 1)) for a = -A < 0.  So every moment is a
 * difference of antiderivatives at the two ends of the tension interval, built from
 *   dec_k(x) = int_0^x t^(2k) exp(-A t^2) dt  (erf and two recurrence steps) and
 *   gro_k(x) = int_0^x t^(2k) exp(A (t^2 - 1)) dt  (Dawson's integral, the same steps),
 * k = 0, 1, 2.  The recurrences cancel for small A x^2, where the power series in A x^2 is
 * used instead (it covers |a| < CF_Z0 entirely, b = 0 included). */
#define CF_Z0 0.1
#define CF_NS 16   /* series coefficients tabulated (cf_series_sum uses at most 10) */

/* 1 / (m! (2m + 2k + 1)), rows k = 0, 1, 2 */
#define CF_F0 1.0
#define CF_F1 1.0
#define CF_F2 2.0
#define CF_F3 6.0
#define CF_F4 24.0
#define CF_F5 120.0
#define CF_F6 720.0
#define CF_F7 5040.0
#define CF_F8 40320.0
#define CF_F9 362880.0
#define CF_F10 3628800.0
#define CF_F11 39916800.0
#define CF_F12 479001600.0
#define CF_F13 6227020800.0
#define CF_F14 87178291200.0
#define CF_F15 1307674368000.0
#define CF_C(k, m) (1.0 / (CF_F##m * (2.0 * m + 2.0 * k + 1.0)))
#define CF_ROW(k)                                                                              \
    {CF_C(k, 0), CF_C(k, 1), CF_C(k, 2), CF_C(k, 3), CF_C(k, 4), CF_C(k, 5), CF_C(k, 6),       \
     CF_C(k, 7), CF_C(k, 8), CF_C(k, 9), CF_C(k, 10), CF_C(k, 11), CF_C(k, 12), CF_C(k, 13),   \
     CF_C(k, 14), CF_C(k, 15)}
static const double cf_series[3][CF_NS] = {CF_ROW(0), CF_ROW(1), CF_ROW(2)};

typedef struct {
    int sign;          /* sign of a */
    double A, sA, eA;  /* |a|, sqrt|a|, exp(-|a|) */
    double h, isA, ef; /* 1 / (2|a|), 1 / sqrt|a|, sqrt(pi) / (2 sqrt|a|) */
    double norm;
    double full[3];    /* full-meridian moments m0, m2, m4 (odd ones vanish) */
} cf_rule;

typedef struct {
    const cart_density *d;
    const double *x, *w;   /* Gauss rule in Theta */
    int n;
    double piece;          /* longest Theta piece */
    double sup[2][2];      /* density support pieces (Theta), nsup of them */
    int nsup;
    int points;
    int closed;            /* 1: Theta integrals in closed form (cf) instead of Gauss */
    cf_rule cf;
} inner_rule;

static void cf_init(cf_rule *c, const cart_density *d)
{
    c->sign = d->a > 0.0 ? 1 : (d->a < 0.0 ? -1 : 0);
    c->A = fabs(d->a);
    c->sA = sqrt(c->A);
    c->eA = exp(-c->A);
    c->h = c->A > 0.0 ? 0.5 / c->A : 0.0;
    c->isA = c->A > 0.0 ? 1.0 / c->sA : 0.0;
    c->ef = 0.5 * sqrt(M_PI) * c->isA;
    c->norm = d->norm;
    c->full[0] = d->E4 / (2.0 * M_PI);
    c->full[1] = (d->E2 - d->E4) / (2.0 * M_PI);
    c->full[2] = (1.0 - 2.0 * d->E2 + d->E4) / (2.0 * M_PI);
}

/* sum_(m < n) c[m] z^m by Estrin's scheme, the number of terms n from |z| (< CF_Z0): the first
 * term left out, z^n / (n! (2n + 1)), is below 1e-18 for n = 10 at |z| < 0.1 and for n = 6 at
 * |z| < 0.003 (the tangent meridians of a cone plane M.K = 0 put their ends there) */
static inline double cf_series_sum(const double *c, double z)
{
    double z2 = z * z, z4 = z2 * z2;
    double a0 = c[0] + c[1] * z, a1 = c[2] + c[3] * z, a2 = c[4] + c[5] * z;
    if (fabs(z) < 0.003) return (a0 + a1 * z2) + a2 * z4;
    double a3 = c[6] + c[7] * z, a4 = c[8] + c[9] * z;
    return ((a0 + a1 * z2) + (a2 + a3 * z2) * z4) + a4 * (z4 * z4);
}

/* F_k = dec_k(x), x >= 0, E = exp(-A x^2) */
static inline void cf_dec(const cf_rule *c, double x, double E, double F[3])
{
    double x2 = x * x, z = c->A * x2;
    if (z < CF_Z0) {
        F[0] = x * cf_series_sum(cf_series[0], -z);
        F[1] = x * x2 * cf_series_sum(cf_series[1], -z);
        F[2] = x * x2 * x2 * cf_series_sum(cf_series[2], -z);
        return;
    }
    F[0] = c->ef * fm_erf(c->sA * x);
    F[1] = c->h * (F[0] - x * E);
    F[2] = c->h * (3.0 * F[1] - x * x2 * E);
}

/* F_k = gro_k(x), x >= 0, E = exp(A (x^2 - 1)) */
static inline void cf_gro(const cf_rule *c, double x, double E, double F[3])
{
    double x2 = x * x, z = c->A * x2;
    if (z < CF_Z0) {
        double ex = c->eA * x;
        F[0] = ex * cf_series_sum(cf_series[0], z);
        F[1] = ex * x2 * cf_series_sum(cf_series[1], z);
        F[2] = ex * x2 * x2 * cf_series_sum(cf_series[2], z);
        return;
    }
    F[0] = E * fm_dawson(c->sA * x) * c->isA;
    F[1] = c->h * (x * E - F[0]);
    F[2] = c->h * (x * x2 * E - 3.0 * F[1]);
}

/* Antiderivatives (without norm) at the direction (u, v) = (cos T, sin T), v >= 0:
 * m_n over [T0, T1] is P[n/2](u0) - P[n/2](u1) for n = 0, 2, 4 and Q[n/2](v1) - Q[n/2](v0)
 * for n = 1, 3. */
static inline void cf_end(const cf_rule *c, double u, double v, double P[3], double Q[2])
{
    double au = fabs(u), F[3], G[3];
    if (c->sign > 0) {
        double E = exp(-c->A * v * v);
        cf_gro(c, au, E, F);
        cf_dec(c, v, E, G);
    } else if (c->sign < 0) {
        double E = exp(-c->A * u * u);
        cf_dec(c, au, E, F);
        cf_gro(c, v, E, G);
    } else {
        double u2 = au * au, v2 = v * v;
        F[0] = au;
        F[1] = au * u2 * (1.0 / 3.0);
        F[2] = au * u2 * u2 * 0.2;
        G[1] = v * v2 * (1.0 / 3.0);
        G[2] = v * v2 * v2 * 0.2;
    }
    double su = u < 0.0 ? -1.0 : 1.0;
    P[0] = su * F[2];
    P[1] = su * (F[1] - F[2]);
    P[2] = su * (F[0] - 2.0 * F[1] + F[2]);
    Q[0] = G[1] - G[2];
    Q[1] = G[2];
}

/* (cos T, sin T), T in [0, pi), from (cos 2T, sin 2T) without cancellation */
static inline void half_angle(double C, double S, double *c, double *s)
{
    if (C <= 0.0) {
        *s = sqrt(0.5 * (1.0 - C));
        *c = 0.5 * S / *s;
    } else {
        double h = sqrt(0.5 * (1.0 + C));
        *c = S < 0.0 ? -h : h;
        *s = 0.5 * S / *c;
    }
}

/* Inner moments of the meridian whose tension set is the arc (T_s, T_e) (mod pi, T_e > T_s
 * by less than pi), given by (cos 2T, sin 2T) at both ends. */
static void cf_arc(inner_rule *r, double Cs, double Ss, double Ce, double Se, double m[5])
{
    const cf_rule *c = &r->cf;
    double cs, ss, ce, se;
    half_angle(Cs, Ss, &cs, &ss);
    half_angle(Ce, Se, &ce, &se);
    /* both ends in [0, pi): the arc wraps through pi iff the end comes first */
    int wrap = ce > cs;
    double P0[3], Q0[2], P1[3], Q1[2];
    cf_end(c, cs, ss, P0, Q0);
    cf_end(c, ce, se, P1, Q1);
    double nm = c->norm;
    m[0] = nm * (P0[0] - P1[0]);
    m[2] = nm * (P0[1] - P1[1]);
    m[4] = nm * (P0[2] - P1[2]);
    m[1] = nm * (Q1[0] - Q0[0]);
    m[3] = nm * (Q1[1] - Q0[1]);
    if (wrap) {
        m[0] += c->full[0];
        m[2] += c->full[1];
        m[4] += c->full[2];
    }
    r->points += 2;
}

/* m[n] += int_{t0}^{t1} rho sin T sin^n T cos^(4-n) T dT */
static void inner_piece(inner_rule *r, double t0, double t1, double m[5])
{
    double len = t1 - t0;
    if (isnan(len)) {
        m[0] = NAN;   /* propagates to the output check (CART_E_RANGE), no NaN to int below */
        return;
    }
    if (len <= 0.0) return;
    double pf = ceil(len / r->piece - 1e-9);
    int pieces = pf < 1e6 ? (int)pf : 1000000;
    if (pieces < 1) pieces = 1;
    double h = len / pieces, half = 0.5 * h;
    double m0 = 0, m1 = 0, m2 = 0, m3 = 0, m4 = 0;
    for (int k = 0; k < pieces; k++) {
        double mid = t0 + (k + 0.5) * h;
        for (int j = 0; j < r->n; j++) {
            double T = mid + half * r->x[j];
            double s = sin(T), c = cos(T), s2 = s * s, c2 = c * c;
            double wt = half * r->w[j] * density_rho(r->d, s2, c2) * s;
            double sc = wt * s * c;
            m0 += wt * c2 * c2;
            m1 += sc * c2;
            m2 += wt * s2 * c2;
            m3 += sc * s2;
            m4 += wt * s2 * s2;
        }
    }
    r->points += pieces * r->n;
    m[0] += m0; m[1] += m1; m[2] += m2; m[3] += m3; m[4] += m4;
}

/* the same over [t0, t1] intersected with the density's support */
static void inner(inner_rule *r, double t0, double t1, double m[5])
{
    if (r->nsup == 0) {
        inner_piece(r, t0, t1, m);
        return;
    }
    for (int k = 0; k < r->nsup; k++) {
        double a = fmax(t0, r->sup[k][0]), b = fmin(t1, r->sup[k][1]);
        if (b > a) inner_piece(r, a, b, m);
    }
}

/* Inner moments over the tension set of the meridian at longitude (cp, sp). */
static void meridian(inner_rule *r, const double D[6], double cp, double sp, double m[5])
{
    double Dke = D[4] * cp + D[5] * sp;
    double Dee = D[0] * cp * cp + 2.0 * D[3] * cp * sp + D[1] * sp * sp;
    double c0 = 0.5 * (D[2] + Dee), A = 0.5 * (D[2] - Dee), B = Dke;
    memset(m, 0, 5 * sizeof m[0]);
    if (r->closed) {
        /* I4 - 1 = c0 + R cos(2T - delta): tension on the arc (delta - gam, delta + gam) / 2,
         * cos gam = -c0 / R, sin gam = sqrt(h) / R with h = R^2 - c0^2 = D_Ke^2 - D_KK D_ee */
        double h = B * B - D[2] * Dee;
        if (h <= 0.0) {
            if (c0 > 0.0) {
                m[0] = r->cf.full[0];
                m[2] = r->cf.full[1];
                m[4] = r->cf.full[2];
            }
            return;
        }
        /* e^(2i T) at the ends: e^(i (delta -+ gam)) = (A + i B)(-c0 -+ i sqrt h) / R^2 */
        double sh = sqrt(h), iR2 = 1.0 / (A * A + B * B);
        double Cs = (-A * c0 + B * sh) * iR2, Ss = (-B * c0 - A * sh) * iR2;
        double Ce = (-A * c0 - B * sh) * iR2, Se = (-B * c0 + A * sh) * iR2;
        cf_arc(r, Cs, Ss, Ce, Se, m);
        return;
    }
    double R = hypot(A, B);
    if (R <= fabs(c0)) {
        if (c0 > 0.0) inner(r, 0.0, M_PI, m);
        return;
    }
    double gam = acos(-c0 / R), delta = atan2(B, A);
    double s0 = fmod(0.5 * (delta - gam), M_PI);
    if (s0 < 0.0) s0 += M_PI;
    double e0 = s0 + gam;
    if (e0 <= M_PI) {
        inner(r, s0, e0, m);
    } else {
        inner(r, s0, M_PI, m);
        inner(r, 0.0, e0 - M_PI, m);
    }
}

/* Exact int_{pa}^{pb} cos^i p sin^j p dp for i + j in {0, 2, 4}, times meridian moments
 * m0, m2, m4 that do not depend on p (odd ones vanish for such meridians by symmetry about
 * T = pi/2). */
static void add_even_arc(double A4[SYM4_N], double m0, double m2, double m4, double pa, double pb)
{
    double L = pb - pa;
    double C2 = 0.5 * (sin(2 * pb) - sin(2 * pa)), S2 = -0.5 * (cos(2 * pb) - cos(2 * pa));
    double C4 = 0.25 * (sin(4 * pb) - sin(4 * pa)), S4 = -0.25 * (cos(4 * pb) - cos(4 * pa));
    A4[sym4_index(0, 0)] += m0 * L;
    A4[sym4_index(2, 0)] += m2 * 0.5 * (L + C2);   /* cos^2 */
    A4[sym4_index(2, 1)] += m2 * 0.5 * S2;         /* cos sin */
    A4[sym4_index(2, 2)] += m2 * 0.5 * (L - C2);   /* sin^2 */
    A4[sym4_index(4, 0)] += m4 * (3 * L + 4 * C2 + C4) / 8.0;
    A4[sym4_index(4, 1)] += m4 * (2 * S2 + S4) / 8.0;
    A4[sym4_index(4, 2)] += m4 * (L - C4) / 8.0;
    A4[sym4_index(4, 3)] += m4 * (2 * S2 - S4) / 8.0;
    A4[sym4_index(4, 4)] += m4 * (3 * L - 4 * C2 + C4) / 8.0;
}

/* the same with the full-meridian moments of the density */
static void add_full_arc(double A4[SYM4_N], const cart_density *d, double pa, double pb)
{
    add_even_arc(A4, d->E4 / (2.0 * M_PI), (d->E2 - d->E4) / (2.0 * M_PI),
                 (1.0 - 2.0 * d->E2 + d->E4) / (2.0 * M_PI), pa, pb);
}

static void support(inner_rule *r, const cart_plan *plan)
{
    double a = fabs(plan->dens.a);
    r->nsup = 0;
    if (plan->clip <= 0.0 || a <= plan->clip) return;
    double ts = asin(sqrt(plan->clip / a));
    if (plan->dens.a > 0.0) {
        r->sup[0][0] = 0.0; r->sup[0][1] = ts;
        r->sup[1][0] = M_PI - ts; r->sup[1][1] = M_PI;
        r->nsup = 2;
    } else {
        r->sup[0][0] = 0.5 * M_PI - ts; r->sup[0][1] = 0.5 * M_PI + ts;
        r->nsup = 1;
    }
}

/* One meridian's contribution to the 15 moments (before the p-weight), kept so that a
 * refined rule can reuse it; padded to 16 and aligned for pairs of doubles (GNU vector
 * extension: SSE2 on x86-64, plain code elsewhere). */
#define NPAD 16
typedef double v2d __attribute__((vector_size(16)));
typedef union {
    double c[NPAD];
    v2d v[NPAD / 2];
} merv;

/* the 15 contributions of a meridian at (cp, sp) with inner moments m */
static inline void spread(const double m[5], double cp, double sp, double *c)
{
    double c2 = cp * cp, s2 = sp * sp, cs = cp * sp;
    c[0] = m[0];
    c[1] = m[1] * cp;
    c[2] = m[1] * sp;
    c[3] = m[2] * c2;
    c[4] = m[2] * cs;
    c[5] = m[2] * s2;
    c[6] = m[3] * c2 * cp;
    c[7] = m[3] * c2 * sp;
    c[8] = m[3] * s2 * cp;
    c[9] = m[3] * s2 * sp;
    c[10] = m[4] * c2 * c2;
    c[11] = m[4] * c2 * cs;
    c[12] = m[4] * c2 * s2;
    c[13] = m[4] * s2 * cs;
    c[14] = m[4] * s2 * s2;
    c[15] = 0.0;
}

/* The meridians at (cp[i], sp[i]), i < n, into v[g[i]].c.  With the closed-form Theta
 * integrals in three passes (the ends of all tension intervals, the antiderivatives at all
 * ends, the differences): short loops of independent iterations, whose latencies (square
 * roots, divisions, exp) the processor overlaps, unlike one long body per meridian. */
static void eval_batch(inner_rule *r, const double D[6], int n, const double *cp,
                       const double *sp, const int *g, merv *v)
{
    if (!r->closed) {
        for (int i = 0; i < n; i++) {
            double m[5];
            meridian(r, D, cp[i], sp[i], m);
            spread(m, cp[i], sp[i], v[g[i]].c);
        }
        return;
    }
    const cf_rule *c = &r->cf;
    /* kind: 0 compressed, 1 in tension, 2 crossing, 3 crossing through the pole T = pi */
    int kind[CC_NMAX];
    double eu[2 * CC_NMAX], ev[2 * CC_NMAX], P[2 * CC_NMAX][3], Q[2 * CC_NMAX][2];
    int ne = 0;
    for (int i = 0; i < n; i++) {
        double Dke = D[4] * cp[i] + D[5] * sp[i];
        double Dee = D[0] * cp[i] * cp[i] + 2.0 * D[3] * cp[i] * sp[i] + D[1] * sp[i] * sp[i];
        double c0 = 0.5 * (D[2] + Dee), A = 0.5 * (D[2] - Dee), B = Dke;
        double h = B * B - D[2] * Dee;
        if (h <= 0.0) {
            kind[i] = c0 > 0.0;
            continue;
        }
        double sh = sqrt(h), iR2 = 1.0 / (A * A + B * B);
        double cs, ss, ce, se;
        half_angle((-A * c0 + B * sh) * iR2, (-B * c0 - A * sh) * iR2, &cs, &ss);
        half_angle((-A * c0 - B * sh) * iR2, (-B * c0 + A * sh) * iR2, &ce, &se);
        kind[i] = ce > cs ? 3 : 2;
        eu[ne] = cs;
        ev[ne] = ss;
        eu[ne + 1] = ce;
        ev[ne + 1] = se;
        ne += 2;
    }
    for (int j = 0; j < ne; j++) cf_end(c, eu[j], ev[j], P[j], Q[j]);
    r->points += ne;
    double nm = c->norm;
    for (int i = 0, j = 0; i < n; i++) {
        double m[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
        if (kind[i] >= 2) {
            const double *P0 = P[j], *P1 = P[j + 1], *Q0 = Q[j], *Q1 = Q[j + 1];
            m[0] = nm * (P0[0] - P1[0]);
            m[2] = nm * (P0[1] - P1[1]);
            m[4] = nm * (P0[2] - P1[2]);
            m[1] = nm * (Q1[0] - Q0[0]);
            m[3] = nm * (Q1[1] - Q0[1]);
            j += 2;
        }
        if (kind[i] & 1) {
            m[0] += c->full[0];
            m[2] += c->full[1];
            m[4] += c->full[2];
        }
        spread(m, cp[i], sp[i], v[g[i]].c);
    }
}

static double maxdiff(const double *a, const double *b, int n)
{
    double e = 0.0;
    for (int i = 0; i < n; i++) {
        double d = fabs(a[i] - b[i]);
        if (d > e) e = d;
    }
    return e;
}

/* One level's weighted sum of the 16 padded moments, as 8 pairs held in registers (a struct
 * of named lanes, not an array, so that the compiler keeps them there). */
typedef struct {
    v2d s0, s1, s2, s3, s4, s5, s6, s7;
} level_sum;
#define LEVEL_SUM_ZERO {{0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}, {0, 0}}
_Static_assert(sizeof(level_sum) == NPAD * sizeof(double), "level_sum covers the padded moments");

static inline void level_add(level_sum *sum, double wk, const v2d *c)
{
    v2d w2 = {wk, wk};
    sum->s0 += w2 * c[0];
    sum->s1 += w2 * c[1];
    sum->s2 += w2 * c[2];
    sum->s3 += w2 * c[3];
    sum->s4 += w2 * c[4];
    sum->s5 += w2 * c[5];
    sum->s6 += w2 * c[6];
    sum->s7 += w2 * c[7];
}

/* The nodes of the nested p-rules on the finest level (CC_NMAX = 128), g = 0..64 (the rest
 * by symmetry), evaluated in long double and rounded; tables, because the node positions
 * cost two sines each otherwise:
 *   cc_u[g] = (1 - cos(pi t)) / 2, cc_f[g] = (pi / 2) sin(pi t), t = (1 - cos(pi g / 128)) / 2:
 *     p - pa and dp/dt of Clenshaw-Curtis node g over L;
 *   rot_c[g], rot_s[g] = cos, sin (pi g / 128): the trapezoid node g relative to pa. */
static const double cc_u[65] = {
    0, 5.5954597056700724e-08, 8.95003683236466e-07,
    4.5286765705784869e-06, 1.4302751064934285e-05, 3.488704194639443e-05,
    7.2260996262281293e-05, 0.00013369498991512574, 0.00022772719422668063,
    0.00036413585856841495, 0.00055390683642707154, 0.00080919616804421893,
    0.001143287523612921, 0.0015705443074648022, 0.0021063562262114656,
    0.0027670801328240212, 0.0035699749744774823, 0.0045331306949037958,
    0.0056753909721472245, 0.0070162697100572703, 0.0085758612465377387,
    0.010374744293330651, 0.012433879680663687, 0.014774502045015861,
    0.017418005669014292, 0.02038582475838913, 0.023699308521176563,
    0.027379591498035077, 0.031447459678568067, 0.035923213025751723,
    0.040826525117671451, 0.046176300701403404, 0.051990532036596711,
    0.058286154984620107, 0.065078905871504986, 0.072383180217811566,
    0.080211894484450527, 0.088576352028945426, 0.097486114500233798,
    0.10694887992060235, 0.11697036870959523, 0.12755421889575855,
    0.13870189173711783, 0.15041258892978235, 0.16268318252572964,
    0.17550815860561275, 0.18887957566059313, 0.20278703852927252,
    0.21721768861260279, 0.23215621095231909, 0.24758485860836874,
    0.26348349460967763, 0.27982965158232748, 0.29659860898196289,
    0.31376348767534229, 0.33129536143188598, 0.3491633847024565,
    0.36733493588210403, 0.38577577507879923, 0.40445021524391794,
    0.42332130536499385, 0.44235102427945605, 0.46150048354196421,
    0.48073013766956735, 0.5};
static const double cc_f[65] = {
    0, 0.00074313505264594893, 0.0029720909113277127,
    0.0066855099878205737, 0.011881097417584675, 0.018555573027621432,
    0.026704604679753084, 0.036322723577717222, 0.047403222294595697,
    0.059938036444988657, 0.073917611093678837, 0.089330753158834555,
    0.10616447123242792, 0.12440380440266355, 0.14403164182179387,
    0.16502853491650227, 0.18737250428562655, 0.21103884346973181,
    0.2359999219070946, 0.26222498950903123, 0.28967998539204609,
    0.31832735339272639, 0.34812586706132814, 0.37903046687920372,
    0.4109921124712414, 0.44395765258502323, 0.47786971558126112,
    0.51266662312324529, 0.54828232966476065, 0.58464639021473019,
    0.62168395870163284, 0.65931581907083459, 0.69745845102316506,
    0.73602413204369721, 0.77492107707663394, 0.81405361687697697,
    0.8533224157143714, 0.89262472872194265, 0.93185469877647542,
    0.9709036923699409, 1.0096606734907672, 1.0480126140815338,
    1.0858449391835936, 1.1230420044245415, 1.1594876030578587,
    1.1950654993320582, 1.2296599845559955, 1.263156451844389,
    1.2954419851796466, 1.3264059581191274, 1.3559406372169525,
    1.3839417850218412, 1.4103092573619636, 1.4349475895385131,
    1.4577665660247676, 1.478681768309035, 1.4976150956292582,
    1.5144952535242842, 1.5292582053708741, 1.5418475823843147,
    1.5522150479307359, 1.5603206124266364, 1.5661328955803353,
    1.5696293332548432, 1.5707963267948966};
static const double rot_c[65] = {
    1, 0.99969881869620425, 0.99879545620517241,
    0.99729045667869021, 0.99518472667219693, 0.99247953459870997,
    0.98917650996478101, 0.98527764238894122, 0.98078528040323043,
    0.97570213003852857, 0.97003125319454397, 0.96377606579543984,
    0.95694033573220882, 0.94952818059303667, 0.94154406518302081,
    0.93299279883473885, 0.92387953251128674, 0.91420975570353069,
    0.90398929312344334, 0.89322430119551532, 0.88192126434835505,
    0.87008699110871146, 0.85772861000027212, 0.84485356524970712,
    0.83146961230254524, 0.81758481315158371, 0.80320753148064494,
    0.78834642762660623, 0.77301045336273699, 0.75720884650648457,
    0.74095112535495911, 0.72424708295146689, 0.70710678118654757,
    0.68954054473706694, 0.67155895484701844, 0.65317284295377676,
    0.63439328416364549, 0.61523159058062682, 0.59569930449243336,
    0.57580819141784534, 0.55557023301960218, 0.53499761988709726,
    0.51410274419322177, 0.49289819222978404, 0.47139673682599764,
    0.4496113296546066, 0.42755509343028208, 0.40524131400498986,
    0.38268343236508978, 0.35989503653498817, 0.33688985339222005,
    0.31368174039889146, 0.29028467725446239, 0.26671275747489837,
    0.2429801799032639, 0.2191012401568698, 0.19509032201612828,
    0.17096188876030122, 0.14673047445536175, 0.1224106751992162,
    0.098017140329560604, 0.073564563599667426, 0.049067674327418015,
    0.024541228522912288, -2.5082788063341661e-20};
static const double rot_s[65] = {
    0, 0.024541228522912288, 0.049067674327418015,
    0.073564563599667426, 0.098017140329560604, 0.1224106751992162,
    0.14673047445536175, 0.17096188876030122, 0.19509032201612828,
    0.2191012401568698, 0.2429801799032639, 0.26671275747489837,
    0.29028467725446239, 0.31368174039889146, 0.33688985339222005,
    0.35989503653498817, 0.38268343236508978, 0.40524131400498986,
    0.42755509343028208, 0.4496113296546066, 0.47139673682599764,
    0.49289819222978404, 0.51410274419322177, 0.53499761988709726,
    0.55557023301960218, 0.57580819141784534, 0.59569930449243336,
    0.61523159058062682, 0.63439328416364549, 0.65317284295377676,
    0.67155895484701844, 0.68954054473706694, 0.70710678118654757,
    0.72424708295146689, 0.74095112535495911, 0.75720884650648457,
    0.77301045336273699, 0.78834642762660623, 0.80320753148064494,
    0.81758481315158371, 0.83146961230254524, 0.84485356524970712,
    0.85772861000027212, 0.87008699110871146, 0.88192126434835505,
    0.89322430119551532, 0.90398929312344334, 0.91420975570353069,
    0.92387953251128674, 0.93299279883473885, 0.94154406518302081,
    0.94952818059303667, 0.95694033573220882, 0.96377606579543984,
    0.97003125319454397, 0.97570213003852857, 0.98078528040323043,
    0.98527764238894122, 0.98917650996478101, 0.99247953459870997,
    0.99518472667219693, 0.99729045667869021, 0.99879545620517241,
    0.99969881869620425, 1};

/* The p-integral over [pa, pa + L] by nested rules, doubled until two successive levels
 * agree to atol (or once, at the plan's order, when the order is fixed):
 *   periodic = 1: the trapezoid rule on a full period (L = pi), spectrally accurate;
 *   periodic = 0: Clenshaw-Curtis in t after p = pa + L (1 - cos(pi t)) / 2, whose nodes
 *                 cluster quadratically at both ends, where the integrand behaves like
 *                 sqrt(p - p*) (a tangent meridian) or |p - p*| (a double root) and becomes
 *                 smooth in t. */
static void arc(inner_rule *r, const cart_plan *plan, const double D[6], double pa, double L,
                int periodic, double atol, double A4[SYM4_N])
{
    merv v[CC_NMAX + 1];
    double fac[CC_NMAX + 1];
    unsigned char have[CC_NMAX + 1] = {0};
    double prev[NPAD], cur[NPAD];
    int N = plan->n_phi, first = 1;
    double sa, ca;
    fm_sincos(pa, &sa, &ca);
    /* The finer level is accepted when it agrees with the coarser one to atol: the
     * difference bounds the coarser level's error, so the finer one is usually far better.
     * Measured on random deformations (bench_sphere --calibrate and its level study):
     * extrapolating from the ratio of successive differences, or accepting at 10 atol,
     * is fooled where a narrow density (|b| = 20..50) makes two coarse levels agree
     * before they resolve it; the conservative test, from a first level that resolves the
     * density (sphere_order.c), keeps tol a guarantee. */
    for (;;) {
        int step = CC_NMAX / N;
        const double *w = periodic ? NULL : cc_weights(N);
        /* the nodes new at this level, then the level's sum */
        double ncp[CC_NMAX], nsp[CC_NMAX];
        int ng[CC_NMAX], nn = 0;
        for (int k = periodic ? 0 : 1; k < N; k++) {
            int g = k * step;
            if (have[g]) continue;
            int h = g <= CC_NMAX / 2 ? g : CC_NMAX - g;
            if (periodic) {
                double rc = g <= CC_NMAX / 2 ? rot_c[h] : -rot_c[h], rs = rot_s[h];
                ncp[nn] = ca * rc - sa * rs;
                nsp[nn] = sa * rc + ca * rs;
                fac[g] = 1.0;
            } else {
                double p = g <= CC_NMAX / 2 ? pa + L * cc_u[h] : (pa + L) - L * cc_u[h];
                fm_sincos(p, &nsp[nn], &ncp[nn]);
                fac[g] = L * cc_f[h];
            }
            ng[nn++] = g;
            have[g] = 1;
        }
        eval_batch(r, D, nn, ncp, nsp, ng, v);
        /* the level's sum in registers: 8 pairs */
        level_sum sum = LEVEL_SUM_ZERO;
        for (int k = periodic ? 0 : 1; k < N; k++) {
            int g = k * step;
            level_add(&sum, periodic ? L / N : w[k] * fac[g], v[g].v);
        }
        memcpy(cur, &sum, sizeof cur);
        if (!plan->phi_adapt || N >= CC_NMAX || (!first && maxdiff(cur, prev, SYM4_N) <= atol)) break;
        memcpy(prev, cur, sizeof cur);
        first = 0;
        N *= 2;
    }
    for (int k = 0; k < SYM4_N; k++) A4[k] += cur[k];
}

/* The periodic p-range when h has an exact double root at ps (to rounding): the tangent
 * meridian there lies in the cone (simple shear in a plane containing K makes C - I of rank two
 * with a null direction normal to K: the cone is a pair of planes through it), the integrand has
 * a kink |p - ps| at ps and is analytic elsewhere on [ps, ps + pi], but the zeros of
 * R^2 = A^2 + B^2 (where the tension ends, functions of (A + iB) / R^2, are singular) lie at a
 * distance delta from ps in the complex plane, so close (0.15 for shear 0.3) that the
 * Clenshaw-Curtis rule of arc() converges slowly.  The two halves [ps, ps + pi/2] and
 * [ps + pi, ps + pi/2] get p = p0 +- delta sinh(mu tau), mu = asinh(pi / (2 delta)), with
 * Clenshaw-Curtis in tau in [0, 1] (the sinh map of Elliott & Johnston 2007 for near
 * singularities: in tau they sit at distance ~pi / (2 mu) instead of ~delta / pi).  Nested
 * levels doubled until two agree to atol, as in arc(); delta only decides the map. */
static void arc_sinh(inner_rule *r, const cart_plan *plan, const double D[6], double ps,
                     double delta, double atol, double A4[SYM4_N])
{
    enum { HN = CC_NMAX / 2 };          /* finest level per half (the stack of arc()) */
    merv v[2][HN + 1];
    double fac[HN + 1], xg[HN + 1], ex[HN + 1];
    unsigned char have[HN + 1];
    memset(have, 0, sizeof have);
    double prev[NPAD], cur[NPAD];
    double mu = asinh(0.5 * M_PI / delta), emu = exp(mu);
    int N = plan->n_phi / 2, first = 1;
    if (N < 4) N = 4;
    for (;;) {
        int step = HN / N;
        const double *w = cc_weights(N);
        /* the nodes new at this level: the same tau in both halves, and e^(mu tau) of
         * tau' = 1 - tau is e^mu / e^(mu tau): one exp per pair of nodes */
        int ng[HN + 1], nn = 0;
        for (int k = 0; k <= N; k++) {
            int g = k * step;
            if (have[g]) continue;
            double e;
            if (2 * g <= HN) {
                /* tau = (1 - cos(pi g / HN)) / 2 from the table of cos(pi j / CC_NMAX) */
                e = exp(0.5 * mu * (1.0 - rot_c[g * (CC_NMAX / HN)]));
                ex[HN - g] = emu / e;
            } else {
                e = ex[g];
            }
            double ie = 1.0 / e;
            xg[g] = 0.5 * delta * (e - ie);
            fac[g] = 0.5 * delta * mu * (e + ie);
            have[g] = 1;
            ng[nn++] = g;
        }
        for (int hf = 0; hf < 2; hf++) {
            double ncp[HN + 1], nsp[HN + 1];
            int mg[HN + 1], mm = 0;
            for (int i = 0; i < nn; i++) {
                int g = ng[i];
                if (hf && g == HN) {
                    v[1][HN] = v[0][HN];   /* ps + pi/2, shared by the halves */
                    continue;
                }
                fm_sincos(hf ? ps + M_PI - xg[g] : ps + xg[g], &nsp[mm], &ncp[mm]);
                if (g == 0) {
                    /* the tangent meridian itself (h = 0, which rounding may make slightly
                     * positive, with an empty tension interval instead of a full one): its
                     * limit, the whole meridian if c0 > 0, else nothing */
                    double c = ncp[mm], sn = nsp[mm], m[5] = {0.0, 0.0, 0.0, 0.0, 0.0};
                    if (D[2] + D[0] * c * c + 2.0 * D[3] * c * sn + D[1] * sn * sn > 0.0) {
                        m[0] = r->cf.full[0];
                        m[2] = r->cf.full[1];
                        m[4] = r->cf.full[2];
                    }
                    spread(m, c, sn, v[hf][0].c);
                    continue;
                }
                mg[mm++] = g;
                if (mm == CC_NMAX) {   /* eval_batch takes at most CC_NMAX */
                    eval_batch(r, D, mm, ncp, nsp, mg, v[hf]);
                    mm = 0;
                }
            }
            if (mm) eval_batch(r, D, mm, ncp, nsp, mg, v[hf]);
        }
        level_sum sum = LEVEL_SUM_ZERO;
        for (int hf = 0; hf < 2; hf++)
            for (int k = 0; k <= N; k++) {
                int g = k * step;
                level_add(&sum, w[k] * fac[g], v[hf][g].v);
            }
        memcpy(cur, &sum, sizeof cur);
        if (!plan->phi_adapt || N >= HN || (!first && maxdiff(cur, prev, SYM4_N) <= atol)) break;
        memcpy(prev, cur, sizeof cur);
        first = 0;
        N *= 2;
    }
    for (int k = 0; k < SYM4_N; k++) A4[k] += cur[k];
}

/* Distance from ps of the nearest zero of R^2(p) = A^2 + B^2 (A = (D_KK - D_ee)/2, B = D_Ke),
 * from its quadratic Taylor model at ps; 0 if the model has no usable root. */
static double r2_zero_distance(const double D[6], double ps)
{
    double c = cos(ps), sn = sin(ps), c2 = c * c - sn * sn, s2 = 2.0 * c * sn;
    double e0 = 0.5 * (D[0] + D[1]), ec = 0.5 * (D[0] - D[1]), es = D[3];
    double Dee = e0 + ec * c2 + es * s2, Dee1 = 2.0 * (es * c2 - ec * s2), Dee2 = -4.0 * (ec * c2 + es * s2);
    double A = 0.5 * (D[2] - Dee), A1 = -0.5 * Dee1, A2 = -0.5 * Dee2;
    double B = D[4] * c + D[5] * sn, B1 = D[5] * c - D[4] * sn, B2 = -B;
    double r0 = A * A + B * B, r1 = 2.0 * (A * A1 + B * B1), r2 = A1 * A1 + A * A2 + B1 * B1 + B * B2;
    /* r0 + r1 x + r2 x^2 = 0 */
    if (!(r2 > 0.0) || !(r0 > 0.0)) return 0.0;
    double disc = r1 * r1 - 4.0 * r0 * r2;
    if (disc < 0.0) return sqrt(r0 / r2);   /* complex pair: |x|^2 = r0 / r2 */
    double q = -0.5 * (r1 + (r1 < 0.0 ? -1.0 : 1.0) * sqrt(disc));
    return fmin(fabs(q / r2), fabs(r0 / q));
}

/* Meridians that are all uniform (h = 0 identically): D_Ke = 0 and D_KK D_ee = 0.  With
 * D_KK = 0 the cone degenerates into the pair of planes D_ee(p) = 0 through K, and every
 * meridian is entirely in tension where D_ee(p) > 0: exact arcs between the roots of the
 * second harmonic D_ee. */
static void degenerate(const cart_plan *plan, const double D[6], double A4[SYM4_N])
{
    if (D[2] != 0.0) {
        if (D[2] > 0.0) sphere_full_moments(&plan->dens, A4);  /* rank one along K */
        return;
    }
    double e0 = 0.5 * (D[0] + D[1]), ec = 0.5 * (D[0] - D[1]), es = D[3], re = hypot(ec, es);
    if (e0 - re >= 0.0) {
        if (e0 + re > 0.0) sphere_full_moments(&plan->dens, A4);
        return;
    }
    if (e0 + re <= 0.0) return;
    double g = acos(-e0 / re), eps = atan2(es, ec);
    /* D_ee > 0 on (eps - g, eps + g) / 2, an arc of length g (mod pi) */
    add_full_arc(A4, &plan->dens, 0.5 * (eps - g), 0.5 * (eps + g));
    for (int k = 0; k < SYM4_N; k++) A4[k] *= 2.0;
}

int sphere_meridian(const cart_plan *plan, const double D[6], double A4[SYM4_N])
{
    inner_rule r;
    r.d = &plan->dens;
    r.n = plan->n_theta;
    r.x = gauss_nodes(r.n);
    r.w = gauss_weights(r.n);
    r.piece = plan->theta_piece;
    r.points = 0;
    /* the tolerance-driven rule is exact in Theta; a fixed order (convergence studies,
     * references) keeps the Gauss rule, an independent evaluation */
    r.closed = plan->phi_adapt || r.n < 1;
    cf_init(&r.cf, &plan->dens);
    support(&r, plan);
    memset(A4, 0, SYM4_N * sizeof A4[0]);

    /* h(p) = D_Ke^2 - D_KK D_ee = h0 + hc cos 2p + hs sin 2p: a meridian crosses the cone
     * iff h > 0 */
    double P = D[4] * D[4] - D[2] * D[0], Q = D[5] * D[5] - D[2] * D[1];
    double h0 = 0.5 * (P + Q), hc = 0.5 * (P - Q), hs = D[4] * D[5] - D[2] * D[3];
    double rh = hypot(hc, hs), eh = atan2(hs, hc);
    double hscale = fabs(h0) + rh;

    if (hscale == 0.0) {
        degenerate(plan, D, A4);
        return 0;
    }
    double dn = fabs(D[0]) + fabs(D[1]) + fabs(D[2]) + fabs(D[3]) + fabs(D[4]) + fabs(D[5]);
    if (fabs(D[3]) + fabs(D[4]) + fabs(D[5]) + fabs(D[0] - D[1]) <= 1e-14 * dn) {
        /* C transversely isotropic about K: every meridian is the same, one suffices and
         * the p-integral is exact */
        double m[5];
        meridian(&r, D, 1.0, 0.0, m);
        add_even_arc(A4, m[0], m[2], m[4], 0.0, M_PI);
        for (int k = 0; k < SYM4_N; k++) A4[k] *= 2.0;
        return r.points;
    }
    if (h0 + rh <= 0.0) {
        /* no meridian crosses the cone: all in tension (K is) or none */
        if (D[2] > 0.0) sphere_full_moments(&plan->dens, A4);
        return 0;
    }
    /* absolute tolerance of the moments: relative to the largest full-sphere moment, and
     * halved for the doubling at the end */
    double full[SYM4_N], scale = 0.0;
    sphere_full_moments(&plan->dens, full);
    for (int k = 0; k < SYM4_N; k++) scale = fmax(scale, fabs(full[k]));
    double atol = 0.5 * plan->tol * scale;
    double ps = 0.5 * (eh + M_PI), dR;
    if (plan->phi_adapt && fabs(h0 - rh) <= 1e-12 * (h0 + rh) &&
        (dR = r2_zero_distance(D, ps)) > 1e-3 && dR < 0.5 * M_PI) {
        /* an exact double root of h at ps, and a zero of R^2 near it (arc_sinh) */
        arc_sinh(&r, plan, D, ps, dR, atol, A4);
    } else if (h0 - rh >= 0.0) {
        /* every meridian crosses: periodic in p.  If h nearly touches 0 (a near-double
         * root at p_min = (eh + pi)/2), cluster there; otherwise the trapezoid rule. */
        if (h0 - rh < 0.1 * (h0 + rh)) arc(&r, plan, D, 0.5 * (eh + M_PI), M_PI, 0, atol, A4);
        else arc(&r, plan, D, 0.5 * (eh + M_PI), M_PI, 1, atol, A4);
    } else {
        /* h > 0 on the arc (eh - gh, eh + gh) / 2 of length gh; uniform meridians elsewhere */
        double gh = acos(-h0 / rh);
        double pa = 0.5 * (eh - gh), L = gh;
        arc(&r, plan, D, pa, L, 0, atol, A4);
        double pm = pa + 0.5 * (L + M_PI), cm = cos(pm), sm = sin(pm);
        double c0 = 0.5 * (D[2] + D[0] * cm * cm + 2.0 * D[3] * cm * sm + D[1] * sm * sm);
        if (c0 > 0.0) add_full_arc(A4, &plan->dens, pa + L, pa + M_PI);
    }
    for (int k = 0; k < SYM4_N; k++) A4[k] *= 2.0;
    return r.points;
}

/* White-box reference for the exact double root (bench_sphere --calibrate): on each half
 * [ps, ps + pi/2], [ps + pi, ps + pi/2] composite Gauss-Legendre (64 points) on the pieces
 * [2^-(j+1), 2^-j] pi/2, j = 0..29, and [0, 2^-30 pi/2], graded towards the kink at ps; closed
 * form in Theta.  Independent of arc_sinh's map and nodes.  Returns -1 (A4 untouched) unless h
 * has an exact double root (the arc_sinh case). */
int sphere_meridian_graded(const cart_plan *plan, const double D[6], double A4[SYM4_N])
{
    double P = D[4] * D[4] - D[2] * D[0], Q = D[5] * D[5] - D[2] * D[1];
    double h0 = 0.5 * (P + Q), hc = 0.5 * (P - Q), hs = D[4] * D[5] - D[2] * D[3];
    double rh = hypot(hc, hs), eh = atan2(hs, hc), ps = 0.5 * (eh + M_PI);
    if (!(h0 + rh > 0.0) || !(fabs(h0 - rh) <= 1e-12 * (h0 + rh))) return -1;
    inner_rule r;
    memset(&r, 0, sizeof r);
    r.d = &plan->dens;
    r.closed = 1;
    cf_init(&r.cf, &plan->dens);
    const double *x = gauss_nodes(64), *w = gauss_weights(64);
    double acc[SYM4_N] = {0};
    for (int hf = 0; hf < 2; hf++)
        for (int j = 0; j <= 30; j++) {
            double b = 0.5 * M_PI * ldexp(1.0, -j), a = j == 30 ? 0.0 : 0.5 * b;
            double cp[64], sp[64];
            int g[64];
            merv v[64];
            for (int k = 0; k < 64; k++) {
                double t = a + (b - a) * 0.5 * (1.0 + x[k]);
                double pp = hf ? ps + M_PI - t : ps + t;
                cp[k] = cos(pp);
                sp[k] = sin(pp);
                g[k] = k;
            }
            eval_batch(&r, D, 64, cp, sp, g, v);
            for (int k = 0; k < 64; k++)
                for (int i = 0; i < SYM4_N; i++) acc[i] += 0.5 * (b - a) * w[k] * v[k].c[i];
        }
    for (int k = 0; k < SYM4_N; k++) A4[k] = 2.0 * acc[k];
    return r.points;
}
