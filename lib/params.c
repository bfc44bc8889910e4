/* params.c - parameter sets: INI loading with inih, key=value assignments,
 * validation, writing (contract in modal/params.h). */
#include "modal/params.h"

#include <ctype.h>
#include <errno.h>
#include <ini.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>
#include <strings.h>

#include "modal/parse.h"
#include "suggest_impl.h"

#define NINST (MODAL_NSEATS + 1) /* slot 0: group value, 1..4: instances */
#define ORIGIN_MAX 160
#define NOTE_MAX 256

struct modal_params {
    double value[NINST][MODAL_NPARAMS];
    unsigned char set[NINST][MODAL_NPARAMS]; /* instance override present */
    char origin[NINST][MODAL_NPARAMS][ORIGIN_MAX]; /* "file:line" or an assignment's origin */
    char source[256];
    char notes[MODAL_PARAMS_MAXNOTES][NOTE_MAX]; /* modal_params_note */
    size_t nnotes;
};

/* Keys renamed by meaning (modal_param_renamed): the old key in its section
 * and the parameter it names now. */
static const struct renamed_key {
    const char *section, *old_key;
    int id;
} renamed[] = {
    {"seat", "x", MODAL_P_SEAT_LATERAL},
    {"seat", "y", MODAL_P_SEAT_LONGITUDINAL},
};
#define NRENAMED (sizeof renamed / sizeof renamed[0])

static const char *const sections[] = {"vehicle", "body", "geometry", "wheel",
                                       "suspension", "seat", "occupant"};
#define NSECTIONS (sizeof sections / sizeof sections[0])

modal_params *modal_params_create(void)
{
    modal_params *p = calloc(1, sizeof *p);
    if (!p)
        return NULL;
    for (int id = 0; id < MODAL_NPARAMS; id++)
        p->value[0][id] = modal_param_def_get(id)->def;
    snprintf(p->source, sizeof p->source, "defaults");
    return p;
}

modal_params *modal_params_clone(const modal_params *p)
{
    modal_params *q = malloc(sizeof *q);
    if (q)
        memcpy(q, p, sizeof *q);
    return q;
}

void modal_params_destroy(modal_params *p)
{
    free(p);
}

const char *modal_params_source(const modal_params *p)
{
    return p->source;
}

size_t modal_params_nnotes(const modal_params *p)
{
    return p->nnotes;
}

const char *modal_params_note(const modal_params *p, size_t i)
{
    return i < p->nnotes && i < MODAL_PARAMS_MAXNOTES ? p->notes[i] : NULL;
}

void modal_params_clear_notes(modal_params *p)
{
    p->nnotes = 0;
}

static void add_note(modal_params *p, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static void add_note(modal_params *p, const char *fmt, ...)
{
    if (p->nnotes < MODAL_PARAMS_MAXNOTES) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(p->notes[p->nnotes], NOTE_MAX, fmt, ap);
        va_end(ap);
    }
    p->nnotes++;
}

/* ---- names ---------------------------------------------------------- */

static int scope_of_section(const char *sec, size_t len)
{
    for (int id = 0; id < MODAL_NPARAMS; id++) {
        const modal_param_def *d = modal_param_def_get(id);
        if (strlen(d->section) == len && strncmp(d->section, sec, len) == 0)
            return d->scope;
    }
    return -1;
}

/* Split "section[.N]" into base length and instance; -1 if malformed. */
static int parse_section(const char *sec, size_t *base_len, int *instance)
{
    const char *dot = strchr(sec, '.');
    *instance = 0;
    *base_len = dot ? (size_t)(dot - sec) : strlen(sec);
    if (!dot)
        return 0;
    if (!isdigit((unsigned char)dot[1]) || dot[2] != '\0')
        return -1;
    *instance = dot[1] - '0';
    return (*instance >= 1 && *instance <= MODAL_NSEATS) ? 0 : -1;
}

static int in_section(const char *name, const char *sec, size_t len)
{
    return strlen(name) == len && strncmp(name, sec, len) == 0;
}

