#!/bin/sh
# verify_hosts.sh CCX CCX_DUMMY COMPARE MATPOINT RUNDIR DARCY BIPHASIC TERZAGHI HISTORY PROPS
# REFERENCE_FE: runs the CalculiX decks of
# examples/calculix/decks with CCX (ccx relinked with libcartumat), checks the UMAT banner and
# the quiet ABAQUSNL wrapper, compares each run with the C API (COMPARE = ccx_compare) and the
# uniaxial runs also with the material-point driver (MATPOINT, decks/material.ini), and runs
# a negative control with CCX_DUMMY (the same ccx linked without libcartumat, i.e. with
# CalculiX's dummy umat.f) that must be caught.  The Darcy decks (UMATHT permeability after a
# mechanical step) are checked with DARCY (= ccx_darcy) and their mechanical step with COMPARE;
# the Terzaghi column runs in BIPHASIC (= ccx_biphasic) and is checked with TERZAGHI
# (= ccx_terzaghi) against the exact solution of the time-discrete problem.  The drained thesis
# cylinder is compared with REFERENCE_FE's drained run of examples/thesis_unconfined.ini
# (HISTORY = ccx_history for the force and zonal strains, PROPS = ccx_props for the block).  (The longer
# unconfined-compression study is biphasic_study.sh, make verify-biphasic.)  One PASS/FAIL line per case, a closing
# "N passed, N failed" line, and RUNDIR/summary.txt; exit status 1 on any miss.
set -u
CCX=$1 DUMMY=$2 CMP=$3 MP=$4 RUN=$5 DARCY=$6 BIPHASIC=$7 TERZ=$8 HIST=$9 PROPS=${10} REFFE=${11}
ROOT=$(cd "$(dirname "$0")/../../.." && pwd)
HERE=$(cd "$(dirname "$0")" && pwd)
USER_DIR=$ROOT/examples/calculix   # what a user copies: decks, README
DECKS=$USER_DIR/decks
case $CCX in /*) ;; *) CCX=$PWD/$CCX ;; esac
case $DUMMY in /*) ;; *) DUMMY=$PWD/$DUMMY ;; esac
case $CMP in /*) ;; *) CMP=$PWD/$CMP ;; esac
case $MP in /*) ;; *) MP=$PWD/$MP ;; esac
case $DARCY in /*) ;; *) DARCY=$PWD/$DARCY ;; esac
case $BIPHASIC in /*) ;; *) BIPHASIC=$PWD/$BIPHASIC ;; esac
case $TERZ in /*) ;; *) TERZ=$PWD/$TERZ ;; esac
case $HIST in /*) ;; *) HIST=$PWD/$HIST ;; esac
case $PROPS in /*) ;; *) PROPS=$PWD/$PROPS ;; esac
case $REFFE in /*) ;; *) REFFE=$PWD/$REFFE ;; esac
mkdir -p "$RUN"
SUMMARY=$RUN/summary.txt
: > "$SUMMARY"
# two results threads: the UMAT must be re-entrant (CalculiX calls it from pthreads)
export OMP_NUM_THREADS=2
unset CARTUMAT_QUIET
npass=0 nfail=0

say() { echo "$*"; echo "$*" >> "$SUMMARY"; }
# a check's verdict line, counted
pass() { say "$*"; npass=$((npass + 1)); }
fail() { say "$*"; nfail=$((nfail + 1)); }

# run_ccx BIN NAME: fresh directory, run, leave ccx.log / ccx.err there; returns ccx's status
run_ccx() {
    d=$RUN/$2
    rm -rf "$d" && mkdir -p "$d" && cp "$DECKS/$2.inp" "$d/" || return 99
    (cd "$d" && "$1" -i "$2" > ccx.log 2> ccx.err)
}

# iterations: "increments I, iterations <= M, cut-backs C" from the .cvg table
iters() {
    awk 'NR > 4 && NF >= 4 { n[$2] += 1; if ($3 > 1) cb[$2] = 1 }
         END { m = 0; c = 0; i = 0
               for (k in n) { i++; if (n[k] > m) m = n[k] }
               for (k in cb) c++
               printf "%d increments, <= %d iterations each, %d cut back", i, m, c }' "$1"
}

# run_case NAME "B STRETCH" [ccx_compare options]: B STRETCH (uniaxial cases) also runs the
# material-point driver along the same path and compares the axial nominal stress
run_case() {
    name=$1; mp=$2; shift 2
    d=$RUN/$name
    t0=$(date +%s.%N)
    run_ccx "$CCX" "$name"; rc=$?
    t1=$(date +%s.%N)
    secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
    why=""
    [ $rc = 0 ] && grep -q "Job finished" "$d/ccx.log" || why="ccx exit status $rc (see $d/ccx.log)"
    nb=$(grep -c '^cartumat .*: Federico-Grillo cartilage UMAT loaded$' "$d/ccx.err" 2>/dev/null)
    [ -n "$why" ] || [ "$nb" = 1 ] || why="banner printed $nb times, expected once"
    nq=$(grep -c 'umat_abaqusnl' "$d/ccx.log" 2>/dev/null)
    [ -n "$why" ] || [ "$nq" = 0 ] || why="ccx printed $nq 'umat_abaqusnl' lines: noisy wrapper linked"
    if [ -z "$why" ]; then
        line=$("$CMP" --deck "$d/$name.inp" --frd "$d/$name.frd" --label "$name" \
               --csv "$d/compare.csv" "$@" 2> "$d/compare.err"); crc=$?
        [ -n "$line" ] || line="FAIL $name: $(cat "$d/compare.err")"
        it=$(iters "$d/$name.cvg")
        if [ $crc = 0 ] && [ -n "$mp" ]; then
            set -- $mp
            if "$MP" "$DECKS/material.ini" --set b="$1" --path uniaxial --from 1 --to "$2" \
                   --steps 10 --axis 3 --out "$d/matpoint.csv" 2> "$d/matpoint.err"; then
                mline=$(/usr/bin/python3 "$HERE/compare_matpoint.py" "$d/compare.csv" \
                        "$d/matpoint.csv"); crc=$?
            else
                mline="FAIL matpoint: $(cat "$d/matpoint.err")"; crc=1
            fi
            line="$line; $mline"
            [ $crc = 0 ] || line="FAIL ${line#PASS }"
        fi
        if [ $crc = 0 ]; then
            pass "$line; ccx: $it, $secs s"; return
        fi
        fail "$line; ccx: $it"; return
    fi
    fail "FAIL $name: $why"
}

# run_darcy NAME: step 1 mechanical (checked by COMPARE), step 2 steady Darcy flow through
# our umatht_ (checked by DARCY against cart_permeability at the same F)
run_darcy() {
    name=$1
    d=$RUN/$name
    t0=$(date +%s.%N)
    run_ccx "$CCX" "$name"; rc=$?
    t1=$(date +%s.%N)
    secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.2f", b - a }')
    why=""
    [ $rc = 0 ] && grep -q "Job finished" "$d/ccx.log" || why="ccx exit status $rc (see $d/ccx.log)"
    nb=$(grep -c '^cartumat .*: Federico-Grillo cartilage UMAT loaded$' "$d/ccx.err" 2>/dev/null)
    [ -n "$why" ] || [ "$nb" = 1 ] || why="banner printed $nb times, expected once"
    if [ -z "$why" ]; then
        line=$("$DARCY" --deck "$d/$name.inp" --frd "$d/$name.frd" --label "$name" \
               --csv "$d/darcy.csv" 2> "$d/darcy.err"); drc=$?
        [ -n "$line" ] || line="FAIL $name: $(cat "$d/darcy.err")"
        mline=$("$CMP" --deck "$d/$name.inp" --frd "$d/$name.frd" --label "step 1" \
                --csv "$d/compare.csv" 2> "$d/compare.err"); crc=$?
        [ -n "$mline" ] || mline="FAIL step 1: $(cat "$d/compare.err")"
        mline=$(echo "$mline" | sed 's/ (ccx extrapolation factor [^)]*)//; s/, homogeneity.*//')
        if [ $drc = 0 ] && [ $crc = 0 ]; then
            pass "$line; mechanical $mline; ccx $secs s"; return
        fi
        fail "FAIL ${line#PASS }; mechanical $mline"; return
    fi
    fail "FAIL $name: $why"
}

