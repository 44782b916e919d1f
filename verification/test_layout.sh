#!/bin/sh
# test_layout: nothing outside umat/ includes umat's internal headers.  umat exports
# @EXPORTS@ (the top Makefile's UMAT_EXPORTS: the host API and the project toolkit); every other
# header of umat/ is internal, and the white-box tests that need them live in umat/tests/.
# Also: the README layout table names every top-level folder of the tree and nothing else.
exports="@EXPORTS@"
pass=0; fail=0
ok() { pass=$((pass + 1)); }
ko() { fail=$((fail + 1)); echo "FAIL: $1" >&2; }
internal=""
for h in umat/*.h; do
    b=$(basename "$h")
    case " $exports " in *" $b "*) ;; *) internal="$internal $b" ;; esac
done
[ -n "$internal" ] && ok || ko "no internal headers found in umat/ (run from the repository root)"
bad=""
for f in $(git ls-files '*.c' '*.h' 2>/dev/null | grep -v '^umat/'); do
    for b in $internal; do
        grep -q "^[[:space:]]*#[[:space:]]*include[[:space:]]*\"$b\"" "$f" && bad="$bad $f:$b"
    done
done
[ -z "$bad" ] && ok || ko "internal umat headers included outside umat/:$bad"
# the check can fail: a file that includes an internal header is caught
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
first=$(echo $internal | cut -d' ' -f1)
printf '#include "%s"\n' "$first" > "$tmp/probe.c"
grep -q "^[[:space:]]*#[[:space:]]*include[[:space:]]*\"$first\"" "$tmp/probe.c" && ok || ko "the include scan misses a plain #include"
# README layout table: each top-level folder appears in it
for d in umat reference_fe remodel verification examples; do
    grep -q "^| \`$d/\`" README.md && ok || ko "README layout table lacks $d/"
done
top=$(git ls-files | cut -d/ -f1 | sort -u | tr '\n' ' ')
for t in $top; do
    case "$t" in Makefile|README.md|umat|reference_fe|remodel|verification|examples|.ci|.gitignore) ok ;;
        *) ko "top level holds '$t' (the design card fixes Makefile, umat, reference_fe, remodel, verification, examples, README.md)" ;;
    esac
done
echo "test_layout: $pass passed, $fail failed"
[ $fail -eq 0 ]