/* The id of key in section sec[0..len), or -1; *old = 1 if the key is a
 * deprecated name (renamed[]). */
static int find_key_old(const char *sec, size_t len, const char *key, int *old)
{
    *old = 0;
    for (int id = 0; id < MODAL_NPARAMS; id++) {
        const modal_param_def *d = modal_param_def_get(id);
        if (in_section(d->section, sec, len) && strcmp(d->key, key) == 0)
            return id;
    }
    for (size_t r = 0; r < NRENAMED; r++)
        if (in_section(renamed[r].section, sec, len) && strcmp(renamed[r].old_key, key) == 0) {
            *old = 1;
            return renamed[r].id;
        }
    return -1;
}


/* lookup with *old = 1 for a deprecated name. */
static int lookup_old(const char *name, int *instance, int *old)
{
    const char *dot = strrchr(name, '.');
    int inst = 0;
    size_t base;
    char sec[64];
    *old = 0;
    if (!dot || (size_t)(dot - name) >= sizeof sec)
        return -1;
    memcpy(sec, name, (size_t)(dot - name));
    sec[dot - name] = '\0';
    if (parse_section(sec, &base, &inst) != 0)
        return -1;
    int id = find_key_old(sec, base, dot + 1, old);
    if (id < 0 || (inst > 0 && modal_param_def_get(id)->scope == MODAL_SCOPE_GLOBAL))
        return -1;
    if (instance)
        *instance = inst;
    return id;
}

int modal_param_lookup(const char *name, int *instance)
{
    int old;
    return lookup_old(name, instance, &old);
}

static void full_name(char *buf, size_t size, int id, int inst);

int modal_param_renamed(const char *name, char *buf, size_t size)
{
    int inst = 0, old = 0;
    int id = name ? lookup_old(name, &inst, &old) : -1;
    if (id < 0 || !old)
        return 0;
    full_name(buf, size, id, inst);
    return 1;
}

const char *modal_closest(const char *word, const char *const *candidates, size_t n,
                          size_t *distance)
{
    const char *best = NULL;
    size_t bd = (size_t)-1;
    for (size_t i = 0; i < n; i++) {
        size_t d = modal_edit_distance(word, candidates[i]);
        if (d < bd) {
            bd = d;
            best = candidates[i];
        }
    }
    if (distance)
        *distance = bd;
    return best;
}

int modal_near_miss(const char *word, size_t distance)
{
    size_t len = word ? strlen(word) : 0;
    return distance > 0 && distance <= (len / 3 > 2 ? len / 3 : 2);
}

const char *modal_did_you_mean(char *buf, size_t cap, const char *near)
{
    if (near)
        snprintf(buf, cap, "did you mean '%s'?", near);
    else
        snprintf(buf, cap, "no name is close");
    return buf;
}

const char *modal_param_suggest(const char *name)
{
    static _Thread_local char best_name[96]; /* one per thread: sweeps run in threads */
    size_t best = (size_t)-1;
    for (int id = 0; id < MODAL_NPARAMS; id++) {
        const modal_param_def *d = modal_param_def_get(id);
        char full[96];
        snprintf(full, sizeof full, "%s.%s", d->section, d->key);
        size_t dist = modal_edit_distance(name, full);
        if (dist < best) {
            best = dist;
            snprintf(best_name, sizeof best_name, "%s", full);
        }
    }
    return modal_near_miss(name, best) ? best_name : NULL;
}

static const char *suggest_section(const char *sec)
{
    size_t best = (size_t)-1;
    const char *out = sections[0];
    for (size_t i = 0; i < NSECTIONS; i++) {
        size_t d = modal_edit_distance(sec, sections[i]);
        if (d < best) {
            best = d;
            out = sections[i];
        }
    }
    return out;
}

