#!/bin/sh
# soak.sh BINDIR N: N runs of reference_fe on the example scenes with varied meshes, effects
# and tolerances, each stopped by SIGINT or SIGTERM at a random time (or completed); after
# every run series.csv must be valid: '#' comment lines, the column header, and rows of 11
# finite numbers.  Prints the runs, how many were interrupted, and the invalid series (0).
bin=$1; n=${2:-40}
tmp=$(mktemp -d); bad=0; intr=0; done_=0
set -- examples/thesis_unconfined.ini examples/confined_linear.ini examples/unconfined_linear.ini examples/perm_validation.ini
scenes="$*"
i=0
while [ $i -lt "$n" ]; do
    i=$((i + 1))
    k=$(( (i - 1) % 4 + 1 )); sc=$(echo $scenes | cut -d' ' -f$k)
    nr=$(( 4 + i % 9 )); nz=$(( 3 + i % 5 ))
    case $((i % 4)) in 0) eff="--set effects.fluid=off";; 1) eff="--set material.perm_model=holmes_mow";;
                       2) eff="--set material.fibres=iso";; *) eff="";; esac
    sig=INT; [ $((i % 2)) -eq 0 ] && sig=TERM
    t=$(awk -v s=$i 'BEGIN { srand(s); printf "%.3f", 0.02 + 0.35 * rand() }')
    out=$tmp/run$i
    timeout -s $sig "$t" "$bin/reference_fe" "$sc" --quiet --out "$out" --set mesh.nr=$nr \
        --set mesh.nz=$nz --set outputs.vtk_times=1 $eff >/dev/null 2>&1
    rc=$?
    [ $rc -eq 0 ] && done_=$((done_ + 1)) || intr=$((intr + 1))
    if [ -f "$out/series.csv" ]; then
        awk -F, '/^#/ { next } !h { h = 1; if (NF != 11 || $1 != "time_s") bad = 1; next }
                 { if (NF != 11) bad = 1; for (j = 1; j <= NF; j++) if ($j !~ /^-?[0-9.]+([eE][-+]?[0-9]+)?$/) bad = 1 }
                 END { exit bad || !h }' "$out/series.csv" || { bad=$((bad + 1)); echo "invalid: $sc ($eff, $sig at $t s)"; }
    else
        bad=$((bad + 1)); echo "no series.csv: $sc ($eff, $sig at $t s, exit $rc)"
    fi
    rm -rf "$out"
done
rm -rf "$tmp"
echo "soak: $n runs, $intr interrupted, $done_ completed, $bad invalid series.csv"
[ $bad -eq 0 ]
