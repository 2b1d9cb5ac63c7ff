#!/usr/bin/env bash
# Builds and tests each named preset in turn, keeps going past a failure so
# one broken target does not hide the others, and ends with one line:
#   N passed, N failed
# A preset that fails to configure or build counts as one failed test.
# The summary is also written to build/test-summary.txt (for .ci/run).
set -u
cd "$(dirname "$0")/.."
presets=("$@")
[[ ${#presets[@]} -gt 0 ]] || presets=(host host-asan aarch64 cortex-m4)

total_pass=0
total_fail=0
report=()
mkdir -p build
for preset in "${presets[@]}"; do
  start=$SECONDS
  log="build/test-${preset}.log"
  echo "=== ${preset}: configure and build"
  if ! { cmake --preset "$preset" && cmake --build --preset "$preset"; } >"build/build-${preset}.log" 2>&1; then
    tail -40 "build/build-${preset}.log"
    echo "=== ${preset}: BUILD FAILED (full log: build/build-${preset}.log)"
    total_fail=$((total_fail + 1))
    report+=("$(printf '%-10s build failed %5ds' "$preset" $((SECONDS - start)))")
    continue
  fi
  echo "=== ${preset}: test"
  ctest --preset "$preset" -j 2 2>&1 | tee "$log" | grep -vE '^\s+(Start|[0-9]+/[0-9]+ Test.*Passed)' || true
  line=$(grep -E '[0-9]+% tests passed, [0-9]+ tests? failed out of [0-9]+' "$log" | tail -1)
  if [[ -z "$line" ]]; then
    echo "=== ${preset}: ctest printed no summary (no tests, or it crashed)"
    total_fail=$((total_fail + 1))
    report+=("$(printf '%-10s no tests ran %5ds' "$preset" $((SECONDS - start)))")
    continue
  fi
  failed=$(sed -E 's/.* ([0-9]+) tests? failed out of ([0-9]+).*/\1/' <<<"$line")
  count=$(sed -E 's/.* failed out of ([0-9]+).*/\1/' <<<"$line")
  passed=$((count - failed))
  total_pass=$((total_pass + passed))
  total_fail=$((total_fail + failed))
  report+=("$(printf '%-10s %4d passed %4d failed %5ds' "$preset" "$passed" "$failed" $((SECONDS - start)))")
done

echo
echo "=== summary"
printf '%s\n' "${report[@]}"
summary="${total_pass} passed, ${total_fail} failed"
echo "$summary" > build/test-summary.txt
echo "$summary"
[[ $total_fail -eq 0 ]]
