/* abaqus_umat.c: the Abaqus UMAT entry point (Fortran ABI).  Host convention from CMNAME:
 *   default    Abaqus NLGEOM: STRESS Cauchy, DDSDDE the Jaumann-rate tangent (umat/MODEL.md 3);
 *   CART_TL... CalculiX "ABAQUS" materials: STRESS PK2, DDSDDE dS/dE (total Lagrangian);
 *   CART_NL... CalculiX "ABAQUSNL": STRESS R^T sigma R, DDSDDE the rotated Truesdell tangent
 *              of Kirchhoff stress U(x)U(x)U(x)U : CC.
 * F = DFGRD1 in every mode.  NTENS = 6
 * (11,22,33,12,13,23) or 4 (11,22,33,12: axisymmetric r,z,hoop / plane strain).  Thin: it
 * unpacks PROPS, STATEV and COORDS, calls the kernel and repacks.  PROPS and STATEV
 * layouts: umat/README.md. */
#include "internal.h"
#include "umat_adapter.h"
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static pthread_once_t banner_once = PTHREAD_ONCE_INIT;

static void banner(void)
{
    const char *q = getenv("CARTUMAT_QUIET");
    if (q && *q && strcmp(q, "0")) return;
    fprintf(stderr, "cartumat %s: Federico-Grillo cartilage UMAT loaded\n", CART_VERSION);
}

void cart_umat_announce(void) { pthread_once(&banner_once, banner); }

/* Abaqus' own stop routine (Fortran SUBROUTINE XIT): inside Abaqus a user subroutine must
 * end the job through it so that the .msg/.dat files are closed properly.  Weak: where the
 * host provides none, the address is null and we fall back to exit(3). */
extern void xit_(void) __attribute__((weak));

void cart_umat_fatal(const char *msg)
{
    fprintf(stderr, "cartumat: fatal: %s\n", msg);
    fflush(stderr);
    if (xit_) xit_();
    exit(3);
}

/* Checksum of the cache slots from the depth to the end of the plan (the PROPS are compared
 * exactly): catches a host that interpolates or edits state variables.  Four lanes; each step
 * rotates a lane by a constant (so a value's position matters) and xors in the next value's
 * bits: one cycle per value, no multiply chain.  The lanes are mixed once at the end; < 2^52,
 * so it is stored exactly as a double. */
#define CACHE_SUMMED (CART_SVC_PROPS - CART_SVC_XI)
_Static_assert(CACHE_SUMMED % 4 == 0, "four lanes");
#define ROTL64(x, r) (((x) << (r)) | ((x) >> (64 - (r))))

double cart_umat_cache_sum(const double *c)
{
    uint64_t h0 = 0x9e3779b97f4a7c15u, h1 = 0xc2b2ae3d27d4eb4fu, h2 = 0x165667b19e3779f9u,
             h3 = 0x27d4eb2f165667c5u, w[4];
    for (const double *v = c + CART_SVC_XI; v < c + CART_SVC_PROPS; v += 4) {
        memcpy(w, v, sizeof w);
        h0 = ROTL64(h0, 5) ^ w[0];
        h1 = ROTL64(h1, 11) ^ w[1];
        h2 = ROTL64(h2, 17) ^ w[2];
        h3 = ROTL64(h3, 23) ^ w[3];
    }
    uint64_t x = (h0 * 0x100000001b3u) ^ (h1 * 0xff51afd7ed558ccdu) ^
                 (h2 * 0xc4ceb9fe1a85ec53u) ^ (h3 * 0x9e3779b97f4a7c15u);
    x ^= x >> 29;
    return (double)(x >> 12);
}

/* The plan of this point from the STATEV cache if it was built from these PROPS at this depth
 * (1), else 0. */
static int cache_load(const double *props, int nprops, const double *statev, int nstatv,
                      cart_plan *plan, double *phishom)
{
    if (nstatv < CART_NSTATV_CACHE || nprops != CART_NPROPS) return 0;
    const double *c = statev + CART_SV_CACHE;
    if (c[CART_SVC_TAG] != CART_SVC_TAG_VALUE || statev[CART_SV_XISET] != 1.0 ||
        memcmp(&c[CART_SVC_XI], &statev[CART_SV_XI], sizeof(double)) ||
        memcmp(&c[CART_SVC_PROPS], props, CART_NPROPS * sizeof(double)) ||
        c[CART_SVC_SUM] != cart_umat_cache_sum(c))
        return 0;
    cart_plan_load(plan, c + CART_SVC_PLAN);
    *phishom = c[CART_SVC_PHISHOM];
    return 1;
}

