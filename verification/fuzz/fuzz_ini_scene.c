/* fuzz_ini_scene.c: the scene readers of the two solvers, fe_scene_parse (reference_fe) and
 * rm_scene_parse (remodel), on the same text.
 * Contract: no crash; a rejection has one message, printable, starting "scene.ini:"; a scene
 * reference_fe accepts has a material that umat_ takes (PROPS) with a finite plan at every
 * depth: nothing the solver uses is left to fail at model set-up. */
#include "cartumat.h"
#include "fuzz_common.h"
#include "remodel.h"
#include "scene.h"

int LLVMFuzzerInitialize(int *argc, char ***argv)
{
    (void)argc;
    (void)argv;
    fz_init("ini_scene");
    return 0;
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = malloc(size + 1);
    if (!text) return 0;
    memcpy(text, data, size);
    text[size] = 0;
    char err[1024] = "";
    static fe_scene sc;   /* large; the fuzzing thread only */
    fz_calls++;
    if (fe_scene_parse(&sc, "scene.ini", text, NULL, 0, err, sizeof err)) {
        fz_fatal++;
        fz_check_message("fe_scene_parse", "scene.ini", err);
    } else {
        fz_ok++;
        double props[21];
        if (cart_params_to_props(&sc.mat, props, err, sizeof err))
            fz_finding("scene", "accepted scene, material not expressible as PROPS: %s", err);
        cart_params q;
        if (cart_params_from_props(&q, props, 21, err, sizeof err))
            fz_finding("scene", "accepted scene, PROPS rejected by umat_: %s", err);
        for (int k = 0; k <= 4; k++) {
            cart_plan pl;
            if (cart_plan_init(&pl, &sc.mat, 0.25 * k, err, sizeof err))
                fz_finding("scene", "accepted scene, no plan at xi = %g: %s", 0.25 * k, err);
        }
    }
    rm_scene rs;
    err[0] = 0;
    if (rm_scene_parse(&rs, "scene.ini", text, err, sizeof err))
        fz_check_message("rm_scene_parse", "scene.ini", err);
    free(text);
    return 0;
}
