/* tube.c: the tube as a whole at one instant: the pressure constraint that fixes K, the
 * radial stress profile, the energies, and the closed-form neo-Hookean tube.
 *
 * Equilibrium (umat/MODEL.md 6): d sigma_rr/dr + (sigma_rr - sigma_tt)/r = 0 with
 * sigma_rr(r0) = -lambda0, sigma_rr(r1) = 0.  With r dr = R dR (incompressibility) and
 * sigma^d_tt - sigma^d_rr = lam dW/dlam,
 *     (sigma^d_tt - sigma^d_rr) dr / r = (dW/dlam) dR / r,
 * so  lambda0 = Int_R0^R1 (dW/dlam)/r dR  and  sigma_rr(R) = -lambda0 + Int_R0^R (dW/dlam)/r dR'.
 * The same integral is -(1/pi) d/dK of the total potential energy, which makes the DAE a
 * gradient flow (README).
 */
#include "remodel.h"
#include "gauss.h"
#include <math.h>
#include <stdio.h>

int rm_constraint(const rm_model *m, double K, const double *omega, double *c, double *dc_dK,
                  double *dc_dom)
{
    double sum = 0.0, dsum = 0.0;
    if (dc_dom)
        for (int j = m->nR; j < m->nN; j++) dc_dom[j] = 0.0;
    for (int j = 0; j < m->nR; j++) {
        rm_point pt;
        if (rm_point_eval(m, m->R[j], K, omega[j], &pt)) return -1;
        double r = pt.r;
        sum += m->wR[j] * pt.dW_dlam / r;
        /* d/dK: dlam/dK = 1/(2 R r), dr/dK = 1/(2 r) */
        dsum += m->wR[j] * (pt.d2W_dlam2 / (2.0 * m->R[j] * r * r) - pt.dW_dlam / (2.0 * r * r * r));
        if (dc_dom) dc_dom[j] = m->wR[j] * pt.d2W_domdlam / r;
    }
    *c = sum - m->sc.lambda0;
    if (dc_dK) *dc_dK = dsum;
    return isfinite(*c) ? 0 : -1;
}

/* Safeguarded Newton on the bracket (-R0^2, K_hi]: c -> -inf as r0 -> 0, and K_hi is where
 * the hoop stretch at R0 reaches max_hoop_stretch. */
int rm_solve_K(const rm_model *m, const double *omega, double *K, char *err, size_t errlen)
{
    const rm_scene *sc = &m->sc;
    double R02 = sc->R0 * sc->R0;
    double lo = -R02 * (1.0 - 1e-12), hi = (sc->max_hoop * sc->max_hoop - 1.0) * R02;
    double chi, clo, d;
    if (rm_constraint(m, hi, omega, &chi, NULL, NULL) || chi < 0.0) {
        /* what the wall carries at that stretch, for the message */
        double carried = sc->lambda0 + (isfinite(chi) ? chi : NAN);
        snprintf(err, errlen,
                 "no equilibrium: lambda0 = %g MPa inflates the tube beyond hoop stretch %g at R0 "
                 "(max_hoop_stretch), where the wall carries only %.6g MPa; without fibres the "
                 "tube's limit pressure is mu ln(R1/R0) = %.6g MPa",
                 sc->lambda0, sc->max_hoop, carried, m->mu * log(sc->R1 / sc->R0));
        return RM_E_NOEQ;
    }
    if (rm_constraint(m, lo, omega, &clo, NULL, NULL) == 0 && clo > 0.0) {
        snprintf(err, errlen, "no equilibrium: lambda0 = %g MPa collapses the cavity (r0 -> 0)",
                 sc->lambda0);
        return RM_E_NOEQ;
    }
    double x = (isfinite(*K) && *K > lo && *K < hi) ? *K : 0.0;
    for (int it = 0; it < 200; it++) {
        double c;
        if (rm_constraint(m, x, omega, &c, &d, NULL)) {
            x = 0.5 * (lo + hi);
            continue;
        }
        if (c == 0.0) break;
        if (c < 0.0) lo = x; else hi = x;
        double xn = x - c / d;
        if (!(d > 0.0) || !(xn > lo && xn < hi)) xn = 0.5 * (lo + hi);
        double step = fabs(xn - x);
        x = xn;
        if (step <= 1e-15 * (fabs(x) + R02)) break;
        if (hi - lo <= 1e-15 * (fabs(x) + R02)) break;
    }
    *K = x;
    return 0;
}

double rm_interp(const rm_model *m, const double *omega, double R)
{
    for (int j = m->nR; j < m->nN; j++)
        if (R == m->R[j]) return omega[j];
    double num = 0.0, den = 0.0;
    for (int j = 0; j < m->nR; j++) {
        double dx = R - m->R[j];
        if (dx == 0.0) return omega[j];
        double t = m->bw[j] / dx;
        num += t * omega[j];
        den += t;
    }
    return num / den;
}

