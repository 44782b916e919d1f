/* linsol.h: a SUNLinearSolver of our own (band LU, UMFPACK, the timing shim) from its table of
 * operations, written once: SUNDIALS' generic object with the eight operations we implement. */
#ifndef FE_LINSOL_H
#define FE_LINSOL_H
#include <sundials/sundials_linearsolver.h>

typedef struct fe_linsol_ops {
    SUNLinearSolver_Type (*gettype)(SUNLinearSolver);
    SUNLinearSolver_ID (*getid)(SUNLinearSolver);
    int (*initialize)(SUNLinearSolver);
    int (*setup)(SUNLinearSolver, SUNMatrix);
    int (*solve)(SUNLinearSolver, SUNMatrix, N_Vector, N_Vector, sunrealtype);
    sunindextype (*lastflag)(SUNLinearSolver);
    int (*space)(SUNLinearSolver, long *, long *);
    int (*free)(SUNLinearSolver);
} fe_linsol_ops;

/* An empty solver carrying ops, or NULL (out of memory); content is the caller's to set. */
static inline SUNLinearSolver fe_linsol_new(SUNContext ctx, const fe_linsol_ops *o)
{
    SUNLinearSolver S = SUNLinSolNewEmpty(ctx);
    if (!S) return NULL;
    S->ops->gettype = o->gettype;
    S->ops->getid = o->getid;
    S->ops->initialize = o->initialize;
    S->ops->setup = o->setup;
    S->ops->solve = o->solve;
    S->ops->lastflag = o->lastflag;
    S->ops->space = o->space;
    S->ops->free = o->free;
    return S;
}
#endif
