/* frd.c: reader for binary double-precision CalculiX .frd files (see frd.h).
 *
 * Layout (CalculiX 2.20 frd.c, frdheader.c, frdselect.c): text lines ending in '\n', and after
 * some of them binary records whose number the line announces:
 *   "    2C"  node block: count in columns 25-36, then count x (int id, 3 doubles X)
 *   "    3C"  element block: count in columns 25-36, then count x (int id, type, group,
 *            material, nodes...), the node count given by the frd element type
 *   "    1PSTEP"  columns 25-36 load case, 37-48 increment, 49-60 step
 *   "  100CL" result block: node count in columns 25-36, format in column 75 ('3' = double);
 *            then a " -4  NAME" line and one " -5" line per component ("ALL" entries hold no
 *            data); then count x (int id, ncomp doubles)
 *   "9999"    end of file
 * Every record is checked against the announced counts, so a file of another format fails with
 * a message instead of yielding garbage. */
#include "frd.h"
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const unsigned char *b;
    size_t n, pos;
} cursor;

static int fail(char *err, size_t errlen, const char *path, size_t pos, const char *msg)
{
    snprintf(err, errlen, "%s: offset %zu: %s", path, pos, msg);
    return 1;
}

/* next text line into line (without '\n'); 0 at end of data */
static int next_line(cursor *c, char *line, size_t cap)
{
    if (c->pos >= c->n) return 0;
    size_t k = 0;
    while (c->pos < c->n && c->b[c->pos] != '\n') {
        if (k + 1 < cap) line[k++] = (char)c->b[c->pos];
        c->pos++;
    }
    if (c->pos < c->n) c->pos++;
    line[k] = 0;
    return 1;
}

static long field_int(const char *line, int col0, int width)
{
    char buf[32];
    size_t len = strlen(line);
    if ((size_t)col0 >= len) return -1;
    snprintf(buf, sizeof buf, "%.*s", width, line + col0);
    char *end;
    long v = strtol(buf, &end, 10);
    return end == buf ? -1 : v;
}

static int take(cursor *c, void *dst, size_t size)
{
    if (c->pos + size > c->n) return 1;
    memcpy(dst, c->b + c->pos, size);
    c->pos += size;
    return 0;
}

/* nodes per element of each frd element type (1 he8 ... 12 be3) */
static int frd_type_nodes(int type)
{
    static const int n[13] = {0, 8, 6, 4, 20, 15, 10, 3, 6, 4, 8, 2, 3};
    return type >= 1 && type <= 12 ? n[type] : -1;
}

int frd_node_index(const frd_file *f, int id)
{
    for (int k = 0; k < f->nnode; k++)
        if (f->id[k] == id) return k;
    return -1;
}

void frd_free(frd_file *f)
{
    for (int i = 0; i < f->nblock; i++) free(f->block[i].val);
    free(f->block);
    free(f->id);
    free(f->X);
    memset(f, 0, sizeof *f);
}

static int read_results(cursor *c, frd_file *f, const char *line, int step, int inc,
                        const char *path, char *err, size_t errlen)
{
    long count = field_int(line, 24, 12);
    size_t len = strlen(line);
    if (len < 75 || line[74] != '3')
        return fail(err, errlen, path, c->pos,
                    "result block not in binary double format (use *NODE FILE, DOUBLE)");
    char l4[256], l5[256];
    if (!next_line(c, l4, sizeof l4) || strncmp(l4, " -4", 3))
        return fail(err, errlen, path, c->pos, "expected a ' -4' line after 100CL");
    frd_block blk;
    memset(&blk, 0, sizeof blk);
    sscanf(l4 + 3, "%8s", blk.name);
    long ndecl = field_int(l4, 13, 5);
    blk.step = step;
    blk.inc = inc;
    blk.time = strtod(line + 12, NULL);
    int ncomp = 0;
    for (long k = 0; k < ndecl; k++) {
        if (!next_line(c, l5, sizeof l5) || strncmp(l5, " -5", 3))
            return fail(err, errlen, path, c->pos, "expected a ' -5' component line");
        char cname[16] = "";
        sscanf(l5 + 3, "%15s", cname);
        if (strcmp(cname, "ALL")) ncomp++;
    }
    /* CalculiX may add nodes of its own (expanded or collapsed elements) and then writes
     * some blocks for the deck's nodes only: nodes without a value get NAN */
    if (count < 1 || count > f->nnode || ncomp <= 0)
        return fail(err, errlen, path, c->pos, "result block does not match the node block");
    blk.ncomp = ncomp;
    blk.nval = (int)count;
    blk.val = malloc(sizeof(double) * (size_t)ncomp * (size_t)f->nnode);
    if (!blk.val) return fail(err, errlen, path, c->pos, "out of memory");
    for (size_t k = 0; k < (size_t)ncomp * (size_t)f->nnode; k++) blk.val[k] = NAN;
    for (long k = 0; k < count; k++) {
        int id;
        double v[64];
        if (ncomp > 64 || take(c, &id, sizeof id) || take(c, v, sizeof(double) * (size_t)ncomp)) {
            free(blk.val);
            return fail(err, errlen, path, c->pos, "truncated result block");
        }
        int idx = frd_node_index(f, id);
        if (idx < 0) {
            free(blk.val);
            return fail(err, errlen, path, c->pos, "result for an unknown node");
        }
        memcpy(blk.val + (size_t)ncomp * (size_t)idx, v, sizeof(double) * (size_t)ncomp);
    }
    frd_block *nb = realloc(f->block, sizeof *nb * (size_t)(f->nblock + 1));
    if (!nb) {
        free(blk.val);
        return fail(err, errlen, path, c->pos, "out of memory");
    }
    f->block = nb;
    f->block[f->nblock++] = blk;
    return 0;
}

