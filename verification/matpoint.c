/* matpoint.c: the material-point driver, the analogue of a single-element test.
 *
 *   matpoint MATERIAL.ini [--set key=value]... --F "F11 F12 F13 F21 F22 F23 F31 F32 F33"
 *       one JSON object: energy, Cauchy stress, Abaqus DDSDDE, PK2, diagnostics, permeability
 *   matpoint MATERIAL.ini [--set key=value]... --path NAME [--from A --to B --steps N --axis a]
 *       a load path as CSV (header with units) on stdout or --out FILE
 *   matpoint --params     the parameter table (markdown)
 *
 * Paths: uniaxial (stretch along --axis, the two lateral faces free: their stresses are solved to
 * zero by Newton with the UMAT's own tangent), confined (stretch along --axis, lateral stretches 1),
 * equibiaxial (stretch on the two other axes, --axis free), shear (F = I + gamma e_i (x) e_j,
 * i, j the two axes after --axis), file:PATH (rows "t F11 F12 ... F33", '#' comments).
 * Everything goes through the public C API of libcartumat (umat/cartumat.h). */
#include "cartumat.h"
#include "ini.h"
#include "params_ini.h"
#include <errno.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static void usage(FILE *f)
{
    fprintf(f,
            "usage: matpoint MATERIAL.ini [--set key=value]... --F \"F11 F12 F13 F21 F22 F23 F31 F32 F33\"\n"
            "       matpoint MATERIAL.ini [--set key=value]... --path uniaxial|confined|equibiaxial|shear|file:PATH\n"
            "                [--from A] [--to B] [--steps N] [--axis 1|2|3] [--out FILE.csv]\n"
            "       matpoint --params                  (the parameter table, markdown)\n"
            "       matpoint --check-props V1 V2 ...   (validate an Abaqus PROPS list)\n"
            "MATERIAL.ini holds a [material] section (keys: `matpoint --params`, umat/README.md).\n"
            "--F prints one JSON object: energy (MPa), cauchy [6] and pk2 [6] (MPa, Voigt 11,22,33,12,13,23),\n"
            "ddsdde [36] (MPa, Abaqus Jaumann tangent, row-major), J, I4min, I4max, active (fibre fraction in\n"
            "tension), k [6] (mm^4/(N s), spatial permeability), K [6] (material), dk [36] (spatial tangent D\n"
            "of (7.27)), dK_dC [36].  Load paths write CSV; --from/--to are stretches (shear: gamma), default\n"
            "1 -> 1.2 in 20 steps, load axis 3.\n");
}

static void print_vec(const char *name, const double *v, int n, int last)
{
    printf("\"%s\":[", name);
    for (int i = 0; i < n; i++) printf("%s%.17g", i ? "," : "", v[i]);
    printf("]%s", last ? "" : ",");
}

typedef struct {
    cart_params p;
    cart_plan plan;
} material;

static int eval(const material *m, const double F[9], cart_result *r, cart_perm_result *k)
{
    int rc = cart_point(&m->plan, F, CART_FRAME_SPATIAL, CART_WANT_ALL, r);
    if (rc) return rc;
    return cart_permeability(&m->plan, F, 1, k);
}

static int run_F(const material *m, const char *spec)
{
    double F[9];
    char *end;
    const char *s = spec;
    for (int i = 0; i < 9; i++) {
        errno = 0;
        F[i] = strtod(s, &end);
        if (end == s || errno) {
            fprintf(stderr, "matpoint: --F needs 9 numbers (row-major F), got '%s'\n", spec);
            return 2;
        }
        s = end;
    }
    cart_result r;
    cart_perm_result k;
    int rc = eval(m, F, &r, &k);
    if (rc) {
        printf("{\"status\":\"%s\"}\n", cart_status_name(rc));
        return 1;
    }
    cart_result rm;
    cart_point(&m->plan, F, CART_FRAME_MATERIAL, CART_WANT_STRESS, &rm);
    printf("{\"status\":\"ok\",\"energy\":%.17g,", r.W);
    print_vec("cauchy", r.stress, 6, 0);
    print_vec("ddsdde", r.ddsdde, 36, 0);
    print_vec("pk2", rm.stress, 6, 0);
    printf("\"J\":%.17g,\"I4min\":%.17g,\"I4max\":%.17g,\"active\":%.17g,\"sphere_points\":%d,",
           r.J, r.I4min, r.I4max, r.active, r.sphere_points);
    print_vec("k", k.k, 6, 0);
    print_vec("K", k.K, 6, 0);
    print_vec("dk", k.D, 36, 0);
    print_vec("dK_dC", k.dK_dC, 36, 1);
    printf("}\n");
    return 0;
}

