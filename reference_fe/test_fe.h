/* test_fe.h: what the reference_fe tests share. */
#ifndef FE_TEST_FE_H
#define FE_TEST_FE_H
#include <stdio.h>
#include <unistd.h>

/* Remove what a test run wrote into its scratch output directory (CSV, VTK series), then it. */
static inline void fe_test_remove_outputs(const char *dir)
{
    char path[600];
    static const char *const names[] = {"series.csv", "summary.txt", "fields.pvd"};
    for (int i = 0; i < 3; i++) {
        snprintf(path, sizeof path, "%s/%s", dir, names[i]);
        unlink(path);
    }
    for (int k = 1; k < 10; k++) {
        snprintf(path, sizeof path, "%s/fields_%04d.vtu", dir, k);
        unlink(path);
    }
    rmdir(dir);
}
#endif
