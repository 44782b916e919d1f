/* ini.c: see ini.h. */
#include "ini.h"
#include <ctype.h>
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

static char *dupn(const char *s, size_t n)
{
    char *d = malloc(n + 1);
    if (d) {
        memcpy(d, s, n);
        d[n] = 0;
    }
    return d;
}

static void trim(const char **b, const char **e)
{
    while (*b < *e && isspace((unsigned char)**b)) (*b)++;
    while (*e > *b && isspace((unsigned char)(*e)[-1])) (*e)--;
}

void ini_sanitize(char *s)
{
    /* printable ASCII only: a control character from the input (an escape sequence, a
     * carriage return) must not reach a terminal or a log through a message */
    for (; s && *s; s++)
        if ((unsigned char)*s < 0x20 || (unsigned char)*s > 0x7e) *s = '?';
}

static void verror(const ini_doc *doc, const ini_kv *kv, const char *section, const char *key,
                   char *err, size_t errlen, const char *fmt, va_list ap)
{
    if (!err || !errlen) return;
    int k;
    if (kv && kv->line == 0)
        k = snprintf(err, errlen, "command line (--set): %s: ", kv->key);
    else if (kv && kv->line < 0)   /* INI_LINE_HOST: a default the host program supplied */
        k = snprintf(err, errlen, "%s: [%s] %s (host default): ", doc->path,
                     kv->section ? kv->section : "", kv->key);
    else if (kv)
        k = snprintf(err, errlen, "%s:%d: %s: ", doc->path, kv->line, kv->key);
    else if (key && *key)
        k = snprintf(err, errlen, "%s: [%s] %s: ", doc->path, section ? section : "", key);
    else
        k = snprintf(err, errlen, "%s: [%s]: ", doc->path, section ? section : "");
    if (k >= 0 && (size_t)k < errlen) vsnprintf(err + k, errlen - (size_t)k, fmt, ap);
    ini_sanitize(err);
}

void ini_error(const ini_doc *doc, const ini_kv *kv, char *err, size_t errlen, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    verror(doc, kv, kv ? kv->section : "", kv ? kv->key : NULL, err, errlen, fmt, ap);
    va_end(ap);
}

void ini_error_key(ini_doc *doc, const char *section, const char *key, char *err, size_t errlen,
                   const char *fmt, ...)
{
    ini_kv *kv = key ? ini_find(doc, section, key) : NULL;
    va_list ap;
    va_start(ap, fmt);
    verror(doc, kv, section, key, err, errlen, fmt, ap);
    va_end(ap);
}

/* a syntax error: "file:line: TOKEN: message", TOKEN the first word of the line (what a reader
 * looks for in the file), printable characters only */
static void syntax_error(char *err, size_t errlen, const char *path, int line, const char *b,
                         const char *e, const char *msg)
{
    const char *t = b;
    while (t < e && !isspace((unsigned char)*t) && t - b < 40) t++;
    snprintf(err, errlen, "%s:%d: %.*s: %s", path, line, (int)(t - b), b, msg);
    ini_sanitize(err);
}

static int add(ini_doc *doc, const char *sec, const char *kb, const char *ke, const char *vb,
               const char *ve, int line)
{
    if (doc->n == doc->cap) {
        int cap = doc->cap ? 2 * doc->cap : 32;
        ini_kv *kv = realloc(doc->kv, (size_t)cap * sizeof *kv);
        if (!kv) return -1;
        doc->kv = kv;
        doc->cap = cap;
    }
    ini_kv *e = &doc->kv[doc->n];
    e->section = dupn(sec, strlen(sec));
    e->key = dupn(kb, (size_t)(ke - kb));
    e->value = dupn(vb, (size_t)(ve - vb));
    e->line = line;
    e->used = 0;
    if (!e->section || !e->key || !e->value) return -1;
    doc->n++;
    return 0;
}

