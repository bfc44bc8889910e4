#!/usr/bin/env python3
"""The README's sample outputs, rerun from the program so they cannot drift.

A sample is a fenced block right after an HTML comment that holds the command:

    <!-- sample: ./modal comfort data/params.ini --road C --speed 20 -->
    ```
    $ ./modal comfort data/params.ini --road C --speed 20
    modal comfort: data/params.ini, 39 DOF
    ...
    ```

  <!-- sample: CMD -->   the block is "$ CMD" (its lines as written in the
                         comment, so a long command may continue on the next
                         line with a backslash) followed by what CMD prints;
                         several lines of commands make a transcript, each
                         command followed by its output;
  <!-- output: CMD -->   the block is what CMD prints, without the command;
  <!-- table: CMD -->    no block: the lines up to the next blank line (a
                         Markdown table) are what CMD prints;
  [keep=A..B,C..]        after "sample" or "output": only these lines of the
                         block (1-based, "C.." to the end, negative from the
                         end), a line "..." where lines between them are
                         left out;
  <!-- setup: SH -->     just before a sample: run first, in the same
                         directory, not shown (e.g. a parameter file to read).

Every sample runs with sh in a fresh temporary directory that links every
top-level entry of the repository (so `data/params.ini` reads as in the
repository's root, and files a command writes go nowhere), with `./modal`
there and `modal` on the PATH being the binary under test (--modal, default
build/modal).  Standard output and standard error are shown together, as a
terminal shows them; trailing blanks are dropped.

    readme-samples.py --check [--tap] [--modal BIN] [README]
        exit 1 and a diff naming each sample that differs from the program
        (numbers compared to a relative 1e-6, so the last of 10 digits may
        differ between machines); also every link to a heading (](#...))
        that leads to none, and the layout tree of "Layout and tests"
        against the files.  --tap: one "ok"/"not ok" line per check, as
        the command-line tests print.
    readme-samples.py --write [--modal BIN] [README]
        rewrite every sample block from the program.
Exit status 2 for a marker without its block, or a setup that fails.
"""
import argparse
import difflib
import os
import re
import shutil
import subprocess
import sys
import tempfile

MARK = re.compile(r'^(\s*)<!-- (sample|output|table|setup)(\[[^\]]*\])?: ?(.*)$')
NUMBER = re.compile(r'[-+]?(?:\d+\.?\d*|\.\d+)(?:[eE][-+]?\d+)?')
TIMEOUT = 300


class MarkerError(Exception):
    pass


def comment_text(lines, i, first):
    """The text of a comment that starts on line i (its text after the
    colon is `first`), up to its closing -->: (text, index after it)."""
    parts = []
    text = first
    while True:
        end = text.find('-->')
        if end >= 0:
            parts.append(text[:end].rstrip())
            return '\n'.join(parts).strip('\n'), i + 1
        parts.append(text.rstrip('\n'))
        i += 1
        if i >= len(lines):
            raise MarkerError('comment never closed')
        text = lines[i].rstrip('\n')


def parse_keep(opts):
    if not opts:
        return None
    m = re.fullmatch(r'\[keep=([-0-9.,]+)\]', opts)
    if not m:
        raise MarkerError(f'unknown option {opts} (expected [keep=A..B,...])')
    ranges = []
    for part in m.group(1).split(','):
        a, sep, b = part.partition('..')
        ranges.append((int(a), int(b) if b else None) if sep else (int(a), int(a)))
    return ranges


def find_samples(lines):
    """Every sample: dict with its marker line, command, options, setup and
    the [start, end) line range of its block's contents."""
    samples = []
    setup = None
    i = 0
    while i < len(lines):
        m = MARK.match(lines[i])
        if not m:
            i += 1
            continue
        indent, kind, opts, first = m.groups()
        lineno = i + 1
        text, i = comment_text(lines, i, first)
        # a marker inside a list item: its lines are indented as the item's
        text = '\n'.join(l[len(indent):] if l.startswith(indent) else l for l in text.split('\n'))
        if kind == 'setup':
            setup = text
            continue
        if kind == 'table':
            # a Markdown table: the lines up to the next blank one
            end = i
            while end < len(lines) and lines[end].strip():
                end += 1
            if end == i:
                raise MarkerError(f'line {lineno}: no table right after the table marker')
            samples.append({'line': lineno, 'kind': kind, 'command': text, 'setup': setup,
                            'keep': parse_keep(opts), 'indent': indent, 'start': i, 'end': end})
            setup = None
            i = end
            continue
        if i >= len(lines) or not lines[i].strip().startswith('```'):
            raise MarkerError(f'line {lineno}: no ``` block right after the {kind} marker')
        fence_indent = lines[i][:len(lines[i]) - len(lines[i].lstrip())]
        start = i + 1
        end = start
        while end < len(lines) and lines[end].strip() != '```':
            end += 1
        if end >= len(lines):
            raise MarkerError(f'line {lineno}: the block is not closed')
        samples.append({'line': lineno, 'kind': kind, 'command': text, 'setup': setup,
                        'keep': parse_keep(opts), 'indent': fence_indent,
                        'start': start, 'end': end})
        setup = None
        i = end + 1
    return samples


