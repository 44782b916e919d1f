#!/bin/sh
# run.sh FUZZDIR SECONDS TARGET...: runs each libFuzzer target for SECONDS (one after the
# other), corpus in FUZZDIR/corpus/TARGET, seeds from FUZZDIR/seeds/TARGET and the committed
# verification/fuzz/corpus/TARGET; prints per target the executions, the corpus size, the
# findings (crashes incl. sanitizer reports, non-finite outputs, broken messages) and the
# exit(3) rejections intercepted, and a markdown table into FUZZDIR/report.md.
# Exit status 1 if any target found anything.  Environment: FUZZ_FLAGS (extra libFuzzer flags).
dir=$1; secs=$2; shift 2
here=$(cd "$(dirname "$0")" && pwd)
report=$dir/report.md
bad=0
printf '| target | seconds | executions | exec/s | corpus | crashes | non-finite | other findings | rejected (exit(3) intercepted, CART_E_PARAM) |\n|---|---|---|---|---|---|---|---|---|\n' > "$report"
for t in "$@"; do
    bin=$dir/bin/fuzz_$t
    corpus=$dir/corpus/$t
    art=$dir/artifacts/$t
    log=$dir/fuzz_$t.log
    mkdir -p "$corpus" "$art" "$dir/seeds/$t" "$here/corpus/$t"
    rm -f "$art"/crash-* "$art"/leak-* "$art"/timeout-* "$art"/oom-*
    "$bin" -max_total_time="$secs" -timeout=20 -rss_limit_mb=2048 -print_final_stats=1 \
        -use_value_profile=1 -artifact_prefix="$art/" $FUZZ_FLAGS \
        "$corpus" "$dir/seeds/$t" "$here/corpus/$t" > "$log" 2>&1
    rc=$?
    execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -n 1)
    rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -n 1)
    ncorp=$(ls "$corpus" | wc -l)
    crashes=$(ls "$art" | grep -c -E '^(crash|leak|timeout|oom)-')
    nonfin=$(grep -c 'FINDING nonfinite' "$log")
    other=$(grep 'FINDING' "$log" | grep -c -v 'FINDING nonfinite')
    fatal=$(sed -n 's/^fuzz-stats: .* rejected \([0-9]*\).*/\1/p' "$log" | tail -n 1)
    printf '%-13s %4ss  %10s executions (%s/s)  corpus %5s  crashes %s  non-finite %s  other %s  rejected %s\n' \
        "$t" "$secs" "${execs:-?}" "${rate:-?}" "$ncorp" "$crashes" "$nonfin" "$other" "${fatal:-?}"
    printf '| %s | %s | %s | %s | %s | %s | %s | %s | %s |\n' "$t" "$secs" "${execs:-?}" "${rate:-?}" \
        "$ncorp" "$crashes" "$nonfin" "$other" "${fatal:-?}" >> "$report"
    if [ "$rc" -ne 0 ] || [ "$crashes" -ne 0 ] || [ -z "$execs" ]; then
        bad=1
        echo "== $t: exit $rc; the finding (log $log, input in $art):"
        grep -E 'FINDING|ERROR|runtime error|SUMMARY' "$log" | head -n 5
    fi
done
[ $bad -eq 0 ] && echo "fuzz: no findings" || echo "fuzz: FINDINGS (see above)"
exit $bad