# terz_check NAME: ccx_terzaghi on the run of NAME against the exact solution of the
# time-discrete (backward Euler) problem; run_terzaghi NAME: run it in ccx_biphasic and check
terz_check() {
    d=$RUN/$1
    s0=$(awk -F, '/^ETOP, P2,/ { print $3 }' "$d/$1.inp")
    dt=$(awk -F, '/^\*COUPLED/ { getline; print $1 }' "$d/$1.inp")
    "$TERZ" --deck "$d/$1.inp" --frd "$d/$1.frd" --sigma0 "$s0" --backward-euler "$dt" \
        --tol 1e-3 --label "$1" --csv "$d/terzaghi.csv" 2> "$d/terzaghi.err"
}
run_terzaghi() {
    name=$1
    d=$RUN/$name
    t0=$(date +%s.%N)
    run_ccx "$BIPHASIC" "$name"; rc=$?
    t1=$(date +%s.%N)
    secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
    it=$(iters "$d/$name.cvg")
    if [ $rc = 0 ] && grep -q "Job finished" "$d/ccx.log"; then
        line=$(terz_check "$name"); trc=$?
        [ -n "$line" ] || line="FAIL $name: $(cat "$d/terzaghi.err")"
        if [ $trc = 0 ]; then
            pass "$line; ccx: $it, $secs s"; return
        fi
        fail "$line; ccx: $it"; return
    fi
    fail "FAIL $name: ccx_biphasic exit status $rc (see $d/ccx.log)"
}
# plain_coupling NAME: CalculiX's own staggered coupling without the storage must fail
plain_coupling() {
    name=$1
    d=$RUN/$name
    run_ccx "$BIPHASIC" "$name"; rc=$?
    why=$(grep -m1 -o 'solution seems to diverge' "$d/ccx.log")
    if [ $rc != 0 ] || ! grep -q "Job finished" "$d/ccx.log"; then
        line=$(terz_check "$name" 2>/dev/null | sed -n 's/.*\(settlement error [^ ]*\).*\(base pressure error [^ ]*\).*/\1, \2/p')
        pass "PASS negative control: plain staggered coupling (no storage) fails: ccx_biphasic exit $rc (${why:-stopped}) after $(iters "$d/$name.cvg")${line:+; stored increments: $line}"
    elif line=$(terz_check "$name"); then
        fail "FAIL negative control: plain staggered coupling matched Terzaghi ($line)"
    else
        pass "PASS negative control: plain staggered coupling is wrong -- ${line#FAIL }"
    fi
}

