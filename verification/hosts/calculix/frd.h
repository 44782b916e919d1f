/* frd.h: reader for CalculiX result files (.frd) written with `*NODE FILE, DOUBLE`, i.e. in
 * binary with every nodal value in double precision (the ASCII form keeps only 6 digits, too
 * few for the 1e-8 host comparisons).  Only what the comparisons need: the node coordinates and
 * every nodal result block (DISP, FORC, STRESS, SDV, ...), one set of blocks per stored
 * increment.  Units are the deck's (here mm, N, MPa). */
#ifndef CCX_FRD_H
#define CCX_FRD_H
#include <stddef.h>

typedef struct frd_block {
    char name[9];      /* "DISP", "STRESS", "FORC", "SDV", ... */
    int step;          /* step number of the 1PSTEP line */
    int inc;           /* increment number within the step (1PSTEP) */
    double time;       /* total time of the block (100CL line: 6 digits only) */
    int ncomp;         /* values per node */
    int nval;          /* nodes with values (< nnode: the others hold NAN) */
    double *val;       /* val[ncomp * (node_index)]: same node order as frd_file.id */
} frd_block;

typedef struct frd_file {
    int nnode;
    int *id;           /* node numbers */
    double *X;         /* X[3*k]: reference coordinates of node id[k] */
    int nblock;
    frd_block *block;
    int complete;      /* 1: the end marker was read; 0 (frd_read_partial only): run cut short */
} frd_file;

/* 0 on success; otherwise nonzero with a message "path: offset N: ..." in err. */
int frd_read(const char *path, frd_file *f, char *err, size_t errlen);
/* The same, but a file cut short (a run that stopped: no end marker, last block truncated)
 * keeps every complete block and sets f->complete = 0; the message of the cut is in err. */
int frd_read_partial(const char *path, frd_file *f, char *err, size_t errlen);
void frd_free(frd_file *f);
/* Index of node number id in f->id, or -1. */
int frd_node_index(const frd_file *f, int id);
/* the result block NAME of (step, increment), or NULL */
const frd_block *frd_find_block(const frd_file *f, const char *name, int step, int inc);
/* bounding box of the reference node coordinates: lo[3], hi[3] (mm) */
void frd_bbox(const frd_file *f, double lo[3], double hi[3]);
/* sum of component comp of block b over the nodes on the face X_a = xa (to 1e-12 relative):
 * a face's reaction (FORC, RFL) */
double frd_face_sum(const frd_file *f, const frd_block *b, int a, double xa, int comp);
#endif
