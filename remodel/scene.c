/* scene.c: the remodelling scene: Table 8.1 defaults, the INI reader (umat/ini.h: every error
 * is "file:line: key: message"), and the range checks. */
#include "remodel.h"
#include "ini.h"
#include "ini_table.h"
#include "params_ini.h"
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

/* Every key of the scene: section, type, field, default (Table 8.1).  The range checks are
 * check_at's (they also run without a file, rm_scene_check). */
static const char *const dens_words[] = {"gaussian", "mirrored", NULL};
static const double prof_def[] = {0, 100, 200, 500, 1000};
static const double track_def[] = {1.0, 1.25, 1.5, 1.75, 2.0};
#define F(f) .offset = offsetof(rm_scene, f)
static const ini_row rows[] = {
    {"geometry", "R0", INI_DOUBLE, F(R0), .def = 1.0},
    {"geometry", "R1", INI_DOUBLE, F(R1), .def = 2.0},
    {"material", "phi0R", INI_DOUBLE, F(phi0R), .def = 0.8},
    {"material", "phi1R", INI_DOUBLE, F(phi1R), .def = 0.2},
    {"material", "c0", INI_DOUBLE, F(c0), .def = 0.03574},
    {"material", "c1", INI_DOUBLE, F(c1), .def = 0.03574},
    {"material", "c2", INI_DOUBLE, F(c2), .def = 0.3574},
    {"material", "s", INI_DOUBLE, F(s), .def = 0.5},
    {"material", "density", INI_WORD, F(density), .def = RM_DENS_GAUSS, .words = dens_words},
    {"load", "lambda0", INI_DOUBLE, F(lambda0), .def = 0.020},
    {"remodelling", "remodel", INI_BOOL, F(remodel), .def = 1},
    {"remodelling", "Gamma", INI_DOUBLE, F(Gamma), .def = 1.0},
    {"remodelling", "y_ext", INI_DOUBLE, F(y_ext), .def = 0.0},
    /* degrees in the file, radians in the struct */
    {"remodelling", "omega0", INI_DOUBLE, F(omega0), .def = 45.0 * M_PI / 180.0, .scale = M_PI / 180.0},
    {"numerics", "n_radial", INI_INT, F(n_radial), .def = 24},
    {"numerics", "quad_tol", INI_DOUBLE, F(quad_tol), .def = 1e-12},
    {"numerics", "rtol", INI_DOUBLE, F(rtol), .def = 1e-8},
    {"numerics", "max_hoop_stretch", INI_DOUBLE, F(max_hoop), .def = 10.0},
    {"output", "t_end", INI_DOUBLE, F(t_end), .def = 1000.0},
    {"output", "n_out", INI_INT, F(n_out), .def = 200},
    {"output", "profile_times", INI_LIST, F(prof_t), .ldef = prof_def, .nldef = 5, .size = RM_LIST_MAX,
     .count_at = offsetof(rm_scene, n_prof)},
    {"output", "track_R", INI_LIST, F(track_R), .ldef = track_def, .nldef = 5, .size = RM_LIST_MAX,
     .count_at = offsetof(rm_scene, n_track)},
    {"output", "n_profile", INI_INT, F(n_profile), .def = 41},
    {"output", "plot", INI_BOOL, F(plot), .def = 1},
};
#undef F
#define NROWS ((int)(sizeof rows / sizeof rows[0]))

void rm_scene_default(rm_scene *sc)
{
    memset(sc, 0, sizeof *sc);
    ini_table_defaults(rows, NROWS, sc);
}

void rm_scene_fit_profiles(rm_scene *sc)
{
    int n = 0;
    for (int i = 0; i < sc->n_prof; i++)
        if (sc->prof_t[i] < sc->t_end) sc->prof_t[n++] = sc->prof_t[i];
    if (n < RM_LIST_MAX) sc->prof_t[n++] = sc->t_end;
    sc->n_prof = n;
}

#define TRY(call)                       \
    do {                                \
        if ((call) < 0) return RM_E_INPUT; \
    } while (0)

static int check_at(const rm_scene *sc, ini_doc *doc, char *err, size_t errlen);

