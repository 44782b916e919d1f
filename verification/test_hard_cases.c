/* test_hard_cases.c: hard cases stay numerically stable (finite outputs, symmetric Jaumann
 * tangent) or are diagnosed: near compaction, both sides of J_crit, fibres at the tension
 * threshold, |b| = 200, stretch 3, compression to J = 0.3, degenerate cone geometry, and
 * inadmissible kinematics through umat_ (STRESS kept, PNEWDT < 1, DDSDDE finite). */
#include "cartumat.h"
#include "testmat.h"
#include <stdlib.h>

static int finite_all(const cart_result *r)
{
    int ok = isfinite(r->W);
    for (int i = 0; i < 6; i++) ok = ok && isfinite(r->stress[i]);
    for (int i = 0; i < 36; i++) ok = ok && isfinite(r->ddsdde[i]) && isfinite(r->tangent[i]);
    return ok;
}

static double asym(const double D[36])
{
    double e = 0, m = 0;
    for (int i = 0; i < 6; i++)
        for (int j = 0; j < 6; j++) {
            e = fmax(e, fabs(D[6 * i + j] - D[6 * j + i]));
            m = fmax(m, fabs(D[6 * i + j]));
        }
    return e / m;
}

static void stable(const cart_plan *pl, const double F[9], const char *what)
{
    cart_result r;
    int rc = cart_point(pl, F, CART_FRAME_SPATIAL, CART_WANT_ALL, &r);
    CHECK(rc == CART_OK, "%s: status %s", what, cart_status_name(rc));
    if (rc) return;
    CHECK(finite_all(&r), "%s: non-finite output", what);
    CHECK(asym(r.ddsdde) < 1e-12, "%s: DDSDDE asymmetric (%.2e)", what, asym(r.ddsdde));
}