def sandbox(root, modal):
    d = tempfile.mkdtemp(prefix='readme-sample.')
    for name in os.listdir(root):
        if name in ('modal', 'build') or name.startswith('.'):
            continue
        os.symlink(os.path.join(root, name), os.path.join(d, name))
    os.symlink(modal, os.path.join(d, 'modal'))
    return d


def run(sh, cwd, env):
    p = subprocess.run(['sh', '-c', sh], cwd=cwd, env=env, stdin=subprocess.DEVNULL,
                       stdout=subprocess.PIPE, stderr=subprocess.STDOUT, timeout=TIMEOUT)
    return p.returncode, p.stdout.decode('utf-8', 'replace')


def keep_lines(block, ranges):
    if ranges is None:
        return block
    n = len(block)
    want = set()
    for a, b in ranges:
        a = a + n + 1 if a < 0 else a
        b = n if b is None else (b + n + 1 if b < 0 else b)
        want.update(range(max(a, 1), min(b, n) + 1))
    out, gap = [], False
    for k in range(1, n + 1):
        if k not in want:
            gap = True
            continue
        if gap and out:
            out.append('...')
        out.append(block[k - 1])
        gap = False
    return out


def generate(s, root, modal):
    """The block of sample s as the program writes it today (lines, no
    newlines)."""
    d = sandbox(root, modal)
    try:
        env = dict(os.environ, PATH=d + os.pathsep + os.environ.get('PATH', ''),
                   MODAL_PLOTS=os.path.join(root, 'plots'), LC_ALL='C', TZ='UTC')
        env.pop('MODAL_TEST_WRITE', None)
        if s['setup']:
            rc, out = run(s['setup'], d, env)
            if rc != 0:
                raise MarkerError(f"line {s['line']}: setup failed ({rc}): {out.strip()}")
        block = []
        for cmd in commands(s['command']):
            if s['kind'] == 'sample':
                block.append('$ ' + cmd[0])
                block.extend(cmd[1:])
            rc, out = run('\n'.join(cmd), d, env)
            if out.strip():
                block.extend(line.rstrip() for line in out.rstrip('\n').split('\n'))
    finally:
        shutil.rmtree(d, ignore_errors=True)
    return keep_lines(block, s['keep'])


def commands(text):
    """The commands of a marker, each a list of its lines: a line that ends
    with a backslash continues on the next."""
    out, cur = [], []
    for line in text.split('\n'):
        cur.append(line)
        if not line.endswith('\\'):
            out.append(cur)
            cur = []
    if cur:
        out.append(cur)
    return out


def same(got, want):
    """Lines equal, numbers within a relative 1e-6."""
    if len(got) != len(want):
        return False
    for g, w in zip(got, want):
        if g == w:
            continue
        if NUMBER.sub('#', g) != NUMBER.sub('#', w):
            return False
        for a, b in zip(NUMBER.findall(g), NUMBER.findall(w)):
            x, y = float(a), float(b)
            if abs(x - y) > 1e-6 * max(abs(x), abs(y)):
                return False
    return True


def slug(heading):
    """The anchor GitHub gives a heading."""
    h = re.sub(r'[^\w\- ]', '', heading.strip().lower())
    return h.replace(' ', '-')


def broken_links(lines):
    """Links to a heading of this file (](#anchor)) that lead nowhere."""
    anchors, seen, fence = set(), {}, False
    for line in lines:
        if line.strip().startswith('```'):
            fence = not fence
        m = None if fence else re.match(r'^#{1,6} (.*)$', line)
        if m:
            s = slug(m.group(1))
            n = seen.get(s, 0)
            seen[s] = n + 1
            anchors.add(f'{s}-{n}' if n else s)
    text = re.sub(r'`[^`\n]*`', '', '\n'.join(lines))  # not in inline code
    return sorted({a for a in re.findall(r'\]\(#([^)\s]+)\)', text) if a not in anchors})


LAYOUT_INTRO = 'One line per folder (and its key files) with its role:'