static int frd_parse(const char *path, frd_file *f, char *err, size_t errlen, int partial)
{
    memset(f, 0, sizeof *f);
    FILE *fp = fopen(path, "rb");
    if (!fp) {
        snprintf(err, errlen, "%s: cannot open", path);
        return 1;
    }
    size_t cap = 1 << 16, n = 0;
    unsigned char *buf = malloc(cap);
    size_t got;
    while (buf && (got = fread(buf + n, 1, cap - n, fp)) > 0) {
        n += got;
        if (n == cap) {
            unsigned char *nb = realloc(buf, cap *= 2);
            if (!nb) { free(buf); buf = NULL; }
            else buf = nb;
        }
    }
    fclose(fp);
    if (!buf) {
        snprintf(err, errlen, "%s: out of memory", path);
        return 1;
    }
    cursor c = {buf, n, 0};
    char line[512];
    int step = 0, inc = 0, rc = 0, ended = 0;
    while (!rc && next_line(&c, line, sizeof line)) {
        if (!strncmp(line, "    2C", 6)) {
            long count = field_int(line, 24, 12);
            if (count <= 0) { rc = fail(err, errlen, path, c.pos, "bad node count"); break; }
            f->nnode = (int)count;
            f->id = malloc(sizeof(int) * (size_t)count);
            f->X = malloc(sizeof(double) * 3 * (size_t)count);
            if (!f->id || !f->X) { rc = fail(err, errlen, path, c.pos, "out of memory"); break; }
            for (long k = 0; k < count && !rc; k++)
                if (take(&c, &f->id[k], sizeof(int)) || take(&c, &f->X[3 * k], 3 * sizeof(double)))
                    rc = fail(err, errlen, path, c.pos, "truncated node block");
        } else if (!strncmp(line, "    3C", 6)) {
            long count = field_int(line, 24, 12);
            for (long k = 0; k < count && !rc; k++) {
                int hdr[4], nodes[20];
                if (take(&c, hdr, sizeof hdr)) { rc = fail(err, errlen, path, c.pos, "truncated element block"); break; }
                int nn = frd_type_nodes(hdr[1]);
                if (nn < 0) { rc = fail(err, errlen, path, c.pos, "unknown element type"); break; }
                if (take(&c, nodes, sizeof(int) * (size_t)nn))
                    rc = fail(err, errlen, path, c.pos, "truncated element block");
            }
        } else if (!strncmp(line, "    1PSTEP", 10)) {
            inc = (int)field_int(line, 36, 12);
            step = (int)field_int(line, 48, 12);
        } else if (!strncmp(line, "  100C", 6)) {
            if (!f->nnode) { rc = fail(err, errlen, path, c.pos, "results before the node block"); break; }
            rc = read_results(&c, f, line, step, inc, path, err, errlen);
        } else if (!strncmp(line + strspn(line, " "), "9999", 4)) {
            ended = 1;
            break;
        }
    }
    free(buf);
    if (!rc && !f->nnode) rc = fail(err, errlen, path, c.pos, "no node block");
    if (!rc && !ended) rc = fail(err, errlen, path, c.pos, "no end marker 9999 (run incomplete?)");
    f->complete = !rc;
    if (rc && partial && f->nnode && f->id && f->X) return 0;   /* keep the complete blocks */
    if (rc) frd_free(f);
    return rc;
}

int frd_read(const char *path, frd_file *f, char *err, size_t errlen)
{
    return frd_parse(path, f, err, errlen, 0);
}

int frd_read_partial(const char *path, frd_file *f, char *err, size_t errlen)
{
    return frd_parse(path, f, err, errlen, 1);
}

const frd_block *frd_find_block(const frd_file *f, const char *name, int step, int inc)
{
    for (int i = 0; i < f->nblock; i++)
        if (f->block[i].step == step && f->block[i].inc == inc && !strcmp(f->block[i].name, name))
            return &f->block[i];
    return NULL;
}

void frd_bbox(const frd_file *f, double lo[3], double hi[3])
{
    for (int a = 0; a < 3; a++) {
        lo[a] = HUGE_VAL;
        hi[a] = -HUGE_VAL;
    }
    for (int k = 0; k < f->nnode; k++)
        for (int a = 0; a < 3; a++) {
            lo[a] = fmin(lo[a], f->X[3 * k + a]);
            hi[a] = fmax(hi[a], f->X[3 * k + a]);
        }
}

double frd_face_sum(const frd_file *f, const frd_block *b, int a, double xa, int comp)
{
    double sum = 0.0;
    for (int k = 0; k < f->nnode; k++)
        if (fabs(f->X[3 * k + a] - xa) <= 1e-12 * (1 + fabs(xa)))
            sum += b->val[(size_t)b->ncomp * k + comp];
    return sum;
}
