#!/bin/sh
# test_symbols: what a host links sees only our public surface (umat/cartumat.h).  Every
# global symbol that libcartumat.a and libcartumat.so define must be umat_, umatht_ or
# cart_*; the Abaqus entries must be there; and a host may define its own helpers with the
# names we use inside (here: ini_read, mat3_det) and still link against the archive.
liba=@LIBA@; libso=@LIBSO@; ldflags="@LDFLAGS@"
pass=0; fail=0
ok() { pass=$((pass + 1)); }
ko() { fail=$((fail + 1)); echo "FAIL: $1" >&2; }
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
nm -g --defined-only "$liba" | awk 'NF == 3 {print $3}' | sort -u > "$tmp/a"
nm -D -g --defined-only "$libso" | awk 'NF == 3 {print $3}' | sort -u > "$tmp/so"
for f in a so; do
    bad=$(grep -Ev '^(umat_|umatht_|cart_[A-Za-z0-9_]+)$' "$tmp/$f" | head -n 20 | tr '\n' ' ')
    [ -z "$bad" ] && ok || ko "lib $f exports names outside the public surface: $bad"
    for s in umat_ umatht_ cart_point cart_permeability cart_umat_batch cart_perm_batch; do
        grep -qx "$s" "$tmp/$f" && ok || ko "lib $f does not export $s"
    done
    n=$(wc -l < "$tmp/$f")
    [ "$n" -ge 20 ] && ok || ko "lib $f exports only $n names (listing broken?)"
done
# a host with its own ini_read and mat3_det links and keeps its own
cat > "$tmp/host.c" <<'C'
#include <stdio.h>
int ini_read(void);
double mat3_det(const double *a);
int ini_read(void) { return 42; }
double mat3_det(const double *a) { return a[0] * 0.0 - 7.0; }
void umat_(void);
int main(void) { double a[9] = {0}; void (*u)(void) = umat_; printf("%d %g %d\n", ini_read(), mat3_det(a), u != 0); return 0; }
C
if ${CC:-cc} -std=c11 $ldflags -o "$tmp/host" "$tmp/host.c" "$liba" -lm -lpthread 2>"$tmp/err"; then
    out=$("$tmp/host")
    [ "$out" = "42 -7 1" ] && ok || ko "host's own helpers replaced: printed '$out'"
else
    ko "a host with its own ini_read / mat3_det does not link: $(head -c 400 "$tmp/err")"
fi
echo "test_symbols: $pass passed, $fail failed"
[ $fail -eq 0 ]
