#!/usr/bin/env bash
# Tests scripts/compare_bench.py with two fake benchmark binaries whose times move together
# by a factor of 2 from one round to the next, as the machine's phases do, while "new" takes
# 0.8, 0.9, 1.0 and 0.9 of "old" in rounds 1–4: the ratios must be paired within rounds
# (median 0.9, quartiles 0.875 and 0.925, where the ratio of the medians is 0.967), and the
# medians must follow the rounds. Then its bad inputs. Usage: compare_bench_test.sh SOURCE_DIR
set -euo pipefail
compare="$1/scripts/compare_bench.py"
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT

fail() { echo "compare_bench_test: FAIL: $*" >&2; exit 1; }

# fake NAME SCALES EXTRA_BENCHMARK ERROR: a benchmark binary printing Google Benchmark's JSON,
# 10 µs and 200 ns times SCALES[r] times 2^r in round r (two calls per round, counted in a
# shared file); EXTRA_BENCHMARK adds one benchmark of its own, ERROR reports one as failed.
fake() {
  cat >"$tmp/$1" <<FAKE
#!/usr/bin/env bash
[[ " \$* " == *" --benchmark_format=json "* ]] || exit 3
calls=\$(cat "$tmp/calls" 2>/dev/null || echo 0)
echo \$((calls + 1)) >"$tmp/calls"
python3 - "\$((calls / 2))" <<'PY'
import json, sys
r = int(sys.argv[1]) % 4
scale = $2[r] * 2.0 ** r
benches = [{"name": "BM_A", "run_type": "iteration", "cpu_time": 10.0 * scale,
            "time_unit": "us"},
           {"name": "BM_B", "run_type": "iteration", "cpu_time": 200.0 * scale,
            "time_unit": "ns", "error_occurred": $4, "error_message": "not optimal"},
           {"name": "BM_B_mean", "run_type": "aggregate", "cpu_time": 1.0, "time_unit": "ns"}]
if "$3" == "yes":
    benches.append({"name": "BM_OnlyHere", "run_type": "iteration", "cpu_time": 1.0,
                    "time_unit": "us"})
print(json.dumps({"context": {}, "benchmarks": benches}))
PY
FAKE
  chmod +x "$tmp/$1"
}

fake old "[1.0, 1.0, 1.0, 1.0]" no False
fake new "[0.8, 0.9, 1.0, 0.9]" yes False
"$compare" --rounds 4 --min-time 0.01 --json "$tmp/summary.json" "$tmp/old" "$tmp/new" \
  >"$tmp/table" || fail "exit status $? on the fakes"
python3 - "$tmp/summary.json" <<'PY' || fail "summary: $(cat "$tmp/summary.json")"
import json, sys
s = json.load(open(sys.argv[1]))["benchmarks"]
assert sorted(s) == ["BM_A", "BM_B"], sorted(s)
for name, old in (("BM_A", 10.0), ("BM_B", 0.2)):
    b = s[name]
    assert b["rounds"] == 4, b
    for key, value in (("ratio_median", 0.9), ("ratio_q1", 0.875), ("ratio_q3", 0.925)):
        assert abs(b[key] - value) < 1e-12, (name, key, b[key])
    assert abs(b["old_median_us"] - 3.0 * old) < 1e-12, (name, b)  # of 1, 2, 4, 8
    assert abs(b["old_min_us"] - old) < 1e-12, (name, b)
    assert abs(b["new_median_us"] - 2.9 * old) < 1e-12, (name, b)  # of 0.8, 1.8, 4, 7.2
    assert abs(b["new_min_us"] - 0.8 * old) < 1e-12, (name, b)
PY
grep -q "^BM_A .* 0.9000 \[0.8750, 0.9250\]$" "$tmp/table" || fail "table: $(cat "$tmp/table")"

# Fails unless compare_bench.py exits with STATUS and names WHAT on stderr.
expect_error() {
  local status_wanted=$1 what=$2 status=0
  shift 2
  "$compare" "$@" >/dev/null 2>"$tmp/stderr" || status=$?
  [[ $status == "$status_wanted" ]] || fail "exit status $status on $*, expected $status_wanted"
  grep -q -- "$what" "$tmp/stderr" \
    || fail "the error on $* does not name $what: $(cat "$tmp/stderr")"
  [[ $(wc -l <"$tmp/stderr") == 1 ]] || fail "not a one-line error on $*"
}

expect_error 2 "$tmp/missing" --rounds 1 "$tmp/missing" "$tmp/new"
expect_error 2 "--rounds" --rounds 0 "$tmp/old" "$tmp/new"
expect_error 2 "--min-time" --min-time 0 "$tmp/old" "$tmp/new"
fake broken "[1.0, 1.0, 1.0, 1.0]" no True
expect_error 1 "BM_B: not optimal" --rounds 1 --min-time 0.01 "$tmp/old" "$tmp/broken"
printf '#!/usr/bin/env bash\nexit 7\n' >"$tmp/crashing" && chmod +x "$tmp/crashing"
expect_error 1 "exit code 7" --rounds 1 --min-time 0.01 "$tmp/crashing" "$tmp/new"
printf '#!/usr/bin/env bash\necho "{}"\n' >"$tmp/empty" && chmod +x "$tmp/empty"
expect_error 1 "no benchmark matches" --rounds 1 --min-time 0.01 "$tmp/empty" "$tmp/new"
printf '#!/usr/bin/env bash\necho "Failed to match" >&2\n' >"$tmp/silent" && chmod +x "$tmp/silent"
expect_error 1 "no benchmark matches" --rounds 1 --min-time 0.01 "$tmp/silent" "$tmp/new"
printf '#!/usr/bin/env bash\necho "not json"\n' >"$tmp/garbled" && chmod +x "$tmp/garbled"
expect_error 1 "not JSON" --rounds 1 --min-time 0.01 "$tmp/garbled" "$tmp/new"
echo "compare_bench_test: ok"