static const char *suggest_key_in(const char *sec, size_t len, const char *key)
{
    size_t best = (size_t)-1;
    const char *out = NULL;
    for (int id = 0; id < MODAL_NPARAMS; id++) {
        const modal_param_def *d = modal_param_def_get(id);
        if (strlen(d->section) != len || strncmp(d->section, sec, len) != 0)
            continue;
        size_t dist = modal_edit_distance(key, d->key);
        if (dist < best) {
            best = dist;
            out = d->key;
        }
    }
    return out;
}

/* ---- values --------------------------------------------------------- */

/* What a value that is not a number was expected to be, by its fault
 * (modal/parse.h). */
static const char *number_expectation(int fault)
{
    switch (fault) {
    case MODAL_NUMBER_HEX: return "expected a decimal number (hexadecimal is not accepted)";
    case MODAL_NUMBER_NONFINITE: return "expected a finite number (inf and nan are not accepted)";
    case MODAL_NUMBER_OVERFLOW:
        return "expected a finite number (too large: the magnitude exceeds 1.8e308)";
    default: return "expected a number";
    }
}

/* Parse a value for parameter id (white space around it ignored); returns 0
 * or -1 with *why set. */
static int parse_value(int id, const char *text, double *out, const char **why)
{
    const modal_param_def *d = modal_param_def_get(id);
    char buf[256]; /* longer than any line the reader accepts (inih's limit) */
    while (isspace((unsigned char)*text))
        text++;
    size_t len = strlen(text);
    while (len > 0 && isspace((unsigned char)text[len - 1]))
        len--;
    if (len >= sizeof buf) {
        *why = "expected a number (the value is too long)";
        return -1;
    }
    memcpy(buf, text, len);
    buf[len] = '\0';
    text = buf;
    if (d->kind == MODAL_KIND_BOOL) {
        static const char *const yes[] = {"true", "yes", "on", "1"};
        static const char *const no[] = {"false", "no", "off", "0"};
        for (size_t i = 0; i < 4; i++) {
            if (strcasecmp(text, yes[i]) == 0) { *out = 1.0; return 0; }
            if (strcasecmp(text, no[i]) == 0) { *out = 0.0; return 0; }
        }
        *why = "expected true or false";
        return -1;
    }
    int fault = modal_parse_double(text, out);
    if (fault != MODAL_NUMBER_OK) {
        *why = number_expectation(fault);
        return -1;
    }
    return 0;
}

static const char *kind_expectation(int kind)
{
    switch (kind) {
    case MODAL_KIND_POSITIVE: return "a finite number > 0";
    case MODAL_KIND_NONNEG: return "a finite number >= 0";
    case MODAL_KIND_BOOL: return "true or false";
    default: return "a finite number";
    }
}

static int value_ok(int kind, double v)
{
    if (!isfinite(v))
        return 0;
    if (kind == MODAL_KIND_POSITIVE)
        return v > 0.0;
    if (kind == MODAL_KIND_NONNEG)
        return v >= 0.0;
    if (kind == MODAL_KIND_BOOL)
        return v == 0.0 || v == 1.0;
    return 1;
}

static void store(modal_params *p, int id, int inst, double v, const char *origin)
{
    p->value[inst][id] = v;
    if (inst > 0)
        p->set[inst][id] = 1;
    snprintf(p->origin[inst][id], ORIGIN_MAX, "%s", origin ? origin : "");
}

double modal_params_value(const modal_params *p, int id, int instance)
{
    if (instance >= 1 && instance <= MODAL_NSEATS && p->set[instance][id])
        return p->value[instance][id];
    return p->value[0][id];
}

static void full_name(char *buf, size_t size, int id, int inst)
{
    const modal_param_def *d = modal_param_def_get(id);
    if (inst > 0)
        snprintf(buf, size, "%s.%d.%s", d->section, inst, d->key);
    else
        snprintf(buf, size, "%s.%s", d->section, d->key);
}

static int unknown_name(modal_error *err, const char *where, const char *name)
{
    char hint[128];
    return modal_error_set(err, MODAL_EINPUT, "%sunknown parameter '%s' (%s)", where, name,
                           modal_did_you_mean(hint, sizeof hint, modal_param_suggest(name)));
}

