/* test_bad_input.c: every invalid PROPS gets one message naming the parameter and its value
 * and a defined failure (cart_umat_point returns CART_E_PARAM; umat_ prints the message and
 * exits with status 3); a malformed INI is rejected with file, line and key, by the library
 * and by matpoint. */
#include "cartumat.h"
#include "testmat.h"
#include "umat_call.h"
#include <stdlib.h>
#include <sys/wait.h>
#include <unistd.h>

static double good[21];

static void props_case(int idx, double v, const char *want1, const char *want2)
{
    double pr[21];
    memcpy(pr, good, sizeof pr);
    pr[idx - 1] = v;
    double sv[16] = {0}, X[3] = {0, 0, 0.5}, F[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    cart_result r;
    char err[512] = "";
    int rc = cart_umat_point(pr, 21, sv, 16, X, F, CART_FRAME_SPATIAL, &r, err, sizeof err);
    CHECK(rc == CART_E_PARAM && strstr(err, want1) && (!want2 || strstr(err, want2)),
          "PROPS(%d) = %g: rc %d, message '%s' lacks '%s'/'%s'", idx, v, rc, err, want1, want2 ? want2 : "");
}

/* run umat_ in a child with bad PROPS: exit status 3 and the message on stderr */
static void fatal_case(void)
{
    int fd[2];
    if (pipe(fd)) return;
    pid_t pid = fork();
    if (pid == 0) {
        dup2(fd[1], 2);
        close(fd[0]);
        double pr[21];
        memcpy(pr, good, sizeof pr);
        pr[6] = 0.05;   /* J_crit below phi_sR */
        umat_io io;
        memset(&io, 0, sizeof io);
        io.F[0] = io.F[4] = io.F[8] = 1.0;
        io.ntens = 6;
        io.nstatv = 16;
        io.pnewdt = 1e30;
        io.cmname = "CART";
        umat_call(&io, pr, 21);
        _exit(0);
    }
    close(fd[1]);
    char buf[2048] = "";
    ssize_t n, tot = 0;
    while ((n = read(fd[0], buf + tot, sizeof buf - 1 - (size_t)tot)) > 0) tot += n;
    buf[tot] = 0;
    close(fd[0]);
    int st = 0;
    waitpid(pid, &st, 0);
    CHECK(WIFEXITED(st) && WEXITSTATUS(st) == 3, "umat_ with bad PROPS: exit status %d", WEXITSTATUS(st));
    CHECK(strstr(buf, "J_crit") && strstr(buf, "0.05") && strstr(buf, "PROPS(7)"),
          "umat_ fatal message: '%s'", buf);
}

static void ini_case(const char *text, const char *want_line, const char *want_key)
{
    char path[] = "/tmp/cart_bad_XXXXXX";
    int fd = mkstemp(path);
    if (fd < 0) return;
    if (write(fd, text, strlen(text)) < 0) {}
    close(fd);
    cart_params p;
    char err[512] = "";
    int rc = cart_params_from_ini(&p, path, err, sizeof err);
    char where[600];
    snprintf(where, sizeof where, "%s:%s", path, want_line);
    CHECK(rc == CART_E_PARAM && strstr(err, where) && (!want_key || strstr(err, want_key)),
          "INI error '%s' lacks '%s' / '%s'", err, where, want_key ? want_key : "");
    unlink(path);
}

static void matpoint_case(const char *argv0)
{
    char path[32], buf[1024];
    int st = tl_matpoint(argv0, "[material]\nb = 2\nE1 = 10 MPa\n", "--F '1 0 0 0 1 0 0 0 1'", "2>&1",
                         path, buf, sizeof buf);
    char want[600];
    snprintf(want, sizeof want, "%s:3: E1:", path);
    CHECK(WEXITSTATUS(st) == 2 && strstr(buf, want), "matpoint on a bad INI: status %d, '%s'", WEXITSTATUS(st), buf);
    unlink(path);
}

int main(int argc, char **argv)
{
    (void)argc;
    setenv("CARTUMAT_QUIET", "1", 1);
    cart_params p;
    cart_params_default(&p);
    char err[512];
    CHECK(cart_params_to_props(&p, good, err, sizeof err) == 0, "defaults: %s", err);
    double sv[16] = {0}, X[3] = {0}, F[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1};
    cart_result r;
    CHECK(cart_umat_point(good, 21, sv, 16, X, F, 0, &r, err, sizeof err) == CART_OK, "defaults rejected: %s", err);
    CHECK(cart_umat_point(good, 20, sv, 16, X, F, 0, &r, err, sizeof err) == CART_E_PARAM &&
              strstr(err, "NPROPS = 20"), "NPROPS too small: '%s'", err);
    CHECK(cart_umat_point(good, 21, sv, 1, X, F, 0, &r, err, sizeof err) == CART_E_PARAM &&
              strstr(err, "NSTATV = 1"), "NSTATV too small: '%s'", err);
    props_case(1, -0.5, "H_A0exp", "-0.5");
    props_case(2, 0.5, "nu0", "0.5");
    props_case(3, 0.0, "beta", "PROPS(3)");
    props_case(4, -1.0, "E1", "-1");
    props_case(6, -2.0, "c1b", "-2");
    props_case(7, 0.1, "J_crit", "0.1");
    props_case(7, 1.2, "J_crit", "1.2");
    props_case(8, 1.0, "q", "PROPS(8)");
    props_case(8, 2.5, "q", "2.5");
    props_case(9, 0.0, "r", "PROPS(9)");
    props_case(9, 1.5, "r", "1.5");
    props_case(10, 0.0, "phi0R", "PROPS(10)");
    props_case(11, 0.99, "phi0R + phi1R", NULL);
    props_case(12, 5000.0, "b", "5000");
    props_case(16, 4.0, "depth_axis", "4");
    props_case(18, 0.0, "thickness", "PROPS(18)");
    props_case(19, 3.0, "fibres", "3");
    props_case(20, 16.0, "switches", "16");
    props_case(21, 0.0, "sphere_tol", "PROPS(21)");
    props_case(21, 2.5, "sphere_tol", "2.5");
    props_case(5, NAN, "PROPS(5)", "not finite");
    props_case(4, 0.1, "c1b", "(7.49)");   /* a tiny E1 makes the derived c1b negative */
    fatal_case();

    ini_case("[material]\nb = 2\nE1 = abc\n", "3: E1:", "number");
    ini_case("[material]\nnu0 0.1\n", "2:", "key = value");
    ini_case("[material]\nb = 1\nfoo = 3\n", "3: foo:", "unknown key");
    ini_case("[material]\nb = 1\nb = 2\n", "3: b:", "duplicate");
    ini_case("[materal]\nb = 1\n", "2: b:", "unknown section");
    ini_case("[material]\ndepth_b = on\nb = 3\n", "3: b:", "depth_b");
    ini_case("[material]\ndepth_b = on\nb_table = 0:1 0.5\n", "3: b_table:", NULL);
    ini_case("[material]\nfibres = some\n", "2: fibres:", "off, iso, full");
    ini_case("[material]\nK = 1 0\n", "2: K:", "3 numbers");
    matpoint_case(argv[0]);
    return tl_report("test_bad_input");
}
