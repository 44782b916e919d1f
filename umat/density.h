/* density.h: the orientation density rho(Theta) of (7.44), transversely isotropic about K,
 * normalised over the unit sphere, in the numerically stable forms of umat/MODEL.md 2:
 *   a = 2b > 0: rho = sqrt(a) exp(-a sin^2 Theta) / (4 pi D(sqrt a))   (D: Dawson)
 *   a = 2b < 0: rho = sqrt(c) exp(-c cos^2 Theta) / (2 pi^(3/2) erf(sqrt c)),  c = -a
 *   b = 0     : rho = 1 / (4 pi)
 * No overflow for any finite b; continuous through b = 0. */
#ifndef CART_DENSITY_H
#define CART_DENSITY_H
#include "cartumat.h"
#include <math.h>

/* Fills d for concentration b; E2 = <cos^2 Theta>, E4 = <cos^4 Theta> in closed form. */
void density_init(cart_density *d, double b);
/* Dawson's integral D(x) = exp(-x^2) int_0^x exp(t^2) dt, x >= 0, full double accuracy. */
double dawson(double x);

/* rho from s2 = sin^2 Theta and c2 = cos^2 Theta (1/sr). */
static inline double density_rho(const cart_density *d, double s2, double c2)
{
    return d->norm * exp(-fabs(d->a) * (d->a > 0.0 ? s2 : c2));
}
#endif
