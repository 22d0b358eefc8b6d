#!/usr/bin/env bash
# Runs each `make STEP` given, goes on after a failure (skipping the steps that need the failed
# one), prints each step's duration and ends with one line: `steps: N passed, N failed, N skipped`.
# Exits non-zero when any step failed or was skipped.
set -uo pipefail

make=${MAKE:-make}
# Steps that cannot say anything once another has failed.
declare -A needs=([typecheck]=wasm [page]=wasm [test-e2e]=page)

declare -A status
passed=0 failed=0 skipped=0
report=()
start_all=$SECONDS

for step in "$@"; do
  need=${needs[$step]:-}
  if [[ -n $need && -n ${status[$need]:-} && ${status[$need]} != ok ]]; then
    status[$step]=skipped
    skipped=$((skipped + 1))
    report+=("$(printf '  %-8s %-10s (needs %s)' skipped "$step" "$need")")
    continue
  fi
  printf '\n==> %s\n' "$step"
  start=${EPOCHREALTIME/./}
  if $make --no-print-directory "$step"; then
    status[$step]=ok
    passed=$((passed + 1))
  else
    status[$step]=FAILED
    failed=$((failed + 1))
  fi
  tenths=$(((${EPOCHREALTIME/./} - start) / 100000))
  report+=("$(printf '  %-8s %-10s %5d.%d s' "${status[$step]}" "$step" $((tenths / 10)) $((tenths % 10)))")
done

printf '\n==> summary (%d s)\n' $((SECONDS - start_all))
printf '%s\n' "${report[@]}"
echo "steps: $passed passed, $failed failed, $skipped skipped"
[[ $failed -eq 0 && $skipped -eq 0 ]]
