/* sparse.h: the compressed-sparse-column pattern of the Jacobian (every pair of unknowns that
 * share an element) and, per element, where each entry of its matrix goes.  For the sparse LUs
 * (linear = klu, umfpack, auto); the assembly writes through fe_matrix.emap. */
#ifndef FE_SPARSE_H
#define FE_SPARSE_H
#include "model.h"

typedef struct fe_csc {
    int n, nnz;
    int *colptr, *rowind;   /* n + 1 and nnz entries, rows sorted within a column */
    int *emap;              /* nel x nde x nde: position in the value array, or -1 */
} fe_csc;

/* 0 or -1 (out of memory, message in err) */
int fe_csc_build(fe_csc *c, const fe_model *m, char *err, size_t errlen);
void fe_csc_free(fe_csc *c);
#endif
