/* element.c: the axisymmetric total-Lagrangian u-p element (quadratic u, bilinear p).
 *
 * At a point, with F in (r, z, hoop) and the spatial gradients gx = F^-T Grad N (r, z block) and
 * h = N / r (hoop), a virtual displacement of node a along r / z has the spatial velocity
 * gradient l = (gx_r, gx_z, 0, 0, h) / (0, 0, gx_r, gx_z, 0) in the reduced components
 * (rr, rz, zr, zz, hoop).  Then (J = det F, sigma = sigma_e - p I):
 *   momentum   R_a  = int J sigma : l_a dV0
 *   tangent    K_ab = int J l_a : A : l_b dV0,
 *              A_ijkl = c_ijkl + d_ik sigma_e,jl - p (d_ij d_kl - d_il d_jk)
 *              (c: spatial elasticity of the solid; the pressure term is d(-p J F^-T)/dF)
 *   coupling   dR_a/dp_k = -int J tr(l_a) Np_k dV0
 *   mass       R_k  = int [ Np_k J tr(l_v) + Grad Np_k . K Grad p ] dV0,  l_v = Grad v F^-1
 *   dR_k/dv_b  = int Np_k J tr(l_b) dV0                          (times cj)
 *   dR_k/du_b  = int Np_k J [tr(l_b) tr(l_v) - tr(l_v l_b)] dV0 + int Grad Np_k . dK_b Grad p dV0
 *              with dK_b = dK/dC : dC_b, dC_b = F^T G_b + G_b^T F (G_b the material gradient)
 *   dR_k/dp_m  = int Grad Np_k . K Grad Np_m dV0 */
#include "model.h"
#include <math.h>
#include <string.h>

/* reduced component m -> (i, j); Voigt index of (i, j) */
static const int ri[5] = {0, 0, 1, 1, 2}, rj[5] = {0, 1, 0, 1, 2};
static int voigt4(int i, int j) { return i == j ? i : 3; }

static double sym3(const double s[4], int i, int j)
{
    if (i == j) return s[i];
    if (i + j == 1) return s[3];
    return 0.0;
}

/* A (5x5) in the reduced components from c (4x4), the effective stress and p */
static void tangent5(const double c[16], const double se[4], double p, double A[25])
{
    for (int m = 0; m < 5; m++)
        for (int n = 0; n < 5; n++) {
            int i = ri[m], j = rj[m], k = ri[n], l = rj[n];
            double a = c[4 * voigt4(i, j) + voigt4(k, l)];
            if (i == k) a += sym3(se, j, l);
            a -= p * ((i == j && k == l ? 1.0 : 0.0) - (i == l && j == k ? 1.0 : 0.0));
            A[5 * m + n] = a;
        }
}

void fe_gp_F(const fe_gp *g, int nen, const double *ue, double F[9])
{
    double ur = 0.0;
    F[0] = F[4] = 1.0;
    F[1] = F[2] = F[3] = F[5] = F[6] = F[7] = 0.0;
    for (int a = 0; a < nen; a++) {
        F[0] += g->dNR[a] * ue[2 * a];
        F[1] += g->dNZ[a] * ue[2 * a];
        F[3] += g->dNR[a] * ue[2 * a + 1];
        F[4] += g->dNZ[a] * ue[2 * a + 1];
        ur += g->N[a] * ue[2 * a];
    }
    /* on the axis the hoop stretch equals the radial one (u_r / R -> du_r/dR) */
    F[8] = g->X[0] > 0.0 ? 1.0 + ur / g->X[0] : F[0];
}

