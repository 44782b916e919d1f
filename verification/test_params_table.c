/* test_params_table.c: the parameter table (umat/params.c) is the one description of the
 * parameters.  Checked here: its bindings cover every field of cart_params exactly once (a field
 * added to the struct without a row fails), the PROPS slots 1..21 are all bound, every row
 * round-trips default -> PROPS -> params -> INI text -> params bit-identically, a value just
 * outside the admissible range is rejected naming the key (PROPS, struct and INI paths), and a
 * value outside the calibrated range but inside the admissible one is accepted with a warning
 * naming the key (also by matpoint). */
#include "cartumat.h"
#include "ini.h"
#include "params_ini.h"
#include "testlib.h"
#include <stdalign.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <sys/wait.h>
#include <unistd.h>

static const cart_param_info *T;
static int N;

static double *dbl(cart_params *p, const cart_param_info *t) { return (double *)(void *)((char *)p + t->offset); }
static int *intp(cart_params *p, const cart_param_info *t) { return (int *)(void *)((char *)p + t->offset); }

static size_t align_of(int type)
{
    return type == CART_PT_INT || type == CART_PT_BOOL || type == CART_PT_ENUM ? alignof(int)
                                                                               : alignof(double);
}

/* every byte of cart_params belongs to exactly one row, or is the padding the layout of the
 * rows in offset order forces (a new double anywhere, or an int outside a padding hole, fails) */
static void coverage(void)
{
    int order[64], n = 0;
    for (int i = 0; i < N; i++) {
        const cart_param_info *t = &T[i];
        if (t->type == CART_PT_SLOT) {
            CHECK(t->offset == 0 && t->size == 0 && t->enc == CART_PE_SWITCHES, "row %s: a slot row binds no field", t->key);
            continue;
        }
        size_t want = t->type == CART_PT_DOUBLE ? sizeof(double)
                      : t->type == CART_PT_VEC3 ? 3 * sizeof(double)
                      : t->type == CART_PT_BTABLE ? offsetof(cart_params, b_val) + sizeof(double) * CART_BTAB_MAX -
                                                        offsetof(cart_params, nb)
                                                  : sizeof(int);
        CHECK(t->size == want, "row %s: size %zu, its type needs %zu", t->key, t->size, want);
        CHECK(t->offset % align_of(t->type) == 0 && t->offset + t->size <= sizeof(cart_params),
              "row %s: offset %zu", t->key, t->offset);
        if (n < 64) order[n++] = i;
    }
    for (int a = 1; a < n; a++)   /* insertion sort by offset */
        for (int b = a; b > 0 && T[order[b]].offset < T[order[b - 1]].offset; b--) {
            int x = order[b];
            order[b] = order[b - 1];
            order[b - 1] = x;
        }
    size_t end = 0, covered = 0;
    for (int k = 0; k < n; k++) {
        const cart_param_info *t = &T[order[k]];
        size_t al = align_of(t->type), pad = (al - end % al) % al;
        CHECK(t->offset >= end, "rows %s and %s overlap", T[order[k - (k > 0)]].key, t->key);
        CHECK(t->offset <= end + pad, "bytes [%zu, %zu) before %s are bound by no row (a field without a row?)",
              end, t->offset, t->key);
        end = t->offset + t->size;
        covered += t->size;
    }
    size_t tail = (alignof(cart_params) - end % alignof(cart_params)) % alignof(cart_params);
    CHECK(end + tail == sizeof(cart_params), "bytes [%zu, %zu) at the end bound by no row", end, sizeof(cart_params));
    CHECK(covered > sizeof(cart_params) / 2, "covered %zu of %zu bytes", covered, sizeof(cart_params));
    /* a few bindings by name (the key is not always the field's name) */
    for (int i = 0; i < N; i++) {
        if (!strcmp(T[i].key, "M")) CHECK(T[i].offset == offsetof(cart_params, perm_M), "M binds perm_M");
        if (!strcmp(T[i].key, "K")) CHECK(T[i].offset == offsetof(cart_params, K), "K binds K");
        if (!strcmp(T[i].key, "b_table")) CHECK(T[i].offset == offsetof(cart_params, nb), "b_table binds nb, b_xi, b_val");
    }
}

