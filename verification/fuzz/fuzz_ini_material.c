/* fuzz_ini_material.c: the two public readers of a material file, cart_params_from_ini (a
 * [material] file: matpoint, the examples) and cart_props_from_ini (PROPS and thermal PROPS
 * from a section of any INI file, for hosts).  The input is the file's text.
 * Contract: no crash; a rejection has one message, printable, starting "file:" (file:line:
 * key, or file: [section]); an accepted parameter set gives a finite plan at every depth and
 * a finite reference state (cart_point at F = I), and PROPS that umat_'s unpacking accepts. */
#include "cartumat.h"
#include "fuzz_common.h"
#include <unistd.h>

static char path[64];

static void cleanup(void) { unlink(path); }

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    fz_init("ini_material");
    /* the readers take a path: a file per process, in memory where the system has it */
    const char *dir = access("/dev/shm", W_OK) == 0 ? "/dev/shm" : getenv("TMPDIR");
    snprintf(path, sizeof path, "%s/cart_fuzz_%d.ini", dir && strlen(dir) < 30 ? dir : "/tmp",
             (int)getpid());
    atexit(cleanup);
    return 0;
}

static void accepted(const cart_params *p)
{
    char err[512];
    for (int k = 0; k <= 4; k++) {
        cart_plan pl;
        if (cart_plan_init(&pl, p, 0.25 * k, err, sizeof err))
            fz_finding("plan", "accepted material, no plan at xi = %g: %s", 0.25 * k, err);
        double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
        cart_result r;
        if (cart_point(&pl, I, CART_FRAME_SPATIAL, CART_WANT_ALL, &r) != CART_OK)
            fz_finding("reference", "accepted material, reference state status %d", r.status);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    FILE *f = fopen(path, "wb");
    if (!f) return 0;
    fwrite(data, 1, size, f);
    fclose(f);
    char err[1024] = "";
    cart_params p;
    fz_calls++;
    int rc = cart_params_from_ini(&p, path, err, sizeof err);
    if (rc) {
        fz_fatal++;
        if (rc != CART_E_PARAM) fz_finding("status", "status %d", rc);
        fz_check_message("cart_params_from_ini", path, err);
    } else {
        fz_ok++;
        accepted(&p);
        double props[21];
        if (cart_params_to_props(&p, props, err, sizeof err) == CART_OK) {
            cart_params q;
            if (cart_params_from_props(&q, props, 21, err, sizeof err))
                fz_finding("props", "PROPS of an accepted material rejected: %s", err);
        }
    }
    double props[21], tprops[6];
    err[0] = 0;
    rc = cart_props_from_ini(path, "material", "depth_axis = 3", props, tprops, err, sizeof err);
    if (rc) fz_check_message("cart_props_from_ini", path, err);
    else {
        cart_params q;
        if (cart_params_from_props(&q, props, 21, err, sizeof err))
            fz_finding("props", "cart_props_from_ini gave PROPS that umat_ rejects: %s", err);
        accepted(&q);
    }
    return 0;
}
