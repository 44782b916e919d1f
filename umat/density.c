/* density.c: see density.h. */
#include "density.h"
#include "fastmath.h"

double dawson(double x)
{
    if (x < 7.0) {
        /* exp(-x^2) sum x^(2n+1) / (n! (2n+1)): all terms positive, no cancellation. */
        double x2 = x * x, t = x, s = x;
        for (int n = 1; n < 400; n++) {
            t *= x2 / n;
            double term = t / (2 * n + 1);
            s += term;
            if (term < 1e-18 * s) break;
        }
        return exp(-x2) * s;
    }
    /* asymptotic series sum (2n-1)!! / (2^(n+1) x^(2n+1)); its smallest term at x >= 7 is
     * below 1e-21 relative. */
    double inv2 = 1.0 / (2.0 * x * x), t = 1.0 / (2.0 * x), s = t;
    for (int n = 1; n < 60; n++) {
        double tn = t * (2 * n - 1) * inv2;
        if (tn > t) break;
        t = tn;
        s += t;
        if (t < 1e-18 * s) break;
    }
    return s;
}

/* Moments E2, E4 of cos^2 over the sphere with weight exp(a x^2), x = cos Theta.
 * With I_k = int_0^1 x^(2k) exp(a x^2) dx:  E_2k = I_k / I_0, and by parts
 * I_k = (e^a - (2k-1) I_(k-1)) / (2a), i.e. with g = e^a / I_0:
 * E2 = (g - 1) / (2a), E4 = (g - 3 E2) / (2a).  That recursion cancels for small |a|, where
 * the power series of I_k is used instead. */
static void moments_series(double a, double *E2, double *E4)
{
    double s0 = 0, s1 = 0, s2 = 0, t = 1.0;
    for (int m = 0; m < 60; m++) {
        s0 += t / (2 * m + 1);
        s1 += t / (2 * m + 3);
        s2 += t / (2 * m + 5);
        t *= a / (m + 1);
        if (fabs(t) < 1e-20) break;
    }
    *E2 = s1 / s0;
    *E4 = s2 / s0;
}

static void moments_closed(double a, double g, double *E2, double *E4)
{
    double e2 = (g - 1.0) / (2.0 * a);
    *E2 = e2;
    *E4 = (g - 3.0 * e2) / (2.0 * a);
}

void density_init(cart_density *d, double b)
{
    d->b = b;
    d->a = 2.0 * b;
    double a = d->a;
    if (a == 0.0) {
        d->norm = 1.0 / (4.0 * M_PI);
        d->E2 = 1.0 / 3.0;
        d->E4 = 1.0 / 5.0;
        return;
    }
    if (a > 0.0) {
        /* I0s = e^(-a) I_0 = D(sqrt a) / sqrt a;  rho = exp(-a sin^2) / (4 pi I0s).  The
         * table Dawson (2.3e-16 relative) rather than the series: every umat_ call builds a
         * plan, and the series took ~800 instructions of it */
        double sa = sqrt(a), I0s = fm_dawson(sa) / sa;
        d->norm = 1.0 / (4.0 * M_PI * I0s);
        if (a < 2.0) moments_series(a, &d->E2, &d->E4);
        else moments_closed(a, 1.0 / I0s, &d->E2, &d->E4);
    } else {
        /* I_0 = sqrt(pi) erf(sqrt c) / (2 sqrt c), c = -a;  rho = exp(-c cos^2) / (4 pi I_0) */
        double c = -a, sc = sqrt(c), I0 = 0.5 * sqrt(M_PI) * erf(sc) / sc;
        d->norm = 1.0 / (4.0 * M_PI * I0);
        if (c < 2.0) moments_series(a, &d->E2, &d->E4);
        else moments_closed(a, exp(a) / I0, &d->E2, &d->E4);
    }
}
