/* test_batch: the batch entries give what point-by-point host calls give.
 *  - cart_umat_batch == umat_ called one point at a time (bit-identical), in every CMNAME mode
 *    and NTENS, with and without caller STATEV, for 1 and 3 threads;
 *  - cart_perm_batch == cart_plan_init + cart_permeability at the point's depth (bit-identical);
 *  - bad PROPS / NTENS / thermal PROPS return CART_E_PARAM with a message (no exit);
 *  - an inadmissible point is named (index, reason) and the others are still evaluated;
 *  - cart_props_from_ini reads a scene's [material], applies host defaults only where absent,
 *    and reports unknown keys with file:line: key. */
#include "cartumat.h"
#include "testlib.h"
#include "umat_call.h"
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#define NPT 40

static void random_F(unsigned long long *seed, double F[9])
{
    for (;;) {
        for (int i = 0; i < 9; i++) F[i] = (i % 4 == 0 ? 1.0 : 0.0) + 0.3 * (2.0 * tl_rand(seed) - 1.0);
        double d = F[0] * (F[4] * F[8] - F[5] * F[7]) - F[1] * (F[3] * F[8] - F[5] * F[6]) +
                   F[2] * (F[3] * F[7] - F[4] * F[6]);
        if (d > 0.6 && d < 1.6) return;
    }
}

static void thesis_props(double props[21], double tprops[6])
{
    cart_params p;
    char err[512];
    cart_params_default(&p);
    p.depth_comp = p.depth_k = 1;   /* depth from coordinates matters */
    p.b = 5.0;
    p.K[0] = 0.3; p.K[1] = -0.2; p.K[2] = 0.9;
    p.perm_model = CART_PERM_FIBRE;
    p.z_tol = 1e-8;
    if (cart_params_to_props(&p, props, err, sizeof err)) fprintf(stderr, "%s\n", err);
    if (cart_params_to_tprops(&p, tprops, err, sizeof err)) fprintf(stderr, "%s\n", err);
}

static int same(const double *a, const double *b, int n)
{
    return memcmp(a, b, sizeof(double) * (size_t)n) == 0;
}

static void check_solid(const double props[21], const double *F, const double *X)
{
    static const char *modes[] = {"CART", "CART_TL", "CART_NL"};
    char err[512];
    for (int m = 0; m < 3; m++)
        for (int nt = 4; nt <= 6; nt += 2)
            for (int threads = 1; threads <= 3; threads += 2)
                for (int own = 0; own < 2; own++) {
                    double stress[NPT * 6] = {0}, dd[NPT * 36] = {0}, sse[NPT], pn[NPT];
                    double sv[NPT * 23] = {0};
                    int bad = 99;
                    int rc = cart_umat_batch(NPT, modes[m], nt, props, 21, F, X, own ? sv : NULL,
                                             23, stress, dd, sse, pn, threads, &bad, err, sizeof err);
                    CHECK(rc == CART_OK && bad == -1, "%s nt %d: rc %d bad %d %s", modes[m], nt, rc,
                          bad, err);
                    int ok = 1;
                    for (int i = 0; i < NPT; i++) {
                        umat_io io;
                        memset(&io, 0, sizeof io);
                        io.ntens = nt;
                        io.nstatv = 23;
                        io.cmname = modes[m];
                        io.pnewdt = 1.0;
                        memcpy(io.F, F + 9 * i, sizeof io.F);
                        memcpy(io.coords, X + 3 * i, sizeof io.coords);
                        umat_call(&io, props, 21);
                        ok &= same(io.stress, stress + nt * i, nt) &&
                              same(io.ddsdde, dd + nt * nt * i, nt * nt) && pn[i] == 1.0 &&
                              (!own || same(io.statev, sv + 23 * i, 23));
                    }
                    CHECK(ok, "batch differs from umat_ (%s, ntens %d, %d threads, statev %d)",
                          modes[m], nt, threads, own);
                }
}

static void check_perm(const double props[21], const double tprops[6], const double *F,
                       const double *X)
{
    char err[512];
    cart_params p, t;
    CHECK(cart_params_from_props(&p, props, 21, err, sizeof err) == 0, "props: %s", err);
    cart_params_default(&t);
    t.perm_model = (int)tprops[0]; t.k0R = tprops[1]; t.perm_M = tprops[2]; t.kappa = tprops[3];
    t.depth_k = (int)tprops[4]; t.z_tol = tprops[5];
    cart_params_copy_perm(&p, &t);
    for (int threads = 1; threads <= 2; threads++) {
        static double k[NPT * 6], K[NPT * 6], dK[NPT * 36], D[NPT * 36], k0[NPT], J[NPT];
        int bad = 99;
        int rc = cart_perm_batch(NPT, props, 21, tprops, 6, F, X, 1, k, K, dK, D, k0, J, threads,
                                 &bad, err, sizeof err);
        CHECK(rc == CART_OK && bad == -1, "perm batch: rc %d bad %d %s", rc, bad, err);
        int ok = 1;
        for (int i = 0; i < NPT; i++) {
            cart_plan plan;
            cart_perm_result r;
            cart_plan_init(&plan, &p, cart_depth_from_coords(&p, X + 3 * i), err, sizeof err);
            cart_permeability(&plan, F + 9 * i, 1, &r);
            ok &= same(r.k, k + 6 * i, 6) && same(r.K, K + 6 * i, 6) && same(r.dK_dC, dK + 36 * i, 36) &&
                  same(r.D, D + 36 * i, 36) && r.k0 == k0[i] && r.J == J[i];
        }
        CHECK(ok, "perm batch differs from cart_permeability (%d threads)", threads);
    }
}

