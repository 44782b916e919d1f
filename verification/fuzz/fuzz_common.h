/* fuzz_common.h: what every libFuzzer harness of verification/fuzz/ shares.
 *
 *  - the exit(3) path: umat_ and umatht_ end the job through cart_umat_fatal (invalid PROPS,
 *    NTENS, NSTATV, NTGRD), which calls the host's Abaqus XIT routine when one is linked (a
 *    weak xit_) before exit(3).  The harness is that host: its xit_ jumps back into the
 *    harness, so a rejection is counted, not a process exit (which libFuzzer would report as
 *    "fuzz target exited");
 *  - a byte reader with defaults (an input shorter than the structure keeps the default of
 *    every field it does not reach, so the seeds are short and mutations stay meaningful);
 *  - the findings: fz_finding() prints one "fuzz: FINDING <class>: ..." line and aborts, so
 *    libFuzzer stops, saves the input as crash-<sha1> and verification/fuzz/run.sh counts it;
 *  - counters printed at exit: "fuzz-stats: <target> calls N ok N inadmissible N rejected N",
 *    rejected = the exit(3) path intercepted (umat_, umatht_) or CART_E_PARAM (plans, files).
 * The counters are per process and touched by the fuzzing thread only. */
#ifndef CART_FUZZ_COMMON_H
#define CART_FUZZ_COMMON_H
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);
int LLVMFuzzerInitialize(int *argc, char ***argv);
void xit_(void);

static jmp_buf fz_jmp;
static int fz_armed;
static long fz_calls, fz_ok, fz_bad, fz_fatal;
static const char *fz_name = "?";

/* Abaqus XIT, as the host provides it: back to the harness (never returns) */
void xit_(void)
{
    if (fz_armed) {
        fz_armed = 0;
        longjmp(fz_jmp, 1);
    }
    fprintf(stderr, "fuzz: FINDING fatal-outside-call: xit_ called outside a fuzzed call\n");
    abort();
}

static void fz_stats(void)
{
    fprintf(stderr, "fuzz-stats: %s calls %ld ok %ld inadmissible %ld rejected %ld\n", fz_name,
            fz_calls, fz_ok, fz_bad, fz_fatal);
}

static void fz_init(const char *name)
{
    fz_name = name;
    setenv("CARTUMAT_QUIET", "1", 1);
    atexit(fz_stats);
}

static void fz_finding(const char *cls, const char *fmt, ...) __attribute__((format(printf, 2, 3), noreturn));
static void fz_finding(const char *cls, const char *fmt, ...)
{
    char msg[1024];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    fprintf(stderr, "fuzz: FINDING %s: %s\n", cls, msg);
    abort();
}

/* the input as a stream of fields, each with a default when the bytes run out */
typedef struct {
    const uint8_t *p;
    size_t n;
} fz_in;

static inline uint8_t fz_u8(fz_in *in, uint8_t def)
{
    if (!in->n) return def;
    in->n--;
    return *in->p++;
}

static inline double fz_f64(fz_in *in, double def)
{
    if (in->n < 8) {
        in->n = 0;
        return def;
    }
    double v;
    memcpy(&v, in->p, 8);
    in->p += 8;
    in->n -= 8;
    return v;
}

static inline int fz_all_finite(const double *v, int n)
{
    for (int i = 0; i < n; i++)
        if (!isfinite(v[i])) return 0;
    return 1;
}

/* a rejection message: printable ASCII, starting with the input's name and a colon */
static inline void fz_check_message(const char *what, const char *name, const char *err)
{
    size_t ln = strlen(name);
    if (!*err) fz_finding("message", "%s: rejected without a message", what);
    for (const char *c = err; *c; c++)
        if ((unsigned char)*c < 0x20 || (unsigned char)*c > 0x7e)
            fz_finding("message", "%s: control character 0x%02x in '%s'", what, (unsigned char)*c, err);
    if (strncmp(err, name, ln) || err[ln] != ':')
        fz_finding("message", "%s: message without the file:line: key location: '%s'", what, err);
}
#endif
