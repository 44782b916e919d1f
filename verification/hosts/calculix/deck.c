/* deck.c: the deck's cartilage material and affine fits of nodal fields (see deck.h). */
#include "deck.h"
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const char *param(const char *line, const char *key)
{
    const char *p = strstr(line, key);
    return p ? p + strlen(key) : NULL;
}

/* a card line upper-cased with every blank removed */
static void squeeze_upper(const char *line, char *up, size_t cap)
{
    size_t k = 0;
    for (const char *s = line; *s && k + 1 < cap; s++)
        if (!isspace((unsigned char)*s)) up[k++] = (char)toupper((unsigned char)*s);
    up[k] = 0;
}

int ccx_read_deck(const char *path, ccx_material *m, char *err, size_t errlen)
{
    FILE *fp = fopen(path, "r");
    if (!fp) {
        snprintf(err, errlen, "%s: cannot open", path);
        return 1;
    }
    char line[1024], up[1024], cur[96] = "";
    int lineno = 0, found = 0, want = 0, rc = 0;
    double *dst = NULL;     /* the PROPS being read: m->props or m->tprops */
    int *count = NULL;
    memset(m, 0, sizeof *m);
    while (!rc && fgets(line, sizeof line, fp)) {
        lineno++;
        if (!strncmp(line, "**", 2)) continue;
        squeeze_upper(line, up, sizeof up);
        if (up[0] == '*') {
            dst = NULL;
            const char *v;
            if (!strncmp(up, "*MATERIAL", 9) && (v = param(up, "NAME="))) {
                snprintf(cur, sizeof cur, "%.*s", (int)strcspn(v, ","), v);
            } else if (!strncmp(up, "*USERMATERIAL", 13)) {
                int thermal = strstr(up, "TYPE=THERMAL") != NULL;
                v = param(up, "CONSTANTS=");
                want = v ? atoi(v) : 0;
                if (thermal) {
                    if (want != 6 || strcmp(cur, m->name)) {
                        snprintf(err, errlen, "%s:%d: *USER MATERIAL, TYPE=THERMAL: %s", path,
                                 lineno, want != 6 ? "CONSTANTS must be 6 (our UMATHT)"
                                                   : "not in the cartilage material");
                        rc = 1;
                        break;
                    }
                    dst = m->tprops;
                    count = &m->ntprops;
                    continue;
                }
                if (found) {
                    snprintf(err, errlen, "%s:%d: *USER MATERIAL: more than one mechanical user "
                             "material (the comparison needs one)", path, lineno);
                    rc = 1;
                    break;
                }
                if (want != 21) {
                    snprintf(err, errlen, "%s:%d: CONSTANTS: %d, the cartilage UMAT takes 21",
                             path, lineno, want);
                    rc = 1;
                    break;
                }
                snprintf(m->name, sizeof m->name, "%s", cur);
                found = 1;
                dst = m->props;
                count = &m->nprops;
            }
            continue;
        }
        if (!dst) continue;
        /* data line: up to 8 values; value CONSTANTS + 1 would be a temperature */
        char *s = line;
        while (*s && *count < want) {
            while (*s == ' ' || *s == ',' || *s == '\t') s++;
            if (!*s || *s == '\n' || *s == '\r') break;
            char *end;
            double v = strtod(s, &end);
            if (end == s) {
                snprintf(err, errlen, "%s:%d: *USER MATERIAL: not a number: %.20s", path, lineno, s);
                rc = 1;
                break;
            }
            dst[(*count)++] = v;
            s = end;
        }
        if (*count == want) dst = NULL;
    }
    fclose(fp);
    if (rc) return rc;
    if (!found || m->nprops != 21) {
        snprintf(err, errlen, "%s: no *USER MATERIAL with 21 constants found (%d read)", path,
                 m->nprops);
        return 1;
    }
    if (m->ntprops && m->ntprops != 6) {
        snprintf(err, errlen, "%s: *USER MATERIAL, TYPE=THERMAL: %d of 6 constants read", path,
                 m->ntprops);
        return 1;
    }
    return 0;
}