static void cache_store(const double *props, double *statev, int nstatv, const cart_plan *plan,
                        double phishom)
{
    if (nstatv < CART_NSTATV_CACHE) return;
    double *c = statev + CART_SV_CACHE;
    c[CART_SVC_XI] = statev[CART_SV_XI];
    c[CART_SVC_PHISHOM] = phishom;
    memcpy(&c[CART_SVC_PROPS], props, CART_NPROPS * sizeof(double));
    cart_plan_store(plan, c + CART_SVC_PLAN);
    c[CART_SVC_SUM] = cart_umat_cache_sum(c);
    c[CART_SVC_TAG] = CART_SVC_TAG_VALUE;
}

/* PROPS -> plan: checked parameters, the depth set once from COORDS, the plan built (or
 * taken from the STATEV cache, where the host gave its slots) */
static int point_plan(const double *props, int nprops, double *statev, int nstatv,
                      const double *coords, cart_plan *plan, double *phishom, char *err,
                      size_t errlen)
{
    if (cache_load(props, nprops, statev, nstatv, plan, phishom)) return CART_OK;
    cart_params p;
    int rc = cart_params_from_props(&p, props, nprops, err, errlen);
    if (rc) return rc;
    if (nstatv < CART_NSTATV_MIN) {
        snprintf(err, errlen, "NSTATV = %d: the cartilage UMAT needs at least %d state variables "
                 "(*DEPVAR; layout in umat/README.md)", nstatv, CART_NSTATV_MIN);
        return CART_E_PARAM;
    }
    if (statev[CART_SV_XISET] != 1.0) {
        statev[CART_SV_XI] = cart_depth_from_coords(&p, coords);
        statev[CART_SV_XISET] = 1.0;
    }
    rc = cart_plan_build(plan, &p, statev[CART_SV_XI], err, errlen);   /* p checked above */
    if (rc) return rc;
    *phishom = p.phi0R + p.phi1R;
    cache_store(props, statev, nstatv, plan, *phishom);
    return CART_OK;
}

int cart_umat_point(const double *props, int nprops, double *statev, int nstatv,
                    const double *coords, const double *dfgrd1, int frame, cart_result *res,
                    char *err, size_t errlen)
{
    cart_plan plan;
    double phishom;
    int rc = point_plan(props, nprops, statev, nstatv, coords, &plan, &phishom, err, errlen);
    if (rc) return rc;
    double F[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) F[3 * i + j] = dfgrd1[i + 3 * j];   /* column-major in */
    rc = cart_point(&plan, F, frame, CART_WANT_ALL, res);
    if (rc == CART_OK) {
        double out[CART_NSTATV_MAX];
        out[CART_SV_J] = res->J;
        out[CART_SV_ACTIVE] = res->active;
        out[CART_SV_I4MIN] = res->I4min;
        out[CART_SV_I4MAX] = res->I4max;
        out[CART_SV_W] = res->W;
        for (int k = 0; k < 9; k++) out[CART_SV_F + k] = F[k];
        out[CART_SV_PHI1] = plan.phi1R;
        out[CART_SV_PHIS] = plan.phisR;
        out[CART_SV_B] = plan.dens.b;
        for (int k = 0; k < 3; k++) out[CART_SV_K + k] = plan.R_K[3 * k + 2];
        out[CART_SV_PHISHOM] = phishom;
        int n = nstatv < CART_NSTATV_MAX ? nstatv : CART_NSTATV_MAX;
        if (n > CART_SV_J) memcpy(statev + CART_SV_J, out + CART_SV_J, (size_t)(n - CART_SV_J) * sizeof *out);
    } else {
        /* a finite fallback tangent: the reference-state one; where even that is not finite
         * (parameters at the edge of the double range), zero: always defined */
        double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        cart_result r0;
        if (cart_point(&plan, I, frame, CART_WANT_ALL, &r0) == CART_OK) {
            memcpy(res->tangent, r0.tangent, sizeof r0.tangent);
            memcpy(res->ddsdde, r0.ddsdde, sizeof r0.ddsdde);
        } else {
            memset(res->tangent, 0, sizeof res->tangent);
            memset(res->ddsdde, 0, sizeof res->ddsdde);
        }
    }
    return rc;
}

