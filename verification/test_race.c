/* test_race.c: 8 threads call umat_, umatht_ and the permeability hook at once, as a threaded
 * host does, from the very first call of the process (the one-time banner and every lazily
 * set-up piece race there): private plans (each thread builds its own) and one shared plan
 * (built once, read by all threads through cart_point and cart_permeability).  Results must be
 * bit-identical to serial calls made afterwards.  Part of make test (gcc, ASan) and, built
 * with clang -fsanitize=thread, of `make tsan` (verification/fuzz/module.mk), where any data
 * race is a failure. */
#include "testmat.h"
#include "umat_call.h"
#include <pthread.h>
#include <stdlib.h>

#define NTH 8
#define NPT 96

static double props[21];
static const double tprops[6] = {2, 0.001, 4.638, 0.0848, 0, 1e-8};
static cart_plan shared;
static pthread_barrier_t start;

typedef struct {
    umat_io io;                 /* umat_ at the point */
    double flux[3], dfdg[9];    /* umatht_ from the STATEV hand-over */
    double pnewdt_ht;
    cart_result pt;             /* cart_point on the shared plan */
    cart_perm_result pr;        /* cart_permeability on the shared plan */
    cart_perm_result pp;        /* and on a private plan */
    int rc_pt, rc_pr, rc_pp;
} point_out;

static point_out par[NPT], ser[NPT];

static void umatht_call(point_out *o)
{
    double u = 0, dudt = 0, dudg[3] = {0}, dfdt[3] = {0}, temp = 0, dtemp = 0, tim[2] = {0, 0};
    double dtime = 1, predef = 0, dpred = 0, dtemdx[3] = {0.1, -0.2, 0.3};
    int ntgrd = 3, nstatv = 23, nprops = 6, noel = 1, npt = 1, layer = 1, kspt = 1, kstep = 1, kinc = 1;
    char name[80];
    memset(name, ' ', sizeof name);
    memcpy(name, "CART", 4);
    o->pnewdt_ht = 1.0;
    umatht_(&u, &dudt, dudg, o->flux, dfdt, o->dfdg, o->io.statev, &temp, &dtemp, dtemdx, tim,
            &dtime, &predef, &dpred, name, &ntgrd, &nstatv, (double *)tprops, &nprops,
            o->io.coords, &o->pnewdt_ht, &noel, &npt, &layer, &kspt, &kstep, &kinc, sizeof name);
}

static void point(int k, point_out *o)
{
    unsigned long long seed = 77 + (unsigned long long)k;
    memset(o, 0, sizeof *o);
    tm_random_F(&seed, 0.3, 0.6, 1.5, o->io.F);
    o->io.coords[2] = tl_rand(&seed);
    o->io.ntens = 6;
    o->io.nstatv = (k & 1) ? CART_NSTATV_CACHE : 23;   /* odd points: the plan cache, hit twice */
    o->io.pnewdt = 1.0;
    o->io.cmname = (k % 3 == 0) ? "CART" : (k % 3 == 1 ? "CART_TL" : "CART_NL");
    for (int c = 0; c < ((k & 1) ? 3 : 1); c++) umat_call(&o->io, props, 21);
    umatht_call(o);
    o->rc_pt = cart_point(&shared, o->io.F, k % 3, CART_WANT_ALL, &o->pt);
    o->rc_pr = cart_permeability(&shared, o->io.F, 1, &o->pr);
    cart_params p;
    tm_params(&p, 4.0 - 0.1 * k, NULL);
    p.K[0] = 1;
    p.K[2] = 1;
    cart_plan mine;
    char err[256];
    o->rc_pp = cart_plan_init(&mine, &p, 0.3, err, sizeof err);
    if (!o->rc_pp) o->rc_pp = cart_permeability(&mine, o->io.F, 1, &o->pp);
}

static void *worker(void *arg)
{
    int t = (int)(size_t)arg;
    pthread_barrier_wait(&start);   /* every thread's first call at the same time */
    for (int k = t; k < NPT; k += NTH) point(k, &par[k]);
    return NULL;
}

static int same(const point_out *a, const point_out *b)
{
    return !memcmp(a->io.stress, b->io.stress, sizeof a->io.stress) &&
           !memcmp(a->io.ddsdde, b->io.ddsdde, sizeof a->io.ddsdde) &&
           !memcmp(a->io.statev, b->io.statev, sizeof a->io.statev) &&
           !memcmp(a->flux, b->flux, sizeof a->flux) && !memcmp(a->dfdg, b->dfdg, sizeof a->dfdg) &&
           a->rc_pt == b->rc_pt && a->rc_pr == b->rc_pr && a->rc_pp == b->rc_pp &&
           !memcmp(a->pt.stress, b->pt.stress, sizeof a->pt.stress) &&
           !memcmp(a->pt.tangent, b->pt.tangent, sizeof a->pt.tangent) &&
           !memcmp(a->pr.k, b->pr.k, sizeof a->pr.k) && !memcmp(a->pr.D, b->pr.D, sizeof a->pr.D) &&
           !memcmp(a->pp.k, b->pp.k, sizeof a->pp.k) && !memcmp(a->pp.D, b->pp.D, sizeof a->pp.D);
}

int main(void)
{
    /* no CARTUMAT_QUIET: the banner's pthread_once races too (one line on stderr) */
    cart_params p;
    char err[256];
    CHECK(tm_depth_model(&p, props) == 0, "props of the depth model");
    p.perm_model = CART_PERM_FIBRE;
    CHECK(cart_plan_init(&shared, &p, 0.5, err, sizeof err) == 0, "shared plan: %s", err);
    pthread_barrier_init(&start, NULL, NTH);
    pthread_t th[NTH];
    for (int t = 0; t < NTH; t++) pthread_create(&th[t], NULL, worker, (void *)(size_t)t);
    for (int t = 0; t < NTH; t++) pthread_join(th[t], NULL);
    pthread_barrier_destroy(&start);
    int nsame = 0, nok = 0;
    for (int k = 0; k < NPT; k++) {
        point(k, &ser[k]);
        nsame += same(&par[k], &ser[k]);
        nok += par[k].io.pnewdt == 1.0 && par[k].pnewdt_ht == 1.0 && par[k].rc_pt == CART_OK &&
               par[k].rc_pr == CART_OK && par[k].rc_pp == CART_OK;
    }
    CHECK(nsame == NPT, "%d of %d points differ between 8 threads and serial calls", NPT - nsame, NPT);
    CHECK(nok == NPT, "%d of %d points not evaluated (a test that checks nothing)", NPT - nok, NPT);
    CHECK(memcmp(ser[0].io.stress, ser[1].io.stress, sizeof ser[0].io.stress) != 0, "points identical");
    printf("%d threads x %d points (umat_, umatht_, shared and private plans): bit-identical\n", NTH, NPT);
    return tl_report("test_race");
}