/* Note a deprecated name used at `where` (the caller's origin of the
 * assignment, e.g. "assignment 'seat.x=1': "). */
static void note_renamed(modal_params *p, const char *where, const char *name, int id, int inst)
{
    char now[96];
    full_name(now, sizeof now, id, inst);
    add_note(p, "%s%s is deprecated: it is now %s", where, name, now);
}

int modal_params_set(modal_params *p, const char *name, double value, modal_error *err)
{
    int inst = 0, old = 0;
    int id = lookup_old(name, &inst, &old);
    if (id < 0)
        return unknown_name(err, "", name);
    const modal_param_def *d = modal_param_def_get(id);
    if (!value_ok(d->kind, value))
        return modal_error_set(err, MODAL_EINPUT, "%s = %g: expected %s", name, value,
                               kind_expectation(d->kind));
    char origin[ORIGIN_MAX];
    snprintf(origin, sizeof origin, "set %s", name);
    store(p, id, inst, value, origin);
    if (old)
        note_renamed(p, "", name, id, inst);
    return MODAL_OK;
}

int modal_params_get(const modal_params *p, const char *name, double *value, modal_error *err)
{
    int inst = 0;
    int id = modal_param_lookup(name, &inst);
    if (id < 0)
        return unknown_name(err, "", name);
    *value = modal_params_value(p, id, inst);
    return MODAL_OK;
}

int modal_params_assign(modal_params *p, const char *assignment, modal_error *err)
{
    return modal_params_assign_from(p, assignment, NULL, err);
}

int modal_params_assign_from(modal_params *p, const char *assignment, const char *origin,
                             modal_error *err)
{
    char label[ORIGIN_MAX];
    if (origin)
        snprintf(label, sizeof label, "%s", origin);
    else
        snprintf(label, sizeof label, "assignment '%.120s'", assignment);
    const char *eq = strchr(assignment, '=');
    char name[96];
    if (!eq || eq == assignment || (size_t)(eq - assignment) >= sizeof name)
        return modal_error_set(err, MODAL_EINPUT,
                               "%s: expected SECTION[.N].KEY=VALUE, e.g. seat.stiffness=15000",
                               label);
    memcpy(name, assignment, (size_t)(eq - assignment));
    name[eq - assignment] = '\0';
    int inst = 0, old = 0;
    int id = lookup_old(name, &inst, &old);
    char where[ORIGIN_MAX + 2];
    snprintf(where, sizeof where, "%s: ", label);
    if (id < 0)
        return unknown_name(err, where, name);
    double v;
    const char *why = NULL;
    if (parse_value(id, eq + 1, &v, &why) != 0)
        return modal_error_set(err, MODAL_EINPUT, "%s: %s: %s", label, name, why);
    store(p, id, inst, v, label);
    if (old)
        note_renamed(p, where, name, id, inst);
    return MODAL_OK;
}

/* ---- INI loading ------------------------------------------------------ */

/* inih counts one line per call of the reader and holds at most its buffer
 * size minus 3 characters ('\r', '\n', '\0'): longer lines would reach it in
 * pieces, each counted as a line.  So the reader reads whole lines itself
 * (getline: any length, NUL bytes seen), hands comment lines over as empty
 * lines, refuses NUL bytes and over-long lines with their own line numbers,
 * and hands every other line over whole: inih's line numbers are then the
 * file's. */
typedef struct load_ctx {
    modal_params *p;
    const char *name;  /* file name for messages */
    int line;          /* lines handed to inih so far (inih counts the same) */
    int section_line;  /* line of the last [section] header */
    int given[NINST][MODAL_NPARAMS]; /* line each key was given on, 0 if not */
    modal_error *err;
    int failed;
    int fail_line;     /* line of the reader's or handler's error */
    /* the source: a stream (f, with getline's buffer) or a text */
    FILE *f;
    char *buf;
    size_t cap;
    const char *text;
} load_ctx;