/* PROPS slots 1..21 all bound; the switch bits distinct and summing to the slot's range */
static void props_layout(void)
{
    int bound[22] = {0}, bits = 0, slot_hi = -1;
    for (int i = 0; i < N; i++) {
        const cart_param_info *t = &T[i];
        CHECK((t->props == 0) == (t->enc == CART_PE_NONE), "row %s: PROPS index %d vs encoding %d", t->key, t->props, t->enc);
        if (t->props >= 1 && t->props <= 21) bound[t->props] = 1;
        if (t->type == CART_PT_VEC3 && t->props) bound[t->props + 1] = bound[t->props + 2] = 1;
        if (t->enc == CART_PE_BIT) {
            CHECK(t->bit > 0 && (t->bit & (t->bit - 1)) == 0 && !(bits & t->bit), "row %s: bit %d", t->key, t->bit);
            bits |= t->bit;
        }
        if (t->enc == CART_PE_SWITCHES) slot_hi = (int)t->hi;
    }
    for (int k = 1; k <= 21; k++) CHECK(bound[k], "PROPS(%d) is bound by no row", k);
    CHECK(bits == slot_hi && bits == 15, "switch bits %d, slot range %d", bits, slot_hi);
}

/* defaults: the table's def is the field's value; the packed slot's def is what the bits pack */
static void defaults(void)
{
    cart_params p;
    cart_params_default(&p);
    char err[512] = "", w[512];
    CHECK(cart_params_check(&p, err, sizeof err) == CART_OK, "defaults: %s", err);
    CHECK(cart_params_warnings(&p, w, sizeof w) == 0, "defaults warn: %s", w);
    double pr[21];
    CHECK(cart_params_to_props(&p, pr, err, sizeof err) == CART_OK, "defaults to PROPS: %s", err);
    for (int i = 0; i < N; i++) {
        const cart_param_info *t = &T[i];
        if (t->type == CART_PT_DOUBLE) CHECK(*dbl(&p, t) == t->def, "default of %s", t->key);
        else if (t->type == CART_PT_INT || t->type == CART_PT_BOOL || t->type == CART_PT_ENUM)
            CHECK(*intp(&p, t) == (int)t->def, "default of %s", t->key);
        else if (t->type == CART_PT_VEC3) CHECK(p.K[0] == t->def && p.K[1] == t->def && p.K[2] == t->def, "default K");
        else if (t->type == CART_PT_SLOT) CHECK(pr[t->props - 1] == t->def, "default of %s: %g vs packed %g", t->key, t->def, pr[t->props - 1]);
        CHECK(t->cal_lo >= t->lo && t->cal_hi <= t->hi && t->cal_lo <= t->cal_hi, "row %s: calibrated range inside the admissible", t->key);
        if (t->type == CART_PT_DOUBLE || t->type == CART_PT_INT)
            CHECK(t->def >= t->cal_lo && t->def <= t->cal_hi, "row %s: default outside its calibrated range", t->key);
    }
}

