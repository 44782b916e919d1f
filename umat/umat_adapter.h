/* umat_adapter.h: what the Fortran-ABI entries (abaqus_umat.c, umatht.c, batch.c) share
 * inside umat/.  The STATEV layout and the C form of umat_ are public (cartumat.h). */
#ifndef CART_UMAT_ADAPTER_H
#define CART_UMAT_ADAPTER_H
#include "cartumat.h"

/* the one-line banner, once per process (pthread_once) */
void cart_umat_announce(void);
/* one message on stderr, then the host's XIT where it has one, else exit(3) */
void cart_umat_fatal(const char *msg);
/* Voigt-6 stress / 6x6 tangent to an NTENS = 6 or 4 Fortran STRESS / DDSDDE (column-major). */
void cart_umat_pack(int ntens, const double *v6, const double *m36, double *stress, double *ddsdde);
#endif
