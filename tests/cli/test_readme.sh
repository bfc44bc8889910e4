#!/bin/sh
# The README's sample outputs are what the program prints today: each block
# marked <!-- sample: CMD --> (or output:) is rerun against $MODAL and
# compared (tools/readme-samples.py; make readme-samples rewrites them).
. "$(dirname "$0")/lib.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
python3 "$ROOT/tools/readme-samples.py" --check --tap --modal "$MODAL" "$ROOT/README.md" 2>"$T/samples.err"
rc=$?
[ "$rc" -le 1 ] && ok readme_samples_ran \
  || notok readme_samples_ran "tools/readme-samples.py: status $rc: $(head -c 300 "$T/samples.err")"
