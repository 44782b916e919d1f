/* test_reference_state.c: objectivity, the stress-free reference, the tangent at C = I,
 * the density normalisation, and the Holmes-Mow confined-compression closed form (9.1). */
#include "density.h"
#include "gauss.h"
#include "testmat.h"

/* Q from a rotation vector (Rodrigues) */
static void rotation(const double w[3], double Q[9])
{
    double t = sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]), k[3] = {w[0] / t, w[1] / t, w[2] / t};
    double c = cos(t), s = sin(t), v = 1 - c;
    double R[9] = {c + k[0] * k[0] * v, k[0] * k[1] * v - k[2] * s, k[0] * k[2] * v + k[1] * s,
                   k[1] * k[0] * v + k[2] * s, c + k[1] * k[1] * v, k[1] * k[2] * v - k[0] * s,
                   k[2] * k[0] * v - k[1] * s, k[2] * k[1] * v + k[0] * s, c + k[2] * k[2] * v};
    memcpy(Q, R, sizeof R);
}

static void objectivity(void)
{
    unsigned long long seed = 77;
    double worst = 0.0;
    for (int ib = 0; ib < 3; ib++) {
        double bs[3] = {-8, 0, 8}, K[3] = {0.2, 0.4, 1.0};
        cart_params p;
        tm_params(&p, bs[ib], K);
        cart_plan pl;
        tm_plan(&pl, &p, 0.5);
        for (int k = 0; k < 20; k++) {
            double F[9], Q[9], QF[9], w[3];
            tm_random_F(&seed, 0.4, 0.6, 1.6, F);
            for (int i = 0; i < 3; i++) w[i] = 3.0 * (tl_rand(&seed) - 0.5);
            rotation(w, Q);
            mat3_mul(Q, F, QF);
            cart_result r, rq;
            cart_point(&pl, F, CART_FRAME_SPATIAL, CART_WANT_ALL, &r);
            cart_point(&pl, QF, CART_FRAME_SPATIAL, CART_WANT_ALL, &rq);
            double s[6], V[36], D[36];
            sym_push(Q, r.stress, s);
            voigt_push_matrix(Q, V);
            tan_push(V, r.ddsdde, D);
            double e = fmax(tm_relerr(rq.stress, s, 6), tm_relerr(rq.ddsdde, D, 36));
            worst = fmax(worst, e);
            CHECK(e < 1e-12 && fabs(rq.W - r.W) <= 1e-13 * fabs(r.W), "objectivity: %.2e", e);
        }
    }
    printf("objectivity: worst relative difference %.2e\n", worst);
}

static void reference_state(void)
{
    /* W(I) = 0, sigma(I) = 0, tangent = linear isotropic elasticity with lambda = 4 alpha a2,
     * mu = 2 alpha (a1 + a2), i.e. the aggregate modulus phi0R H_A0 (+ phi1R H_A0 for the
     * isotropic fibre part) and nu0.  The tension-only ensemble contributes nothing at C = I:
     * every direction has I4 = 1 exactly and H(0) = 0. */
    for (int fib = 0; fib <= 2; fib++) {
        cart_params p;
        tm_params(&p, 5.0, NULL);
        p.fibres = fib;
        cart_plan pl;
        tm_plan(&pl, &p, 0.5);
        double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        cart_result r;
        cart_point(&pl, I, CART_FRAME_SPATIAL, CART_WANT_ALL, &r);
        double HA0 = p.H_A0exp / p.phi0R, HA = HA0 * (p.phi0R + (fib >= 1 ? p.phi1R : 0.0));
        double nu = p.nu0, lam = HA * nu / (1 - nu), mu = HA * (1 - 2 * nu) / (2 * (1 - nu));
        double want[36] = {0};
        for (int i = 0; i < 3; i++) {
            for (int j = 0; j < 3; j++) want[6 * i + j] = lam;
            want[6 * i + i] += 2 * mu;
            want[6 * (i + 3) + i + 3] = mu;
        }
        double smax = 0;
        for (int i = 0; i < 6; i++) smax = fmax(smax, fabs(r.stress[i]));
        CHECK(fabs(r.W) < 1e-15 && smax < 1e-14, "reference state not stress-free: W %g, |s| %g", r.W, smax);
        double e = tm_relerr(r.ddsdde, want, 36);
        CHECK(e < 1e-12, "fibres=%d: tangent at C = I differs from (7.6)/(7.48) by %.2e", fib, e);
        CHECK(r.active == 0.0, "fibres at I4 = 1 counted as active (%g)", r.active);
    }
}