/* Kirchhoff stress tau = J sigma and its derivative along a diagonal stretch change:
 * with dF = diag(dl) F the rate of deformation is diag(dl / l) and the spin vanishes, so
 * d tau_ii / d l_j = J DDSDDE_ij / l_j (the Jaumann tangent times J is the Kirchhoff one). */
static int solve_lateral(const material *m, double F[9], int fixed_count, const int *fixed,
                         int nfree, const int *fr, cart_result *r)
{
    (void)fixed_count;
    (void)fixed;
    for (int it = 0; it < 50; it++) {
        cart_perm_result k;
        int rc = eval(m, F, r, &k);
        if (rc) return rc;
        double res[2], Jm[2][2], nr = 0.0, ns = 0.0;
        for (int a = 0; a < nfree; a++) {
            int i = fr[a];
            res[a] = r->J * r->stress[i];
            nr += fabs(res[a]);
            for (int b = 0; b < nfree; b++) {
                int j = fr[b];
                Jm[a][b] = r->J * r->ddsdde[6 * i + j] / F[4 * j];
            }
        }
        for (int i = 0; i < 6; i++) ns += fabs(r->stress[i]);
        if (nr <= 1e-12 * fmax(ns, 1e-8)) return 0;
        double d[2];
        if (nfree == 1) d[0] = res[0] / Jm[0][0];
        else {
            double det = Jm[0][0] * Jm[1][1] - Jm[0][1] * Jm[1][0];
            d[0] = (res[0] * Jm[1][1] - res[1] * Jm[0][1]) / det;
            d[1] = (Jm[0][0] * res[1] - Jm[1][0] * res[0]) / det;
        }
        double dmax = 0.0;
        for (int a = 0; a < nfree; a++) dmax = fmax(dmax, fabs(d[a]));
        if (dmax < 1e-15) return 0;   /* stagnated at rounding level */
        for (int a = 0; a < nfree; a++) {
            double l = F[4 * fr[a]], ln = l - d[a];
            if (!(ln > 0.2 * l)) ln = 0.2 * l;   /* damped: stretches stay positive */
            if (ln > 5.0 * l) ln = 5.0 * l;
            F[4 * fr[a]] = ln;
        }
    }
    return CART_E_RANGE;
}

static int read_path_file(const char *path, double (**rows)[10], int *n)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "matpoint: %s: cannot open: %s\n", path, strerror(errno));
        return 2;
    }
    char line[1024];
    int cap = 64, k = 0, ln = 0;
    double (*v)[10] = malloc((size_t)cap * sizeof *v);
    while (v && fgets(line, sizeof line, f)) {
        ln++;
        char *s = line;
        while (*s == ' ' || *s == '\t') s++;
        if (*s == '#' || *s == '\n' || *s == 0) continue;
        if (k == cap) {
            void *nv = realloc(v, (size_t)(cap *= 2) * sizeof *v);
            if (!nv) break;
            v = nv;
        }
        char *e;
        for (int c = 0; c < 10; c++) {
            while (*s == ',' || *s == ' ' || *s == '\t') s++;
            errno = 0;
            v[k][c] = strtod(s, &e);
            if (e == s || errno || !isfinite(v[k][c])) {
                fprintf(stderr, "matpoint: %s:%d: expected 10 numbers 't F11 F12 F13 F21 F22 F23 F31 F32 F33'\n",
                        path, ln);
                fclose(f);
                free(v);
                return 2;
            }
            s = e;
        }
        k++;
    }
    fclose(f);
    if (!v) return 2;
    *rows = v;
    *n = k;
    return 0;
}

