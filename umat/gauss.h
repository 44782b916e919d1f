/* gauss.h: Gauss-Legendre rules on [-1, 1], n = 1..GAUSS_NMAX points, as const tables
 * generated at build time by umat/gen_gauss.c (long double Newton on P_n). */
#ifndef CART_GAUSS_H
#define CART_GAUSS_H
#define GAUSS_NMAX 128
/* Nodes ascending and weights of the n-point rule; NULL if n is out of range. */
const double *gauss_nodes(int n);
const double *gauss_weights(int n);
/* Clenshaw-Curtis weights on [0, 1] for the N + 1 nodes t_k = (1 - cos(k pi / N)) / 2,
 * N = 4, 8, 16, 32, 64, 128 (nested under doubling); NULL otherwise. */
#define CC_NMAX 128
const double *cc_weights(int N);
/* cos and sin of 2 pi j / TRIG_N, j = 0..TRIG_N-1 (the phi nodes of trapezoid rules with
 * N | TRIG_N). */
#define TRIG_N 1920
const double *trig_cos(void);
const double *trig_sin(void);
#endif