static int parse_lines(ini_doc *doc, const char *path, const char *text, char *err, size_t errlen)
{
    char sec[128] = "";
    int line = 0;
    const char *p = text;
    while (*p) {
        const char *eol = strchr(p, '\n');
        if (!eol) eol = p + strlen(p);
        line++;
        const char *b = p, *e = eol;
        /* strip comments: '#'/';' at line start or after white space */
        for (const char *c = b; c < e; c++)
            if ((*c == '#' || *c == ';') && (c == b || isspace((unsigned char)c[-1]))) {
                e = c;
                break;
            }
        trim(&b, &e);
        if (b < e) {
            if (*b == '[') {
                if (e[-1] != ']' || e - b < 3) {
                    syntax_error(err, errlen, path, line, b, e,
                                 "malformed section header (expected '[name]')");
                    return -1;
                }
                const char *sb = b + 1, *se = e - 1;
                trim(&sb, &se);
                if ((size_t)(se - sb) >= sizeof sec) {
                    syntax_error(err, errlen, path, line, b, e, "section name too long");
                    return -1;
                }
                memcpy(sec, sb, (size_t)(se - sb));
                sec[se - sb] = 0;
            } else {
                const char *eq = memchr(b, '=', (size_t)(e - b));
                if (!eq) {
                    syntax_error(err, errlen, path, line, b, e, "expected 'key = value'");
                    return -1;
                }
                const char *kb = b, *ke = eq, *vb = eq + 1, *ve = e;
                trim(&kb, &ke);
                trim(&vb, &ve);
                if (kb == ke) {
                    syntax_error(err, errlen, path, line, b, e, "missing key before '='");
                    return -1;
                }
                for (int i = 0; i < doc->n; i++)
                    if (!strcmp(doc->kv[i].section, sec) &&
                        strlen(doc->kv[i].key) == (size_t)(ke - kb) &&
                        !strncmp(doc->kv[i].key, kb, (size_t)(ke - kb))) {
                        snprintf(err, errlen, "%s:%d: %.*s: duplicate key (first at line %d)",
                                 path, line, (int)(ke - kb), kb, doc->kv[i].line);
                        ini_sanitize(err);
                        return -1;
                    }
                if (vb == ve) {
                    snprintf(err, errlen, "%s:%d: %.*s: missing value", path, line,
                             (int)(ke - kb), kb);
                    ini_sanitize(err);
                    return -1;
                }
                if (add(doc, sec, kb, ke, vb, ve, line)) {
                    snprintf(err, errlen, "%s:%d: %.*s: out of memory", path, line,
                             (int)(ke - kb), kb);
                    ini_sanitize(err);
                    return -1;
                }
            }
        }
        p = *eol ? eol + 1 : eol;
    }
    return 0;
}

int ini_parse(ini_doc *doc, const char *path, const char *text, char *err, size_t errlen)
{
    memset(doc, 0, sizeof *doc);
    snprintf(doc->path, sizeof doc->path, "%s", path);
    if (parse_lines(doc, path, text, err, errlen)) {
        ini_free(doc);   /* a failed parse leaves nothing to free */
        return -1;
    }
    return 0;
}

int ini_read(ini_doc *doc, const char *path, char *err, size_t errlen)
{
    memset(doc, 0, sizeof *doc);
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, errlen, "%s: cannot open: %s", path, strerror(errno));
        ini_sanitize(err);
        return -1;
    }
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    size_t k;
    while (buf && (k = fread(buf + n, 1, cap - n - 1, f)) > 0) {
        n += k;
        if (n + 1 >= cap) {
            char *nb = realloc(buf, cap *= 2);
            if (!nb) {
                free(buf);
                buf = NULL;
            } else buf = nb;
        }
    }
    fclose(f);
    if (!buf) {
        snprintf(err, errlen, "%s: out of memory", path);
        ini_sanitize(err);
        return -1;
    }
    buf[n] = 0;
    if (memchr(buf, 0, n)) {
        free(buf);
        snprintf(err, errlen, "%s: not a text file (NUL byte)", path);
        ini_sanitize(err);
        return -1;
    }
    int rc = ini_parse(doc, path, buf, err, errlen);
    free(buf);
    return rc;
}

void ini_free(ini_doc *doc)
{
    for (int i = 0; i < doc->n; i++) {
        free(doc->kv[i].section);
        free(doc->kv[i].key);
        free(doc->kv[i].value);
    }
    free(doc->kv);
    doc->kv = NULL;
    doc->n = doc->cap = 0;
}

ini_kv *ini_find(ini_doc *doc, const char *section, const char *key)
{
    for (int i = 0; i < doc->n; i++)
        if (!strcmp(doc->kv[i].section, section) && !strcmp(doc->kv[i].key, key)) {
            doc->kv[i].used = 1;
            return &doc->kv[i];
        }
    return NULL;
}

static int parse_num(const char *s, const char **end, double *v)
{
    errno = 0;
    char *e;
    double x = strtod(s, &e);
    if (e == s || errno == ERANGE || !isfinite(x)) return -1;
    *v = x;
    *end = e;
    return 0;
}

int ini_double_list(ini_doc *doc, const char *section, const char *key, double *v, int nmax,
                    int *n, char *err, size_t errlen)
{
    ini_kv *kv = ini_find(doc, section, key);
    if (!kv) return 0;
    const char *s = kv->value;
    int k = 0;
    while (*s) {
        while (*s && (isspace((unsigned char)*s) || *s == ',')) s++;
        if (!*s) break;
        double x;
        const char *e;
        if (parse_num(s, &e, &x) || (*e && !isspace((unsigned char)*e) && *e != ',')) {
            ini_error(doc, kv, err, errlen, "expected a number, got '%s'", kv->value);
            return -1;
        }
        if (k == nmax) {
            ini_error(doc, kv, err, errlen, "at most %d numbers expected, got '%s'", nmax, kv->value);
            return -1;
        }
        v[k++] = x;
        s = e;
    }
    if (k == 0) {
        ini_error(doc, kv, err, errlen, "expected a number, got '%s'", kv->value);
        return -1;
    }
    *n = k;
    return 1;
}

