#!/bin/sh
# biphasic_study.sh BIPHASIC HISTORY ANALYTIC RUNDIR: the transient biphasic problem in CalculiX
# (ccx_biphasic, README "The transient biphasic problem") on the thesis' small-strain
# validation case: Armstrong, Lai & Mow (1984) frictionless unconfined compression of a linear
# biphasic cylinder (0.5 % in a 30 s ramp, held to 1200 s), decks/unconfined_sector_c3d20r.inp,
# against analytic_biphasic's series.  Writes RUNDIR/unconfined.csv (ccx history),
# RUNDIR/armstrong.csv, RUNDIR/unconfined.png and one PASS/FAIL line (also in
# RUNDIR/summary.txt); exit status 1 on a miss.  About 1 minute on 2 cores.
set -u
BIP=$1 HIST=$2 ANA=$3 RUN=$4
HERE=$(cd "$(dirname "$0")" && pwd)
DECKS=$(cd "$HERE/../../../examples/calculix/decks" && pwd)
case $BIP in /*) ;; *) BIP=$PWD/$BIP ;; esac
case $HIST in /*) ;; *) HIST=$PWD/$HIST ;; esac
case $ANA in /*) ;; *) ANA=$PWD/$ANA ;; esac
name=unconfined_sector_c3d20r
d=$RUN/$name
rm -rf "$d" && mkdir -p "$d" && cp "$DECKS/$name.inp" "$d/" || exit 2
export OMP_NUM_THREADS=2
echo "biphasic study: $name in $BIP (about 1 minute; progress in $d/$name.sta)" >&2
t0=$(date +%s)
(cd "$d" && "$BIP" -i "$name" > ccx.log 2> ccx.err); rc=$?
t1=$(date +%s)
"$HIST" --frd "$d/$name.frd" --face 3 --line 1 --out "$RUN/unconfined.csv" || exit 1
"$ANA" unconfined --dt 1 --tend 1200 > "$RUN/armstrong.csv" 2> /dev/null || exit 1
line=$(/usr/bin/python3 "$HERE/compare_unconfined.py" "$RUN/unconfined.csv" "$RUN/armstrong.csv" \
       10 --tol 0.02 --plot "$RUN/unconfined.png"); crc=$?
it=$(awk 'NR > 4 && NF >= 4 { n[$1 " " $2]++; s++ } END { m = 0; for (k in n) if (n[k] > m) m = n[k];
          printf "%d increments, %d iterations in all, <= %d each", length(n), s, m }' "$d/$name.cvg")
[ $rc = 0 ] || { line="FAIL $name: ccx_biphasic exit status $rc (see $d/ccx.log); $line"; crc=1; }
echo "$line; ccx: $it, $((t1 - t0)) s" | tee "$RUN/summary.txt"
exit $crc