# drained_thesis NAME: issue 6 part 2, the drained thesis cylinder (base bonded, 15 %) in ccx
# against reference_fe's drained run of the thesis scene on the same mesh density (its 12 x 8
# elements, Q8); the deck's PROPS must be ccx_props of the scene's [material]
drained_thesis() {
    name=$1
    d=$RUN/$name
    scene=$ROOT/examples/thesis_unconfined.ini
    t0=$(date +%s.%N)
    run_ccx "$CCX" "$name"; rc=$?
    t1=$(date +%s.%N)
    secs=$(awk -v a="$t0" -v b="$t1" 'BEGIN { printf "%.1f", b - a }')
    if [ $rc != 0 ] || ! grep -q "Job finished" "$d/ccx.log"; then
        fail "FAIL $name: ccx exit status $rc (see $d/ccx.log)"; return
    fi
    want=$("$PROPS" "$scene" --depth-axis 3 --length-scale 1000 --thickness 1 | sed -n 2,4p |
           tr ',' '\n' | awk 'NF { printf "%.15g\n", $1 }')
    have=$("$CMP" --deck "$d/$name.inp" --props | awk '{ printf "%.15g\n", $3 }')
    if [ -z "$want" ] || [ "$want" != "$have" ]; then
        fail "FAIL $name: the deck's PROPS are not ccx_props of $scene"; return
    fi
    if ! "$REFFE" "$scene" --set effects.fluid=off --set mesh.element=q8 --quiet \
            --out "$d/reference_fe" > "$d/reference_fe.log" 2>&1; then
        fail "FAIL $name: reference_fe failed (see $d/reference_fe.log)"; return
    fi
    "$HIST" --frd "$d/$name.frd" --face 3 --line 1 --zones 0,500,900,1000 --out "$d/history.csv" \
        2> "$d/history.err" || { fail "FAIL $name: $(cat "$d/history.err")"; return; }
    line=$(/usr/bin/python3 "$HERE/compare_drained.py" "$d/history.csv" \
           "$d/reference_fe/series.csv" 5 --tol 5e-3); crc=$?
    it=$(iters "$d/$name.cvg")
    if [ $crc = 0 ]; then
        pass "$line; PROPS = ccx_props of the scene; ccx: $it, $secs s"
    else
        fail "${line:-FAIL $name: compare_drained.py exit $crc}"
    fi
}

