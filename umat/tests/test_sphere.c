/* test_sphere.c: the sphere rules against independent references.
 *  - uniaxial stretch along K: the tension set is two polar caps (b > 0 case) or an
 *    equatorial band, and the moments are 1-D integrals, done here by composite Gauss;
 *  - the baseline equal-weight rule with 10^6 points agrees with the meridian rule;
 *  - the tolerance is honoured on random deformations (against fixed high order);
 *  - closed forms: full tension, no tension, and the structure integral Z at C = lambda^2 I. */
#include "density.h"
#include "gauss.h"
#include "sphere.h"
#include "testmat.h"

static double scale_of(const cart_density *d)
{
    double f[SYM4_N], s = 0;
    sphere_full_moments(d, f);
    for (int k = 0; k < SYM4_N; k++) s = fmax(s, fabs(f[k]));
    return s;
}

/* int over {Theta: l^2 cos^2 + t^2 sin^2 > 1} of rho sin^n cos^(4-n) sin, both hemispheres */
static double cap_integral(const cart_density *d, double l, double t, int n)
{
    double c2s = (1 - t * t) / (l * l - t * t), Ts = acos(sqrt(c2s));  /* boundary */
    int tension_at_pole = l > 1.0;
    double a = tension_at_pole ? 0.0 : Ts, b = tension_at_pole ? Ts : 0.5 * M_PI;
    const double *x = gauss_nodes(30), *w = gauss_weights(30);
    double s = 0.0;
    for (int k = 0; k < 50; k++) {
        double lo = a + (b - a) * k / 50.0, hi = a + (b - a) * (k + 1) / 50.0;
        for (int j = 0; j < 30; j++) {
            double T = 0.5 * (lo + hi) + 0.5 * (hi - lo) * x[j], sn = sin(T), cs = cos(T);
            s += 0.5 * (hi - lo) * w[j] * density_rho(d, sn * sn, cs * cs) * sn * pow(sn, n) * pow(cs, 4 - n);
        }
    }
    return 2.0 * s;
}

static void caps(void)
{
    double cases[3][3] = {{1.2, 0.93, 5}, {0.85, 1.0847, -5}, {1.1, 0.97, 0}};
    for (int c = 0; c < 3; c++) {
        cart_params p;
        double K[3] = {0, 0, 1};
        tm_params(&p, cases[c][2], K);
        cart_plan pl;
        tm_plan(&pl, &p, 0.5);
        double l = cases[c][0], t = cases[c][1], F[9] = {t, 0, 0, 0, t, 0, 0, 0, l}, D[6], A[SYM4_N];
        tm_D_of(&pl, F, D);
        sphere_meridian(&pl, D, A);
        /* p-integrals of cos^i sin^j over 2 pi */
        double m0 = cap_integral(&pl.dens, l, t, 0), m2 = cap_integral(&pl.dens, l, t, 2),
               m4 = cap_integral(&pl.dens, l, t, 4);
        double want[SYM4_N] = {0};
        want[sym4_index(0, 0)] = 2 * M_PI * m0;
        want[sym4_index(2, 0)] = M_PI * m2;
        want[sym4_index(2, 2)] = M_PI * m2;
        want[sym4_index(4, 0)] = 0.75 * M_PI * m4;
        want[sym4_index(4, 2)] = 0.25 * M_PI * m4;
        want[sym4_index(4, 4)] = 0.75 * M_PI * m4;
        double e = 0;
        for (int k = 0; k < SYM4_N; k++) e = fmax(e, fabs(A[k] - want[k]));
        e /= scale_of(&pl.dens);
        CHECK(e < 1e-11, "caps case %d: meridian vs 1-D integrals %.2e", c, e);
    }
}

static const double Fg[3][9] = {{1.1, 0.1, 0.05, 0.02, 0.95, 0.1, 0.08, 0.03, 0.9},
                                {1, 0, 0.3, 0, 1, 0, 0, 0, 1},
                                {0.9, 0.2, -0.1, 0.1, 1.15, 0.05, 0, -0.1, 1.0}};

static void design_vs_meridian(void)
{
    double bs[3] = {-5, 0, 5}, worst = 0;
    for (int ib = 0; ib < 3; ib++)
        for (int f = 0; f < 3; f++) {
            cart_params p;
            double K[3] = {0.2, 0, 1};
            tm_params(&p, bs[ib], K);
            cart_plan pm, pd;
            tm_plan(&pm, &p, 0.5);
            p.sphere = CART_SPHERE_DESIGN;
            p.sphere_order = 1000000;
            tm_plan(&pd, &p, 0.5);
            double D[6], Am[SYM4_N], Ad[SYM4_N];
            tm_D_of(&pm, Fg[f], D);
            sphere_meridian(&pm, D, Am);
            sphere_design(&pd, D, Ad);
            double e = 0;
            for (int k = 0; k < SYM4_N; k++) e = fmax(e, fabs(Am[k] - Ad[k]));
            e /= scale_of(&pm.dens);
            worst = fmax(worst, e);
            CHECK(e < 2e-4, "b = %g, F%d: design(1e6) vs meridian %.2e", bs[ib], f, e);
        }
    printf("baseline rule (1e6 points) vs meridian rule: worst %.2e\n", worst);
}