/* Int_R0^R (dW/dlam)/r dR' with omega interpolated from the nodes. */
static int partial_integral(const rm_model *m, double K, const double *omega, double R, double *I)
{
    int n = 2 * m->nR;
    if (n < 32) n = 32;
    if (n > GAUSS_NMAX) n = GAUSS_NMAX;
    const double *x = gauss_nodes(n), *w = gauss_weights(n);
    double a = m->sc.R0, half = 0.5 * (R - a), mid = 0.5 * (R + a), sum = 0.0;
    *I = 0.0;
    if (half <= 0.0) return 0;
    for (int k = 0; k < n; k++) {
        double Rk = mid + half * x[k];
        rm_point pt;
        if (rm_point_eval(m, Rk, K, rm_interp(m, omega, Rk), &pt)) return -1;
        sum += w[k] * pt.dW_dlam / pt.r;
    }
    *I = half * sum;
    return 0;
}

int rm_profile_at(const rm_model *m, double K, const double *omega, double R, rm_profile *pr)
{
    rm_point pt;
    double om = rm_interp(m, omega, R), I;
    if (rm_point_eval(m, R, K, om, &pt) || partial_integral(m, K, omega, R, &I)) return -1;
    pr->R = R;
    pr->r = pt.r;
    pr->omega = om;
    pr->mean_alpha = pt.mean_alpha;
    pr->srr = -m->sc.lambda0 + I;
    pr->sd_rr = pt.sd_rr;
    pr->sd_tt = pt.sd_tt;
    pr->sd_zz = pt.sd_zz;
    pr->p = pt.sd_rr - pr->srr;
    pr->stt = pt.sd_tt - pr->p;
    pr->szz = pt.sd_zz - pr->p;
    pr->Prr = pr->srr * pt.r / R;
    pr->Ptt = pr->stt * R / pt.r;
    pr->p_dev = pr->p - (pt.sd_rr + pt.sd_tt + pt.sd_zz) / 3.0;
    return 0;
}

int rm_equilibrium_residual(const rm_model *m, double K, const double *omega, double R,
                            double h, double *res)
{
    static const double c[7] = {-1.0, 9.0, -45.0, 0.0, 45.0, -9.0, 1.0};
    double d = 0.0;
    rm_profile pr;
    for (int i = 0; i < 7; i++) {
        if (i == 3) continue;
        if (rm_profile_at(m, K, omega, R + (i - 3) * h, &pr)) return -1;
        d += c[i] * pr.Prr;
    }
    d /= 60.0 * h;
    if (rm_profile_at(m, K, omega, R, &pr)) return -1;
    *res = d + (pr.Prr - pr.Ptt) / R;
    return 0;
}

int rm_omega_rate(const rm_model *m, double K, const double *omega, double *omega_dot)
{
    for (int j = 0; j < m->nN; j++) {
        rm_point pt;
        if (rm_point_eval(m, m->R[j], K, omega[j], &pt)) return -1;
        omega_dot[j] = m->sc.remodel ? (m->sc.y_ext - pt.dW_dom) / m->sc.Gamma : 0.0;
    }
    return 0;
}

int rm_energies(const rm_model *m, double K, const double *omega, rm_energy *e)
{
    const rm_scene *sc = &m->sc;
    double stored = 0.0, om = 0.0, diss = 0.0;
    for (int j = 0; j < m->nR; j++) {
        rm_point pt;
        if (rm_point_eval(m, m->R[j], K, omega[j], &pt)) return -1;
        double dV = 2.0 * M_PI * m->R[j] * m->wR[j];   /* mm^2 per mm of length */
        double rate = sc->remodel ? (sc->y_ext - pt.dW_dom) / sc->Gamma : 0.0;
        stored += dV * pt.W;
        om += dV * omega[j];
        diss += dV * sc->Gamma * rate * rate;
    }
    e->stored = stored;
    e->work = sc->lambda0 * M_PI * K;
    e->total = stored - e->work;
    e->lyapunov = e->total - sc->y_ext * om;
    e->rate = sc->remodel ? -diss : 0.0;
    return 0;
}

/* Closed-form neo-Hookean tube, W = mu/2 (I1 - 3): dW/dlam = mu (lam - lam^-3), so
 * (dW/dlam)/r = mu (1/R - R^3/r^4), and with u = R^2 + K,
 * Int R^3/u^2 dR = (ln u + K/u)/2. */
static double nh_integral(double mu, double Ra, double Rb, double K)
{
    double ua = Ra * Ra + K, ub = Rb * Rb + K;
    return mu * (log(Rb / Ra) - 0.5 * (log(ub / ua) + K / ub - K / ua));
}

double rm_nh_pressure(double mu, double R0, double R1, double K)
{
    return nh_integral(mu, R0, R1, K);
}

void rm_nh_profile(double mu, double R0, double lambda0, double K, double R, double *srr,
                   double *stt, double *p)
{
    double r2 = R * R + K;
    *srr = -lambda0 + nh_integral(mu, R0, R, K);
    *p = mu * R * R / r2 - *srr;
    *stt = mu * r2 / (R * R) - *p;
}
