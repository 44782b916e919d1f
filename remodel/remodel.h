/* remodel.h: the fibre-remodelling benchmark of thesis chapter 8 (umat/MODEL.md section 6).
 *
 * A thick-walled incompressible tube, plane strain, inflated by an inner pressure lambda0,
 * r(R, t) = sqrt(R^2 + K(t)).  Per unit reference volume
 *     W = mu/2 (I1 - 3) + phi1R c2 Int_S2 psi(M, omega) H(I4 - 1) (I4 - 1)^2 ds,
 *     mu = phi0R c0 + phi1R c1,
 * and the mean fibre angle omega(R, t) follows d omega/dt = (y_ext - dW/d omega) / Gamma.
 * With M = (sin a cos b, sin a sin b, cos a) in (R, Theta, Z) and C = diag(C_RR, C_TT, 1),
 *     I4 - 1 = sin^2 a g(b),   g(b) = (C_RR - 1) cos^2 b + (C_TT - 1) sin^2 b,
 * so the tension set is a product (all co-latitudes a > 0) x (the b where g > 0), and the
 * sphere integral is the product of an a-integral (the density, remodel/fibre_alpha.c) and a
 * b-integral over the stretched intervals only (remodel/fibre_beta.c).  Every stress and
 * derivative below is derived from this single W (remodel/point.c).
 *
 * Units: mm, MPa (N/mm^2), s, rad (omega0 is read in degrees).  Energies of the tube are per
 * unit axial length: N mm / mm = N.
 */
#ifndef REMODEL_H
#define REMODEL_H
#include <stddef.h>

#define RM_NR_MAX 128      /* radial Gauss nodes (umat/gauss.h tables) */
#define RM_LIST_MAX 64     /* profile times, tracked radii */
#define RM_NODE_MAX (RM_NR_MAX + RM_LIST_MAX + 2)

enum { RM_DENS_GAUSS = 0, RM_DENS_MIRRORED = 1 };

/* return codes of the solver layer */
enum {
    RM_OK = 0,
    RM_E_INPUT = 1,      /* bad scene or options */
    RM_E_NOEQ = 2,       /* no equilibrium K for this pressure (diagnosis in err) */
    RM_E_BLOWUP = 3,     /* hoop stretch passed max_hoop_stretch during the run */
    RM_E_SOLVER = 4,     /* IDA failed (flag name in err) */
    RM_E_IO = 5
};

typedef struct rm_scene {
    /* [geometry] */
    double R0, R1;                 /* reference inner / outer radius, mm */
    /* [material] (Table 8.1) */
    double phi0R, phi1R;           /* volume fractions, - */
    double c0, c1, c2;             /* MPa */
    double s;                      /* spread of the Gaussian in co-latitude, rad */
    int density;                   /* RM_DENS_GAUSS (umat/MODEL.md 6) or RM_DENS_MIRRORED */
    /* [load] */
    double lambda0;                /* inner pressure, MPa */
    /* [remodelling] */
    int remodel;                   /* 0: omega frozen (static inflation) */
    double Gamma;                  /* MPa s / rad^2 */
    double y_ext;                  /* external remodelling force, MPa / rad */
    double omega0;                 /* initial mean fibre angle, rad */
    /* [numerics] */
    int n_radial;                  /* radial Gauss-Legendre nodes */
    double quad_tol;               /* relative tolerance for the angular orders */
    double rtol;                   /* IDA relative tolerance */
    double max_hoop;               /* stop with a diagnosis beyond this hoop stretch at R0 */
    /* [output] */
    double t_end;                  /* s */
    int n_out;                     /* time-series intervals */
    double prof_t[RM_LIST_MAX];    /* profile times, s */
    int n_prof;
    double track_R[RM_LIST_MAX];   /* radii for omega(t), mm */
    int n_track;
    int n_profile;                 /* points per radial profile */
    int plot;                      /* call the plot script */
} rm_scene;

/* Table 8.1 and the numerical defaults. */
void rm_scene_default(rm_scene *sc);
/* Keeps the profile times below t_end and adds t_end (used when profile_times is not given). */
void rm_scene_fit_profiles(rm_scene *sc);
/* Reads an INI scene over the defaults; overrides are "section.key=value" strings that
 * replace or add to the file's values.  0, or RM_E_INPUT with "file:line: key: message" in err. */
int rm_scene_read(rm_scene *sc, const char *path, const char *const *overrides, int n_over,
                  char *err, size_t errlen);
/* The same from INI text (tests). */
int rm_scene_parse(rm_scene *sc, const char *name, const char *text, char *err, size_t errlen);
/* Range checks; 0 or RM_E_INPUT with a message naming the key. */
int rm_scene_check(const rm_scene *sc, char *err, size_t errlen);