static int check_section(load_ctx *c, const char *section, size_t *base, int *inst);

/* The next whole line with its '\n' (if any) and its length, which counts
 * NUL bytes; NULL at the end or on a read error. */
static const char *whole_line(load_ctx *c, size_t *len)
{
    if (c->f) {
        ssize_t n = getline(&c->buf, &c->cap, c->f);
        *len = n > 0 ? (size_t)n : 0;
        return n > 0 ? c->buf : NULL;
    }
    if (!*c->text)
        return NULL;
    const char *s = c->text, *nl = strchr(s, '\n');
    *len = nl ? (size_t)(nl - s) + 1 : strlen(s);
    c->text += *len;
    return s;
}

static char *reader_fail(load_ctx *c)
{
    c->failed = 1;
    c->fail_line = c->line;
    return NULL;
}

/* Where an inline comment (';' after white space, inih's rule) starts, or
 * the end of the line. */
static size_t before_comment(const char *s, size_t n)
{
    for (size_t i = 1; i < n; i++)
        if (s[i] == ';' && isspace((unsigned char)s[i - 1]))
            return i;
    return n;
}

/* Copy line s (len bytes, its '\n' included) into inih's buffer of `size`
 * bytes, without leading white space (inih would take an indented line for
 * a continuation of the previous value); check a [section] header at once,
 * so that an unknown section is an error even when no key follows it.
 * Returns buf, or NULL to stop parsing after an error. */
static char *hand_line(load_ctx *c, const char *s, size_t len, char *buf, size_t size)
{
    const char *nul = memchr(s, '\0', len);
    if (nul) {
        modal_error_set(c->err, MODAL_EINPUT, "%s:%d: NUL byte at column %zu: expected text",
                        c->name, c->line, (size_t)(nul - s) + 1);
        return reader_fail(c);
    }
    size_t n = len;
    if (n > 0 && s[n - 1] == '\n')
        n--;
    if (n > 0 && s[n - 1] == '\r')
        n--;
    size_t total = n;
    if (c->line == 1 && n >= 3 && memcmp(s, "\xEF\xBB\xBF", 3) == 0) { /* UTF-8 BOM */
        s += 3;
        n -= 3;
    }
    size_t skip = strspn(s, " \t");
    s += skip < n ? skip : n;
    n -= skip < n ? skip : n;
    if (n == 0 || s[0] == ';' || s[0] == '#') { /* blank or comment: any length */
        snprintf(buf, size, "\n");
        return buf;
    }
    size_t most = size > 3 ? size - 3 : 0;
    if (n > most)
        n = before_comment(s, n); /* a trailing comment may be long too */
    while (n > 0 && isspace((unsigned char)s[n - 1]))
        n--;
    if (n > most) {
        modal_error_set(c->err, MODAL_EINPUT, "%s:%d: line too long: %zu characters, at most "
                        "%zu before a ';' comment", c->name, c->line, total, most);
        return reader_fail(c);
    }
    memcpy(buf, s, n);
    buf[n] = '\n';
    buf[n + 1] = '\0';
    const char *close = buf[0] == '[' ? strchr(buf, ']') : NULL;
    if (!close)
        return buf;
    c->section_line = c->line;
    char name[64];
    size_t base = 0;
    int inst = 0;
    snprintf(name, sizeof name, "%.*s", (int)(close - buf - 1), buf + 1);
    return check_section(c, name, &base, &inst) == 0 ? buf : reader_fail(c);
}

static char *reader(char *buf, int size, void *stream)
{
    load_ctx *c = stream;
    size_t len = 0;
    const char *s = c->failed ? NULL : whole_line(c, &len);
    if (!s)
        return NULL;
    c->line++;
    return hand_line(c, s, len, buf, (size_t)size);
}