/* INI text of p, from the table (b with depth_b off, b_table with it on) */
static void to_ini(const cart_params *p0, char *buf, size_t len)
{
    cart_params p = *p0;
    size_t u = (size_t)snprintf(buf, len, "[material]\n");
    for (int i = 0; i < N && u < len; i++) {
        const cart_param_info *t = &T[i];
        char *o = buf + u;
        size_t l = len - u;
        if ((!strcmp(t->key, "b") && p.depth_b) || (t->type == CART_PT_BTABLE && !p.depth_b)) continue;
        switch (t->type) {
        case CART_PT_DOUBLE: u += (size_t)snprintf(o, l, "%s = %.17g\n", t->key, *dbl(&p, t)); break;
        case CART_PT_INT: u += (size_t)snprintf(o, l, "%s = %d\n", t->key, *intp(&p, t)); break;
        case CART_PT_BOOL: u += (size_t)snprintf(o, l, "%s = %s\n", t->key, *intp(&p, t) ? "on" : "off"); break;
        case CART_PT_ENUM: u += (size_t)snprintf(o, l, "%s = %s\n", t->key, t->words[*intp(&p, t) - t->word0]); break;
        case CART_PT_VEC3:
            u += (size_t)snprintf(o, l, "%s = %.17g %.17g %.17g\n", t->key, p.K[0], p.K[1], p.K[2]);
            break;
        case CART_PT_BTABLE:
            u += (size_t)snprintf(o, l, "%s =", t->key);
            for (int k = 0; k < p.nb && u < len; k++)
                u += (size_t)snprintf(buf + u, len - u, " %.17g:%.17g", p.b_xi[k], p.b_val[k]);
            if (u < len) u += (size_t)snprintf(buf + u, len - u, "\n");
            break;
        default: break;
        }
    }
}

static int from_ini(cart_params *p, const char *text, char *err, size_t errlen)
{
    ini_doc doc;
    if (ini_parse(&doc, "t.ini", text, err, errlen)) return -1;
    int rc = cart_params_from_ini_doc(p, &doc, "material", err, errlen);
    static const char *const secs[] = {"material", NULL};
    if (!rc && ini_check_unused(&doc, secs, err, errlen)) rc = -1;
    ini_free(&doc);
    return rc;
}

/* with depth_b on, b is unused (PROPS(12) carries b(0) of the table): not part of the state */
static int same(const cart_params *a, const cart_params *b)
{
    cart_params x = *a, y = *b;
    if (x.depth_b && y.depth_b) x.b = y.b = 0.0;
    return !memcmp(&x, &y, sizeof x);
}

/* a value of row t other than its default, admissible, calibrated and passing the checks */
static int variant(const cart_param_info *t, cart_params *p)
{
    cart_params_default(p);
    char err[512];
    switch (t->type) {
    case CART_PT_BOOL: *intp(p, t) = !*intp(p, t); break;
    case CART_PT_ENUM: *intp(p, t) = *intp(p, t) == t->word0 ? t->word0 + 1 : t->word0; break;
    case CART_PT_VEC3: p->K[0] = 0.3; p->K[1] = -0.2; p->K[2] = 1.0; break;
    case CART_PT_BTABLE:
        p->depth_b = 1;
        for (int k = 0; k < p->nb; k++) p->b_val[k] *= 0.5;
        break;
    case CART_PT_INT: *intp(p, t) = (int)t->def + (t->def + 1 <= t->hi ? 1 : -1); break;
    case CART_PT_DOUBLE: {
        double d = t->def, c[5] = {d * 1.25, d * 0.8, d + 0.1, d - 0.1, d + 1.0};
        for (int k = 0; k < 5; k++) {
            *dbl(p, t) = c[k];
            if (c[k] != d && c[k] >= t->cal_lo && c[k] <= t->cal_hi &&
                cart_params_check(p, err, sizeof err) == CART_OK)
                return 1;
        }
        return 0;
    }
    default: return 0;
    }
    if (t->type == CART_PT_BOOL && !strcmp(t->key, "depth_b")) p->b = p->b_val[0];
    return cart_params_check(p, err, sizeof err) == CART_OK;
}