static int read_doc(rm_scene *sc, ini_doc *doc, char *err, size_t errlen)
{
    int rc;
    if (ini_table_read(rows, NROWS, NULL, doc, sc, err, errlen)) return RM_E_INPUT;
    /* the default profile times end at t_end (a list the file gives is checked instead) */
    if (!ini_find(doc, "output", "profile_times")) rm_scene_fit_profiles(sc);
    static const char *const secs[] = {"geometry", "material", "load", "remodelling",
                                       "numerics", "output", NULL};
    if (ini_check_unused(doc, secs, err, errlen)) return RM_E_INPUT;
    if (check_at(sc, doc, err, errlen)) return RM_E_INPUT;
    /* what the model set-up rejects (a quadrature order that cannot reach quad_tol at this s)
     * is a parameter error too: find it here, with its location, before any solve */
    rm_model *m = malloc(sizeof *m);
    if (!m) {
        snprintf(err, errlen, "out of memory");
        return RM_E_INPUT;
    }
    char msg[600];
    rc = rm_model_init(m, sc, msg, sizeof msg);
    free(m);
    if (rc) {
        const char *const s2[] = {"numerics", "material", NULL};
        cart_params_error_at(doc, s2, "quad_tol s", msg, err, errlen);
        ini_sanitize(err);
        return RM_E_INPUT;
    }
    return 0;
}

/* "section.key=value" */
static int apply_override(ini_doc *doc, const char *o, char *err, size_t errlen)
{
    const char *dot = strchr(o, '.'), *eq = strchr(o, '=');
    if (!dot || !eq || dot > eq || dot == o || eq == dot + 1) {
        snprintf(err, errlen, "--set '%s': expected section.key=value", o);
        return RM_E_INPUT;
    }
    char sec[64], key[64];
    size_t ls = (size_t)(dot - o), lk = (size_t)(eq - dot - 1);
    if (ls >= sizeof sec || lk >= sizeof key) {
        snprintf(err, errlen, "--set '%s': name too long", o);
        return RM_E_INPUT;
    }
    memcpy(sec, o, ls);
    sec[ls] = 0;
    memcpy(key, dot + 1, lk);
    key[lk] = 0;
    if (ini_set(doc, sec, key, eq + 1)) {
        snprintf(err, errlen, "--set '%s': out of memory", o);
        return RM_E_INPUT;
    }
    return 0;
}

int rm_scene_read(rm_scene *sc, const char *path, const char *const *overrides, int n_over,
                  char *err, size_t errlen)
{
    ini_doc doc;
    rm_scene_default(sc);
    if (ini_read(&doc, path, err, errlen)) return RM_E_INPUT;
    int rc = 0;
    for (int i = 0; i < n_over && !rc; i++) rc = apply_override(&doc, overrides[i], err, errlen);
    if (!rc) rc = read_doc(sc, &doc, err, errlen);
    ini_free(&doc);
    if (rc) ini_sanitize(err);
    return rc;
}

int rm_scene_parse(rm_scene *sc, const char *name, const char *text, char *err, size_t errlen)
{
    ini_doc doc;
    rm_scene_default(sc);
    if (ini_parse(&doc, name, text, err, errlen)) return RM_E_INPUT;
    int rc = read_doc(sc, &doc, err, errlen);
    ini_free(&doc);
    if (rc) ini_sanitize(err);
    return rc;
}

/* Every rejection names where the value came from when the scene came from a file:
 * "file:line: key: message" for the first of the keys the file sets, else "file: [section] key:
 * message" (a default that a changed neighbour makes invalid). */
static void located(ini_doc *doc, const char *sec, const char *keys, char *err, size_t errlen,
                    const char *fmt, ...) __attribute__((format(printf, 6, 7)));
static void located(ini_doc *doc, const char *sec, const char *keys, char *err, size_t errlen,
                    const char *fmt, ...)
{
    char msg[600];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (doc) {
        const char *const secs[] = {sec, NULL};
        cart_params_error_at(doc, secs, keys, msg, err, errlen);
    } else {
        snprintf(err, errlen, "%s", msg);
    }
    ini_sanitize(err);
}

#define REQUIRE(cond, sec, keys, ...)                              \
    do {                                                           \
        if (!(cond)) {                                             \
            located(doc, sec, keys, err, errlen, __VA_ARGS__);     \
            return RM_E_INPUT;                                     \
        }                                                          \
    } while (0)