int cart_umat_mode(const char *cmname, size_t len)
{
    /* CMNAME is blank-padded, not NUL-terminated; hosts may upper-case it */
    char buf[32] = {0};
    size_t n = 0;
    while (n < len && n < sizeof buf - 1 && cmname[n] && cmname[n] != ' ') {
        char c = cmname[n];
        buf[n++] = (c >= 'a' && c <= 'z') ? (char)(c - 32) : c;
    }
    /* CalculiX strips its ABAQUS / ABAQUSNL routing prefix for the UMAT but passes the
     * full material name to UMATHT: skip it here so both see the same mode */
    /* buf is zero-filled past the name, so fixed-length memcmp (inlined) cannot over-read */
    const char *s = buf;
    if (!memcmp(s, "ABAQUSNL", 8)) s += 8;
    else if (!memcmp(s, "ABAQUS", 6)) s += 6;
    if (!memcmp(s, "CART_TL", 7)) return CART_FRAME_MATERIAL;
    if (!memcmp(s, "CART_NL", 7)) return CART_FRAME_ROTATED;
    return CART_FRAME_SPATIAL;
}

void cart_umat_pack(int ntens, const double *v6, const double *m36, double *stress, double *ddsdde)
{
    /* NTENS = 4 (11, 22, 33, 12) is the leading block of our Voigt order 11, 22, 33, 12, 13, 23,
     * so both sizes are the same transposing copy (DDSDDE column-major out) */
    if (ntens == 6) {   /* the common case written out: a quarter of the loop's instructions */
        for (int a = 0; a < 6; a++) {
            const double *row = m36 + 6 * a;
            ddsdde[a] = row[0];
            ddsdde[a + 6] = row[1];
            ddsdde[a + 12] = row[2];
            ddsdde[a + 18] = row[3];
            ddsdde[a + 24] = row[4];
            ddsdde[a + 30] = row[5];
        }
    } else
        for (int a = 0; a < ntens; a++)
            for (int b = 0; b < ntens; b++) ddsdde[a + ntens * b] = m36[6 * a + b];
    if (stress) memcpy(stress, v6, (size_t)ntens * sizeof *stress);
}

void umat_(CART_UMAT_ARGS)
{
    (void)spd; (void)scd; (void)rpl; (void)ddsddt; (void)drplde; (void)drpldt; (void)stran;
    (void)dstran; (void)time; (void)dtime; (void)temp; (void)dtemp; (void)predef; (void)dpred;
    (void)drot; (void)celent; (void)dfgrd0; (void)noel; (void)npt; (void)layer;
    (void)kspt; (void)kstep; (void)kinc;
    cart_umat_announce();
    char err[512];
    if (!((*ntens == 6 && *ndi == 3 && *nshr == 3) || (*ntens == 4 && *ndi == 3 && *nshr == 1))) {
        snprintf(err, sizeof err, "NTENS = %d (NDI = %d, NSHR = %d): only 3-D (6) and "
                 "axisymmetric/plane strain (4) elements are supported", *ntens, *ndi, *nshr);
        cart_umat_fatal(err);
    }
    int frame = cart_umat_mode(cmname, cmname_len);
    cart_result res;
    int rc = cart_umat_point(props, *nprops, statev, *nstatv, coords, dfgrd1, frame, &res, err,
                             sizeof err);
    if (rc == CART_E_PARAM) cart_umat_fatal(err);
    if (rc != CART_OK) {
        /* inadmissible kinematics: keep STRESS, ask for a smaller increment */
        if (*pnewdt < 0.0 || *pnewdt > 0.25) *pnewdt = 0.25;
        cart_umat_pack(*ntens, res.stress, frame == CART_FRAME_SPATIAL ? res.ddsdde : res.tangent,
                       NULL, ddsdde);
        return;
    }
    cart_umat_pack(*ntens, res.stress, frame == CART_FRAME_SPATIAL ? res.ddsdde : res.tangent,
                   stress, ddsdde);
    *sse = res.W;
}