# negative control: CalculiX's own dummy umat.f must be detected (no banner; the comparison
# must fail because SDV(2) is not 1 and the stresses differ)
negative_control() {
    name=tension_b5_c3d8_tl
    d=$RUN/dummy_$name
    rm -rf "$d" && mkdir -p "$d" && cp "$DECKS/$name.inp" "$d/"
    (cd "$d" && "$DUMMY" -i "$name" > ccx.log 2> ccx.err)
    nb=$(grep -c 'Federico-Grillo cartilage UMAT loaded' "$d/ccx.err")
    "$CMP" --deck "$d/$name.inp" --frd "$d/$name.frd" --label dummy > "$d/compare.txt" \
        2> "$d/compare.err"; crc=$?
    if [ "$nb" = 0 ] && [ $crc != 0 ]; then
        pass "PASS negative control: ccx linked without libcartumat (CalculiX's dummy umat.f) is caught: no banner, ccx_compare exit $crc ($(head -1 "$d/compare.err"))"
    else
        fail "FAIL negative control: dummy-linked ccx not detected (banner lines $nb, ccx_compare exit $crc)"
    fi
}

# expect_reject CHECKER NAME WHAT: our ccx on deck NAME, which breaks a convention on purpose;
# the checker (ccx_compare, ccx_darcy) must reject it with exit status 1
expect_reject() {
    chk=$1 name=$2 what=$3 cname=$(basename "$1")
    d=$RUN/$name
    run_ccx "$CCX" "$name"
    line=$("$chk" --deck "$d/$name.inp" --frd "$d/$name.frd" --label "$name" 2> "$d/$cname.err"); rc=$?
    if [ $rc = 1 ]; then
        pass "PASS negative control: $what rejected -- ${line#FAIL }"
    else
        fail "FAIL negative control: $what not rejected ($cname exit $rc: $line $(cat "$d/$cname.err"))"
    fi
}

# the block to copy in README.md is what the tension deck uses and what the PROPS check accepts
readme_block() {
    blk=$(sed -n '/^    \*USER MATERIAL, CONSTANTS=21/,/^    \*DEPVAR/p' "$USER_DIR/README.md" | sed 's/^    //')
    deck=$(sed -n '/^\*USER MATERIAL, CONSTANTS=21/,/^\*DEPVAR/p' "$DECKS/tension_b5_c3d8_tl.inp")
    props=$(printf '%s\n' "$blk" | grep -v '^\*' | tr -d ' ' | tr '\n' ',')
    if [ -n "$blk" ] && [ "$blk" = "$deck" ] && "$MP" --check-props "$props" > /dev/null 2>&1; then
        pass "PASS README.md PROPS block: same as decks/tension_b5_c3d8_tl.inp, accepted by matpoint --check-props"
    else
        fail "FAIL README.md PROPS block differs from the deck or is rejected by matpoint --check-props"
    fi
}

echo "verify-hosts: CalculiX 2.20 with libcartumat ($CCX); runs in $RUN"
# phase 1: homogeneous states, both CalculiX conventions, compared with the C API
for m in tl nl; do
    run_case tension_b5_c3d8_$m "5 1.2" --uniaxial 3
    run_case compression_bm5_c3d8_$m "-5 0.8" --uniaxial 3
    run_case rotated_b5_c3d8_$m ""
done
run_case tension_b5_block_c3d20_tl "5 1.2" --uniaxial 3
run_case compression_bm5_block_c3d8_nl "-5 0.8" --uniaxial 3
# phase 2: Darcy flow through the pre-compressed sample, UMATHT permeability
for model in hm_ fibre_; do
    el=c3d8; [ $model = fibre_ ] && el=c3d20
    for b in b5 bm5; do
        for w in along across; do run_darcy darcy_$model${b}_${w}_$el; done
    done
done
run_darcy darcy_fibre_b5_rotated_c3d8
# phase 3: the transient biphasic problem (ccx_biphasic)
run_terzaghi terzaghi_c3d20r
plain_coupling terzaghi_c3d20r_plain
# issue 6 part 2: drained thesis cylinder against the reference FE
drained_thesis thesis_drained_sector_c3d20
negative_control
# negative control 2: the Abaqus convention (Cauchy from DFGRD1 + Jaumann tangent) in an
# ABAQUSNL material applies the rotation twice; ccx_compare must reject it
expect_reject "$CMP" rotated_b5_c3d8_abq_in_nl "wrong convention"
# negative control 3: the Abaqus UMATHT convention (spatial k on CalculiX's reference gradient)
# in the rotated Darcy deck (every node prescribed, so ccx's solve cannot hide it); ccx_darcy
# must reject it
expect_reject "$DARCY" darcy_fibre_b5_rotated_c3d8_abq "Abaqus UMATHT convention"
readme_block
say "verify-hosts: $npass passed, $nfail failed"
[ $nfail = 0 ]
