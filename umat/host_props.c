/* host_props.c: the PROPS arrays a host passes (21 solid constants for umat_, 6 thermal
 * constants for umatht_) from an INI file, for hosts that do not link our INI reader into
 * their own input (a Python host through ctypes, a deck writer). */
#include "ini.h"
#include "params_ini.h"
#include "umat_adapter.h"
#include <ctype.h>
#include <stdio.h>
#include <string.h>

int cart_params_to_tprops(const cart_params *p, double tprops[6], char *err, size_t errlen)
{
    cart_params d;
    cart_params_default(&d);
    if (p->e_Rhom != d.e_Rhom) {
        snprintf(err, errlen, "parameter e_Rhom = %g: the UMATHT thermal PROPS have no slot for "
                 "it (only the default %g can be passed)", p->e_Rhom, d.e_Rhom);
        return CART_E_PARAM;
    }
    double t[6] = {(double)p->perm_model, p->k0R, p->perm_M, p->kappa, (double)p->depth_k,
                   p->z_order ? (double)p->z_order : p->z_tol};
    memcpy(tprops, t, sizeof t);
    return CART_OK;
}

/* Apply "key = value" lines of `defaults` to [section] where the key is not set. */
static int apply_defaults(ini_doc *doc, const char *section, const char *defaults, char *err,
                          size_t errlen)
{
    const char *s = defaults;
    while (s && *s) {
        const char *eol = strchr(s, '\n');
        size_t len = eol ? (size_t)(eol - s) : strlen(s);
        char line[256], *key, *val, *eq;
        if (len >= sizeof line) len = sizeof line - 1;
        memcpy(line, s, len);
        line[len] = '\0';
        s = eol ? eol + 1 : s + len;
        for (key = line; isspace((unsigned char)*key); key++) {}
        if (!*key) continue;
        if (!(eq = strchr(key, '='))) {
            snprintf(err, errlen, "host defaults: '%s' is not 'key = value'", key);
            return CART_E_PARAM;
        }
        *eq = '\0';
        for (char *e = eq; e > key && isspace((unsigned char)e[-1]); *--e = '\0') {}
        for (val = eq + 1; isspace((unsigned char)*val); val++) {}
        for (char *e = val + strlen(val); e > val && isspace((unsigned char)e[-1]); *--e = '\0') {}
        ini_kv *kv = ini_find(doc, section, key);
        if (kv) kv->used = 0;   /* the reader below marks what it reads */
        else if (ini_set(doc, section, key, val)) {
            snprintf(err, errlen, "host defaults: out of memory");
            return CART_E_PARAM;
        } else {
            ini_find(doc, section, key)->line = INI_LINE_HOST;   /* name it in messages */
            ini_find(doc, section, key)->used = 0;
        }
    }
    return CART_OK;
}

int cart_props_from_ini(const char *path, const char *section, const char *defaults,
                        double props[21], double tprops[6], char *err, size_t errlen)
{
    ini_doc doc;
    if (ini_read(&doc, path, err, errlen)) return CART_E_PARAM;
    int rc = CART_OK;
    if (!ini_has_section(&doc, section)) {
        snprintf(err, errlen, "%s: no [%s] section", path, section);
        rc = CART_E_PARAM;
    }
    if (!rc) rc = apply_defaults(&doc, section, defaults, err, errlen);
    cart_params p;
    if (!rc) rc = cart_params_from_ini_doc(&p, &doc, section, err, errlen);
    for (int i = 0; i < doc.n && !rc; i++)   /* other sections belong to the host */
        if (!strcmp(doc.kv[i].section, section) && !doc.kv[i].used) {
            ini_error(&doc, &doc.kv[i], err, errlen, "unknown key in [%s]", section);
            rc = CART_E_PARAM;
        }
    if (!rc) rc = cart_params_to_props(&p, props, err, errlen);
    if (!rc) rc = cart_params_to_tprops(&p, tprops, err, errlen);
    if (rc && strncmp(err, path, strlen(path))) {
        /* a range error from the checks names the parameter: say where it came from */
        char tmp[512];
        snprintf(tmp, sizeof tmp, "%s: [%s]: %s", path, section, err);
        snprintf(err, errlen, "%s", tmp);
    }
    ini_free(&doc);
    return rc;
}