int main(void)
{
    cart_params p;
    cart_plan pl;
    double K[3] = {0, 0, 1};
    tm_params(&p, 5.0, K);
    p.sphere_tol = 1e-8;
    tm_plan(&pl, &p, 0.5);
    double phis = pl.phisR;

    /* near compaction: J = phi_sR + 1e-9, isotropic and uniaxial */
    double s = cbrt(phis + 1e-9), Fi[9] = {s, 0, 0, 0, s, 0, 0, 0, s};
    stable(&pl, Fi, "J = phi_sR + 1e-9 (isotropic)");
    double Fu[9] = {1, 0, 0, 0, 1, 0, 0, 0, phis + 1e-9};
    stable(&pl, Fu, "J = phi_sR + 1e-9 (uniaxial)");

    /* both sides of J_crit: the penalty is C^2 there, stress and tangent continuous */
    cart_result a, b;
    double Fa[9] = {1, 0, 0, 0, 1, 0, 0, 0, p.J_crit * (1 + 1e-12)};
    double Fb[9] = {1, 0, 0, 0, 1, 0, 0, 0, p.J_crit * (1 - 1e-12)};
    stable(&pl, Fa, "J_crit + 1e-12");
    stable(&pl, Fb, "J_crit - 1e-12");
    cart_point(&pl, Fa, CART_FRAME_SPATIAL, CART_WANT_ALL, &a);
    cart_point(&pl, Fb, CART_FRAME_SPATIAL, CART_WANT_ALL, &b);
    CHECK(tm_relerr(a.stress, b.stress, 6) < 1e-9 && tm_relerr(a.ddsdde, b.ddsdde, 36) < 1e-9,
          "jump across J_crit: stress %.2e, tangent %.2e", tm_relerr(a.stress, b.stress, 6),
          tm_relerr(a.ddsdde, b.ddsdde, 36));

    /* fibres at the tension threshold I4 = 1 +/- 1e-12 (along K), with an off-axis rotation
     * of K for a general cone too */
    for (int k = 0; k < 2; k++) {
        double K2[3] = {0, 0.3 * k, 1};
        cart_params q = p;
        memcpy(q.K, K2, sizeof K2);
        cart_plan ql;
        tm_plan(&ql, &q, 0.5);
        double lp = sqrt(1 + 1e-12), lm = sqrt(1 - 1e-12);
        double Fp[9] = {0.9, 0.05, 0, 0, 0.95, 0, 0, 0, lp}, Fm[9] = {0.9, 0.05, 0, 0, 0.95, 0, 0, 0, lm};
        stable(&ql, Fp, "I4 = 1 + 1e-12");
        stable(&ql, Fm, "I4 = 1 - 1e-12");
        cart_point(&ql, Fp, CART_FRAME_SPATIAL, CART_WANT_ALL, &a);
        cart_point(&ql, Fm, CART_FRAME_SPATIAL, CART_WANT_ALL, &b);
        CHECK(tm_relerr(a.stress, b.stress, 6) < 1e-9 && tm_relerr(a.ddsdde, b.ddsdde, 36) < 1e-8,
              "jump across I4 = 1: stress %.2e, tangent %.2e", tm_relerr(a.stress, b.stress, 6),
              tm_relerr(a.ddsdde, b.ddsdde, 36));
    }

    /* sharply peaked densities, random deformations */
    unsigned long long seed = 4242;
    for (int sg = -1; sg <= 1; sg += 2) {
        cart_params q;
        double K3[3] = {0.1, 0.2, 1};
        tm_params(&q, 200.0 * sg, K3);
        q.sphere_tol = 1e-6;
        cart_plan ql;
        tm_plan(&ql, &q, 0.5);
        for (int k = 0; k < 10; k++) {
            double F[9];
            tm_random_F(&seed, 0.4, 0.5, 2.0, F);
            stable(&ql, F, sg > 0 ? "b = 200" : "b = -200");
        }
    }

    /* stretch 3 (uniaxial, nearly isochoric) and equibiaxial 3; compression to J = 0.3 */
    double l = 3.0, t = 1 / sqrt(3.0);
    double F3[9] = {t, 0, 0, 0, t, 0, 0, 0, l}, Fe[9] = {l, 0, 0, 0, l, 0, 0, 0, 1 / 9.0};
    stable(&pl, F3, "stretch 3");
    double Fc[9] = {1, 0, 0, 0, 1, 0, 0, 0, 0.3}, Fc3[9] = {0.8, 0.1, 0, 0, 0.75, 0, 0, 0, 0.5};
    stable(&pl, Fc, "J = 0.3 (confined)");
    stable(&pl, Fc3, "J = 0.3 (general)");
    cart_result re;
    int rce = cart_point(&pl, Fe, CART_FRAME_SPATIAL, CART_WANT_ALL, &re);
    CHECK(rce == CART_OK || rce == CART_E_COMPACTION, "equibiaxial 3: %s", cart_status_name(rce));

    /* degenerate cones: K exactly on the cone (simple shear, K out of plane), double
     * eigenvalues, C = I + rank one */
    double Fs[9] = {1, 0.4, 0, 0, 1, 0, 0, 0, 1}, Fd[9] = {1.1, 0, 0, 0, 1.1, 0, 0, 0, 0.9};
    double Fr[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1.2};
    stable(&pl, Fs, "simple shear, K on the cone");
    stable(&pl, Fd, "double eigenvalue");
    stable(&pl, Fr, "rank-one C - I");
    /* continuity near the degenerate case */
    double Fs2[9] = {1, 0.4, 0, 0, 1, 0, 0, 0, 1 + 1e-9};
    cart_point(&pl, Fs, CART_FRAME_SPATIAL, CART_WANT_ALL, &a);
    cart_point(&pl, Fs2, CART_FRAME_SPATIAL, CART_WANT_ALL, &b);
    CHECK(tm_relerr(b.ddsdde, a.ddsdde, 36) < 1e-6, "degenerate cone not continuous (%.2e)",
          tm_relerr(b.ddsdde, a.ddsdde, 36));

    /* inadmissible kinematics are diagnosed, not computed */
    double Fneg[9] = {1, 0, 0, 0, 1, 0, 0, 0, -0.5}, Fcomp[9] = {1, 0, 0, 0, 1, 0, 0, 0, 0.5 * phis};
    double Fnan[9] = {1, 0, 0, 0, NAN, 0, 0, 0, 1};
    cart_result r;
    CHECK(cart_point(&pl, Fneg, 0, CART_WANT_ALL, &r) == CART_E_DETF, "det F < 0 not rejected");
    CHECK(cart_point(&pl, Fcomp, 0, CART_WANT_ALL, &r) == CART_E_COMPACTION, "J < phi_sR not rejected");
    CHECK(cart_point(&pl, Fnan, 0, CART_WANT_ALL, &r) == CART_E_DETF, "NaN in F not rejected");

    /* through umat_: STRESS unchanged, PNEWDT < 1, DDSDDE finite */
    double props[21], statev[16] = {0}, stress[6] = {1, 2, 3, 4, 5, 6}, ddsdde[36], coords[3] = {0, 0, 0.5};
    char err[256];
    cart_params_to_props(&p, props, err, sizeof err);
    double sse = 0, spd, scd, rpl, ddsddt[6], drplde[6], drpldt, stran[6], dstran[6], tim[2], dtime = 1;
    double temp = 0, dtemp = 0, predef = 0, dpred = 0, drot[9], pnewdt = 1e30, celent = 1, dfgrd0[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    int ndi = 3, nshr = 3, ntens = 6, nstatv = 16, nprops = 21, noel = 1, npt = 1, layer = 1, kspt = 1, kstep = 1, kinc = 1;
    double dfgrd1[9] = {1, 0, 0, 0, 1, 0, 0, 0, -0.5};
    char cmname[80];
    memset(cmname, ' ', sizeof cmname);
    memcpy(cmname, "CART", 4);
    setenv("CARTUMAT_QUIET", "1", 1);
    umat_(stress, statev, ddsdde, &sse, &spd, &scd, &rpl, ddsddt, drplde, &drpldt, stran, dstran, tim,
          &dtime, &temp, &dtemp, &predef, &dpred, cmname, &ndi, &nshr, &ntens, &nstatv, props, &nprops,
          coords, drot, &pnewdt, &celent, dfgrd0, dfgrd1, &noel, &npt, &layer, &kspt, &kstep, &kinc, 80);
    int kept = 1, fin = 1;
    for (int i = 0; i < 6; i++) kept = kept && stress[i] == i + 1;
    for (int i = 0; i < 36; i++) fin = fin && isfinite(ddsdde[i]);
    CHECK(kept && fin && pnewdt < 1.0, "umat_ at det F < 0: stress kept %d, DDSDDE finite %d, PNEWDT %g",
          kept, fin, pnewdt);
    /* CalculiX passes PNEWDT = -1: any value in ]0, 1[ cuts back */
    pnewdt = -1.0;
    umat_(stress, statev, ddsdde, &sse, &spd, &scd, &rpl, ddsddt, drplde, &drpldt, stran, dstran, tim,
          &dtime, &temp, &dtemp, &predef, &dpred, cmname, &ndi, &nshr, &ntens, &nstatv, props, &nprops,
          coords, drot, &pnewdt, &celent, dfgrd0, dfgrd1, &noel, &npt, &layer, &kspt, &kstep, &kinc, 80);
    CHECK(pnewdt > 0.0 && pnewdt < 1.0, "PNEWDT from -1 became %g", pnewdt);
    return tl_report("test_hard_cases");
}
