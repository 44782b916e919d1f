/* test_fastmath.c: the table-based special functions of umat/fastmath.h (used in the sphere
 * rule's hot loop) against full-accuracy references: Dawson's integral against its positive
 * series in long double (and density.c's asymptotic series beyond 12), erf and sin/cos against
 * libm, over their whole working ranges. */
#include "density.h"
#include "fastmath.h"
#include "testlib.h"

/* Dawson's integral in long double: exp(-y^2) sum y^(2n+1) / (n! (2n+1)), positive terms */
static double dawson_ld(double yd)
{
    long double y = yd, y2 = y * y, t = y, s = y;
    for (int n = 1; n < 4000; n++) {
        t *= y2 / n;
        long double term = t / (2 * n + 1);
        s += term;
        if (term < 1e-21L * s) break;
    }
    return (double)(expl(-y2) * s);
}

int main(void)
{
    double wd = 0, we = 0, ws = 0;
    for (int i = 0; i <= 200000; i++) {
        double y = 20.0 * i / 200000.0;
        double d = y < 12.0 ? dawson_ld(y) : dawson(y);   /* the asymptotic branch is exact there */
        if (y > 0) wd = fmax(wd, fabs(fm_dawson(y) - d) / d);
        we = fmax(we, fabs(fm_erf(0.4 * y) - erf(0.4 * y)));
        double x = -100.0 + 200.0 * i / 200000.0, s, c;
        fm_sincos(x, &s, &c);
        ws = fmax(ws, fmax(fabs(s - sin(x)), fabs(c - cos(x))));
    }
    CHECK(wd < 1e-15, "Dawson: worst relative error %.2e", wd);
    CHECK(we < 1e-15, "erf: worst absolute error %.2e", we);
    CHECK(ws < 1e-15, "sincos: worst absolute error %.2e", ws);
    /* the piece boundaries are continuous */
    double jump = 0;
    for (int j = 1; j < FM_DAWSON_PIECES; j++) {
        double y = 0.5 * j, e = 1e-15 * y;
        jump = fmax(jump, fabs(fm_dawson(y + e) - fm_dawson(y - e)) / fm_dawson(y));
    }
    CHECK(jump < 1e-14, "Dawson pieces jump by %.2e", jump);
    printf("fastmath: Dawson %.2e (relative), erf %.2e, sincos %.2e (absolute)\n", wd, we, ws);
    return tl_report("test_fastmath");
}
