/* dae.c: the remodelling problem as one DAE for IDA (SUNDIALS 6.4, dense direct solver).
 *
 * Unknowns y = (omega_1 .. omega_n, K, D), n = radial Gauss nodes:
 *   F_j = omega_j' - (y_ext - dW/domega(R_j, K, omega_j)) / Gamma      differential
 *   F_K = c(K; omega) / mu                                             algebraic (IDASetId 0)
 *   F_D = D' - Int Gamma omega'^2 dV (omega' from the law)              differential
 * D is the energy dissipated so far (N per unit length); it is integrated with the same
 * error control as the rest, so the balance Pi(t) + D(t) = Pi(0) checks the solution.
 * The initial state is made consistent here (never rely on IDACalcIC for such systems:
 * reference_fe/README.md, "Initial conditions"): K(0) from the constraint at omega0, omega'(0) from the law, and K'(0)
 * from differentiating the constraint.  The Jacobian is analytic (an arrowhead: node j
 * couples only to itself and to K).
 */
#include "remodel.h"
#include "sun_compat.h"
#include <ida/ida.h>
#include <math.h>
#include <nvector/nvector_serial.h>
#include <stdio.h>
#include <string.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

typedef struct {
    const rm_model *m;
} dae_data;

static double inv_gamma(const rm_scene *sc) { return sc->remodel ? 1.0 / sc->Gamma : 0.0; }

static int resfn(sunrealtype t, N_Vector yy, N_Vector yp, N_Vector rr, void *ud)
{
    (void)t;
    const rm_model *m = ((dae_data *)ud)->m;
    const rm_scene *sc = &m->sc;
    const double *y = N_VGetArrayPointer(yy), *yd = N_VGetArrayPointer(yp);
    double *r = N_VGetArrayPointer(rr);
    int n = m->nN;
    double K = y[n], c = 0.0, diss = 0.0, ig = inv_gamma(sc);
    for (int j = 0; j < n; j++) {
        rm_point pt;
        if (rm_point_eval(m, m->R[j], K, y[j], &pt)) return 1;   /* recoverable: IDA cuts h */
        double rate = (sc->y_ext - pt.dW_dom) * ig;
        r[j] = yd[j] - rate;
        c += m->wR[j] * pt.dW_dlam / pt.r;
        diss += 2.0 * M_PI * m->R[j] * m->wR[j] * sc->Gamma * rate * rate;
    }
    r[n] = (c - sc->lambda0) / m->mu;
    r[n + 1] = yd[n + 1] - diss;
    return 0;
}

static int jacfn(sunrealtype t, sunrealtype cj, N_Vector yy, N_Vector yp, N_Vector rr, SUNMatrix J,
                 void *ud, N_Vector t1, N_Vector t2, N_Vector t3)
{
    (void)t, (void)yp, (void)rr, (void)t1, (void)t2, (void)t3;
    const rm_model *m = ((dae_data *)ud)->m;
    const rm_scene *sc = &m->sc;
    const double *y = N_VGetArrayPointer(yy);
    int n = m->nN;
    double K = y[n], ig = inv_gamma(sc);
    SUNMatZero(J);
    for (int j = 0; j < n; j++) {
        rm_point pt;
        if (rm_point_eval(m, m->R[j], K, y[j], &pt)) return 1;
        double R = m->R[j], r = pt.r, dlam_dK = 1.0 / (2.0 * R * r);
        double rate = (sc->y_ext - pt.dW_dom) * ig, dV = 2.0 * M_PI * R * m->wR[j];
        SM_ELEMENT_D(J, j, j) = cj + pt.d2W_dom2 * ig;
        SM_ELEMENT_D(J, j, n) = pt.d2W_domdlam * dlam_dK * ig;
        SM_ELEMENT_D(J, n, j) = m->wR[j] * pt.d2W_domdlam / r / m->mu;
        SM_ELEMENT_D(J, n, n) +=
            m->wR[j] * (pt.d2W_dlam2 / (2.0 * R * r * r) - pt.dW_dlam / (2.0 * r * r * r)) / m->mu;
        /* F_D = D' - sum dV Gamma rate^2, d rate/d omega_j = -W_omom / Gamma */
        SM_ELEMENT_D(J, n + 1, j) = 2.0 * dV * rate * pt.d2W_dom2 * sc->Gamma * ig;
        SM_ELEMENT_D(J, n + 1, n) += 2.0 * dV * rate * pt.d2W_domdlam * dlam_dK * sc->Gamma * ig;
    }
    SM_ELEMENT_D(J, n + 1, n + 1) = cj;
    return 0;
}

/* g = K_max - K: the hoop stretch at R0 reaches max_hoop_stretch */
static int rootfn(sunrealtype t, N_Vector yy, N_Vector yp, sunrealtype *g, void *ud)
{
    (void)t, (void)yp;
    const rm_model *m = ((dae_data *)ud)->m;
    double R02 = m->sc.R0 * m->sc.R0;
    g[0] = (m->sc.max_hoop * m->sc.max_hoop - 1.0) * R02 - N_VGetArrayPointer(yy)[m->nN];
    return 0;
}

