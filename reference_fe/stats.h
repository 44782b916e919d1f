/* stats.h: what a run cost.  Times in seconds (CLOCK_MONOTONIC wall time, summed over threads
 * for the per-point parts). */
#ifndef FE_STATS_H
#define FE_STATS_H
#include <time.h>

typedef struct fe_stats {
    double t_solid;       /* s in umat_ (and the DDSDDE conversion) */
    double t_perm;        /* s in cart_permeability */
    double t_assembly;    /* s wall in fe_eval (includes the two above, divided over threads) */
    double t_lsetup;      /* s LU factorisations */
    double t_lsolve;      /* s triangular solves */
    long n_solid;         /* umat_ calls */
    long n_solid_cached;  /* solid evaluations reused by the Jacobian */
    long n_perm, n_perm_tangent;
    long n_res, n_jac;    /* residual and Jacobian evaluations */
    long n_lsetup, n_lsolve;
    double t_rates;       /* s in the consistent-rate problems (assembly and solves) */
    long n_rates;
    double lu_nnz;        /* sparse LU: entries of L + U (diagonal once) of the last factorisation */
    double lu_flops;      /* its floating-point operations */
} fe_stats;

static inline double fe_now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static inline void fe_stats_add(fe_stats *a, const fe_stats *b)
{
    a->t_solid += b->t_solid;
    a->t_perm += b->t_perm;
    a->n_solid += b->n_solid;
    a->n_solid_cached += b->n_solid_cached;
    a->n_perm += b->n_perm;
    a->n_perm_tangent += b->n_perm_tangent;
}
#endif