/* Is `section` a known [section] or [section.N]?  0, or -1 with the error set. */
static int check_section(load_ctx *c, const char *section, size_t *base, int *inst)
{
    int scope = parse_section(section, base, inst) == 0 ? scope_of_section(section, *base) : -1;
    if (scope < 0) {
        char sec[64];
        snprintf(sec, sizeof sec, "%.*s", (int)*base, section);
        modal_error_set(c->err, MODAL_EINPUT, "%s:%d: unknown section [%s] (did you mean [%s]?)",
                        c->name, c->section_line, section, suggest_section(sec));
        return -1;
    }
    if (*inst > 0 && scope == MODAL_SCOPE_GLOBAL) {
        modal_error_set(c->err, MODAL_EINPUT, "%s:%d: section [%s]: [%.*s] has no per-instance "
                        "values (use [%.*s])", c->name, c->section_line, section, (int)*base,
                        section, (int)*base, section);
        return -1;
    }
    return 0;
}

static int handler(void *user, const char *section, const char *key, const char *text)
{
    load_ctx *c = user;
    if (c->failed)
        return 0;
    size_t base = 0;
    int inst = 0;
    c->failed = 1;
    c->fail_line = c->line;
    if (!section[0]) {
        modal_error_set(c->err, MODAL_EINPUT, "%s:%d: key '%s' is outside a section "
                        "(start with a header such as [seat])", c->name, c->line, key);
        return 0;
    }
    if (check_section(c, section, &base, &inst) != 0)
        return 0;
    int old = 0;
    int id = find_key_old(section, base, key, &old);
    if (id < 0) {
        modal_error_set(c->err, MODAL_EINPUT, "%s:%d: unknown key '%s' in [%s] (did you mean '%s'?)",
                        c->name, c->line, key, section, suggest_key_in(section, base, key));
        return 0;
    }
    if (c->given[inst][id]) {
        char name[96];
        full_name(name, sizeof name, id, inst);
        modal_error_set(c->err, MODAL_EINPUT, "%s:%d: %s given twice: line %d and line %d",
                        c->name, c->line, name, c->given[inst][id], c->line);
        return 0;
    }
    c->given[inst][id] = c->line;
    double v;
    const char *why = NULL;
    if (parse_value(id, text, &v, &why) != 0) {
        modal_error_set(c->err, MODAL_EINPUT, "%s:%d: [%s] %s = '%s': %s", c->name, c->line,
                        section, key, text, why);
        return 0;
    }
    char origin[ORIGIN_MAX];
    snprintf(origin, sizeof origin, "%.120s:%d", c->name, c->line);
    store(c->p, id, inst, v, origin);
    if (old)
        add_note(c->p, "%s: [%s] %s is deprecated: it is now %s", origin, section, key,
                 modal_param_def_get(id)->key);
    c->failed = 0;
    return 1;
}

static int finish_parse(load_ctx *c, int rc)
{
    if (c->failed && !(rc > 0 && rc < c->fail_line)) /* else a syntax error came first */
        return MODAL_EINPUT;
    if (rc == -2)
        return modal_error_set(c->err, MODAL_ENOMEM, "%s: out of memory while parsing", c->name);
    if (rc != 0)
        return modal_error_set(c->err, MODAL_EINPUT,
                               "%s:%d: syntax error: expected '[section]' or 'key = value'",
                               c->name, rc);
    snprintf(c->p->source, sizeof c->p->source, "%s", c->name);
    return MODAL_OK;
}

int modal_params_load_stream(modal_params *p, FILE *f, const char *name, modal_error *err)
{
    load_ctx c = {.p = p, .name = name, .err = err, .f = f};
    errno = 0;
    int rc = ini_parse_stream(reader, &c, handler, &c);
    int read_errno = errno;
    free(c.buf);
    if (ferror(f) && !c.failed)
        return modal_error_set(err, MODAL_EINPUT, "cannot read parameter file '%s': %s", name,
                               strerror(read_errno));
    return finish_parse(&c, rc);
}

int modal_params_load_file(modal_params *p, const char *path, modal_error *err)
{
    FILE *f = fopen(path, "r");
    if (!f)
        return modal_error_set(err, MODAL_EINPUT, "cannot open parameter file '%s': %s", path, strerror(errno));
    int status = modal_params_load_stream(p, f, path, err);
    fclose(f);
    return status;
}