int ini_doubles(ini_doc *doc, const char *section, const char *key, double *v, int n, char *err,
                size_t errlen)
{
    double tmp[64];
    int got = 0;
    if (n > 64) return -1;
    int rc = ini_double_list(doc, section, key, tmp, 64, &got, err, errlen);
    if (rc <= 0) return rc;
    if (got != n) {
        ini_error(doc, ini_find(doc, section, key), err, errlen, "expected %d number%s, got %d",
                  n, n == 1 ? "" : "s", got);
        return -1;
    }
    memcpy(v, tmp, (size_t)n * sizeof *v);
    return 1;
}

int ini_double(ini_doc *doc, const char *section, const char *key, double *v, char *err, size_t errlen)
{
    return ini_doubles(doc, section, key, v, 1, err, errlen);
}

int ini_int(ini_doc *doc, const char *section, const char *key, int *v, char *err, size_t errlen)
{
    double x;
    int rc = ini_double(doc, section, key, &x, err, errlen);
    if (rc <= 0) return rc;
    if (x != floor(x) || fabs(x) > 2e9) {
        ini_error(doc, ini_find(doc, section, key), err, errlen, "expected an integer, got '%s'",
                  ini_find(doc, section, key)->value);
        return -1;
    }
    *v = (int)x;
    return 1;
}

int ini_word(ini_doc *doc, const char *section, const char *key, const char *const *words,
             int *idx, char *err, size_t errlen)
{
    ini_kv *kv = ini_find(doc, section, key);
    if (!kv) return 0;
    for (int i = 0; words[i]; i++)
        if (!strcasecmp(kv->value, words[i])) {
            *idx = i;
            return 1;
        }
    char list[256] = "";
    for (int i = 0; words[i]; i++) {
        strncat(list, i ? ", " : "", sizeof list - strlen(list) - 1);
        strncat(list, words[i], sizeof list - strlen(list) - 1);
    }
    ini_error(doc, kv, err, errlen, "expected one of {%s}, got '%s'", list, kv->value);
    return -1;
}

int ini_bool(ini_doc *doc, const char *section, const char *key, int *v, char *err, size_t errlen)
{
    static const char *const w[] = {"off", "on", "0", "1", "no", "yes", "false", "true", NULL};
    int i;
    int rc = ini_word(doc, section, key, w, &i, err, errlen);
    if (rc == 1) *v = i % 2;
    return rc;
}

int ini_string(ini_doc *doc, const char *section, const char *key, char *out, size_t outlen,
               char *err, size_t errlen)
{
    ini_kv *kv = ini_find(doc, section, key);
    if (!kv) return 0;
    if (strlen(kv->value) >= outlen) {
        ini_error(doc, kv, err, errlen, "value too long (at most %zu characters)", outlen - 1);
        return -1;
    }
    strcpy(out, kv->value);
    return 1;
}

int ini_has_section(const ini_doc *doc, const char *section)
{
    for (int i = 0; i < doc->n; i++)
        if (!strcmp(doc->kv[i].section, section)) return 1;
    return 0;
}

int ini_check_unused(const ini_doc *doc, const char *const *sections, char *err, size_t errlen)
{
    for (int i = 0; i < doc->n; i++) {
        const ini_kv *kv = &doc->kv[i];
        int known = sections == NULL;
        for (int s = 0; sections && sections[s]; s++)
            if (!strcmp(sections[s], kv->section)) known = 1;
        if (!known) {
            ini_error(doc, kv, err, errlen, "unknown section [%s]", kv->section);
            return -1;
        }
        if (!kv->used) {
            ini_error(doc, kv, err, errlen, "unknown key in [%s]", kv->section);
            return -1;
        }
    }
    return 0;
}

int ini_set(ini_doc *doc, const char *section, const char *key, const char *value)
{
    for (int i = 0; i < doc->n; i++)
        if (!strcmp(doc->kv[i].section, section) && !strcmp(doc->kv[i].key, key)) {
            char *v = dupn(value, strlen(value));
            if (!v) return -1;
            free(doc->kv[i].value);
            doc->kv[i].value = v;
            doc->kv[i].line = 0;
            return 0;
        }
    return add(doc, section, key, key + strlen(key), value, value + strlen(value), 0);
}
