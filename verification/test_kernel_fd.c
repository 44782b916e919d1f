/* test_kernel_fd.c: the energy is the source of truth.  At >= 200 random deformations
 * (det F in [0.5, 2], shear up to 0.5) and b in {-50, -8, -1, 0, 1, 8, 50}:
 *   S (as P = F S) against central differences of W,
 *   the Abaqus DDSDDE against the Jaumann finite-difference check of umat/MODEL.md 3,
 *   the material tangent CC against central differences of S(C),
 *   the rotated frame (CalculiX ABAQUSNL) against R^T sigma R and U^4 : CC,
 * each to a relative error <= 1e-6 (of the largest component). */
#include "testmat.h"

static const double bs[7] = {-50, -8, -1, 0, 1, 8, 50};

static void check_point(const cart_plan *pl, const double F[9], double *worst)
{
    cart_result rs, rm, rr;
    int ok = cart_point(pl, F, CART_FRAME_SPATIAL, CART_WANT_ALL, &rs) == CART_OK &&
             cart_point(pl, F, CART_FRAME_MATERIAL, CART_WANT_ALL, &rm) == CART_OK &&
             cart_point(pl, F, CART_FRAME_ROTATED, CART_WANT_ALL, &rr) == CART_OK;
    CHECK(ok, "cart_point failed at det F = %g", mat3_det(F));
    if (!ok) return;
    double P[9], S[9], dW[9], D[36], CC[36];
    sym_to_mat(rm.stress, S);
    mat3_mul(F, S, P);
    tm_fd_dWdF(pl, F, 1e-6, dW);
    tm_fd_ddsdde(pl, F, 1e-6, D);
    tm_fd_CC(pl, F, 1e-6, CC);
    double e[4];
    e[0] = tm_relerr(P, dW, 9);
    e[1] = tm_relerr(rs.ddsdde, D, 36);
    e[2] = tm_relerr(rm.tangent, CC, 36);
    /* rotated: R^T sigma R and U^4:CC */
    double U[9], R[9], Rt[9], sr[6], Q[36], Ur[36];
    polar_right(F, U, R);
    mat3_transpose(R, Rt);
    sym_push(Rt, rs.stress, sr);
    voigt_push_matrix(U, Q);
    tan_push(Q, rm.tangent, Ur);
    e[3] = fmax(tm_relerr(rr.stress, sr, 6), tm_relerr(rr.tangent, Ur, 36));
    for (int k = 0; k < 4; k++) worst[k] = fmax(worst[k], e[k]);
    CHECK(e[0] <= 1e-6 && e[1] <= 1e-6 && e[2] <= 1e-6 && e[3] <= 1e-10,
          "det F %.3f b %g: dW/dF %.2e, DDSDDE %.2e, CC %.2e, rotated %.2e", mat3_det(F),
          pl->dens.b, e[0], e[1], e[2], e[3]);
}

int main(void)
{
    unsigned long long seed = 12345;
    double worst[4] = {0};
    int n = 0;
    for (int ib = 0; ib < 7; ib++) {
        double K[3] = {0.3, -0.2, 1.0};
        cart_params p;
        tm_params(&p, bs[ib], K);
        cart_plan pl;
        if (tm_plan(&pl, &p, 0.5)) return 1;
        for (int k = 0; k < 30; k++, n++) {
            double F[9];
            tm_random_F(&seed, 0.5, 0.5, 2.0, F);
            check_point(&pl, F, worst);
        }
    }
    /* the depth-dependent thesis model, random depths */
    for (int k = 0; k < 30; k++, n++) {
        cart_params p;
        tm_params(&p, 0.0, NULL);
        p.depth_comp = 1;
        p.depth_b = 1;
        cart_plan pl;
        if (tm_plan(&pl, &p, tl_rand(&seed))) return 1;
        double F[9];
        tm_random_F(&seed, 0.5, 0.5, 2.0, F);
        check_point(&pl, F, worst);
    }
    CHECK(n >= 200, "only %d deformations", n);
    printf("worst relative errors over %d points: dW/dF %.2e, DDSDDE %.2e, CC %.2e, rotated %.2e\n",
           n, worst[0], worst[1], worst[2], worst[3]);
    return tl_report("test_kernel_fd");
}
