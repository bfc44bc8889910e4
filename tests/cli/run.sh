#!/bin/sh
# Run every tests/cli/test_*.sh against $MODAL; print "cli: N passed, N failed".
here=$(cd "$(dirname "$0")" && pwd)
: "${MODAL:?set MODAL to the modal binary}"
export MODAL
pass=0; fail=0
for t in "$here"/test_*.sh; do
  [ -f "$t" ] || continue
  out=$(sh "$t" 2>&1)
  p=$(printf '%s\n' "$out" | grep -c '^ok ')
  f=$(printf '%s\n' "$out" | grep -c '^not ok ')
  pass=$((pass + p)); fail=$((fail + f))
  printf '%s\n' "$out" | grep '^not ok ' >&2
  if [ "$p" -eq 0 ] && [ "$f" -eq 0 ]; then
    echo "not ok $(basename "$t") ran no check" >&2; fail=$((fail + 1))
  fi
done
echo "cli: $pass passed, $fail failed"
[ "$fail" -eq 0 ]
