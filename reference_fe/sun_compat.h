/* sun_compat.h: the few SUNDIALS names that differ between 6.x and 7.x, in one place.
 *
 * Used by every file that calls SUNDIALS (reference_fe/ and remodel/; remodel adds
 * -Ireference_fe).  It lives here because reference_fe is the project's main SUNDIALS user.
 * Built and tested against Debian 12's libsundials-dev 6.4.1; the 7.x branch follows the
 * SUNDIALS 7.0 release notes (realtype and booleantype removed, SUNContext_Create takes a
 * SUNComm, IDASetErrHandlerFn replaced by the context's error-handler stack).
 *
 *   sunrealtype, sunbooleantype   use these names (present since 6.0; 7.x has only these)
 *   SUN_COMM_NULL                 SUNContext_Create(SUN_COMM_NULL, &ctx) in both
 *   sunc_err_handler              one error callback type for both, installed by
 *   sunc_ida_set_err_handler()    (6.x: IDASetErrHandlerFn; 7.x: SUNContext_PushErrHandler,
 *                                 after clearing the default handler that prints to stderr,
 *                                 as 6.x's IDASetErrHandlerFn replaced the default one)
 */
#ifndef SUN_COMPAT_H
#define SUN_COMPAT_H
#include <ida/ida.h>
#include <stddef.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sundials/sundials_types.h>

#if !defined(SUNDIALS_VERSION_MAJOR) || SUNDIALS_VERSION_MAJOR < 6
#error "SUNDIALS 6 or later is required (SUNContext)"
#endif

#if SUNDIALS_VERSION_MAJOR < 7
/* 7.x: SUNComm, SUN_COMM_NULL; 6.x: void *comm, NULL for no MPI */
#ifndef SUN_COMM_NULL
#define SUN_COMM_NULL NULL
#endif
#endif

/* error callback: code < 0 for errors; module may be "" (7.x passes the source file instead) */
typedef void (*sunc_err_fn)(int code, const char *module, const char *function, const char *msg,
                            void *user_data);
/* must live as long as the IDA memory / context it is installed in */
typedef struct sunc_err_handler {
    sunc_err_fn fn;
    void *user_data;
} sunc_err_handler;

#if SUNDIALS_VERSION_MAJOR >= 7
static inline void sunc_err_trampoline(int line, const char *func, const char *file, const char *msg,
                                SUNErrCode code, void *ud, SUNContext ctx)
{
    const sunc_err_handler *h = ud;
    (void)line;
    (void)ctx;
    h->fn((int)code, file ? file : "", func ? func : "", msg ? msg : "", h->user_data);
}
#else
static inline void sunc_err_trampoline(int code, const char *module, const char *function, char *msg,
                                void *ud)
{
    const sunc_err_handler *h = ud;
    h->fn(code, module ? module : "", function ? function : "", msg ? msg : "", h->user_data);
}
#endif

/* install h (fn, user_data filled by the caller) for the IDA memory ida_mem created in ctx;
 * returns 0 on success */
static inline int sunc_ida_set_err_handler(void *ida_mem, SUNContext ctx, sunc_err_handler *h)
{
#if SUNDIALS_VERSION_MAJOR >= 7
    (void)ida_mem;
    if (SUNContext_ClearErrHandlers(ctx)) return -1;
    return SUNContext_PushErrHandler(ctx, sunc_err_trampoline, h) ? -1 : 0;
#else
    (void)ctx;
    return IDASetErrHandlerFn(ida_mem, sunc_err_trampoline, h);
#endif
}
#endif