int modal_params_load_string(modal_params *p, const char *text, const char *name,
                             modal_error *err)
{
    load_ctx c = {.p = p, .name = name, .err = err, .text = text};
    return finish_parse(&c, ini_parse_stream(reader, &c, handler, &c));
}

/* ---- validation and writing ------------------------------------------- */

int modal_params_validate(const modal_params *p, modal_error *err)
{
    for (int id = 0; id < MODAL_NPARAMS; id++) {
        const modal_param_def *d = modal_param_def_get(id);
        for (int inst = 0; inst < NINST; inst++) {
            if (inst > 0 && !p->set[inst][id])
                continue;
            double v = p->value[inst][id];
            if (value_ok(d->kind, v))
                continue;
            char name[96];
            full_name(name, sizeof name, id, inst);
            const char *o = p->origin[inst][id];
            return modal_error_set(err, MODAL_EINPUT, "%s%s%s = %g: expected %s (%s, %s)",
                                   o[0] ? o : "", o[0] ? ": " : "", name, v,
                                   kind_expectation(d->kind), d->doc, d->unit);
        }
    }
    return MODAL_OK;
}

/* Shortest text that reads back as exactly v. */
static void format_exact(char *buf, size_t size, double v)
{
    for (int prec = 6; prec <= 17; prec++) {
        snprintf(buf, size, "%.*g", prec, v);
        double back = 0.0;
        if (modal_parse_double(buf, &back) == MODAL_NUMBER_OK && back == v)
            return;
    }
}

static void write_value(const modal_params *p, FILE *out, int id, int inst)
{
    const modal_param_def *d = modal_param_def_get(id);
    char num[40], lhs[64];
    double v = inst > 0 ? p->value[inst][id] : p->value[0][id];
    if (d->kind == MODAL_KIND_BOOL)
        snprintf(num, sizeof num, "%s", v != 0.0 ? "true" : "false");
    else
        format_exact(num, sizeof num, v);
    snprintf(lhs, sizeof lhs, "%s = %s", d->key, num);
    fprintf(out, "%-36s ; %s%s%s [%s]\n", lhs, d->doc, d->unit[0] ? ", " : "", d->unit, d->symbol);
}

int modal_params_write(const modal_params *p, FILE *out)
{
    fprintf(out, "; modal parameter file: the 39-DOF vehicle-seat-occupant model.\n"
                 "; Values are SI. Defaults are Tuncdamar (2021) Table 1 (vehicle) and\n"
                 "; Table 2 (7-DOF occupant, Abbas 2010). [wheel] and [suspension] apply to\n"
                 "; all four wheels, [seat] and [occupant] to all four seats; override one\n"
                 "; with [wheel.N], [suspension.N], [seat.N], [occupant.N] (N = 1..4).\n"
                 "; Wheels/seats: 1 front left, 2 rear left, 3 rear right, 4 front right.\n"
                 "; Any spring may be cubic: F = k x + B x^3 with B = *_stiffness_cubic.\n");
    for (size_t s = 0; s < NSECTIONS; s++) {
        fprintf(out, "\n[%s]\n", sections[s]);
        for (int id = 0; id < MODAL_NPARAMS; id++)
            if (strcmp(modal_param_def_get(id)->section, sections[s]) == 0)
                write_value(p, out, id, 0);
    }
    for (size_t s = 0; s < NSECTIONS; s++) {
        for (int inst = 1; inst < NINST; inst++) {
            int header = 0;
            for (int id = 0; id < MODAL_NPARAMS; id++) {
                if (strcmp(modal_param_def_get(id)->section, sections[s]) != 0 || !p->set[inst][id])
                    continue;
                if (!header++)
                    fprintf(out, "\n[%s.%d]\n", sections[s], inst);
                write_value(p, out, id, inst);
            }
        }
    }
    return ferror(out) ? MODAL_EIO : MODAL_OK;
}
