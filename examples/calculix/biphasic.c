/* biphasic.c: wrappers around libcartumat's umat_ / umatht_ and a user body flux that pose
 * the transient biphasic problem in CalculiX's coupled temperature-displacement procedure
 * (see biphasic.h for the equations, the STATEV layout and why the global table is safe). */
#include "biphasic.h"
#include "cartumat.h"
#include "tensor.h"
#include <math.h>
#include <pthread.h>
#include <stdatomic.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

enum {
    BP_SV_P = 23,       /* 0-based: p at the point, last body-flux evaluation (MPa) */
    BP_SV_BETA = 24,    /* fixed-stress storage beta (1/MPa), from the deck */
    BP_NSTATV = 25,     /* *DEPVAR needed */
    BP_SLOT = 25,       /* doubles kept per point: STATEV 1-25 */
    BP_NPT = 27,        /* integration points per element, at most (C3D20) */
    BP_CHUNK = 1024,    /* elements per table chunk */
    BP_NCHUNK = 16384   /* chunks: up to 16.7 million elements */
};

static _Atomic(double *) bp_chunk[BP_NCHUNK];
static pthread_mutex_t bp_lock = PTHREAD_MUTEX_INITIALIZER;

static void bp_fatal(const char *msg)
{
    char buf[512];
    snprintf(buf, sizeof buf, "ccx_biphasic: %s", msg);
    fprintf(stderr, "cartumat: fatal: %s\n", buf);   /* as umat_ stops on bad input */
    fflush(stderr);
    exit(3);
}

/* the slot of element noel (1-based), point npt (1-based); chunks are allocated once and
 * never move, so a pointer handed out stays valid while other threads allocate */
static double *bp_slot(int noel, int npt)
{
    if (noel < 1 || npt < 1 || npt > BP_NPT || (noel - 1) / BP_CHUNK >= BP_NCHUNK) {
        char msg[128];
        snprintf(msg, sizeof msg, "element %d, point %d outside the point table", noel, npt);
        bp_fatal(msg);
    }
    size_t c = (size_t)(noel - 1) / BP_CHUNK;
    double *p = atomic_load_explicit(&bp_chunk[c], memory_order_acquire);
    if (!p) {
        pthread_mutex_lock(&bp_lock);
        p = atomic_load_explicit(&bp_chunk[c], memory_order_relaxed);
        if (!p) {
            p = calloc((size_t)BP_CHUNK * BP_NPT * BP_SLOT, sizeof(double));
            if (!p) bp_fatal("out of memory for the point table");
            atomic_store_explicit(&bp_chunk[c], p, memory_order_release);
        }
        pthread_mutex_unlock(&bp_lock);
    }
    return p + ((size_t)((noel - 1) % BP_CHUNK) * BP_NPT + (size_t)(npt - 1)) * BP_SLOT;
}

void __wrap_umat_(CART_UMAT_ARGS)
{
    if (*nstatv < BP_NSTATV) {
        char msg[128];
        snprintf(msg, sizeof msg, "*DEPVAR %d: the biphasic wrappers need %d", *nstatv, BP_NSTATV);
        bp_fatal(msg);
    }
    if (*ntens != 6 || cart_umat_mode(cmname, cmname_len) != CART_FRAME_MATERIAL)
        bp_fatal("the pore-pressure term is written for 3-D elements in mode CART_TL "
                 "(*MATERIAL, NAME=ABAQUSCART_TL...)");
    if (statev[CART_SV_XISET] != 1.0) {
        /* initial state: the deck gives beta as SDV 3 (see verification/hosts/calculix/make_decks.py, sdv_init), which
         * umat_ overwrites with J */
        statev[BP_SV_BETA] = statev[CART_SV_J];
    }
    double pnew_in = *pnewdt;
    /* umat_ sees only its own 23 slots: ours (24, 25) sit where its plan cache would go */
    int nstatv_own = CART_NSTATV_MAX, *nstatv_deck = nstatv;
    nstatv = &nstatv_own;
    __real_umat_(CART_UMAT_ARGNAMES);
    nstatv = nstatv_deck;
    double *slot = bp_slot(*noel, *npt);
    if (*pnewdt != pnew_in && *pnewdt > 0) return;   /* cut back requested: nothing to add */
    /* F row-major from the column-major DFGRD1 */
    double F[9], C[6], Ci[6];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) F[3 * i + j] = dfgrd1[i + 3 * j];
    sym_ata(F, C);
    double J = mat3_det(F);
    sym_inverse(C, Ci);
    /* pore pressure: TEMP, i.e. the previous iterate (CalculiX reads it from vold) */
    double pt = *temp;
    /* S = S_e - p J C^-1;  dS/dE += -p J (C^-1 (x) C^-1 - 2 C^-1 (.) C^-1) */
    double T[36] = {0};
    tan_add_dyad(T, -pt * J, Ci, Ci);
    tan_add_odot(T, 2.0 * pt * J, Ci);
    for (int a = 0; a < 6; a++) {
        stress[a] -= pt * J * Ci[a];
        for (int b = 0; b < 6; b++) ddsdde[a + 6 * b] += T[6 * a + b];
    }
    /* keep umat_'s state (and beta) for umatht_ and the body flux; p at the point is the
     * body flux's */
    statev[BP_SV_P] = slot[BP_SV_P];
    memcpy(slot, statev, sizeof(double) * BP_SLOT);
}

