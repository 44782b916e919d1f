/* solid.c: the host side of one material point.  The solid is called exactly as Abaqus calls a
 * UMAT for a CAX element with NLGEOM: NTENS = 4 (NDI = 3, NSHR = 1, order r, z, hoop, rz),
 * DFGRD0/DFGRD1 column-major in (r, z, theta), COORDS = reference coordinates, one STATEV array
 * per point, CMNAME "CART", PNEWDT < 1 = "cut the increment".  DDSDDE is the Jaumann-rate
 * tangent C^MJ (umat/MODEL.md 3); the spatial elasticity c is recovered by removing its stress
 * terms with the library's cart_ddsdde_spatial. */
#include "model.h"
#include <string.h>

/* NTENS = 4 (11, 22, 33, 12; Fortran-order DDSDDE) through the library's 6x6 inverse of the
 * Jaumann terms, cart_ddsdde_spatial: the formula lives in umat/kernel.c only.  The 13 and 23
 * rows and columns are zero for an axisymmetric point (no shear out of the r-z plane). */
void fe_jaumann_to_spatial(const double sig[4], const double D[16], double c[16])
{
    double s6[6] = {sig[0], sig[1], sig[2], sig[3], 0.0, 0.0}, D6[36] = {0}, c6[36];
    for (int I = 0; I < 4; I++)
        for (int J = 0; J < 4; J++) D6[6 * I + J] = D[I + 4 * J];
    cart_ddsdde_spatial(s6, D6, c6);
    for (int I = 0; I < 4; I++)
        for (int J = 0; J < 4; J++) c[4 * I + J] = c6[6 * I + J];
}

int fe_solid(const fe_model *m, fe_gp *g, int noel, int npt, double t, const double F[9],
             double sig[4], double c[16], fe_stats *st)
{
    double t0 = fe_now();
    double stress[4], ddsdde[16], dfgrd1[9], sse = 0, spd = 0, scd = 0, rpl = 0, ddsddt[4] = {0};
    double drplde[4] = {0}, drpldt = 0, stran[4] = {0}, dstran[4] = {0};
    double time[2] = {m->t_last, m->t_last}, dtime = t - m->t_last, temp = 0, dtemp = 0;
    double predef = 0, dpred = 0, drot[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, pnewdt = 1e30;
    double celent = m->sc->height / m->sc->nz, coords[3] = {g->X[0], g->X[1], g->X[2]};
    int ndi = 3, nshr = 1, ntens = 4, nstatv = FE_NSTATV, nprops = m->nprops;
    int layer = 1, kspt = 1, kstep = 1, kinc = m->kinc + 1;
    char cmname[80];
    memset(cmname, ' ', sizeof cmname);
    memcpy(cmname, "CART", 4);
    for (int i = 0; i < 3; i++)
        for (int j = 0; j < 3; j++) dfgrd1[i + 3 * j] = F[3 * i + j];
    memcpy(stress, g->stress0, sizeof stress);
    umat_(stress, g->statev, ddsdde, &sse, &spd, &scd, &rpl, ddsddt, drplde, &drpldt, stran,
          dstran, time, &dtime, &temp, &dtemp, &predef, &dpred, cmname, &ndi, &nshr, &ntens,
          &nstatv, (double *)m->props, &nprops, coords, drot, &pnewdt, &celent, g->dfgrd0, dfgrd1,
          &noel, &npt, &layer, &kspt, &kstep, &kinc, sizeof cmname);
    int bad = pnewdt < 1.0;
    if (!bad) {
        memcpy(sig, stress, sizeof stress);
        fe_jaumann_to_spatial(stress, ddsdde, c);
    }
    st->n_solid++;
    st->t_solid += fe_now() - t0;
    return bad;
}

int fe_perm(fe_gp *g, const double F[9], int tangent, cart_perm_result *res, fe_stats *st)
{
    double t0 = fe_now();
    int rc = cart_permeability(&g->plan, F, tangent, res);
    st->n_perm++;
    st->n_perm_tangent += tangent != 0;
    st->t_perm += fe_now() - t0;
    return rc;
}
