/* test_plan_cache.c: the UMAT's optional plan cache in STATEV (cartumat.h, CART_NSTATV_CACHE).
 * A cached call must give bit for bit what a call without the cache gives, the cache must be
 * used when it is valid (else it saves nothing) and rebuilt whenever the PROPS, the depth or
 * the stored values change; the plan's serialisation must cover every field. */
#include "internal.h"
#include "testmat.h"
#include "umat_call.h"

/* load(store(A)) == A byte for byte, for plans whose integer fields differ from 0 in turn */
static void round_trip(const char *what, const cart_params *p, double xi)
{
    cart_plan a, b;
    if (tm_plan(&a, p, xi)) {
        CHECK(0, "%s: plan", what);
        return;
    }
    double v[CART_PLAN_NVALUES];
    cart_plan_store(&a, v);
    int finite = 1;
    for (int i = 0; i < CART_PLAN_NVALUES; i++) finite &= isfinite(v[i]);
    CHECK(finite, "%s: stored values finite", what);
    memset(&b, 0x5a, sizeof b);
    cart_plan_load(&b, v);
    CHECK(!memcmp(&a, &b, sizeof a), "%s: load(store(plan)) differs from the plan", what);
}

static void set_xi(umat_io *io, double xi)
{
    io->statev[CART_SV_XI] = xi;
    io->statev[CART_SV_XISET] = 1.0;
}

/* the same call with and without the cache slots; equal outputs and STATEV 1..23 */
static int same_call(umat_io *with, umat_io *without, const double *props)
{
    with->pnewdt = without->pnewdt = 1e30;
    umat_call(with, props, 21);
    umat_call(without, props, 21);
    return !memcmp(with->stress, without->stress, sizeof with->stress) &&
           !memcmp(with->ddsdde, without->ddsdde, sizeof with->ddsdde) &&
           !memcmp(with->statev, without->statev, CART_NSTATV_MAX * sizeof(double)) &&
           with->pnewdt == without->pnewdt;
}

int main(void)
{
    setenv("CARTUMAT_QUIET", "1", 1);
    cart_params p;
    double props[21], props2[21];

    /* -------- serialisation: every field, in configurations that set each integer field */
    tm_depth_model(&p, props);
    round_trip("depth model, meridian tolerance", &p, 0.3);
    p.sphere_order = 12;
    p.z_order = 10;
    p.perm_model = CART_PERM_HM;
    round_trip("meridian fixed order, fixed z order", &p, 0.7);
    tm_params(&p, -3.0, NULL);
    p.sphere = CART_SPHERE_DESIGN;
    p.sphere_order = 5000;
    p.fibres = CART_FIBRES_ISO;
    round_trip("design rule, iso fibres", &p, 1.0);

    /* -------- a cached call is the uncached call, bit for bit */
    tm_depth_model(&p, props);
    umat_io with, without;
    memset(&with, 0, sizeof with);
    memset(&without, 0, sizeof without);
    with.ntens = without.ntens = 6;
    with.nstatv = CART_NSTATV_CACHE;
    without.nstatv = CART_NSTATV_MAX;
    with.cmname = without.cmname = "CART";
    with.coords[2] = without.coords[2] = 0.6;   /* mm: xi = 0.6 at the default thickness 1 */
    unsigned long long seed = 7;
    int same = 1;
    for (int k = 0; k < 20; k++) {
        tm_random_F(&seed, 0.15, 0.7, 1.1, with.F);
        memcpy(without.F, with.F, sizeof with.F);
        same &= same_call(&with, &without, props);
    }
    CHECK(same, "20 random F: a call with the plan cache differs from one without");
    double *c = with.statev + CART_SV_CACHE;
    CHECK(c[CART_SVC_TAG] == CART_SVC_TAG_VALUE, "cache tag %g after the first call", c[CART_SVC_TAG]);
    CHECK(!memcmp(&c[CART_SVC_PROPS], props, sizeof props), "cache holds the PROPS");
    CHECK(c[CART_SVC_XI] == with.statev[CART_SV_XI], "cache holds the depth");

    /* -------- the cache is used: a plan altered behind a valid checksum changes the answer */
    double saved[CART_SVC_N];
    memcpy(saved, c, sizeof saved);
    cart_plan pl;
    cart_plan_load(&pl, c + CART_SVC_PLAN);
    pl.alpha *= 2.0;
    cart_plan_store(&pl, c + CART_SVC_PLAN);
    c[CART_SVC_SUM] = cart_umat_cache_sum(c);
    double s_ref = without.stress[2];
    with.pnewdt = 1e30;
    umat_call(&with, props, 21);
    CHECK(with.stress[2] != s_ref, "a valid cache entry is not used (sigma_33 %g both ways)", s_ref);

    /* -------- ... and rebuilt when anything it was built from is not as stored */
    /* the checksum: the same alteration without a new checksum */
    memcpy(c, saved, sizeof saved);
    cart_plan_store(&pl, c + CART_SVC_PLAN);
    CHECK(same_call(&with, &without, props), "an edited cache slot (stale checksum) was used");
    CHECK(!memcmp(c, saved, sizeof saved), "the rebuilt cache is the original one");
    /* one PROPS value (H_A0exp, PROPS(1)) */
    memcpy(props2, props, sizeof props);
    props2[0] *= 1.1;
    CHECK(same_call(&with, &without, props2), "changed PROPS: the cache of the old PROPS was used");
    CHECK(!memcmp(&c[CART_SVC_PROPS], props2, sizeof props2), "cache follows the new PROPS");
    CHECK(same_call(&with, &without, props), "PROPS changed back");
    /* the depth, set by the user */
    set_xi(&with, 0.2);
    set_xi(&without, 0.2);
    CHECK(same_call(&with, &without, props), "changed depth: the cache of the old depth was used");
    CHECK(c[CART_SVC_XI] == 0.2, "cache follows the new depth (%g)", c[CART_SVC_XI]);
    /* a host that zeroes its state variables */
    memset(with.statev, 0, sizeof with.statev);
    memset(without.statev, 0, sizeof without.statev);
    CHECK(same_call(&with, &without, props), "zeroed STATEV");
    CHECK(c[CART_SVC_TAG] == CART_SVC_TAG_VALUE, "cache filled again after zeroing");

    /* -------- invalid PROPS are still rejected with a cache (never filled by them) */
    /* (the exit(3) path is covered by test_reliability; here: no cache is written for NSTATV
     * between the layout and the cache size) */
    umat_io mid;
    memset(&mid, 0, sizeof mid);
    mid.ntens = 6;
    mid.nstatv = CART_NSTATV_CACHE - 1;
    mid.cmname = "CART";
    mid.coords[2] = 0.5;
    memcpy(mid.F, with.F, sizeof mid.F);
    for (int k = CART_NSTATV_MAX; k < CART_NSTATV_CACHE; k++) mid.statev[k] = -7.0;
    mid.pnewdt = 1e30;
    umat_call(&mid, props, 21);
    int untouched = 1;
    for (int k = CART_NSTATV_MAX; k < CART_NSTATV_CACHE; k++) untouched &= mid.statev[k] == -7.0;
    CHECK(untouched, "NSTATV = %d: slots past the layout were written", mid.nstatv);

    /* -------- NTENS = 4 and the material frame take the same cache */
    umat_io w4 = with, wo4 = without;
    w4.ntens = wo4.ntens = 4;
    w4.cmname = wo4.cmname = "CART_TL";
    CHECK(same_call(&w4, &wo4, props), "NTENS 4, CART_TL");
    return tl_report("test_plan_cache");
}
