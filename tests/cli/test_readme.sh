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

# every command of `modal --help` has its row in "Commands at a glance"
missing=""
for c in $("$MODAL" --help | awk '/^commands:/ { f = 1; next } f && /^  [a-z]/ { print $1 } f && /^$/ { exit }'); do
  grep -q "^| \`modal $c \|^| \`modal $c\`\|(= \`modal $c\`)\|, \`modal $c " "$ROOT/README.md" || missing="$missing $c"
done
[ -z "$missing" ] && ok readme_commands_at_a_glance || notok readme_commands_at_a_glance "no row for:$missing"