static void check_errors(const double props[21], const double tprops[6], double *F, const double *X)
{
    char err[512];
    double stress[NPT * 6], dd[NPT * 36], pn[NPT];
    int bad;
    double wrong[21];
    memcpy(wrong, props, sizeof wrong);
    wrong[1] = 0.7;   /* nu0 out of range */
    int rc = cart_umat_batch(NPT, "CART", 6, wrong, 21, F, X, NULL, 0, stress, dd, NULL, pn, 1,
                             &bad, err, sizeof err);
    CHECK(rc == CART_E_PARAM && strstr(err, "nu0"), "bad PROPS: rc %d '%s'", rc, err);
    rc = cart_umat_batch(NPT, "CART", 6, props, 20, F, X, NULL, 0, stress, dd, NULL, pn, 1, &bad,
                         err, sizeof err);
    CHECK(rc == CART_E_PARAM && strstr(err, "NPROPS"), "NPROPS: rc %d '%s'", rc, err);
    rc = cart_umat_batch(NPT, "CART", 5, props, 21, F, X, NULL, 0, stress, dd, NULL, pn, 1, &bad,
                         err, sizeof err);
    CHECK(rc == CART_E_PARAM && strstr(err, "NTENS"), "NTENS: rc %d '%s'", rc, err);
    double t2[6];
    memcpy(t2, tprops, sizeof t2);
    t2[0] = 7;
    rc = cart_perm_batch(NPT, props, 21, t2, 6, F, X, 0, NULL, NULL, NULL, NULL, NULL, NULL, 1,
                         &bad, err, sizeof err);
    CHECK(rc == CART_E_PARAM && strstr(err, "perm_model"), "thermal PROPS: rc %d '%s'", rc, err);
    /* point 7 inverted, point 11 beyond compaction (J = 0.1 < phi_sR) */
    double keep7[9], keep11[9];
    memcpy(keep7, F + 63, sizeof keep7);
    memcpy(keep11, F + 99, sizeof keep11);
    F[63 + 8] = -F[63 + 8];
    for (int j = 0; j < 9; j++) F[99 + j] = j % 4 == 0 ? cbrt(0.1) : 0.0;
    for (int threads = 1; threads <= 2; threads++) {
        for (int i = 0; i < NPT * 6; i++) stress[i] = -123.0;
        rc = cart_umat_batch(NPT, "CART_TL", 6, props, 21, F, X, NULL, 0, stress, dd, NULL, pn,
                             threads, &bad, err, sizeof err);
        CHECK(rc == CART_E_DETF && bad == 7 && strstr(err, "point 7"), "bad point: rc %d bad %d '%s'",
              rc, bad, err);
        CHECK(pn[7] < 1.0 && pn[11] < 1.0 && pn[6] == 1.0 && pn[12] == 1.0,
              "PNEWDT per point: %g %g %g %g", pn[7], pn[11], pn[6], pn[12]);
        CHECK(stress[42] == -123.0 && stress[36] != -123.0 && stress[48] != -123.0,
              "failed point keeps STRESS, others evaluated");
        double J[NPT];
        rc = cart_perm_batch(NPT, props, 21, tprops, 6, F, X, 0, NULL, NULL, NULL, NULL, NULL, J,
                             threads, &bad, err, sizeof err);
        CHECK(rc == CART_E_DETF && bad == 7, "perm bad point: rc %d bad %d '%s'", rc, bad, err);
    }
    memcpy(F + 63, keep7, sizeof keep7);
    rc = cart_umat_batch(NPT, "CART", 6, props, 21, F, X, NULL, 0, stress, dd, NULL, pn, 1, &bad,
                         err, sizeof err);
    CHECK(rc == CART_E_COMPACTION && bad == 11 && strstr(err, "compaction"),
          "compaction point: rc %d bad %d '%s'", rc, bad, err);
    memcpy(F + 99, keep11, sizeof keep11);
    rc = cart_umat_batch(0, "CART", 6, props, 21, NULL, NULL, NULL, 0, stress, dd, NULL, NULL, 2,
                         &bad, err, sizeof err);
    CHECK(rc == CART_OK && bad == -1, "n = 0: rc %d", rc);
}