static void round_trip(void)
{
    int rows = 0;
    for (int i = 0; i < N; i++) {
        const cart_param_info *t = &T[i];
        if (t->type == CART_PT_SLOT) continue;
        cart_params p, q, r;
        CHECK(variant(t, &p), "row %s: no admissible variant", t->key);
        char err[512] = "", text[4096];
        cart_params_default(&q);
        CHECK(!same(&p, &q) || (t->type == CART_PT_BOOL && !strcmp(t->key, "depth_b")), "row %s: variant is the default", t->key);
        q = p;
        if (t->props) {
            double pr[21];
            CHECK(cart_params_to_props(&p, pr, err, sizeof err) == CART_OK, "row %s to PROPS: %s", t->key, err);
            CHECK(cart_params_from_props(&q, pr, 21, err, sizeof err) == CART_OK, "row %s from PROPS: %s", t->key, err);
            CHECK(same(&p, &q), "row %s: PROPS round trip differs", t->key);
        }
        to_ini(&q, text, sizeof text);
        CHECK(from_ini(&r, text, err, sizeof err) == CART_OK, "row %s from INI: %s\n%s", t->key, err, text);
        CHECK(same(&p, &r), "row %s: INI round trip differs\n%s", t->key, text);
        rows++;
    }
    CHECK(rows == N - 1, "%d rows round-tripped", rows);
}

/* just outside the admissible range: rejected naming the key (struct, PROPS and INI) */
static void rejected(void)
{
    for (int i = 0; i < N; i++) {
        const cart_param_info *t = &T[i];
        if (t->type == CART_PT_SLOT) continue;
        for (int side = 0; side < 2; side++) {
            double bound = side ? t->hi : t->lo;
            if (isinf(bound)) continue;
            int integer = t->type != CART_PT_DOUBLE && t->type != CART_PT_VEC3 && t->type != CART_PT_BTABLE;
            double v = integer ? bound + (side ? 1 : -1) : nextafter(bound, side ? HUGE_VAL : -HUGE_VAL);
            cart_params p;
            cart_params_default(&p);
            if (t->type == CART_PT_DOUBLE) *dbl(&p, t) = v;
            else if (t->type == CART_PT_BTABLE) {
                p.depth_b = 1;
                p.b_val[2] = v;
            } else if (integer) *intp(&p, t) = (int)v;
            char err[512] = "", want[80];
            int rc = cart_params_check(&p, err, sizeof err);
            snprintf(want, sizeof want, "parameter %s", t->key);
            CHECK(rc == CART_E_PARAM && strstr(err, want), "%s = %.17g: rc %d, '%s'", t->key, v, rc, err);
            if (t->enc == CART_PE_PLAIN || (t->enc == CART_PE_TOL && side == 0)) {
                double pr[21];
                cart_params d;
                cart_params_default(&d);
                cart_params_to_props(&d, pr, err, sizeof err);
                pr[t->props - 1] = v;
                rc = cart_params_from_props(&p, pr, 21, err, sizeof err);
                snprintf(want, sizeof want, "%s (PROPS(%d))", t->key, t->props);
                CHECK(rc == CART_E_PARAM && strstr(err, want), "PROPS(%d) = %.17g: rc %d, '%s'", t->props, v, rc, err);
            }
            if (t->type == CART_PT_DOUBLE || t->type == CART_PT_INT) {
                char text[200];
                snprintf(text, sizeof text, "[material]\n%s = %.17g\n", t->key, v);
                rc = from_ini(&p, text, err, sizeof err);
                snprintf(want, sizeof want, "t.ini:2: %s: ", t->key);
                CHECK(rc != 0 && strstr(err, want), "INI %s = %.17g: '%s'", t->key, v, err);
            }
        }
    }
    /* the packed switches and the tolerance-or-order slot name their PROPS slot */
    cart_params p, d;
    double pr[21];
    char err[512];
    cart_params_default(&d);
    cart_params_to_props(&d, pr, err, sizeof err);
    pr[19] = 16;
    CHECK(cart_params_from_props(&p, pr, 21, err, sizeof err) == CART_E_PARAM && strstr(err, "switches (PROPS(20)) = 16") &&
              strstr(err, "1, 2, 4, 8"), "switches 16: '%s'", err);
    pr[19] = 1;
    pr[20] = 1e7 + 1;
    CHECK(cart_params_from_props(&p, pr, 21, err, sizeof err) == CART_E_PARAM && strstr(err, "sphere_tol (PROPS(21))") &&
              strstr(err, "sphere_order"), "order 1e7+1: '%s'", err);
    /* each switch bit decodes to its field */
    for (int i = 0; i < N; i++)
        if (T[i].enc == CART_PE_BIT) {
            pr[20] = 1e-6;
            pr[19] = T[i].bit;
            CHECK(cart_params_from_props(&p, pr, 21, err, sizeof err) == CART_OK && *intp(&p, &T[i]) == T[i].bit_on,
                  "bit %d alone: %s = %d (%s)", T[i].bit, T[i].key, *intp(&p, &T[i]), err);
        }
}

