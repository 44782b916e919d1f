/* testlib.h: the few helpers every test uses.  A test binary is a set of CHECKs; it ends by
 * printing "N passed, N failed" (verification/run_tests.sh sums these lines) and returns
 * nonzero if anything failed.  CHECK_REL compares numbers with a relative tolerance and
 * prints both values when it fails. */
#ifndef CART_TESTLIB_H
#define CART_TESTLIB_H
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

static int tl_pass, tl_fail;

#define CHECK(cond, ...)                                                        \
    do {                                                                        \
        if (cond) tl_pass++;                                                    \
        else {                                                                  \
            tl_fail++;                                                          \
            fprintf(stderr, "FAIL %s:%d: ", __FILE__, __LINE__);                \
            fprintf(stderr, __VA_ARGS__);                                       \
            fprintf(stderr, "\n");                                              \
        }                                                                       \
    } while (0)

/* |a - b| <= tol * max(|b|, floor) */
#define CHECK_REL(a, b, tol, floor, what)                                       \
    do {                                                                        \
        double a_ = (a), b_ = (b);                                              \
        double s_ = fmax(fabs(b_), (floor));                                    \
        CHECK(isfinite(a_) && fabs(a_ - b_) <= (tol) * s_,                      \
              "%s: got %.15g, expected %.15g (rel %.3g > %.3g)", (what), a_, b_, \
              fabs(a_ - b_) / s_, (double)(tol));                               \
    } while (0)

static inline int tl_report(const char *name)
{
    printf("%s: %d passed, %d failed\n", name, tl_pass, tl_fail);
    return tl_fail != 0;
}

/* deterministic pseudo-random numbers (no global state beyond the caller's seed) */
static inline double tl_rand(unsigned long long *s)
{
    *s = *s * 6364136223846793005ULL + 1442695040888963407ULL;
    return (double)(*s >> 11) / 9007199254740992.0;
}

/* Runs the matpoint beside argv0 on a temporary INI file holding ini_text (its name in path,
 * removed again by the caller), with args; stdout and stderr as `redirect` says (e.g. "2>&1")
 * into out.  The wait status, or -1 if nothing ran. */
static inline int tl_matpoint(const char *argv0, const char *ini_text, const char *args,
                              const char *redirect, char path[32], char *out, size_t outlen)
{
    char dir[512], cmd[1400];
    snprintf(dir, sizeof dir, "%s", argv0);
    snprintf(path, 32, "/tmp/cart_mp_XXXXXX");
    out[0] = 0;
    char *sl = strrchr(dir, '/');
    int fd = sl ? mkstemp(path) : -1;
    if (fd < 0) return -1;
    *sl = 0;
    if (write(fd, ini_text, strlen(ini_text)) < 0) {}
    close(fd);
    snprintf(cmd, sizeof cmd, "%s/matpoint %s %s %s", dir, path, args, redirect);
    FILE *f = popen(cmd, "r");
    size_t n = f ? fread(out, 1, outlen - 1, f) : 0;
    out[n] = 0;
    return f ? pclose(f) : -1;
}
#endif
