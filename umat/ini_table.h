/* ini_table.h: table-driven reading of INI sections into a caller's struct, on ini.h.  One row
 * per key: its section, type, the field it fills (offsetof in the caller's struct) and its
 * default; optionally a range the key must lie in.  The project's scene readers
 * (reference_fe/scene.c, remodel/scene.c) describe their keys with it, and the material reader
 * (params_ini.c) reads each row of the parameter table through ini_field.  It lives beside ini.c
 * because it is a layer on ini_doc and nothing else (no material internals): a program that
 * can read INI files can use it; in libcartumat.a its names are local like ini.h's. */
#ifndef CART_INI_TABLE_H
#define CART_INI_TABLE_H
#include "ini.h"
#include <stddef.h>

enum ini_type {
    INI_DOUBLE = 0,   /* double; stored = value read * scale (scale 0: 1) */
    INI_INT = 1,      /* int */
    INI_BOOL = 2,     /* int 0/1 from on/off */
    INI_WORD = 3,     /* int word0 + index of one of the NULL-terminated words */
    INI_STRING = 4,   /* char[size] */
    INI_LIST = 5      /* double[size] of 1..size numbers; the count goes to the int at count_at */
};
enum ini_check {
    INI_ANY = 0,      /* no range check */
    INI_WITHIN = 1,   /* "V is outside [lo, hi]: what" */
    INI_POSITIVE = 2  /* "must be a positive number, got V", then INI_WITHIN */
};

typedef struct ini_row {
    const char *section, *key;
    int type;                 /* enum ini_type */
    size_t offset;            /* offsetof(caller's struct, field) */
    double def;               /* default of DOUBLE (stored units), INT, BOOL, WORD */
    const char *sdef;         /* STRING: default (NULL: "") */
    const double *ldef;       /* LIST: default values (nldef of them) */
    int nldef;
    size_t size;              /* STRING: capacity; LIST: the most numbers */
    size_t count_at;          /* LIST: offsetof the int count */
    double scale;             /* DOUBLE: factor from the file's unit to the stored one */
    const char *const *words; /* WORD */
    int word0;
    int check;                /* enum ini_check, applied by ini_table_check */
    double lo, hi;
    const char *what;         /* appended to a range message (unit, meaning); may be NULL */
} ini_row;

/* One key of a section into f by type (not LIST): 1 found, 0 absent (f untouched), -1 malformed
 * (message in err).  size: STRING capacity; words, word0: WORD. */
int ini_field(ini_doc *doc, const char *section, const char *key, int type, void *f, size_t size,
              const char *const *words, int word0, char *err, size_t errlen);
/* The defaults of every row into obj (other fields untouched). */
void ini_table_defaults(const ini_row *rows, int n, void *obj);
/* Every row of `section` (NULL: all rows) from doc into obj, in row order; 0, or -1 with the
 * first malformed value's "file:line: key: message". */
int ini_table_read(const ini_row *rows, int n, const char *section, ini_doc *doc, void *obj,
                   char *err, size_t errlen);
/* The range checks of the rows of `section` (NULL: all), in row order; 0 or -1 with
 * "file:line: key: message" (a default: "file: [section] key: message"). */
int ini_table_check(const ini_row *rows, int n, const char *section, ini_doc *doc, const void *obj,
                    char *err, size_t errlen);
#endif
