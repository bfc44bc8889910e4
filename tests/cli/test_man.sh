#!/bin/sh
# The man page (doc/modal.1) in step with the program: everything below is
# read from `modal --help` and `modal help COMMAND`, nothing is listed here.
# - every command of `modal --help` has a subsection (.SS COMMAND) under
#   COMMANDS, and every option spelled in `modal help COMMAND` appears in it;
# - every option of `modal --help` appears under OPTIONS;
# - every exit status named in a help text is under EXIT STATUS, every
#   $VARIABLE named in one under ENVIRONMENT;
# - the page renders with groff without a warning;
# - every command under EXAMPLES runs and succeeds.
. "$(dirname "$0")/lib.sh"
MAN=$(cd "$(dirname "$0")/../../doc" && pwd)/modal.1

# The page as plain text, one source line per line: font and spacing escapes
# dropped, \- as -, comments removed.  Sections are the .SH and .SS lines.
man_text() {
  sed -e '/^\.\\"/d' -e 's/\\f[BIRP]//g' -e 's/\\-/-/g' -e 's/\\[&:]//g' \
      -e 's/\\(em/-/g' -e 's/"//g' "$MAN"
}
man_text >"$T/man.txt"

# section_of KIND NAME: the lines of `.SH NAME` (KIND SH) or `.SS NAME`
# (KIND SS) up to the next heading of the same or a higher level.
section_of() {
  awk -v kind=".$1" -v name="$2" '
    /^\.S[HS] / {
      head = $0; sub(/^\.S[HS] +/, "", head)
      if (on && ($1 == ".SH" || $1 == kind)) on = 0
      if ($1 == kind && head == name) { on = 1; found = 1; next }
    }
    on { print }
    END { exit found ? 0 : 1 }' "$T/man.txt"
}

# options_in FILE: every option spelled in a help text (-o, --fmin, ...;
# options are lower case, so -Re(lambda) in a formula is not one).
options_in() {
  grep -oE '(^|[^A-Za-z0-9_-])--?[a-z][a-z0-9-]*' "$1" | sed 's/^[^-]*//' | sort -u
}

# has_word FILE WORD: WORD occurs in FILE not as part of a longer name.
has_word() {
  grep -Eq -e "(^|[^A-Za-z0-9_-])$2([^A-Za-z0-9_-]|\$)" "$1"
}

# missing_options HELPFILE SECTIONFILE: the options of HELPFILE not in SECTIONFILE.
missing_options() {
  for o in $(options_in "$1"); do
    has_word "$2" "$o" || printf ' %s' "$o"
  done
}

if [ ! -s "$MAN" ]; then
  notok "man: page" "$MAN missing"
  exit 0
fi

for s in NAME SYNOPSIS DESCRIPTION OPTIONS COMMANDS "EXIT STATUS" ENVIRONMENT FILES EXAMPLES; do
  if section_of SH "$s" >/dev/null; then ok "man: section $s"; else notok "man: section $s" "no .SH $s"; fi
done

"$MODAL" --help >"$T/help" 2>&1
cmds=$(awk '/^commands:/ { on = 1; next } on && /^$/ { exit } on { print $1 }' "$T/help")
if [ -z "$cmds" ]; then notok "man: commands" "no commands in modal --help"; fi

section_of SH OPTIONS >"$T/sec_options"
miss=$(sed '/^commands:/,/^$/d' "$T/help" >"$T/help_global"; missing_options "$T/help_global" "$T/sec_options")
if [ -z "$miss" ]; then ok "man: global options"; else notok "man: global options" "OPTIONS lacks$miss"; fi

cat "$T/help" >"$T/help_all"
for c in $cmds; do
  "$MODAL" help "$c" >"$T/help_$c" 2>&1
  cat "$T/help_$c" >>"$T/help_all"
  if ! section_of SS "$c" >"$T/sec_$c"; then
    notok "man: command $c" "no .SS $c"
    continue
  fi
  n=$(options_in "$T/help_$c" | wc -l)
  miss=$(missing_options "$T/help_$c" "$T/sec_$c")
  if [ -z "$miss" ]; then ok "man: command $c ($n options)"; else notok "man: command $c" ".SS $c lacks$miss"; fi
done

# Exit statuses ("exit status: 0 success, 1 ..." and "(exit status 130)").
section_of SH "EXIT STATUS" >"$T/sec_exit"
codes=$(grep -oiE 'exit status[: ]*[0-9]+([^0-9]+[0-9]+[^0-9,]*)*' "$T/help_all" | grep -oE '[0-9]+' | sort -un)
miss=""
for n in $codes; do
  grep -Eq "^\.B $n\$" "$T/sec_exit" || miss="$miss $n"
done
if [ -n "$codes" ] && [ -z "$miss" ]; then ok "man: exit statuses ($(echo $codes))"
else notok "man: exit statuses" "EXIT STATUS lacks${miss:- any status}"; fi

section_of SH ENVIRONMENT >"$T/sec_env"
miss=""
for v in $(grep -oE '\$[A-Z][A-Z0-9_]+' "$T/help_all" | tr -d '$' | sort -u); do
  has_word "$T/sec_env" "$v" || miss="$miss $v"
done
if [ -z "$miss" ]; then ok "man: environment"; else notok "man: environment" "ENVIRONMENT lacks$miss"; fi

# groff-base is a dependency (tools/deps.sh): render, and any warning fails.
if command -v groff >/dev/null 2>&1; then
  if groff -man -Tutf8 -ww -z "$MAN" >"$T/groff" 2>&1 && [ ! -s "$T/groff" ]; then ok "man: renders without warnings"
  else notok "man: renders without warnings" "$(head -c 300 "$T/groff")"; fi
else
  notok "man: renders without warnings" "groff not installed (tools/deps.sh installs groff-base)"
fi

# The EXAMPLES, run in a scratch directory on the paper's vehicle.
section_of SH EXAMPLES | sed -n 's/^\.B modal //p' >"$T/examples"
[ -s "$T/examples" ] || notok "man: examples" "no example commands"
mkdir -p "$T/ex" && cp "$DATA/params.ini" "$T/ex/params.ini"
i=0
while IFS= read -r line; do
  i=$((i + 1))
  args=$(printf '%s\n' "$line" | sed 's|@DATADIR@/data/params.ini|params.ini|g')
  # the example's words as a shell reads them (quotes: 'CRIT<=V')
  (cd "$T/ex" && eval "set -- $args" && "$MODAL" "$@" >"$T/ex_out" 2>"$T/ex_err" </dev/null)
  rc=$?
  if [ "$rc" -eq 0 ]; then ok "man: example $i (modal $(printf '%s' "$args" | cut -c1-40))"
  else notok "man: example $i" "modal $args: status $rc: $(head -c 200 "$T/ex_err")"; fi
done <"$T/examples"