int rm_initial_state(const rm_model *m, double *omega, double *K, char *err, size_t errlen)
{
    for (int j = 0; j < m->nN; j++) omega[j] = m->sc.omega0;
    /* start Newton from the neo-Hookean K of the matrix alone when it exists */
    *K = NAN;
    return rm_solve_K(m, omega, K, err, errlen);
}

#define CHECK_FLAG(call, what)                                                     \
    do {                                                                           \
        int f_ = (call);                                                           \
        if (f_ < 0) {                                                              \
            snprintf(err, errlen, "IDA: %s failed: %s", what, IDAGetReturnFlagName(f_)); \
            rc = RM_E_SOLVER;                                                      \
            goto done;                                                             \
        }                                                                          \
    } while (0)

int rm_run(const rm_model *m, const double *tout, int nout, rm_output_fn fn, void *ctx,
           rm_stats *st, char *err, size_t errlen)
{
    const rm_scene *sc = &m->sc;
    int n = m->nN, N = n + 2, rc = RM_OK;
    double t0wall = rm_wall_seconds();
    SUNContext sctx = NULL;
    N_Vector y = NULL, yp = NULL, id = NULL, atol = NULL;
    SUNMatrix A = NULL;
    SUNLinearSolver LS = NULL;
    void *mem = NULL;
    dae_data ud = {m};
    double om[RM_NODE_MAX], omd[RM_NODE_MAX], K;
    memset(st, 0, sizeof *st);

    rc = rm_initial_state(m, om, &K, err, errlen);
    if (rc) return rc;
    if (rm_omega_rate(m, K, om, omd)) {
        snprintf(err, errlen, "initial state: the law is not finite");
        return RM_E_NOEQ;
    }
    double c, dcK, dcom[RM_NODE_MAX], Kdot = 0.0;
    rm_constraint(m, K, om, &c, &dcK, dcom);
    for (int j = 0; j < n; j++) Kdot -= dcom[j] * omd[j] / dcK;
    rm_energy e0;
    rm_energies(m, K, om, &e0);

    if (SUNContext_Create(SUN_COMM_NULL, &sctx)) {
        snprintf(err, errlen, "SUNContext_Create failed");
        return RM_E_SOLVER;
    }
    y = N_VNew_Serial(N, sctx);
    yp = N_VNew_Serial(N, sctx);
    id = N_VNew_Serial(N, sctx);
    atol = N_VNew_Serial(N, sctx);
    if (!y || !yp || !id || !atol) {
        snprintf(err, errlen, "out of memory (N_Vector)");
        rc = RM_E_SOLVER;
        goto done;
    }
    double *yv = N_VGetArrayPointer(y), *ypv = N_VGetArrayPointer(yp);
    double *idv = N_VGetArrayPointer(id), *av = N_VGetArrayPointer(atol);
    for (int j = 0; j < n; j++) {
        yv[j] = om[j];
        ypv[j] = omd[j];
        idv[j] = 1.0;
        av[j] = 1e-2 * sc->rtol;                          /* rad */
    }
    yv[n] = K;
    ypv[n] = Kdot;
    idv[n] = 0.0;
    av[n] = 1e-2 * sc->rtol * sc->R0 * sc->R0;            /* mm^2 */
    yv[n + 1] = 0.0;
    ypv[n + 1] = -e0.rate;
    idv[n + 1] = 1.0;
    av[n + 1] = 1e-2 * sc->rtol * fmax(fabs(e0.stored), 1e-30);   /* N */

    {
        rm_sample s0 = {0.0, K, K, 0.0, om, omd};
        int i0 = 0;
        if (nout > 0 && tout[0] <= 0.0) {
            if (fn && (rc = fn(ctx, m, &s0))) goto done;
            i0 = 1;
        }
        if (i0 >= nout) goto done;

        mem = IDACreate(sctx);
        if (!mem) {
            snprintf(err, errlen, "IDACreate failed");
            rc = RM_E_SOLVER;
            goto done;
        }
        CHECK_FLAG(IDAInit(mem, resfn, 0.0, y, yp), "IDAInit");
        CHECK_FLAG(IDASVtolerances(mem, sc->rtol, atol), "IDASVtolerances");
        CHECK_FLAG(IDASetUserData(mem, &ud), "IDASetUserData");
        CHECK_FLAG(IDASetId(mem, id), "IDASetId");
        CHECK_FLAG(IDASetMaxNumSteps(mem, 1000000), "IDASetMaxNumSteps");
        CHECK_FLAG(IDASetStopTime(mem, tout[nout - 1]), "IDASetStopTime");
        CHECK_FLAG(IDARootInit(mem, 1, rootfn), "IDARootInit");
        A = SUNDenseMatrix(N, N, sctx);
        LS = A ? SUNLinSol_Dense(y, A, sctx) : NULL;
        if (!LS) {
            snprintf(err, errlen, "dense matrix/solver creation failed");
            rc = RM_E_SOLVER;
            goto done;
        }
        CHECK_FLAG(IDASetLinearSolver(mem, LS, A), "IDASetLinearSolver");
        CHECK_FLAG(IDASetJacFn(mem, jacfn), "IDASetJacFn");

        for (int i = i0; i < nout; i++) {
            double tret;
            int flag = IDASolve(mem, tout[i], &tret, y, yp, IDA_NORMAL);
            if (flag < 0) {
                snprintf(err, errlen, "IDA failed at t = %.6g s (target %.6g s): %s", tret, tout[i],
                         IDAGetReturnFlagName(flag));
                rc = RM_E_SOLVER;
                st->t_reached = tret;
                goto done;
            }
            for (int j = 0; j < n; j++) om[j] = yv[j];
            double Kp = yv[n];
            /* the interpolated output satisfies the constraint only to the Newton tolerance:
             * re-solve it at fixed omega so that every reported profile is in equilibrium
             * (not at the stretch limit, where there may be no equilibrium below it) */
            if (flag != IDA_ROOT_RETURN && rm_solve_K(m, om, &Kp, err, errlen)) {
                /* the equilibrium has left the admissible range between two outputs */
                snprintf(err, errlen,
                         "stopped at t = %.6g s: no equilibrium below max_hoop_stretch = %g any more "
                         "(IDA's K = %.6g mm^2); the wall cannot carry lambda0 = %g MPa once its fibres "
                         "have turned (without fibres the limit pressure is mu ln(R1/R0) = %.6g MPa)",
                         tret, sc->max_hoop, yv[n], sc->lambda0, m->mu * log(sc->R1 / sc->R0));
                rc = RM_E_BLOWUP;
                goto done;
            }
            rm_omega_rate(m, Kp, om, omd);
            rm_sample smp = {tret, Kp, yv[n], yv[n + 1], om, omd};
            st->t_reached = tret;
            if (fn && (rc = fn(ctx, m, &smp))) goto done;
            if (flag == IDA_ROOT_RETURN) {
                snprintf(err, errlen,
                         "stopped at t = %.6g s: the hoop stretch at R0 reached max_hoop_stretch = %g "
                         "(K = %.6g mm^2); the wall cannot carry lambda0 = %g MPa once its fibres "
                         "have turned (without fibres the limit pressure is mu ln(R1/R0) = %.6g MPa)",
                         tret, sc->max_hoop, yv[n], sc->lambda0, m->mu * log(sc->R1 / sc->R0));
                rc = RM_E_BLOWUP;
                goto done;
            }
        }
    }
done:
    if (mem) {
        long v;
        if (IDAGetNumSteps(mem, &v) == 0) st->steps = v;
        if (IDAGetNumResEvals(mem, &v) == 0) st->res_evals = v;
        if (IDAGetNumJacEvals(mem, &v) == 0) st->jac_evals = v;
        if (IDAGetNumErrTestFails(mem, &v) == 0) st->err_fails = v;
        if (IDAGetNumNonlinSolvConvFails(mem, &v) == 0) st->nl_fails = v;
        IDAFree(&mem);
    }
    if (LS) SUNLinSolFree(LS);
    if (A) SUNMatDestroy(A);
    if (y) N_VDestroy(y);
    if (yp) N_VDestroy(yp);
    if (id) N_VDestroy(id);
    if (atol) N_VDestroy(atol);
    if (sctx) SUNContext_Free(&sctx);
    st->wall_s = rm_wall_seconds() - t0wall;
    return rc;
}