/* The discretised model: scene + radial rule + angular orders (fixed for the run).
 * The DAE carries omega at nN nodes: first the nR radial Gauss nodes, which carry the
 * integrals (constraint, energies), then the walls R0, R1 and the tracked radii with weight 0:
 * omega there obeys the same local law, so it is exact rather than interpolated.  Every
 * omega array below has nN entries. */
typedef struct rm_model {
    rm_scene sc;
    double mu;                     /* phi0R c0 + phi1R c1, MPa */
    int nR, nN;
    double R[RM_NODE_MAX];         /* nodes, mm (the Gauss nodes ascending, then the others) */
    double wR[RM_NODE_MAX];        /* quadrature weights, mm (0 beyond nR) */
    double bw[RM_NR_MAX];          /* barycentric interpolation weights of the Gauss nodes */
    int n_alpha;                   /* Gauss points per co-latitude panel */
    int n_beta;                    /* Gauss points per stretched longitude interval */
    double kcut;                   /* the density is cut where it is exp(-kcut^2/2) of its peak */
} rm_model;

/* Builds the radial rule and chooses n_alpha, n_beta from quad_tol.  0 or RM_E_INPUT. */
int rm_model_init(rm_model *m, const rm_scene *sc, char *err, size_t errlen);

/* ---- fibre_alpha.c: the orientation density in co-latitude ---------------------------
 * Moments over the density psi(a; omega) (weight sin a da on [0, pi/2]) of h = sin^4 a. */
typedef struct rm_amom {
    double h;      /* <sin^4 a>, - */
    double dh;     /* d<h>/d omega, 1/rad */
    double d2h;    /* d^2<h>/d omega^2, 1/rad^2 */
    double mean;   /* <a>, the mean co-latitude, rad */
    double hz;     /* <sin^2 a cos^2 a>, - (axial stress) */
    int points;    /* quadrature points used */
} rm_amom;
void rm_alpha_moments(const rm_scene *sc, int n_alpha, double kcut, double omega, rm_amom *am);

/* ---- fibre_beta.c: the stretched longitudes --------------------------------------------
 * Integrals over {b in [0, 2 pi): g(b) > 0}, g = A cos^2 b + B sin^2 b (A = C_RR - 1,
 * B = C_TT - 1), of cos^4 b, cos^2 b sin^2 b, sin^4 b; Gauss-Legendre on the closed-form
 * intervals, so the integrand is smooth where it is integrated; also of cos^2 b, sin^2 b. */
typedef struct rm_bmom {
    double B40, B22, B04;   /* rad */
    double B20, B02;        /* rad */
    double lo, hi;          /* the stretched interval in [0, pi/2] (empty: lo = hi) */
} rm_bmom;
void rm_beta_moments(int n_beta, double A, double B, rm_bmom *bm);

/* ---- point.c: energy and stress at one material point ---------------------------------- */
typedef struct rm_point {
    double R, r, lam;          /* mm, mm, hoop stretch r/R */
    double W;                  /* MPa */
    double dW_dlam, d2W_dlam2; /* derivatives of W(lam, omega) along the isochoric path, MPa */
    double dW_dom, d2W_dom2;   /* MPa/rad, MPa/rad^2 (fixed deformation) */
    double d2W_domdlam;        /* MPa/rad */
    double sd_rr, sd_tt, sd_zz; /* extra Cauchy stress 2 F dW/dC F^T, MPa */
    double mean_alpha;         /* <a>, rad */
} rm_point;
/* W at a general C = diag(C_RR, C_TT, 1) and its partial derivatives (tests, stresses). */
void rm_energy_C(const rm_model *m, double C_RR, double C_TT, double omega, double *W,
                 double *dW_dCRR, double *dW_dCTT);
/* The point at reference radius R (mm) for the constant K (mm^2).  0, or -1 if the motion
 * is impossible there (R^2 + K <= 0) or a result is not finite. */
int rm_point_eval(const rm_model *m, double R, double K, double omega, rm_point *pt);

/* ---- tube.c: the pressure constraint, K, profiles, energies ---------------------------- */
/* c(K; omega) = Int_R0^R1 (dW/dlam)/r dR - lambda0 (MPa) at the radial nodes, and its
 * derivatives dc/dK (MPa/mm^2), dc/domega_j (MPa/rad, may be NULL). -1 if impossible. */
int rm_constraint(const rm_model *m, double K, const double *omega, double *c, double *dc_dK,
                  double *dc_dom);