void __wrap_umatht_(CART_UMATHT_ARGS)
{
    if (*nstatv < BP_NSTATV) {
        char msg[128];
        snprintf(msg, sizeof msg, "*DEPVAR %d: the biphasic wrappers need %d", *nstatv, BP_NSTATV);
        bp_fatal(msg);
    }
    /* undo CalculiX's reset (thermmodel.f): umat_'s state of this pass, p and beta */
    const double *slot = bp_slot(*noel, *npt);
    if (slot[CART_SV_XISET] == 1.0) memcpy(statev, slot, sizeof(double) * BP_SLOT);
    __real_umatht_(CART_UMATHT_ARGNAMES);
}

void dflux_(double *flux, double *sol, int *kstep, int *kinc, double *time, int *noel, int *npt,
            double *coords, int *jltyp, double *temp, double *press, char *loadtype,
            double *area, double *vold, double *co, char *lakonl, int *konl, int *ipompc,
            int *nodempc, double *coefmpc, int *nmpc, int *ikmpc, int *ilmpc, int *iscale,
            int *mi, double *sti, double *xstateini, double *xstate, int *nstate_,
            double *dtime, size_t loadtype_len, size_t lakonl_len)
{
    (void)kstep; (void)kinc; (void)time; (void)coords; (void)temp; (void)press; (void)area;
    (void)vold; (void)co; (void)lakonl; (void)konl; (void)ipompc; (void)nodempc;
    (void)coefmpc; (void)nmpc; (void)ikmpc; (void)ilmpc; (void)sti; (void)loadtype_len;
    (void)lakonl_len;
    if (*jltyp != 1 || strncmp(loadtype, "BFNU", 4))
        bp_fatal("dflux_: only the body flux BFNU (the volume-change source) is implemented");
    if (*nstate_ < BP_NSTATV) bp_fatal("dflux_: *DEPVAR must be at least 25");
    *iscale = 0;   /* our value is the flux, not a magnitude to ramp */
    size_t off = (size_t)(*nstate_) * ((size_t)(*npt - 1) + (size_t)mi[0] * (size_t)(*noel - 1));
    const double *x = xstate + off, *x0 = xstateini + off;
    double *slot = bp_slot(*noel, *npt);
    slot[BP_SV_P] = *sol;
    double dt = *dtime;
    if (!(dt > 1e-300) || x[CART_SV_XISET] != 1.0) {
        /* no state yet (CalculiX's initial passes) or no time step: no source */
        flux[0] = 0.0;
        return;
    }
    /* before the first converged increment the start state is the reference one, p = 0 */
    int started = x0[CART_SV_XISET] == 1.0;
    double J = x[CART_SV_J], Jn = started ? x0[CART_SV_J] : 1.0;
    double beta = started ? x0[BP_SV_BETA] : x0[CART_SV_J];   /* see __wrap_umat_ */
    double pn = started ? x0[BP_SV_P] : 0.0;
    flux[0] = -(J - Jn) / dt + (beta > 0 ? beta * (*sol - pn) / dt : 0.0);
}
