/* deck.h: what the CalculiX comparison tools need from a deck and a result file: the
 * cartilage material of the deck (name, the 21 mechanical PROPS and the optional 6 thermal
 * PROPS of its UMATHT), CalculiX's routing of the material name, and affine least-squares
 * fits of nodal fields (a homogeneous deformation u = (F - I) X + c, a linear pressure
 * p = p0 + G.X).  Units are the deck's (the shipped decks: um, uN, MPa, s). */
#ifndef CCX_DECK_H
#define CCX_DECK_H
#include "cartumat.h"
#include <stddef.h>

typedef struct ccx_material {
    char name[96];          /* material name as in the deck, upper-cased */
    double props[21];       /* *USER MATERIAL, CONSTANTS=21 */
    int nprops;
    double tprops[6];       /* *USER MATERIAL, TYPE=THERMAL, CONSTANTS=6 (UMATHT) */
    int ntprops;            /* 0: the deck has no UMATHT */
} ccx_material;

/* Reads the (one) cartilage material.  0, or 1 with "file:line: card: message" in err. */
int ccx_read_deck(const char *path, ccx_material *m, char *err, size_t errlen);

/* CalculiX routing (umat_main.f): ABAQUSNL strips 8 characters, ABAQUS 6; the UMAT then sees
 * the rest as CMNAME (UMATHT sees the full name).  *host is set to the prefix. */
const char *ccx_host_cmname(const char *name, const char **host);

/* Least squares v_i(X) = G_ij X_j + c_i over n points X[3k..3k+2] with values
 * v[stride*k + i], i < nv (nv <= 3).  G is nv x 3 row-major, c has nv entries.  Returns the
 * largest absolute fit residual. */
double ccx_fit_affine(int n, const double *X, const double *v, int stride, int nv, double *G,
                      double *c);
/* The uniform material of a deck for the homogeneous comparisons: its PROPS (with perm, also
 * the permeability part of its thermal PROPS) as parameters and the plan at xi = 0.5.  0, or 2
 * with "tool: deck: ..." on stderr (invalid PROPS, a depth-dependent material). */
int ccx_uniform_plan(const char *tool, const char *deck, const ccx_material *m, int perm,
                     cart_params *p, cart_plan *plan);

/* The homogeneous F = I + G (row-major) of nodal displacements u[stride*k + i], i < 3, by
 * ccx_fit_affine; returns its largest residual (mm). */
double ccx_fit_F(int n, const double *X, const double *u, int stride, double F[9]);
#endif