static void tolerance_honoured(void)
{
    double bs[3] = {-8, 0, 8}, tols[2] = {1e-6, 1e-9};
    unsigned long long seed = 31;
    for (int it = 0; it < 2; it++)
        for (int ib = 0; ib < 3; ib++) {
            cart_params p;
            double K[3] = {0.3, -0.2, 1};
            tm_params(&p, bs[ib], K);
            p.sphere_tol = tols[it];
            cart_plan pl;
            tm_plan(&pl, &p, 0.5);
            cart_plan ref = pl;
            tm_fixed_order(&ref);
            double worst = 0, sc = scale_of(&pl.dens);
            for (int k = 0; k < 25; k++) {
                double F[9], D[6], A[SYM4_N], R[SYM4_N];
                tm_random_F(&seed, 0.4, 0.6, 1.8, F);
                tm_D_of(&pl, F, D);
                sphere_meridian(&pl, D, A);
                sphere_meridian(&ref, D, R);
                double e = 0;
                for (int i = 0; i < SYM4_N; i++) e = fmax(e, fabs(A[i] - R[i]));
                worst = fmax(worst, e / sc);
            }
            CHECK(worst <= tols[it], "tol %g, b %g: worst error %.2e", tols[it], bs[ib], worst);
        }
}

static void closed_forms(void)
{
    cart_params p;
    tm_params(&p, 3.0, NULL);
    cart_plan pl;
    tm_plan(&pl, &p, 0.5);
    cart_result r;
    double Ft[9] = {1.1, 0, 0, 0, 1.2, 0.05, 0, 0, 1.3}, Fc[9] = {0.9, 0, 0, 0, 0.95, 0.02, 0, 0, 0.97};
    cart_point(&pl, Ft, CART_FRAME_SPATIAL, CART_WANT_ALL, &r);
    CHECK(fabs(r.active - 1.0) < 1e-14 && r.sphere_points == 0, "full tension: active %g, points %d",
          r.active, r.sphere_points);
    cart_point(&pl, Fc, CART_FRAME_SPATIAL, CART_WANT_ALL, &r);
    CHECK(r.active == 0.0 && r.sphere_points == 0, "no tension: active %g", r.active);
    /* an effect switched off costs nothing: no sphere work with fibres = iso or the
     * permeability model holmes_mow, for a deformation that would need it */
    double Fm[9] = {1.1, 0.1, 0.05, 0.02, 0.95, 0.1, 0.08, 0.03, 0.9};
    cart_point(&pl, Fm, CART_FRAME_SPATIAL, CART_WANT_ALL, &r);
    CHECK(r.sphere_points > 0, "mixed tension set evaluated no directions");
    cart_params pi = p;
    pi.fibres = CART_FIBRES_ISO;
    pi.perm_model = CART_PERM_HM;
    cart_plan pli;
    tm_plan(&pli, &pi, 0.5);
    cart_point(&pli, Fm, CART_FRAME_SPATIAL, CART_WANT_ALL, &r);
    cart_perm_result kr;
    cart_permeability(&pli, Fm, 1, &kr);
    CHECK(r.sphere_points == 0 && kr.sphere_points == 0, "switched-off effects still integrate (%d, %d)",
          r.sphere_points, kr.sphere_points);
    /* Z(lambda^2 I) = int rho A / lambda^2 = diag((1 - E2)/2, (1 - E2)/2, E2) / lambda^2 */
    double l2 = 1.21, CK[6] = {l2, l2, l2, 0, 0, 0}, Z[6], dZ[SYM4_N];
    sphere_structure(&pl, CK, 40, Z, dZ);
    double E2 = pl.dens.E2;
    double want[6] = {0.5 * (1 - E2) / l2, 0.5 * (1 - E2) / l2, E2 / l2, 0, 0, 0};
    CHECK(tm_relerr(Z, want, 6) < 1e-12, "structure integral at C = l^2 I: %.2e", tm_relerr(Z, want, 6));
    /* the adaptive rule of the hook (x = cos Theta, per-node phi orders): the same closed form,
     * dZ(l^2 I) = -A4 / l^4 (the full-sphere moments), the independent Theta x phi product
     * rule at a general C, and Z alone (no tangent) identical to Z with the tangent */
    double Za[6], dZa[SYM4_N], Zb[6], full[SYM4_N];
    sphere_structure_adaptive(&pl, CK, 40, 0, 1e-13, Za, dZa);
    sphere_full_moments(&pl.dens, full);
    for (int k = 0; k < SYM4_N; k++) full[k] = -full[k] / (l2 * l2);
    CHECK(tm_relerr(Za, want, 6) < 1e-12, "adaptive structure integral at C = l^2 I: %.2e",
          tm_relerr(Za, want, 6));
    CHECK(tm_relerr(dZa, full, SYM4_N) < 1e-12, "adaptive dZ at C = l^2 I: %.2e",
          tm_relerr(dZa, full, SYM4_N));
    double CG[6] = {1.3, 0.8, 1.1, 0.2, -0.15, 0.1};
    sphere_structure(&pl, CG, 64, Z, dZ);
    int na = sphere_structure_adaptive(&pl, CG, 64, 0, 1e-14, Za, dZa);
    sphere_structure_adaptive(&pl, CG, 64, 0, 1e-14, Zb, NULL);
    CHECK(tm_relerr(Za, Z, 6) < 1e-12 && tm_relerr(dZa, dZ, SYM4_N) < 1e-12,
          "adaptive vs product rule at a general C: Z %.2e, dZ %.2e (%d points)", tm_relerr(Za, Z, 6),
          tm_relerr(dZa, dZ, SYM4_N), na);
    CHECK(!memcmp(Za, Zb, sizeof Za), "Z without the tangent differs from Z with it");
}

