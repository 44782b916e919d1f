/* params_ini.h: material parameters from a section of an already parsed INI document, for
 * programs whose input holds more than [material] (reference_fe scenes, remodel). */
#ifndef CART_PARAMS_INI_H
#define CART_PARAMS_INI_H
#include "cartumat.h"
#include "ini.h"
int cart_params_from_ini_doc(cart_params *p, ini_doc *doc, const char *section, char *err,
                             size_t errlen);
/* cart_params_check with the location of the rejection: "file:line: key: message" for the
 * first key at fault that one of the sections (NULL-terminated, searched in order) sets,
 * else "file: [first section] key: message".  CART_OK or CART_E_PARAM. */
int cart_params_check_ini(const cart_params *p, ini_doc *doc, const char *const *secs, char *err,
                          size_t errlen);
/* The message msg located at the first of the space-separated keys a section sets. */
void cart_params_error_at(ini_doc *doc, const char *const *secs, const char *keys, const char *msg,
                          char *err, size_t errlen);
#endif
