/* test_sun_compat.c: sun_compat.h compiles against the SUNDIALS we build with (-Werror), its
 * types are the ones the code assumes, and the error handler it installs is the one IDA calls
 * (and the only one: nothing is printed by a default handler). */
#include "sun_compat.h"
#include "testlib.h"
#include <nvector/nvector_serial.h>
#include <string.h>

_Static_assert(_Generic((sunrealtype)0, double: 1, default: 0), "sunrealtype must be double");
_Static_assert(sizeof(sunbooleantype) == sizeof(int), "sunbooleantype is an int");

typedef struct seen {
    int calls, code;
    char function[64];
} seen;

static void handler(int code, const char *module, const char *function, const char *msg, void *ud)
{
    seen *s = ud;
    (void)module;
    (void)msg;
    s->calls++;
    s->code = code;
    snprintf(s->function, sizeof s->function, "%s", function);
}

static int res(sunrealtype t, N_Vector y, N_Vector yp, N_Vector r, void *ud)
{
    (void)t;
    (void)ud;
    NV_Ith_S(r, 0) = NV_Ith_S(yp, 0) + NV_Ith_S(y, 0);
    return 0;
}

int main(void)
{
    printf("SUNDIALS %s (major %d)\n", SUNDIALS_VERSION, SUNDIALS_VERSION_MAJOR);
    SUNContext ctx = NULL;
    CHECK(SUNContext_Create(SUN_COMM_NULL, &ctx) == 0 && ctx, "SUNContext_Create(SUN_COMM_NULL)");
    N_Vector y = N_VNew_Serial(1, ctx), yp = N_VNew_Serial(1, ctx);
    N_VConst(1.0, y);
    N_VConst(-1.0, yp);
    void *mem = IDACreate(ctx);
    CHECK(mem != NULL, "IDACreate");
    CHECK(IDAInit(mem, res, 0.0, y, yp) == IDA_SUCCESS, "IDAInit");
    seen s = {0};
    sunc_err_handler h = {handler, &s};
    CHECK(sunc_ida_set_err_handler(mem, ctx, &h) == 0, "sunc_ida_set_err_handler");
    /* a negative tolerance is an input error that IDA reports through the handler */
    int rc = IDASStolerances(mem, -1.0, 1.0);
    CHECK(rc == IDA_ILL_INPUT, "IDASStolerances(rtol < 0) = %d", rc);
    CHECK(s.calls == 1 && s.code == IDA_ILL_INPUT, "handler called %d times, code %d", s.calls, s.code);
    CHECK(strstr(s.function, "IDASStolerances") != NULL, "handler got function '%s'", s.function);
    IDAFree(&mem);
    N_VDestroy(y);
    N_VDestroy(yp);
    SUNContext_Free(&ctx);
    return tl_report("test_sun_compat");
}
