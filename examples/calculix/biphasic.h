/* biphasic.h: the transient biphasic (u-p) problem inside CalculiX 2.20 through its coupled
 * temperature-displacement procedure, "temperature" = pore pressure p (MPa).  Experimental:
 * see README.md, "The transient biphasic problem", for what it does and what it measured.
 *
 * Linked only into build/bin/ccx_biphasic, with -Wl,--wrap=umat_ -Wl,--wrap=umatht_: every
 * call CalculiX makes to umat_ / umatht_ lands in the wrappers below, which call libcartumat's
 * routines (__real_umat_, __real_umatht_) and add what the biphasic problem needs:
 *
 *   umat_    total PK2 stress S = S_e - p J C^-1 and its tangent (mode CART_TL only), with
 *            p = TEMP (CalculiX passes the previous iterate); copies STATEV 1-25 into the
 *            point table;
 *   umatht_  CalculiX resets STATEV from the start of the increment before UMATHT, wiping what
 *            umat_ wrote: the wrapper copies it back from the table (so umatht_ gets the
 *            deformation hand-over and the state persists), then calls umatht_;
 *   dflux_   body flux (*DFLUX, BFNU) r = -(J - J_n)/dt + beta (p - p_n)/dt: the volume-change
 *            source of the mixture's mass balance dJ/dt + Div W = 0, plus the exact
 *            cancellation of a fixed-stress storage beta (= *DENSITY x *SPECIFIC HEAT,
 *            STATEV 25, 0 = off) that only stabilises the iteration; p_n = STATEV 24.
 *
 * STATEV layout (*DEPVAR 25): 1-23 as umat_ (umat/README.md), 24 p at the point (MPa, the
 * last body-flux evaluation), 25 beta (1/MPa).  The deck gives beta as SDV 3 of the initial
 * state (*INITIAL CONDITIONS, TYPE=SOLUTION, one card per point: CalculiX 2.20 reads only
 * 6 values per card reliably); __wrap_umat_ moves it to 25 before umat_ writes J there.
 *
 * Global state: the point table (one slot of 25 doubles per element and integration point,
 * allocated in chunks under a mutex, never moved or freed).  Race-free because CalculiX gives
 * each element to one thread per pass and joins the mechanical threads before the thermal ones
 * and both before the assembly (results.c, mafillsmmain.c). */
#ifndef CCX_BIPHASIC_H
#define CCX_BIPHASIC_H
#include "cartumat.h"
#include <stddef.h>

/* same argument lists as umat_ / umatht_ (written out once, in cartumat.h) */
void __wrap_umat_(CART_UMAT_ARGS);
void __real_umat_(CART_UMAT_ARGS);
void __wrap_umatht_(CART_UMATHT_ARGS);
void __real_umatht_(CART_UMATHT_ARGS);
/* CalculiX's user body flux (dflux.f argument list; the character lengths come last) */
void dflux_(double *flux, double *sol, int *kstep, int *kinc, double *time, int *noel, int *npt,
            double *coords, int *jltyp, double *temp, double *press, char *loadtype,
            double *area, double *vold, double *co, char *lakonl, int *konl, int *ipompc,
            int *nodempc, double *coefmpc, int *nmpc, int *ikmpc, int *ilmpc, int *iscale,
            int *mi, double *sti, double *xstateini, double *xstate, int *nstate_,
            double *dtime, size_t loadtype_len, size_t lakonl_len);
#endif