static void normalisation(void)
{
    /* int rho ds = 1 and E2, E4 against composite Gauss quadrature in Theta */
    const double *x = gauss_nodes(40), *w = gauss_weights(40);
    double worst = 0.0;
    for (double b = -200; b <= 200; b += (fabs(b) < 10 ? 0.5 : 10)) {
        cart_density d;
        density_init(&d, b);
        double I0 = 0, I2 = 0, I4 = 0;
        int P = 400;
        for (int k = 0; k < P; k++) {
            double a = M_PI * k / P, h = M_PI / P;
            for (int j = 0; j < 40; j++) {
                double T = a + 0.5 * h * (1 + x[j]), s = sin(T), c = cos(T);
                double f = 0.5 * h * w[j] * 2 * M_PI * s * density_rho(&d, s * s, c * c);
                I0 += f;
                I2 += f * c * c;
                I4 += f * c * c * c * c;
            }
        }
        double e = fmax(fabs(I0 - 1.0), fmax(fabs(I2 - d.E2), fabs(I4 - d.E4)));
        worst = fmax(worst, e);
        CHECK(e < 1e-12, "b = %g: normalisation %.16g, E2 %.3e, E4 %.3e off", b, I0, I2 - d.E2, I4 - d.E4);
    }
    printf("density: worst |int rho - 1|, |E2|, |E4| error over b in [-200, 200]: %.2e\n", worst);
    /* the two branches meet continuously at b = 0 */
    cart_density dp, dm, d0;
    density_init(&dp, 1e-12);
    density_init(&dm, -1e-12);
    density_init(&d0, 0.0);
    for (double T = 0.0; T < 3.2; T += 0.4) {
        double s2 = sin(T) * sin(T), c2 = cos(T) * cos(T), r0 = density_rho(&d0, s2, c2);
        CHECK(fabs(density_rho(&dp, s2, c2) - r0) < 1e-11 * r0 && fabs(density_rho(&dm, s2, c2) - r0) < 1e-11 * r0,
              "rho discontinuous at b = 0, Theta = %g", T);
    }
}

static void holmes_mow_confined(void)
{
    /* fibres and penalty off: sigma_33 = (1/2) H_A (l^2 - 1) exp[beta (l^2 - 1)] / l^(2 beta + 1) */
    double worst = 0.0;
    for (int ib = 0; ib < 2; ib++) {
        cart_params p;
        tm_params(&p, 0.0, NULL);
        p.fibres = CART_FIBRES_OFF;
        p.penalty = 0;
        p.beta = ib ? 2.5 : 1.0;
        cart_plan pl;
        tm_plan(&pl, &p, 0.5);
        for (double l = 0.5; l <= 1.5; l += 0.05) {
            double F[9] = {1, 0, 0, 0, 1, 0, 0, 0, l};
            cart_result r;
            cart_point(&pl, F, CART_FRAME_SPATIAL, CART_WANT_STRESS, &r);
            double HA = p.H_A0exp, bt = p.beta;
            double want = 0.5 * HA * (l * l - 1) * exp(bt * (l * l - 1)) / pow(l, 2 * bt + 1);
            double e = fabs(r.stress[2] - want) / fmax(fabs(want), 1e-3 * HA);
            worst = fmax(worst, e);
            CHECK(e < 1e-10, "confined l = %g beta = %g: %.15g vs %.15g", l, bt, r.stress[2], want);
        }
    }
    printf("Holmes-Mow confined compression vs (9.1): worst relative error %.2e\n", worst);
}

int main(void)
{
    objectivity();
    reference_state();
    normalisation();
    holmes_mow_confined();
    return tl_report("test_reference_state");
}
