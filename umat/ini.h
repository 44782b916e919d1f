/* ini.h: a small INI reader shared by every program and by the material parameters.
 * Syntax: "[section]", "key = value", comments start with '#' or ';' (whole line, or after
 * white space).  Every error is reported once as "file:line: key: message". */
#ifndef CART_INI_H
#define CART_INI_H
#include <stddef.h>

#define INI_LINE_HOST (-1)

typedef struct ini_kv {
    char *section, *key, *value;
    int line;         /* 1-based; 0 = set on the command line (--set); INI_LINE_HOST = a host default */
    int used;
} ini_kv;

typedef struct ini_doc {
    char path[512];
    ini_kv *kv;
    int n, cap;
} ini_doc;

/* 0 on success; -1 with a message (unreadable file, syntax error, duplicate key). */
int ini_read(ini_doc *doc, const char *path, char *err, size_t errlen);
/* the same from a string (path is only used in messages) */
int ini_parse(ini_doc *doc, const char *path, const char *text, char *err, size_t errlen);
void ini_free(ini_doc *doc);
/* Replace or add a value (command-line overrides); its line becomes 0.  0 or -1 (memory). */
int ini_set(ini_doc *doc, const char *section, const char *key, const char *value);

/* Lookups mark the key as used.  Each returns 1 if the key was found and parsed, 0 if
 * absent (output untouched), -1 on a malformed value (message in err). */
ini_kv *ini_find(ini_doc *doc, const char *section, const char *key);
int ini_double(ini_doc *doc, const char *section, const char *key, double *v, char *err, size_t errlen);
int ini_int(ini_doc *doc, const char *section, const char *key, int *v, char *err, size_t errlen);
int ini_bool(ini_doc *doc, const char *section, const char *key, int *v, char *err, size_t errlen);
/* exactly n numbers separated by white space or commas */
int ini_doubles(ini_doc *doc, const char *section, const char *key, double *v, int n, char *err,
                size_t errlen);
/* between 1 and nmax numbers; *n receives the count */
int ini_double_list(ini_doc *doc, const char *section, const char *key, double *v, int nmax,
                    int *n, char *err, size_t errlen);
/* one of the NULL-terminated words; *idx receives its position */
int ini_word(ini_doc *doc, const char *section, const char *key, const char *const *words,
             int *idx, char *err, size_t errlen);
int ini_string(ini_doc *doc, const char *section, const char *key, char *out, size_t outlen,
               char *err, size_t errlen);
int ini_has_section(const ini_doc *doc, const char *section);
/* -1 with "file:line: key: unknown key in [section]" for the first key not used in one of
 * the given sections (NULL-terminated list; NULL list = all sections), else 0.  Keys in
 * sections outside the list are reported as an unknown section. */
int ini_check_unused(const ini_doc *doc, const char *const *sections, char *err, size_t errlen);
/* Message helper: "file:line: key: " prefix for a found key ("file: [section]: " for a NULL
 * kv).  Every message of this reader is printable ASCII (control characters become '?'). */
void ini_error(const ini_doc *doc, const ini_kv *kv, char *err, size_t errlen, const char *fmt, ...)
    __attribute__((format(printf, 5, 6)));
/* The same for key of section, wherever it is: "file:line: key: " where the file sets it,
 * else "file: [section] key: " (a default, or a key the file lacks); key NULL: "file: [section]: ". */
void ini_error_key(ini_doc *doc, const char *section, const char *key, char *err, size_t errlen,
                   const char *fmt, ...) __attribute__((format(printf, 6, 7)));
/* Replace every byte outside printable ASCII by '?', in place. */
void ini_sanitize(char *s);
#endif
