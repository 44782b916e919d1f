/* ini_table.c: table-driven INI sections (ini_table.h). */
#include "ini_table.h"
#include <math.h>
#include <stdio.h>
#include <string.h>

int ini_field(ini_doc *doc, const char *section, const char *key, int type, void *f, size_t size,
              const char *const *words, int word0, char *err, size_t errlen)
{
    switch (type) {
    case INI_DOUBLE: return ini_double(doc, section, key, (double *)f, err, errlen);
    case INI_INT: return ini_int(doc, section, key, (int *)f, err, errlen);
    case INI_BOOL: return ini_bool(doc, section, key, (int *)f, err, errlen);
    case INI_STRING: return ini_string(doc, section, key, (char *)f, size, err, errlen);
    case INI_WORD: {
        int idx, rc = ini_word(doc, section, key, words, &idx, err, errlen);
        if (rc == 1) *(int *)f = word0 + idx;
        return rc;
    }
    default: return 0;
    }
}

static void *field_at(void *obj, size_t offset) { return (char *)obj + offset; }

void ini_table_defaults(const ini_row *rows, int n, void *obj)
{
    for (int i = 0; i < n; i++) {
        const ini_row *r = &rows[i];
        void *f = field_at(obj, r->offset);
        switch (r->type) {
        case INI_DOUBLE: *(double *)f = r->def; break;
        case INI_INT:
        case INI_BOOL:
        case INI_WORD: *(int *)f = (int)r->def; break;
        case INI_STRING:
            if (r->size) snprintf((char *)f, r->size, "%s", r->sdef ? r->sdef : "");
            break;
        case INI_LIST:
            for (int k = 0; k < r->nldef && (size_t)k < r->size; k++) ((double *)f)[k] = r->ldef[k];
            *(int *)field_at(obj, r->count_at) = r->nldef;
            break;
        default: break;
        }
    }
}

int ini_table_read(const ini_row *rows, int n, const char *section, ini_doc *doc, void *obj,
                   char *err, size_t errlen)
{
    for (int i = 0; i < n; i++) {
        const ini_row *r = &rows[i];
        if (section && strcmp(section, r->section)) continue;
        void *f = field_at(obj, r->offset);
        int rc;
        if (r->type == INI_LIST) {
            rc = ini_double_list(doc, r->section, r->key, (double *)f, (int)r->size,
                                 (int *)field_at(obj, r->count_at), err, errlen);
        } else if (r->type == INI_DOUBLE && r->scale != 0.0) {
            double v;
            rc = ini_double(doc, r->section, r->key, &v, err, errlen);
            if (rc == 1) *(double *)f = v * r->scale;
        } else {
            rc = ini_field(doc, r->section, r->key, r->type, f, r->size, r->words, r->word0, err,
                           errlen);
        }
        if (rc < 0) return -1;
    }
    return 0;
}

int ini_table_check(const ini_row *rows, int n, const char *section, ini_doc *doc, const void *obj,
                    char *err, size_t errlen)
{
    for (int i = 0; i < n; i++) {
        const ini_row *r = &rows[i];
        if (!r->check || (section && strcmp(section, r->section))) continue;
        const void *f = (const char *)obj + r->offset;
        double v = r->type == INI_DOUBLE ? *(const double *)f : (double)*(const int *)f;
        if (r->check == INI_POSITIVE && !(v > 0.0 && isfinite(v))) {
            ini_error_key(doc, r->section, r->key, err, errlen, "must be a positive number, got %g", v);
            return -1;
        }
        if (!(v >= r->lo && v <= r->hi)) {
            ini_error_key(doc, r->section, r->key, err, errlen, "%g is outside [%g, %g]%s%s", v, r->lo,
                          r->hi, r->what ? ": " : "", r->what ? r->what : "");
            return -1;
        }
    }
    return 0;
}