/* outside the calibrated range, inside the admissible: accepted, one warning naming the key */
static void calibrated(const char *argv0)
{
    int rows = 0;
    for (int i = 0; i < N; i++) {
        const cart_param_info *t = &T[i];
        if (t->cal_lo == t->lo && t->cal_hi == t->hi) continue;
        rows++;
        for (int side = 0; side < 3; side++) {
            double v = side == 0 ? t->cal_hi * (t->cal_hi > 0 ? 2.0 : 0.5)
                       : side == 1 ? t->cal_lo * (t->cal_lo > 0 ? 0.5 : 2.0)
                                   : t->cal_hi;   /* the bound itself is calibrated */
            cart_params p;
            cart_params_default(&p);
            if (t->type == CART_PT_BTABLE) {
                p.depth_b = 1;
                p.b_val[0] = v;
            } else {
                *dbl(&p, t) = v;
            }
            char err[512] = "", w[512] = "", want[80];
            CHECK(cart_params_check(&p, err, sizeof err) == CART_OK, "%s = %g inside admissible: %s", t->key, v, err);
            int n = cart_params_warnings(&p, w, sizeof w);
            snprintf(want, sizeof want, "parameter %s = %.17g is outside its calibrated range", t->key, v);
            if (side == 2) CHECK(n == 0, "%s = %g (calibrated bound) warns: '%s'", t->key, v, w);
            else CHECK(n == 1 && strstr(w, want), "%s = %g: %d warnings '%s'", t->key, v, n, w);
        }
    }
    CHECK(rows >= 4, "%d rows with a calibrated range", rows);
    /* an unused value does not warn: b with depth_b on */
    cart_params p;
    cart_params_default(&p);
    p.b = 200;
    char w[512];
    CHECK(cart_params_warnings(&p, w, sizeof w) == 1, "b = 200 warns");
    p.depth_b = 1;
    CHECK(cart_params_warnings(&p, w, sizeof w) == 0, "b = 200 with depth_b on (unused): '%s'", w);
    CHECK(cart_params_warnings(&p, NULL, 0) == 0, "NULL buffer");
    p.depth_b = 0;
    p.sphere_tol = 1e-12;
    CHECK(cart_params_warnings(&p, NULL, 0) == 2, "two warnings counted without a buffer");
    /* matpoint prints it once and runs */
    char path[32], buf[2048];
    int st = tl_matpoint(argv0, "[material]\nb = 80\n", "--F '1 0 0 0 1 0 0 0 1.05'", "2>&1 >/dev/null",
                         path, buf, sizeof buf);
    char *first = strstr(buf, "warning: parameter b = 80 ");
    CHECK(st != -1 && WIFEXITED(st) && WEXITSTATUS(st) == 0 && first && !strstr(first + 1, "warning:"),
          "matpoint with b = 80: status %d, stderr '%s'", st, buf);
    unlink(path);
}

int main(int argc, char **argv)
{
    (void)argc;
    T = cart_param_table(&N);
    coverage();
    props_layout();
    defaults();
    round_trip();
    rejected();
    calibrated(argv[0]);
    return tl_report("test_params_table");
}
