/* test_orders (white-box): the rule orders are guarded float-to-int conversions.  The order of
 * the structure integral at an infinite or NaN anisotropy kappa of C (the smallest eigenvalue
 * underflowed) is the largest rule, not undefined behaviour (issue 12, class 5). */
#include "internal.h"
#include "testlib.h"
#include <math.h>

int main(void)
{
    cart_params p;
    cart_params_default(&p);
    cart_plan pl;
    char err[512];
    CHECK(cart_plan_init(&pl, &p, 0.5, err, sizeof err) == 0, "plan: %s", err);
    CHECK(cart_z_order(&pl, HUGE_VAL) == 64, "z order at kappa = inf: %d", cart_z_order(&pl, HUGE_VAL));
    CHECK(cart_z_order(&pl, NAN) == 64, "z order at kappa = NaN: %d", cart_z_order(&pl, NAN));
    CHECK(cart_z_order(&pl, 1e300) == 64 && cart_z_order(&pl, 1.0) >= 4,
          "z order at kappa = 1e300: %d, at 1: %d", cart_z_order(&pl, 1e300), cart_z_order(&pl, 1.0));
    int prev = 0, mono = 1;
    for (double k = 1.0; k < 1e6; k *= 1.7) {
        int n = cart_z_order(&pl, k);
        mono &= n >= prev && n >= 1 && n <= 64;
        prev = n;
    }
    CHECK(mono, "z order not monotone in kappa or out of [1, 64]");
    return tl_report("test_orders");
}