static void csv_header(FILE *o)
{
    fprintf(o, "step,t,F11,F12,F13,F21,F22,F23,F31,F32,F33,sigma11_MPa,sigma22_MPa,sigma33_MPa,"
               "sigma12_MPa,sigma13_MPa,sigma23_MPa,P_load_MPa,W_MPa,J,active,I4max,"
               "k11_mm4_Ns,k22_mm4_Ns,k33_mm4_Ns,k12_mm4_Ns,k13_mm4_Ns,k23_mm4_Ns\n");
}

static void csv_row(FILE *o, int step, double t, const double F[9], const cart_result *r,
                    const cart_perm_result *k, int axis)
{
    /* nominal stress along the load axis: P = J sigma F^-T; for diagonal F, tau_aa / F_aa */
    double P = r->J * r->stress[axis] / F[4 * axis];
    fprintf(o, "%d,%.10g", step, t);
    for (int i = 0; i < 9; i++) fprintf(o, ",%.12g", F[i]);
    for (int i = 0; i < 6; i++) fprintf(o, ",%.12g", r->stress[i]);
    fprintf(o, ",%.12g,%.12g,%.12g,%.12g,%.12g", P, r->W, r->J, r->active, r->I4max);
    for (int i = 0; i < 6; i++) fprintf(o, ",%.12g", k->k[i]);
    fprintf(o, "\n");
}