def layout_problems(lines, root):
    """The layout tree (the block after LAYOUT_INTRO) against the files:
    every name it gives exists, and every C file of lib/ and src/ is named
    (by name or pattern).  A line that starts in the first column names a
    path from the root; one indented by two spaces, names (before the first
    two blanks) in the folder above it."""
    import fnmatch
    import glob
    try:
        start = lines.index(LAYOUT_INTRO) + 2
    except ValueError:
        return ['no layout tree (the line "' + LAYOUT_INTRO + '")']
    problems, named, folder = [], {}, ''
    for line in lines[start + 1:]:
        if line.strip().startswith('```'):
            break
        if not line.strip() or line.startswith('   '):
            continue
        sub = line.startswith('  ')
        names = re.split(r'\s{2,}', line.strip())[0].split(' ')
        if not sub:
            folder = names[0] if names[0].endswith('/') else ''
        for n in names:
            path = os.path.join(folder, n) if sub else n
            if not glob.glob(os.path.join(root, path)):
                problems.append(f'{path} is not in the tree')
            named.setdefault(os.path.dirname(path.rstrip('/')), []).append(os.path.basename(path.rstrip('/')))
    for d in ('lib', 'src'):
        for f in sorted(os.listdir(os.path.join(root, d))):
            if f.endswith('.c') and not any(fnmatch.fnmatch(f, pat) for pat in named.get(d, [])):
                problems.append(f'{d}/{f} is not in the layout tree')
    return problems


def first_line(cmd):
    c = cmd.split('\n')[0]
    return c if len(c) <= 70 else c[:67] + '...'


def main():
    ap = argparse.ArgumentParser(description=__doc__.split('\n')[0])
    g = ap.add_mutually_exclusive_group(required=True)
    g.add_argument('--check', action='store_true')
    g.add_argument('--write', action='store_true')
    ap.add_argument('--tap', action='store_true')
    ap.add_argument('--modal')
    ap.add_argument('readme', nargs='?')
    a = ap.parse_args()
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    readme = os.path.abspath(a.readme or os.path.join(root, 'README.md'))
    modal = os.path.abspath(a.modal or os.path.join(root, 'build', 'modal'))
    if not os.access(modal, os.X_OK):
        print(f'readme-samples: {modal}: not an executable (make build, or --modal BIN)', file=sys.stderr)
        return 2
    with open(readme, encoding='utf-8') as f:
        lines = f.read().split('\n')
    try:
        samples = find_samples(lines)
    except MarkerError as e:
        print(f'readme-samples: {e}', file=sys.stderr)
        return 2
    if not samples:
        print(f'readme-samples: {readme}: no sample markers', file=sys.stderr)
        return 2
    bad = 0
    new = list(lines)
    # from the last sample up, so earlier line numbers stay valid in new
    for s in reversed(samples):
        try:
            block = generate(s, root, modal)
        except (MarkerError, subprocess.TimeoutExpired) as e:
            print(f'readme-samples: {e}', file=sys.stderr)
            return 2
        ind = s['indent']
        cur = [l[len(ind):] if l.startswith(ind) else l.lstrip() for l in lines[s['start']:s['end']]]
        cur = [l.rstrip() for l in cur]
        if a.write:
            new[s['start']:s['end']] = [(ind + l).rstrip() if l else '' for l in block]
            continue
        s['ok'] = same(cur, block)
        if not s['ok']:
            bad += 1
            s['diff'] = list(difflib.unified_diff(cur, block, 'README', 'program', lineterm='', n=1))
    if a.write:
        tmp = readme + '.tmp.samples'
        with open(tmp, 'w', encoding='utf-8') as f:
            f.write('\n'.join(new))
        os.replace(tmp, readme)
        print(f'readme-samples: {len(samples)} samples written')
        return 0
    for s in samples:
        name = f"readme_sample_line{s['line']}"
        what = f"{s['kind']}: {first_line(s['command'])}"
        if s['ok']:
            if a.tap:
                print(f'ok {name} ({what})')
            continue
        if a.tap:
            change = next((d for d in s['diff'][2:] if d[:1] in '+-'), '')
            print(f'not ok {name}: README differs from the program ({what}); first change: {change.strip()}'
                  ' (make readme-samples rewrites it)')
        else:
            print(f"{os.path.basename(readme)} line {s['line']}: {what}: differs from the program:", file=sys.stderr)
            print('\n'.join(s['diff']), file=sys.stderr)
    links = broken_links(lines)
    if a.tap:
        print(f'not ok readme_links: no heading for #{", #".join(links)}' if links else 'ok readme_links')
    elif links:
        print(f'{os.path.basename(readme)}: links to no heading: #{", #".join(links)}', file=sys.stderr)
    layout = layout_problems(lines, root)
    if a.tap:
        print(f'not ok readme_layout: {"; ".join(layout)}' if layout else 'ok readme_layout')
    elif layout:
        print(f'{os.path.basename(readme)}: layout tree: {"; ".join(layout)}', file=sys.stderr)
    if not a.tap:
        print(f'readme-samples: {len(samples) - bad} of {len(samples)} samples as the program writes them'
              + ('; make readme-samples rewrites them' if bad else ''), file=sys.stderr)
    return 1 if bad or links or layout else 0


if __name__ == '__main__':
    sys.exit(main())