int fe_element(fe_model *m, int e, const double *ue, const double *ve, const double *pe, double t,
               double cj, int flags, double *Re, double *Ke, fe_stats *st, fe_fail *fail)
{
    const int nen = m->mesh.nen, nu = 2 * nen, nde = m->nde, fluid = m->sc->fluid;
    const int res = flags & FE_RES, jac = flags & FE_JAC, ic = flags & FE_IC;
    if (res) memset(Re, 0, (size_t)nde * sizeof *Re);
    if (jac) memset(Ke, 0, (size_t)(nde * nde) * sizeof *Ke);
    for (int q = 0; q < FE_NGP; q++) {
        fe_gp *g = &m->gp[e * FE_NGP + q];
        /* kinematics */
        double F[9];
        fe_gp_F(g, nen, ue, F);
        double det2 = F[0] * F[4] - F[1] * F[3], J = det2 * F[8];
        if (!(J > 0.0) || !(F[8] > 0.0)) {
            *fail = (fe_fail){e, q, 1, CART_E_DETF, J};
            return 1;
        }
        double sig[4], c[16];
        if (jac && !res && g->cvalid && !memcmp(g->cF, F, sizeof F)) {
            memcpy(sig, g->csig, sizeof sig);
            memcpy(c, g->cc, sizeof c);
            st->n_solid_cached++;
        } else {
            if (fe_solid(m, g, e + 1, q + 1, t, F, sig, c, st)) {
                g->cvalid = 0;
                *fail = (fe_fail){e, q, 1, 0, J};
                return 1;
            }
            memcpy(g->cF, F, sizeof F);
            memcpy(g->csig, sig, sizeof sig);
            memcpy(g->cc, c, sizeof c);
            g->cvalid = 1;
        }
        /* spatial gradients */
        double i00 = F[4] / det2, i01 = -F[1] / det2, i10 = -F[3] / det2, i11 = F[0] / det2;
        double r = g->X[0] * F[8];
        double gxr[9], gxz[9], h[9];
        for (int a = 0; a < nen; a++) {
            gxr[a] = i00 * g->dNR[a] + i10 * g->dNZ[a];
            gxz[a] = i01 * g->dNR[a] + i11 * g->dNZ[a];
            h[a] = g->N[a] / r;
        }
        double p = 0.0, GpR = 0.0, GpZ = 0.0;
        if (fluid)
            for (int k = 0; k < 4; k++) {
                p += g->Np[k] * pe[k];
                GpR += g->dNpR[k] * pe[k];
                GpZ += g->dNpZ[k] * pe[k];
            }
        double wJ = g->w * J;
        if (res) {
            double srr = sig[0] - p, szz = sig[1] - p, stt = sig[2] - p, srz = sig[3];
            for (int a = 0; a < nen; a++) {
                Re[2 * a] += wJ * (srr * gxr[a] + srz * gxz[a] + stt * h[a]);
                Re[2 * a + 1] += wJ * (srz * gxr[a] + szz * gxz[a]);
            }
        }
        if (jac) {
            double A[25];
            tangent5(c, sig, p, A);
            /* B columns: (a, r) = (gxr, gxz, 0, 0, h), (a, z) = (0, 0, gxr, gxz, 0) */
            double AB[5][18];
            for (int mm = 0; mm < 5; mm++)
                for (int a = 0; a < nen; a++) {
                    AB[mm][2 * a] = A[5 * mm + 0] * gxr[a] + A[5 * mm + 1] * gxz[a] + A[5 * mm + 4] * h[a];
                    AB[mm][2 * a + 1] = A[5 * mm + 2] * gxr[a] + A[5 * mm + 3] * gxz[a];
                }
            for (int a = 0; a < nen; a++) {
                double *rowr = Ke + (2 * a) * nde, *rowz = Ke + (2 * a + 1) * nde;
                for (int b = 0; b < nu; b++) {
                    rowr[b] += wJ * (gxr[a] * AB[0][b] + gxz[a] * AB[1][b] + h[a] * AB[4][b]);
                    rowz[b] += wJ * (gxr[a] * AB[2][b] + gxz[a] * AB[3][b]);
                }
            }
        }
        if (!fluid) continue;
        /* mass balance */
        double lv[5] = {0, 0, 0, 0, 0};
        if (ve)
            for (int b = 0; b < nen; b++) {
                lv[0] += ve[2 * b] * gxr[b];
                lv[1] += ve[2 * b] * gxz[b];
                lv[2] += ve[2 * b + 1] * gxr[b];
                lv[3] += ve[2 * b + 1] * gxz[b];
                lv[4] += ve[2 * b] * h[b];
            }
        double trv = lv[0] + lv[3] + lv[4];
        cart_perm_result pr;
        pr.status = 0;
        int need_perm = (res && !(flags & FE_MOMENTUM)) || (jac && !ic);
        if (need_perm) {
            if (fe_perm(g, F, jac && !ic, &pr, st)) {
                *fail = (fe_fail){e, q, 2, pr.status, J};
                return 1;
            }
        }
        const double *K = pr.K;   /* RR 0, ZZ 1, hoop 2, RZ 3 */
        if (res && need_perm) {
            double WR = -(K[0] * GpR + K[3] * GpZ), WZ = -(K[3] * GpR + K[1] * GpZ);
            for (int k = 0; k < 4; k++)
                Re[nu + k] += g->w * (g->Np[k] * J * trv - (g->dNpR[k] * WR + g->dNpZ[k] * WZ));
        }
        if (!jac) continue;
        for (int a = 0; a < nen; a++)
            for (int k = 0; k < 4; k++) {
                double f = -wJ * g->Np[k];
                Ke[(2 * a) * nde + nu + k] += f * (gxr[a] + h[a]);
                Ke[(2 * a + 1) * nde + nu + k] += f * gxz[a];
            }
        double cjf = ic ? 1.0 : cj;
        for (int k = 0; k < 4; k++) {
            double *row = Ke + (nu + k) * nde, f = wJ * g->Np[k];
            for (int b = 0; b < nen; b++) {
                row[2 * b] += cjf * f * (gxr[b] + h[b]);
                row[2 * b + 1] += cjf * f * gxz[b];
            }
        }
        if (ic) continue;
        /* d(J tr l_v)/du: J [tr(l_b) tr(l_v) - tr(l_v l_b)] */
        for (int k = 0; k < 4; k++) {
            double *row = Ke + (nu + k) * nde, f = wJ * g->Np[k];
            for (int b = 0; b < nen; b++) {
                /* l_b(r) = (gxr, gxz, 0, 0, h): tr(l_v l_b) = lv_rr gxr + lv_zr gxz + lv_tt h */
                double trr = gxr[b] + h[b], trz = gxz[b];
                row[2 * b] += f * (trr * trv - (lv[0] * gxr[b] + lv[2] * gxz[b] + lv[4] * h[b]));
                /* l_b(z) = (0, 0, gxr, gxz, 0): tr(l_v l_b) = lv_rz gxr + lv_zz gxz */
                row[2 * b + 1] += f * (trz * trv - (lv[1] * gxr[b] + lv[3] * gxz[b]));
            }
        }
        /* permeability tangent and the pressure block */
        const double *T = pr.dK_dC;
        double Rb = g->X[0];
        for (int b = 0; b < nen; b++)
            for (int dir = 0; dir < 2; dir++) {
                /* dC = F^T G + G^T F for G = e_dir (x) Grad N_b (+ hoop N_b / R for dir r) */
                double Fa = dir == 0 ? F[0] : F[3], Fb = dir == 0 ? F[1] : F[4];
                double dC[4] = {2.0 * Fa * g->dNR[b], 2.0 * Fb * g->dNZ[b],
                                dir == 0 ? 2.0 * F[8] * g->N[b] / Rb : 0.0,
                                Fa * g->dNZ[b] + Fb * g->dNR[b]};
                double dK[4];
                for (int I = 0; I < 4; I++) {
                    int II = I;   /* Voigt 11, 22, 33, 12 of the 6-vector */
                    dK[I] = T[6 * II + 0] * dC[0] + T[6 * II + 1] * dC[1] + T[6 * II + 2] * dC[2] +
                            2.0 * T[6 * II + 3] * dC[3];
                }
                double dWR = dK[0] * GpR + dK[3] * GpZ, dWZ = dK[3] * GpR + dK[1] * GpZ;
                for (int k = 0; k < 4; k++)
                    Ke[(nu + k) * nde + 2 * b + dir] += g->w * (g->dNpR[k] * dWR + g->dNpZ[k] * dWZ);
            }
        for (int k = 0; k < 4; k++)
            for (int l = 0; l < 4; l++)
                Ke[(nu + k) * nde + nu + l] +=
                    g->w * (g->dNpR[k] * (K[0] * g->dNpR[l] + K[3] * g->dNpZ[l]) +
                            g->dNpZ[k] * (K[3] * g->dNpR[l] + K[1] * g->dNpZ[l]));
    }
    return 0;
}
