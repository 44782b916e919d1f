#!/bin/sh
# test_amalgamation: the one-file library (make amalgamation) is what an Abaqus user passes
# with user=FILE.  It must compile alone with `cc -c -std=c11` (no include path, no flags), with
# the project's warnings as errors too, export exactly names of the public surface, and be
# usable by a host: a tiny C host calls umat_ from it and gets the archive's stress.
amalg=@AMALG@; liba=@LIBA@; ldflags="@LDFLAGS@"   # the archive is the sanitizer build under SAN=1
pass=0; fail=0
ok() { pass=$((pass + 1)); }
ko() { fail=$((fail + 1)); echo "FAIL: $1" >&2; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
cp "$amalg" "$tmp/cartumat.c"
(cd "$tmp" && cc -c -std=c11 cartumat.c -o plain.o 2>err) && ok || ko "cc -c -std=c11 fails: $(head -c 600 "$tmp/err")"
(cd "$tmp" && cc -c -std=c11 -O2 -Wall -Wextra -Werror -Wshadow -Wstrict-prototypes -Wmissing-prototypes -pedantic cartumat.c -o strict.o 2>err) \
    && ok || ko "strict warnings: $(head -c 600 "$tmp/err")"
if [ -f "$tmp/plain.o" ]; then
    nm -g --defined-only "$tmp/plain.o" | awk 'NF == 3 {print $3}' | sort > "$tmp/names"
    bad=$(grep -Ev '^(umat_|umatht_|cart_[A-Za-z0-9_]+)$' "$tmp/names" | tr '\n' ' ')
    [ -z "$bad" ] && ok || ko "amalgamation exports non-public names: $bad"
    nm -g --defined-only "$liba" | awk 'NF == 3 {print $3}' | sort > "$tmp/lib"
    extra=$(comm -23 "$tmp/names" "$tmp/lib" | tr '\n' ' ')
    [ -z "$extra" ] && ok || ko "amalgamation exports names the library does not: $extra"
    # internal cart_ helpers of the archive are not in the amalgamation's surface
    for s in cart_admissible cart_plan_build cart_umat_pack; do
        grep -qx "$s" "$tmp/names" && ko "internal $s is global in the amalgamation" || ok
    done
    for s in umat_ umatht_ cart_point cart_permeability cart_umat_batch cart_params_from_ini; do
        grep -qx "$s" "$tmp/names" && ok || ko "amalgamation lacks $s"
    done
    cat > "$tmp/host.c" <<'C'
#include "cartumat.h"
#include <stdio.h>
int main(void)
{
    cart_params p; cart_plan pl; cart_result r; char err[256];
    cart_params_default(&p);
    double F[9] = {1, 0, 0, 0, 1, 0, 0, 0, 0.9};
    if (cart_plan_init(&pl, &p, 0.5, err, sizeof err) || cart_point(&pl, F, CART_FRAME_SPATIAL, CART_WANT_ALL, &r)) return 1;
    printf("%.17g\n", r.stress[2]);
    return 0;
}
C
    cp "$(dirname "$amalg")/cartumat.h" "$tmp/"
    if cc -std=c11 -I"$tmp" "$tmp/host.c" "$tmp/plain.o" -lm -lpthread -o "$tmp/host_a" 2>"$tmp/err" &&
       cc -std=c11 $ldflags -I"$tmp" "$tmp/host.c" "$liba" -lm -lpthread -o "$tmp/host_l" 2>>"$tmp/err"; then
        a=$("$tmp/host_a"); l=$("$tmp/host_l")
        [ -n "$a" ] && [ "$a" = "$l" ] && ok || ko "host stress differs: amalgamation '$a', archive '$l'"
    else
        ko "host does not link: $(head -c 600 "$tmp/err")"
    fi
fi
echo "test_amalgamation: $pass passed, $fail failed"
[ $fail -eq 0 ]
