#!/bin/sh
# `modal report` checked in a real browser (headless Chromium, Debian
# `chromium`, installed by tools/deps.sh): the page renders to a PNG that is
# not blank (tests/cli/png_check.py; a blank page is refused by the same
# check), the DOM Chromium builds has the sections in order and the verdict
# table, and printing gives an A4 PDF with a page per section.  Each Chromium
# run gets its own profile directory, so parallel runs do not share a lock.
. "$(dirname "$0")/lib.sh"
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
export MODAL_PLOTS="$ROOT/plots"
unset DISPLAY
# Debian's python3 if there (a pyenv shim costs 0.4 s a call), else any python3
PY=python3; [ -x /usr/bin/python3 ] && PY=/usr/bin/python3
PNGCHECK="$PY $ROOT/tests/cli/png_check.py"

# chromium_run NAME ARGS...: headless Chromium on $T/NAME's own profile,
# stdout to $T/NAME.out, stderr to $T/NAME.err; a browser that hangs is
# stopped after 120 s (the check then fails on the missing output)
chromium_run() {
  n=$1; shift
  timeout 120 chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --user-data-dir="$T/profile-$n" \
    "$@" >"$T/$n.out" 2>"$T/$n.err" </dev/null
}

if ! command -v chromium >/dev/null 2>&1; then
  notok report_browser "chromium is not installed (tools/deps.sh installs it: apt-get install chromium)"
  exit 0
fi

R=$T/rep
check_ok report_browser_report report "$DATA/params.ini" --duration 2 --speeds 10:30:3 -o "$R" || exit 0

# the screenshot: 1200 x 3000 pixels, not one colour (text, tables, pictures)
chromium_run shot --screenshot="$T/shot.png" --window-size=1200,3000 "file://$R/report.html"
if $PNGCHECK --min-colours 200 "$T/shot.png" 1200 3000 >"$T/png" 2>&1; then ok report_browser_screenshot
else notok report_browser_screenshot "$(cat "$T/png") $(tail -c 300 "$T/shot.err")"; fi
# the same check refuses a blank page
printf '<!DOCTYPE html><html><body></body></html>\n' >"$T/blank.html"
chromium_run blank --screenshot="$T/blank.png" --window-size=1200,3000 "file://$T/blank.html"
if [ ! -s "$T/blank.png" ]; then notok report_browser_blank_refused "no screenshot of the blank page"
elif $PNGCHECK --min-colours 200 "$T/blank.png" 1200 3000 >/dev/null 2>&1; then
  notok report_browser_blank_refused "a blank page passed the check"
else ok report_browser_blank_refused; fi

# the DOM as Chromium parsed it: the sections in order, the verdict table
# with its pass/fail cells, every picture
chromium_run dom --dump-dom "file://$R/report.html"
order=$(grep -o '<h2 id="[a-z]*"' "$T/dom.out" | sed 's/.*id="//; s/"//' | tr '\n' ' ')
[ "$order" = "summary pictures details appendix " ] && ok report_browser_sections ||
  notok report_browser_sections "h2 ids: $order $(tail -c 200 "$T/dom.err")"
tr -d '\n' <"$T/dom.out" | grep -o '<h3 id="verdict">Verdict</h3><table>.*' |
  sed 's#</table>.*##' >"$T/verdict.html"
rows=$(grep -o '<tr>' "$T/verdict.html" | wc -l)
cells=$(grep -Eo '<td class="l (pass|fail)">(pass|fail)</td>' "$T/verdict.html" | wc -l)
# 24 figures (5 per occupied seat, one per wheel) and the header row
[ "$rows" -eq 25 ] && [ "$cells" -eq 24 ] && ok report_browser_verdict_table ||
  notok report_browser_verdict_table "$rows rows, $cells pass/fail cells"
bad=""
for png in frf comfort comfort_speed step road modes energy; do
  grep -q "<img src=\"$png.png\"" "$T/dom.out" || bad="$bad $png"
done
[ -z "$bad" ] && ok report_browser_pictures || notok report_browser_pictures "not in the DOM:$bad"

# printed: a PDF of A4 pages (595 x 842 pt), a page break before every
# section, so at least one page per section
chromium_run pdf --no-pdf-header-footer --print-to-pdf="$T/report.pdf" "file://$R/report.html"
pages=$($PY - "$T/report.pdf" <<'PY'
import re, sys
d = open(sys.argv[1], 'rb').read()
if not d.startswith(b'%PDF-'):
    print('not-a-pdf'); sys.exit()
boxes = re.findall(rb'/MediaBox\s*\[\s*0\s+0\s+([0-9.]+)\s+([0-9.]+)\s*\]', d)
a4 = all(abs(float(w) - 595.3) < 2 and abs(float(h) - 841.9) < 2 for w, h in boxes)
print(len(re.findall(rb'/Type\s*/Page[^s]', d)), 'A4' if boxes and a4 else 'not-A4')
PY
)
set -- $pages
if [ "${1:-0}" -ge 4 ] 2>/dev/null && [ "${2:-}" = A4 ]; then ok report_browser_pdf
else notok report_browser_pdf "$pages $(tail -c 200 "$T/pdf.err")"; fi
