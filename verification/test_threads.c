/* test_threads.c: hosts call the UMAT from many threads.  8 threads calling umat_ on
 * different points (different F, depths and sphere paths) give bit-identical results to
 * serial calls. */
#include "testmat.h"
#include "umat_call.h"
#include <pthread.h>
#include <stdlib.h>

#define NPT 400
#define NTH 8

static double props[21];
static umat_io serial[NPT], par[NPT];

static void setup(umat_io *io, int k)
{
    unsigned long long seed = 1000 + (unsigned long long)k;
    memset(io, 0, sizeof *io);
    tm_random_F(&seed, 0.35, 0.6, 1.6, io->F);
    io->coords[2] = tl_rand(&seed);          /* depth: xi = Z / 1 mm */
    io->ntens = 6;
    io->nstatv = 16;
    io->pnewdt = 1e30;
    io->cmname = "CART";
}

static void *worker(void *arg)
{
    int t = (int)(size_t)arg;
    for (int k = t; k < NPT; k += NTH) umat_call(&par[k], props, 21);
    return NULL;
}

int main(void)
{
    setenv("CARTUMAT_QUIET", "1", 1);
    cart_params p;
    CHECK(tm_depth_model(&p, props) == 0, "props of the depth model");
    for (int k = 0; k < NPT; k++) {
        setup(&serial[k], k);
        setup(&par[k], k);
        umat_call(&serial[k], props, 21);
    }
    pthread_t th[NTH];
    for (int t = 0; t < NTH; t++) pthread_create(&th[t], NULL, worker, (void *)(size_t)t);
    for (int t = 0; t < NTH; t++) pthread_join(th[t], NULL);
    int same = 0;
    for (int k = 0; k < NPT; k++)
        same += !memcmp(serial[k].stress, par[k].stress, sizeof par[k].stress) &&
                !memcmp(serial[k].ddsdde, par[k].ddsdde, sizeof par[k].ddsdde) &&
                !memcmp(serial[k].statev, par[k].statev, sizeof par[k].statev);
    CHECK(same == NPT, "%d of %d points differ between threaded and serial calls", NPT - same, NPT);
    /* the points really differ from each other (not a trivially constant result) */
    CHECK(memcmp(serial[0].stress, serial[1].stress, sizeof serial[0].stress) != 0, "points identical");
    CHECK(serial[5].statev[1] == 1.0 && fabs(serial[5].statev[0] - par[5].coords[2]) < 1e-15,
          "xi not stored in STATEV(1)");
    printf("%d threads x %d points: bit-identical\n", NTH, NPT);
    return tl_report("test_threads");
}
