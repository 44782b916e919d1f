/* umat_call.h: calling umat_ from C tests the way a host does (all by pointer). */
#ifndef CART_UMAT_CALL_H
#define CART_UMAT_CALL_H
#include "cartumat.h"
#include <string.h>

typedef struct {
    double stress[6], statev[CART_NSTATV_CACHE], ddsdde[36], pnewdt;
    double coords[3];
    double F[9];          /* row-major; passed column-major as DFGRD1 */
    int ntens, nstatv;
    const char *cmname;
} umat_io;

static inline void umat_call(umat_io *io, const double *props, int nprops)
{
    double sse = 0, spd = 0, scd = 0, rpl = 0, ddsddt[6] = {0}, drplde[6] = {0}, drpldt = 0;
    double stran[6] = {0}, dstran[6] = {0}, tim[2] = {0, 0}, dtime = 1, temp = 0, dtemp = 0;
    double predef = 0, dpred = 0, drot[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, celent = 1;
    double dfgrd0[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, dfgrd1[9];
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) dfgrd1[i + 3 * j] = io->F[3 * i + j];
    int ndi = 3, nshr = io->ntens == 6 ? 3 : 1, noel = 1, npt = 1, layer = 1, kspt = 1, kstep = 1, kinc = 1;
    char name[80];
    memset(name, ' ', sizeof name);
    memcpy(name, io->cmname, strlen(io->cmname));
    umat_(io->stress, io->statev, io->ddsdde, &sse, &spd, &scd, &rpl, ddsddt, drplde, &drpldt, stran,
          dstran, tim, &dtime, &temp, &dtemp, &predef, &dpred, name, &ndi, &nshr, &io->ntens,
          &io->nstatv, (double *)props, &nprops, io->coords, drot, &io->pnewdt, &celent, dfgrd0,
          dfgrd1, &noel, &npt, &layer, &kspt, &kstep, &kinc, sizeof name);
}
#endif