const char *ccx_host_cmname(const char *name, const char **host)
{
    if (!strncmp(name, "ABAQUSNL", 8)) {
        *host = "ABAQUSNL";
        return name + 8;
    }
    if (!strncmp(name, "ABAQUS", 6)) {
        *host = "ABAQUS";
        return name + 6;
    }
    *host = "?";
    return name;
}

double ccx_fit_affine(int n, const double *X, const double *v, int stride, int nv, double *G,
                      double *c)
{
    /* normal equations of [X 1] a = v, solved by Gauss-Jordan with partial pivoting; the
     * coordinates are centred first so that the system stays well conditioned */
    double m[3] = {0, 0, 0};
    for (int k = 0; k < n; k++)
        for (int j = 0; j < 3; j++) m[j] += X[3 * k + j] / n;
    double A[16] = {0}, B[4][3] = {{0}};
    for (int k = 0; k < n; k++) {
        const double x[4] = {X[3 * k] - m[0], X[3 * k + 1] - m[1], X[3 * k + 2] - m[2], 1.0};
        for (int a = 0; a < 4; a++) {
            for (int b = 0; b < 4; b++) A[4 * a + b] += x[a] * x[b];
            for (int i = 0; i < nv; i++) B[a][i] += x[a] * v[(size_t)stride * k + i];
        }
    }
    for (int p = 0; p < 4; p++) {
        int piv = p;
        for (int r = p + 1; r < 4; r++)
            if (fabs(A[4 * r + p]) > fabs(A[4 * piv + p])) piv = r;
        for (int col = 0; col < 4; col++) {
            double t = A[4 * p + col];
            A[4 * p + col] = A[4 * piv + col];
            A[4 * piv + col] = t;
        }
        for (int i = 0; i < nv; i++) {
            double t = B[p][i];
            B[p][i] = B[piv][i];
            B[piv][i] = t;
        }
        double d = A[4 * p + p];
        for (int r = 0; r < 4; r++) {
            if (r == p) continue;
            double f = A[4 * r + p] / d;
            for (int col = 0; col < 4; col++) A[4 * r + col] -= f * A[4 * p + col];
            for (int i = 0; i < nv; i++) B[r][i] -= f * B[p][i];
        }
    }
    for (int i = 0; i < nv; i++) {
        double ci = B[3][i] / A[15];
        for (int j = 0; j < 3; j++) {
            G[3 * i + j] = B[j][i] / A[4 * j + j];
            ci -= G[3 * i + j] * m[j];
        }
        c[i] = ci;
    }
    double res = 0.0;
    for (int k = 0; k < n; k++)
        for (int i = 0; i < nv; i++) {
            double fit = c[i];
            for (int j = 0; j < 3; j++) fit += G[3 * i + j] * X[3 * k + j];
            res = fmax(res, fabs(fit - v[(size_t)stride * k + i]));
        }
    return res;
}

double ccx_fit_F(int n, const double *X, const double *u, int stride, double F[9])
{
    double G[9], c[3];
    double res = ccx_fit_affine(n, X, u, stride, 3, G, c);
    for (int k = 0; k < 9; k++) F[k] = G[k] + (k % 4 == 0);
    return res;
}

int ccx_uniform_plan(const char *tool, const char *deck, const ccx_material *m, int perm,
                     cart_params *p, cart_plan *plan)
{
    char err[512];
    cart_params tp;
    if (cart_params_from_props(p, m->props, 21, err, sizeof err) ||
        (perm && cart_umatht_props(&tp, m->tprops, 6, err, sizeof err))) {
        fprintf(stderr, "%s: %s: %s\n", tool, deck, err);
        return 2;
    }
    if (perm) cart_params_copy_perm(p, &tp);
    if (p->depth_comp || p->depth_b || (perm && p->depth_k)) {
        fprintf(stderr, "%s: %s: depth-dependent material; the homogeneous comparison needs a "
                "uniform one\n", tool, deck);
        return 2;
    }
    if (cart_plan_init(plan, p, 0.5, err, sizeof err)) {
        fprintf(stderr, "%s: %s: %s\n", tool, deck, err);
        return 2;
    }
    return 0;
}
