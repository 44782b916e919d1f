/* fibre_alpha.c: the orientation density in co-latitude and its moments.
 *
 * umat/MODEL.md 6 (8.26): psi(a; omega) = e(a) / Int e(a) sin a da db over a in [0, pi/2],
 * b in [0, 2 pi) (the half sphere stands for the whole one since M ~ -M), with
 *   density = gaussian (default):  e(a) = exp(-(a - omega)^2 / (2 s^2)), omega any real;
 *   density = mirrored:            e(a) = sum over the images c = +-omega + k pi of
 *                                  exp(-(a - c)^2 / (2 s^2)),
 * the second being the same Gaussian reflected at a = 0 and a = pi/2, so that it is even
 * and pi-periodic in omega (README: why both).  Only ratios of integrals enter, so e may be
 * scaled by any factor that does not depend on a (the derivatives below are ratios too).
 *
 * The rule.  The peak of e on [0, pi/2] is at c = omega clamped to [0, pi/2] (gaussian) or at
 * omega reflected into [0, pi/2] (mirrored); d = |omega - c| is how far the mean lies outside.
 * At the distance u from c the scaled plain Gaussian is exp(-u (u + 2 d) / (2 s^2)): a
 * half-Gaussian of width s when the peak is inside (d = 0), an exponential of length s^2/d at
 * the end when it is outside.  It falls to exp(-kcut^2/2) at
 *     U(d) = -d + sqrt(d^2 + kcut^2 s^2) = kcut^2 s^2 / (d + sqrt(d^2 + kcut^2 s^2)),
 * so each side of c is one Gauss-Legendre panel of n_alpha points over [c, c +- min(U, end)].
 * U is smooth in d and d in omega, so the nodes move smoothly with omega (no panel counts
 * that jump, which IDA's step control would see as a discontinuity; a substitution that makes
 * the integrand exp(-v^2) was tried and converges slowly when d is small, since its Jacobian
 * has poles at v = +-i d / (sqrt 2 s)).  The derivatives in omega differentiate the integrand
 * (d e/d omega), exact for the fixed domain [0, pi/2].
 */
#include "remodel.h"
#include "gauss.h"
#include <math.h>

#define IMAGE_MAX 256

typedef struct {
    double c[IMAGE_MAX], sg[IMAGE_MAX];
    int n;
} images;

/* The image centres whose Gaussian reaches [0, pi/2] within L (mirrored density). */
static void mirror_images(double omega, double L, images *im)
{
    im->n = 0;
    for (int sgn = 1; sgn >= -1; sgn -= 2) {
        double base = sgn * omega;
        int k0 = (int)floor((-L - base) / M_PI), k1 = (int)ceil((0.5 * M_PI + L - base) / M_PI);
        for (int k = k0; k <= k1 && im->n < IMAGE_MAX; k++) {
            double c = base + k * M_PI;
            if (c < -L || c > 0.5 * M_PI + L) continue;
            im->c[im->n] = c;
            im->sg[im->n] = sgn;
            im->n++;
        }
    }
}

typedef struct {
    double Z, Z1, Z2, F, F1, F2, M, Hz;
} sums;

/* One side of the peak: a = c + dir u, u in [0, L]. */
static void side(const rm_scene *sc, const images *im, int n, double omega, double c, double dir,
                 double d, double L, double cf, sums *S)
{
    if (L <= 0.0) return;
    const double s2 = sc->s * sc->s, *x = gauss_nodes(n), *w = gauss_weights(n);
    const int mirrored = sc->density == RM_DENS_MIRRORED;
    double half = 0.5 * L;
    for (int k = 0; k < n; k++) {
        double u = half * (1.0 + x[k]), a = c + dir * u;
        double p0 = 0, p1 = 0, p2 = 0;
        if (mirrored) {
            for (int i = 0; i < im->n; i++) {
                double t = a - im->c[i], e = exp(-t * t / (2.0 * s2));
                p0 += e;
                p1 += im->sg[i] * t / s2 * e;
                p2 += (t * t / s2 - 1.0) / s2 * e;
            }
        } else {
            /* the plain Gaussian scaled by exp(d^2/2s^2): (a - omega)^2 - d^2 = u (u + 2d) */
            double t = a - omega, e = exp(-u * (u + 2.0 * d) / (2.0 * s2));
            p0 = e;
            p1 = t / s2 * e;
            p2 = (t * t / s2 - 1.0) / s2 * e;
        }
        double sa = sin(a), ca = cos(a), s2a = sa * sa;
        double wt = half * w[k] * sa, fc = s2a * s2a - cf;
        S->Z += wt * p0;
        S->Z1 += wt * p1;
        S->Z2 += wt * p2;
        S->F += wt * fc * p0;
        S->F1 += wt * fc * p1;
        S->F2 += wt * fc * p2;
        S->M += wt * a * p0;
        S->Hz += wt * s2a * ca * ca * p0;
    }
}

void rm_alpha_moments(const rm_scene *sc, int n_alpha, double kcut, double omega, rm_amom *am)
{
    const double s = sc->s, hpi = 0.5 * M_PI;
    images im = {.n = 0};
    double c, d;
    if (sc->density == RM_DENS_MIRRORED) {
        mirror_images(omega, kcut * s, &im);
        c = fmod(omega, M_PI);
        if (c < 0.0) c += M_PI;
        if (c > hpi) c = M_PI - c;
        d = 0.0;
    } else {
        c = omega < 0.0 ? 0.0 : (omega > hpi ? hpi : omega);
        d = fabs(omega - c);
    }
    /* subtracting f at the peak keeps F1 - h Z1 free of cancellation for narrow densities */
    double cf = pow(sin(c), 4);
    sums S = {0};
    double ks2 = kcut * kcut * s * s, U = ks2 / (d + sqrt(d * d + ks2));
    side(sc, &im, n_alpha, omega, c, -1.0, d, fmin(U, c), cf, &S);
    side(sc, &im, n_alpha, omega, c, +1.0, d, fmin(U, hpi - c), cf, &S);
    double hc = S.F / S.Z;   /* <h> - cf */
    am->h = cf + hc;
    am->dh = (S.F1 - hc * S.Z1) / S.Z;
    am->d2h = (S.F2 - hc * S.Z2 - 2.0 * am->dh * S.Z1) / S.Z;
    am->mean = S.M / S.Z;
    am->hz = S.Hz / S.Z;
    am->points = 2 * n_alpha;
}