static void check_ini(void)
{
    char err[512], path[64];
    double props[21], tprops[6];
    snprintf(path, sizeof path, "/tmp/test_batch_%d.ini", (int)getpid());
    FILE *f = fopen(path, "w");
    if (!f) { CHECK(0, "cannot write %s", path); return; }
    fprintf(f, "[geometry]\nradius = 1.5\n[material]\nnu0 = 0.2\nthickness = 2\n[solver]\nrtol = 1\n");
    fclose(f);
    int rc = cart_props_from_ini(path, "material", "depth_axis = 2\nthickness = 5\n", props, tprops,
                                 err, sizeof err);
    CHECK(rc == 0, "scene [material]: %s", err);
    CHECK(props[1] == 0.2 && props[15] == 2.0 && props[17] == 2.0,
          "INI value kept, host default only where absent: nu0 %g axis %g thickness %g", props[1],
          props[15], props[17]);
    CHECK(tprops[0] == CART_PERM_FIBRE && tprops[1] == 0.001, "thermal PROPS %g %g", tprops[0], tprops[1]);
    f = fopen(path, "w");
    if (!f) return;
    fprintf(f, "[material]\nnu0 = 0.2\nnu_zero = 3\n");
    fclose(f);
    rc = cart_props_from_ini(path, "material", NULL, props, tprops, err, sizeof err);
    CHECK(rc == CART_E_PARAM && strstr(err, ":3: nu_zero"), "unknown key: '%s'", err);
    f = fopen(path, "w");
    if (!f) return;
    fprintf(f, "[material]\nnu0 = 0.7\n");
    fclose(f);
    rc = cart_props_from_ini(path, "material", NULL, props, tprops, err, sizeof err);
    CHECK(rc == CART_E_PARAM && strstr(err, path) && strstr(err, "nu0"), "range error: '%s'", err);
    /* a bad host default is reported as the host's, not as the user's file or command line */
    f = fopen(path, "w");
    if (!f) return;
    fprintf(f, "[material]\nnu0 = 0.2\n");
    fclose(f);
    rc = cart_props_from_ini(path, "material", "depth_axis = 7\n", props, tprops, err, sizeof err);
    CHECK(rc == CART_E_PARAM && strstr(err, "depth_axis (host default)") && strstr(err, path),
          "bad host default: '%s'", err);
    rc = cart_props_from_ini(path, "material", "no_such_key = 1\n", props, tprops, err, sizeof err);
    CHECK(rc == CART_E_PARAM && strstr(err, "no_such_key (host default)"), "unknown host default: '%s'", err);
    rc = cart_props_from_ini(path, "fenics", NULL, props, tprops, err, sizeof err);
    CHECK(rc == CART_E_PARAM && strstr(err, "[fenics]"), "missing section: '%s'", err);
    remove(path);
}

/* the Jaumann stress terms and their inverse: one formula (umat/kernel.c), two directions */
static void check_jaumann(void)
{
    unsigned long long seed = 7;
    double sg[6], c[36], D[36], back[36];
    for (int i = 0; i < 6; i++) sg[i] = 2.0 * tl_rand(&seed) - 1.0;
    for (int i = 0; i < 36; i++) c[i] = 2.0 * tl_rand(&seed) - 1.0;
    cart_ddsdde_jaumann(sg, c, D);
    cart_ddsdde_spatial(sg, D, back);
    double worst = 0.0;
    for (int i = 0; i < 36; i++) worst = fmax(worst, fabs(back[i] - c[i]));
    CHECK(worst < 1e-15, "cart_ddsdde_spatial(cart_ddsdde_jaumann(c)) != c: %g", worst);
    /* entries by hand: D_1111 = c_1111 + 2 s11; D_1212 = c_1212 + (s11 + s22)/2;
     * D_1112 = c_1112 + s12 (I = 11, J = 12: d_ik s_jl + d_il s_jk = s12 + 0, d_jk s_il ...) */
    CHECK_REL(D[0], c[0] + 2.0 * sg[0], 1e-14, 1.0, "D_1111");
    CHECK_REL(D[6 * 3 + 3], c[21] + 0.5 * (sg[0] + sg[1]), 1e-14, 1.0, "D_1212");
    CHECK_REL(D[3], c[3] + sg[3], 1e-14, 1.0, "D_1112");
}

int main(void)
{
    check_jaumann();
    static double F[NPT * 9], X[NPT * 3];
    unsigned long long seed = 20261218;
    for (int i = 0; i < NPT; i++) {
        random_F(&seed, F + 9 * i);
        X[3 * i] = 0.1 * i;
        X[3 * i + 1] = -0.05 * i;
        X[3 * i + 2] = (i + 0.5) / NPT;   /* depth xi across the thickness (axis 3, thickness 1) */
    }
    double props[21], tprops[6];
    thesis_props(props, tprops);
    check_solid(props, F, X);
    check_perm(props, tprops, F, X);
    check_errors(props, tprops, F, X);
    check_ini();
    return tl_report("test_batch");
}