static int run_path(const material *m, const char *path, double from, double to, int steps,
                    int axis, FILE *o)
{
    int a = axis, b = (axis + 1) % 3, c = (axis + 2) % 3;
    int lat[2] = {b < c ? b : c, b < c ? c : b};
    csv_header(o);
    if (!strncmp(path, "file:", 5)) {
        double (*rows)[10];
        int n;
        int rc = read_path_file(path + 5, &rows, &n);
        if (rc) return rc;
        for (int s = 0; s < n; s++) {
            cart_result r;
            cart_perm_result k;
            rc = eval(m, rows[s] + 1, &r, &k);
            if (rc) {
                fprintf(stderr, "matpoint: %s row %d: %s\n", path + 5, s + 1, cart_status_name(rc));
                free(rows);
                return 1;
            }
            csv_row(o, s, rows[s][0], rows[s] + 1, &r, &k, a);
            fflush(o);
        }
        free(rows);
        return 0;
    }
    double F[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    for (int s = 0; s <= steps; s++) {
        double l = from + (to - from) * s / (double)steps;
        cart_result r;
        cart_perm_result k;
        int rc;
        if (!strcmp(path, "uniaxial")) {
            F[4 * a] = l;
            rc = solve_lateral(m, F, 1, &a, 2, lat, &r);
        } else if (!strcmp(path, "equibiaxial")) {
            F[4 * lat[0]] = F[4 * lat[1]] = l;
            rc = solve_lateral(m, F, 2, lat, 1, &a, &r);
        } else if (!strcmp(path, "confined")) {
            F[4 * a] = l;
            rc = 0;
        } else if (!strcmp(path, "shear")) {
            F[3 * lat[0] + lat[1]] = l;
            rc = 0;
        } else {
            fprintf(stderr, "matpoint: unknown path '%s' (uniaxial, confined, equibiaxial, shear, file:PATH)\n",
                    path);
            return 2;
        }
        if (!rc) rc = eval(m, F, &r, &k);
        if (rc) {
            fprintf(stderr, "matpoint: step %d (%g): %s\n", s, l, cart_status_name(rc));
            return 1;
        }
        csv_row(o, s, l, F, &r, &k, a);
        fflush(o);
    }
    return 0;
}

/* The parameter table as markdown (umat/README.md keeps a copy; test_docs checks it). */
static void print_params(void)
{
    int n;
    const cart_param_info *t = cart_param_table(&n);
    cart_params def;
    cart_params_default(&def);
    printf("| key | type | PROPS | unit | default | admissible | calibrated | meaning |\n"
           "|---|---|---|---|---|---|---|---|\n");
    for (int i = 0; i < n; i++) {
        char type[64] = "", props[32] = "-", dflt[128] = "", cal[64] = "= admissible";
        const void *f = (const char *)&def + t[i].offset;
        switch (t[i].type) {
        case CART_PT_DOUBLE: snprintf(type, sizeof type, "number"); break;
        case CART_PT_INT: snprintf(type, sizeof type, "integer"); break;
        case CART_PT_BOOL: snprintf(type, sizeof type, "on / off"); break;
        case CART_PT_VEC3: snprintf(type, sizeof type, "3 numbers"); break;
        case CART_PT_BTABLE: snprintf(type, sizeof type, "xi:b list"); break;
        case CART_PT_SLOT: snprintf(type, sizeof type, "PROPS only"); break;
        case CART_PT_ENUM:
            for (int w = 0; t[i].words[w]; w++) {
                size_t u = strlen(type);
                snprintf(type + u, sizeof type - u, "%s%s", w ? " / " : "", t[i].words[w]);
            }
            break;
        }
        switch (t[i].type) {
        case CART_PT_INT: snprintf(dflt, sizeof dflt, "%d", *(const int *)f); break;
        case CART_PT_BOOL: snprintf(dflt, sizeof dflt, "%s", *(const int *)f ? "on" : "off"); break;
        case CART_PT_ENUM: snprintf(dflt, sizeof dflt, "%s", t[i].words[*(const int *)f - t[i].word0]); break;
        case CART_PT_VEC3: {
            const double *v = f;
            snprintf(dflt, sizeof dflt, "%.6g %.6g %.6g", v[0], v[1], v[2]);
            break;
        }
        case CART_PT_BTABLE:
            for (int k = 0; k < def.nb; k++) {
                size_t u = strlen(dflt);
                snprintf(dflt + u, sizeof dflt - u, "%s%g:%g", k ? " " : "", def.b_xi[k], def.b_val[k]);
            }
            break;
        case CART_PT_DOUBLE: snprintf(dflt, sizeof dflt, "%.6g", *(const double *)f); break;
        default: snprintf(dflt, sizeof dflt, "%.6g", t[i].def); break;
        }
        switch (t[i].enc) {
        case CART_PE_PLAIN:
            if (t[i].type == CART_PT_VEC3) snprintf(props, sizeof props, "%d-%d", t[i].props, t[i].props + 2);
            else snprintf(props, sizeof props, "%d", t[i].props);
            break;
        case CART_PE_SWITCHES: snprintf(props, sizeof props, "%d", t[i].props); break;
        case CART_PE_BIT: snprintf(props, sizeof props, "%d bit %d", t[i].props, t[i].bit); break;
        case CART_PE_TOL: snprintf(props, sizeof props, "%d if < 1", t[i].props); break;
        case CART_PE_ORDER: snprintf(props, sizeof props, "%d if >= 1", t[i].props); break;
        case CART_PE_BSCALE: snprintf(props, sizeof props, "%d: b(0)", t[i].props); break;
        default: break;
        }
        if (t[i].cal_lo != t[i].lo || t[i].cal_hi != t[i].hi)
            snprintf(cal, sizeof cal, "[%.3g, %.3g]", t[i].cal_lo, t[i].cal_hi);
        printf("| %s | %s | %s | %s | %s | [%.3g, %.3g] | %s | %s |\n", t[i].key, type, props, t[i].unit,
               dflt, t[i].lo, t[i].hi, cal, t[i].doc);
    }
}

/* admissible values outside the calibrated ranges: one warning each, once, at set-up */
static void print_warnings(const cart_params *p)
{
    char buf[2048];
    if (!cart_params_warnings(p, buf, sizeof buf)) return;
    for (char *line = strtok(buf, "\n"); line; line = strtok(NULL, "\n"))
        fprintf(stderr, "matpoint: warning: %s\n", line);
}

int main(int argc, char **argv)
{
    if (argc < 2 || !strcmp(argv[1], "--help") || !strcmp(argv[1], "-h")) {
        usage(argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    if (!strcmp(argv[1], "--params")) {
        print_params();
        return 0;
    }
    if (!strcmp(argv[1], "--check-props")) {
        /* validate an Abaqus PROPS list (comma or space separated), as the UMAT would */
        double pr[64];
        int n = 0;
        char err[512];
        for (int i = 2; i < argc; i++) {
            char *s = argv[i], *e;
            while (*s) {
                while (*s == ',' || *s == ' ' || *s == '\n' || *s == '\t') s++;
                if (!*s) break;
                double v = strtod(s, &e);
                if (e == s || n == 64) {
                    fprintf(stderr, "matpoint: --check-props: not a number at '%s'\n", s);
                    return 2;
                }
                pr[n++] = v;
                s = e;
            }
        }
        cart_params p;
        if (cart_params_from_props(&p, pr, n, err, sizeof err)) {
            fprintf(stderr, "matpoint: %s\n", err);
            return 1;
        }
        print_warnings(&p);
        printf("PROPS ok: %d values; fibres %d, penalty %d, depth_comp %d, depth_b %d, sphere %s\n", n,
               p.fibres, p.penalty, p.depth_comp, p.depth_b,
               p.sphere == CART_SPHERE_DESIGN ? "design" : "meridian");
        return 0;
    }
    const char *ini = argv[1], *Fspec = NULL, *path = NULL, *out = NULL;
    double from = 1.0, to = 1.2;
    int steps = 20, axis = 3;
    char err[1024];
    ini_doc doc;
    if (ini_read(&doc, ini, err, sizeof err)) {
        fprintf(stderr, "matpoint: %s\n", err);
        return 2;
    }
    for (int i = 2; i < argc; i++) {
        const char *o = argv[i];
        const char *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (!strcmp(o, "--help")) {
            usage(stdout);
            return 0;
        }
        if (!v) {
            fprintf(stderr, "matpoint: %s needs a value\n", o);
            return 2;
        }
        i++;
        if (!strcmp(o, "--F")) Fspec = v;
        else if (!strcmp(o, "--path")) path = v;
        else if (!strcmp(o, "--out")) out = v;
        else if (!strcmp(o, "--from")) from = atof(v);
        else if (!strcmp(o, "--to")) to = atof(v);
        else if (!strcmp(o, "--steps")) steps = atoi(v);
        else if (!strcmp(o, "--axis")) axis = atoi(v);
        else if (!strcmp(o, "--set")) {
            const char *eq = strchr(v, '=');
            char key[128];
            if (!eq || eq == v || (size_t)(eq - v) >= sizeof key) {
                fprintf(stderr, "matpoint: --set needs key=value, got '%s'\n", v);
                return 2;
            }
            memcpy(key, v, (size_t)(eq - v));
            key[eq - v] = 0;
            if (ini_set(&doc, "material", key, eq + 1)) return 2;
        } else {
            fprintf(stderr, "matpoint: unknown option '%s' (see --help)\n", o);
            return 2;
        }
    }
    if (axis < 1 || axis > 3 || steps < 1 || !isfinite(from) || !isfinite(to)) {
        fprintf(stderr, "matpoint: --axis must be 1..3, --steps >= 1\n");
        return 2;
    }
    material m;
    static const char *const secs[] = {"material", NULL};
    if (!ini_has_section(&doc, "material")) {
        fprintf(stderr, "matpoint: %s: no [material] section\n", ini);
        return 2;
    }
    if (cart_params_from_ini_doc(&m.p, &doc, "material", err, sizeof err) ||
        ini_check_unused(&doc, secs, err, sizeof err)) {
        fprintf(stderr, "matpoint: %s\n", err);
        ini_free(&doc);
        return 2;
    }
    ini_free(&doc);
    print_warnings(&m.p);
    if (cart_plan_init(&m.plan, &m.p, m.p.xi, err, sizeof err)) {
        fprintf(stderr, "matpoint: %s\n", err);
        return 2;
    }
    if (!!Fspec == !!path) {
        fprintf(stderr, "matpoint: give exactly one of --F or --path (see --help)\n");
        return 2;
    }
    if (Fspec) return run_F(&m, Fspec);
    FILE *o = out ? fopen(out, "w") : stdout;
    if (!o) {
        fprintf(stderr, "matpoint: %s: cannot write: %s\n", out, strerror(errno));
        return 2;
    }
    int rc = run_path(&m, path, from, to, steps, axis - 1, o);
    if (out) fclose(o);
    return rc;
}