static int check_at(const rm_scene *sc, ini_doc *doc, char *err, size_t errlen)
{
    REQUIRE(sc->R0 > 0.0 && sc->R1 > sc->R0 && isfinite(sc->R1), "geometry", "R1 R0",
            "[geometry] R0 = %g, R1 = %g mm: need 0 < R0 < R1", sc->R0, sc->R1);
    REQUIRE(sc->phi0R >= 0.0 && sc->phi1R >= 0.0 && sc->phi0R + sc->phi1R <= 1.0, "material", "phi1R phi0R",
            "[material] phi0R = %g, phi1R = %g: need fractions >= 0 with phi0R + phi1R <= 1",
            sc->phi0R, sc->phi1R);
    REQUIRE(sc->c0 >= 0.0 && sc->c1 >= 0.0 && sc->c2 >= 0.0 && isfinite(sc->c0) &&
                isfinite(sc->c1) && isfinite(sc->c2), "material", "c0 c1 c2",
            "[material] c0, c1, c2 = %g, %g, %g MPa: need >= 0", sc->c0, sc->c1, sc->c2);
    REQUIRE(sc->phi0R * sc->c0 + sc->phi1R * sc->c1 > 0.0, "material", "c0 c1 phi0R phi1R",
            "[material] mu = phi0R c0 + phi1R c1 = 0: the matrix must carry load (the fibres "
            "alone leave the tube unstable: with no stiffness they are all slack at K = 0)");
    REQUIRE(sc->s >= 0.005 && sc->s <= 10.0, "material", "s", "[material] s = %g rad: need 0.005 <= s <= 10",
            sc->s);
    REQUIRE(isfinite(sc->lambda0), "load", "lambda0", "[load] lambda0 must be finite");
    REQUIRE(sc->Gamma > 0.0 && isfinite(sc->Gamma), "remodelling", "Gamma",
            "[remodelling] Gamma = %g MPa s: need > 0 (use remodel = off to freeze omega)",
            sc->Gamma);
    REQUIRE(isfinite(sc->y_ext) && isfinite(sc->omega0), "remodelling", "y_ext omega0", "[remodelling] y_ext and omega0 must be finite");
    REQUIRE(sc->n_radial >= 1 && sc->n_radial <= RM_NR_MAX, "numerics", "n_radial", "[numerics] n_radial = %d: need 1..%d",
            sc->n_radial, RM_NR_MAX);
    REQUIRE(sc->quad_tol >= 1e-15 && sc->quad_tol <= 1e-2, "numerics", "quad_tol",
            "[numerics] quad_tol = %g: need 1e-15 .. 1e-2", sc->quad_tol);
    REQUIRE(sc->rtol >= 1e-13 && sc->rtol <= 1e-2, "numerics", "rtol", "[numerics] rtol = %g: need 1e-13 .. 1e-2",
            sc->rtol);
    REQUIRE(sc->max_hoop > 1.0 && sc->max_hoop <= 1e3, "numerics", "max_hoop_stretch",
            "[numerics] max_hoop_stretch = %g: need 1 < value <= 1000", sc->max_hoop);
    REQUIRE(sc->t_end >= 0.0 && isfinite(sc->t_end), "output", "t_end", "[output] t_end = %g s: need >= 0", sc->t_end);
    REQUIRE(sc->n_out >= 1 && sc->n_out <= 1000000, "output", "n_out", "[output] n_out = %d: need 1 .. 1e6", sc->n_out);
    for (int i = 0; i < sc->n_prof; i++)
        REQUIRE(sc->prof_t[i] >= 0.0 && sc->prof_t[i] <= sc->t_end, "output", "profile_times t_end",
                "[output] profile_times: %g s is outside [0, t_end = %g] (leave profile_times out to "
                "get the defaults that fit)", sc->prof_t[i], sc->t_end);
    for (int i = 0; i < sc->n_track; i++)
        REQUIRE(sc->track_R[i] >= sc->R0 && sc->track_R[i] <= sc->R1, "output", "track_R",
                "[output] track_R: %g mm is outside [R0, R1] = [%g, %g]", sc->track_R[i], sc->R0,
                sc->R1);
    REQUIRE(sc->n_profile >= 2 && sc->n_profile <= 10001, "output", "n_profile", "[output] n_profile = %d: need 2 .. 10001",
            sc->n_profile);
    return 0;
}

int rm_scene_check(const rm_scene *sc, char *err, size_t errlen)
{
    return check_at(sc, NULL, err, errlen);
}