/* The residual and Jacobian as plain arrays, for the tests' finite-difference check. */
int rm_dae_residual(const rm_model *m, const double *y, const double *yp, double *r)
{
    SUNContext sctx;
    if (SUNContext_Create(SUN_COMM_NULL, &sctx)) return -1;
    int N = m->nN + 2, rc;
    N_Vector vy = N_VNew_Serial(N, sctx), vp = N_VNew_Serial(N, sctx), vr = N_VNew_Serial(N, sctx);
    memcpy(N_VGetArrayPointer(vy), y, N * sizeof *y);
    memcpy(N_VGetArrayPointer(vp), yp, N * sizeof *y);
    dae_data ud = {m};
    rc = resfn(0.0, vy, vp, vr, &ud);
    memcpy(r, N_VGetArrayPointer(vr), N * sizeof *r);
    N_VDestroy(vy);
    N_VDestroy(vp);
    N_VDestroy(vr);
    SUNContext_Free(&sctx);
    return rc;
}

int rm_dae_jacobian(const rm_model *m, double cj, const double *y, double *Jd)
{
    SUNContext sctx;
    if (SUNContext_Create(SUN_COMM_NULL, &sctx)) return -1;
    int N = m->nN + 2, rc;
    N_Vector vy = N_VNew_Serial(N, sctx);
    SUNMatrix J = SUNDenseMatrix(N, N, sctx);
    memcpy(N_VGetArrayPointer(vy), y, N * sizeof *y);
    dae_data ud = {m};
    rc = jacfn(0.0, cj, vy, vy, vy, J, &ud, vy, vy, vy);
    for (int i = 0; i < N; i++)
        for (int j = 0; j < N; j++) Jd[i * N + j] = SM_ELEMENT_D(J, i, j);
    SUNMatDestroy(J);
    N_VDestroy(vy);
    SUNContext_Free(&sctx);
    return rc;
}