/* Solves c(K; omega) = 0, starting from *K if finite.  0, or RM_E_NOEQ with a diagnosis. */
int rm_solve_K(const rm_model *m, const double *omega, double *K, char *err, size_t errlen);
/* omega at any R in [R0, R1]: the node value at a node, else barycentric Lagrange on the
 * Gauss nodes. */
double rm_interp(const rm_model *m, const double *omega, double R);

typedef struct rm_profile {
    double R, r, omega, mean_alpha;   /* mm, mm, rad, rad */
    double srr, stt, szz, p;          /* Cauchy stresses and the pressure p = sd_rr - srr, MPa */
    double sd_rr, sd_tt, sd_zz;       /* extra stresses 2 F dW/dC F^T, MPa */
    double Prr, Ptt;                  /* first Piola, MPa */
    double p_dev;                     /* the thesis' pressure (8.9), sigma = -p_dev I + dev sigma^d:
                                       * p - tr(sigma^d)/3, MPa */
} rm_profile;
/* sigma_rr(R) = -lambda0 + Int_R0^R (dW/dlam)/r dR'.  0 or -1. */
int rm_profile_at(const rm_model *m, double K, const double *omega, double R, rm_profile *pr);
/* Radial equilibrium in first-Piola form, dP_rr/dR + (P_rr - P_tt)/R, by a 6th-order central
 * difference of the profile (MPa/mm); R must be at least 3h inside the wall. */
int rm_equilibrium_residual(const rm_model *m, double K, const double *omega, double R,
                            double h, double *res);

typedef struct rm_energy {
    double stored;       /* Int W dV per unit length, N */
    double work;         /* lambda0 * (cavity volume change) = lambda0 pi K, N */
    double total;        /* stored - work, N */
    double lyapunov;     /* total - y_ext Int omega dV, N */
    double rate;         /* d(lyapunov)/dt = -Gamma Int omega_dot^2 dV, N/s */
} rm_energy;
int rm_energies(const rm_model *m, double K, const double *omega, rm_energy *e);
/* d omega/dt at each node from the law (rad/s); 0 or -1. */
int rm_omega_rate(const rm_model *m, double K, const double *omega, double *omega_dot);
/* The closed-form neo-Hookean tube (c2 = 0): lambda0 as a function of K, and the stresses. */
double rm_nh_pressure(double mu, double R0, double R1, double K);
void rm_nh_profile(double mu, double R0, double lambda0, double K, double R, double *srr,
                   double *stt, double *p);

/* ---- dae.c: omega at the nodes (differential), K (algebraic), D (dissipation) with IDA -- */
typedef struct rm_sample {
    double t;                 /* s */
    double K;                 /* mm^2, re-solved from the constraint at the output */
    double K_ida;             /* mm^2, as IDA returned it */
    double D;                 /* dissipated energy Int_0^t Gamma Int omega_dot^2 dV dt, N */
    const double *omega;      /* rad, at the nN nodes */
    const double *omega_dot;  /* rad/s */
} rm_sample;
typedef int (*rm_output_fn)(void *ctx, const rm_model *m, const rm_sample *smp);
typedef struct rm_stats {
    long steps, res_evals, jac_evals, err_fails, nl_fails;
    double wall_s;            /* wall time of the integration, s */
    double t_reached;         /* s */
} rm_stats;
/* Integrates from 0 through the ascending times tout[0..nout) (tout[0] may be 0), calling
 * fn at each (fn != 0 stops the run with that code).  0 or an RM_E_* code with err. */
int rm_run(const rm_model *m, const double *tout, int nout, rm_output_fn fn, void *ctx,
           rm_stats *st, char *err, size_t errlen);
/* The DAE residual and its analytic Jacobian dF/dy + cj dF/dy' (row-major N x N, N = nN + 2)
 * on plain arrays, for the finite-difference test.  0, or nonzero if not evaluable. */
int rm_dae_residual(const rm_model *m, const double *y, const double *yp, double *r);
int rm_dae_jacobian(const rm_model *m, double cj, const double *y, double *Jdense);
/* The consistent initial state: omega0 at every node and K from the constraint. */
int rm_initial_state(const rm_model *m, double *omega, double *K, char *err, size_t errlen);

/* ---- output.c: the CSV files of a run ---------------------------------------------------- */
typedef struct rm_writer rm_writer;
rm_writer *rm_writer_open(const rm_model *m, const char *dir, char *err, size_t errlen);
int rm_writer_sample(void *w, const rm_model *m, const rm_sample *smp);   /* rm_output_fn */
int rm_writer_close(rm_writer *w, const rm_stats *st, int status, const char *msg);
double rm_wall_seconds(void);
#endif