/* the constant Voigt -> moment table against its definition */
static void voigt_table(void)
{
    int bad = 0;
    for (int I = 0; I < 6; I++)
        for (int J = 0; J < 6; J++) {
            int e[3] = {0, 0, 0};
            e[voigt_i[I]]++;
            e[voigt_j[I]]++;
            e[voigt_i[J]]++;
            e[voigt_j[J]]++;
            bad += sym4_of_voigt[6 * I + J] != sym4_index(e[0] + e[1], e[1]);
        }
    CHECK(bad == 0, "%d entries of sym4_of_voigt are wrong", bad);
}

/* the direct push of the 15 moments (fibres.c) against the 6x6 Voigt push Q T Q^T */
static void moment_push(void)
{
    unsigned long long seed = 11;
    double worst = 0.0;
    for (int c = 0; c < 200; c++) {
        double G[9], A4[SYM4_N], A4G[SYM4_N], T[36], Q[36], want[36], got[36];
        for (int i = 0; i < 9; i++) G[i] = (i % 4 == 0 ? 1.0 : 0.0) + (2.0 * tl_rand(&seed) - 1.0);
        for (int k = 0; k < SYM4_N; k++) A4[k] = 2.0 * tl_rand(&seed) - 1.0;
        sym4_to_voigt(A4, T);
        voigt_push_matrix(G, Q);
        tan_push(Q, T, want);
        sym4_push(G, A4, A4G);
        sym4_to_voigt(A4G, got);
        worst = fmax(worst, tm_relerr(got, want, 36));
    }
    CHECK(worst < 1e-13, "sym4_push differs from the 6x6 push by %g", worst);
}

/* simple shear in a plane containing K (C - I of rank two, its null direction normal to K: the
 * exact double root of h, sphere_meridian.c arc_sinh): the tolerance against the graded
 * reference, and that reference against the fixed-order rule where that one is converged */
static void shear_double_root(void)
{
    double bs[4] = {-8, 0, 2, 8}, tols[2] = {1e-6, 1e-9}, gs[3] = {0.1, 0.3, 0.6};
    double K[3] = {0, 0, 1};
    for (int ib = 0; ib < 4; ib++)
        for (int ig = 0; ig < 3; ig++) {
            cart_params p;
            tm_params(&p, bs[ib], K);
            cart_plan pl;
            tm_plan(&pl, &p, 0.5);
            /* shear in the plane (e1 cos a + e2 sin a, e3): the null direction is normal to K */
            double a = 0.4 + ig, ca = cos(a), sa = sin(a), g = gs[ig];
            double F[9] = {1, 0, g * ca, 0, 1, g * sa, 0, 0, 1}, D[6], G[SYM4_N], R[SYM4_N];
            tm_D_of(&pl, F, D);
            int ng = sphere_meridian_graded(&pl, D, G);
            CHECK(ng > 0, "b %g, shear %g: no double root found", bs[ib], g);
            if (ng <= 0) continue;
            double sc = scale_of(&pl.dens), e = 0;
            cart_plan ref = pl;
            tm_fixed_order(&ref);
            sphere_meridian(&ref, D, R);
            for (int i = 0; i < SYM4_N; i++) e = fmax(e, fabs(G[i] - R[i]) / sc);
            CHECK(e < 1e-11, "b %g, shear %g: graded reference vs 64 x 128 rule %.2e", bs[ib], g, e);
            for (int it = 0; it < 2; it++) {
                cart_plan q = pl;
                q.tol = tols[it];
                double A[SYM4_N], w = 0;
                sphere_meridian(&q, D, A);
                for (int i = 0; i < SYM4_N; i++) w = fmax(w, fabs(A[i] - G[i]) / sc);
                CHECK(w <= 0.1 * tols[it], "b %g, shear %g, tol %g: error %.2e", bs[ib], g, tols[it], w);
            }
        }
}

int main(void)
{
    voigt_table();
    moment_push();
    caps();
    design_vs_meridian();
    tolerance_honoured();
    shear_double_root();
    closed_forms();
    return tl_report("test_sphere");
}
