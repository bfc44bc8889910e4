#!/bin/sh
# The line between libmodal (lib/, include/modal/) and the modal tool (src/):
# no string literal of the library names a command-line option ("--fmin"),
# nor does a comment of it (a contract in the library's terms: the key or
# argument, not the tool's spelling; a build command such as pkg-config's
# is no option of the tool),
# the library prints nothing and never exits, and no header includes itself
# through others (lib/, include/modal/, src/).  Reads the sources only.
. "$(dirname "$0")/lib.sh"
ROOT=${MODAL_SRC:-$(cd "$(dirname "$0")/../.." && pwd)}
PY=python3; [ -x /usr/bin/python3 ] && PY=/usr/bin/python3

# boundary_check KIND: prints one line per violation, nothing if none
boundary_check() {
  "$PY" - "$ROOT" "$1" <<'EOF'
import glob, os, re, sys
root, kind = sys.argv[1], sys.argv[2]

def strip(text):
    """C source without comments; string and character literals kept."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if text.startswith('/*', i):
            j = text.find('*/', i + 2)
            j = n if j < 0 else j + 2
            out.append('\n' * text.count('\n', i, j))
            i = j
        elif text.startswith('//', i):
            j = text.find('\n', i)
            i = n if j < 0 else j
        elif c in '"\'':
            j = i + 1
            while j < n and text[j] != c:
                j += 2 if text[j] == '\\' else 1
            out.append(text[i:j + 1])
            i = j + 1
        else:
            out.append(c)
            i += 1
    return ''.join(out)

def literals(code):
    """(line, text) of every string literal."""
    for m in re.finditer(r'"((?:[^"\\\n]|\\.)*)"', code):
        yield code.count('\n', 0, m.start()) + 1, m.group(1)

lib = sorted(glob.glob(root + '/lib/*.[ch]') + glob.glob(root + '/include/modal/*.h'))
if kind == 'options':
    for f in lib:
        code = strip(open(f, errors='replace').read())
        for line, s in literals(code):
            m = re.search(r'(?<![A-Za-z0-9_-])--[a-z][a-z-]*', s)
            if m:
                print('%s:%d: "%s" names a command-line option (%s); say it in the '
                      "library's terms (the argument or key) and let the tool name the option"
                      % (os.path.relpath(f, root), line, s, m.group(0)))
elif kind == 'comments':
    opt = re.compile(r'(?<![A-Za-z0-9_\[-])--[a-z][a-z-]*')
    for f in lib:
        text = open(f, errors='replace').read()
        code = strip(text)
        for m in re.finditer(r'/\*.*?\*/|//[^\n]*', text, re.S):
            line0 = text.count('\n', 0, m.start()) + 1
            for k, l in enumerate(m.group(0).split('\n')):
                o = opt.search(l)
                if o and 'pkg-config' not in l:
                    print('%s:%d: a comment names a command-line option (%s); the library '
                          'speaks of keys and arguments' % (os.path.relpath(f, root), line0 + k,
                                                            o.group(0)))
elif kind == 'quiet':
    calls = re.compile(r'\b(printf|vprintf|puts|putchar|perror|exit|_Exit|abort|system)\s*\(|'
                       r'\b(stdout|stderr|stdin)\b')
    for f in lib:
        code = strip(open(f, errors='replace').read())
        code = re.sub(r'"((?:[^"\\\n]|\\.)*)"', '""', code)
        for m in calls.finditer(code):
            print('%s:%d: %s: the library reports through modal_error and its status; only '
                  'the tool prints and exits' % (os.path.relpath(f, root),
                                                 code.count('\n', 0, m.start()) + 1, m.group(0)))
elif kind == 'cycles':
    files = glob.glob(root + '/lib/*.[ch]') + glob.glob(root + '/include/modal/*.h') + \
        glob.glob(root + '/src/*.[ch]') + glob.glob(root + '/src/plot/*.[ch]')
    graph = {}
    for f in files:
        name = os.path.relpath(f, root)
        for inc in re.findall(r'^\s*#\s*include\s+"([^"]+)"', open(f, errors='replace').read(), re.M):
            for d in (os.path.dirname(name), 'include', 'lib', 'src', 'src/plot'):
                cand = os.path.normpath(os.path.join(d, inc))
                if os.path.exists(os.path.join(root, cand)):
                    graph.setdefault(name, []).append(cand)
                    break
    state = {}
    def visit(v, path):
        state[v] = 1
        for w in graph.get(v, []):
            if state.get(w) == 1:
                print('include cycle: ' + ' -> '.join(path[path.index(w):] + [w]))
            elif w not in state:
                visit(w, path + [w])
        state[v] = 2
    for v in sorted(graph):
        if v not in state:
            visit(v, [v])
EOF
}

for kind in options comments quiet cycles; do
  out=$(boundary_check "$kind")
  case $kind in
    options) name=boundary_no_option_in_library_strings;;
    comments) name=boundary_no_option_in_library_comments;;
    quiet) name=boundary_library_prints_nothing;;
    cycles) name=boundary_no_include_cycles;;
  esac
  if [ -n "$out" ]; then
    notok "$name" "$(printf '%s\n' "$out" | head -5 | tr '\n' ' ')($(printf '%s\n' "$out" | wc -l) in all)"
  else
    ok "$name"
  fi
done
