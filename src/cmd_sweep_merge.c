/* cmd_sweep_merge.c - `modal sweep --merge FILE...`: the shard CSVs of one
 * sweep (`--shard I/N --format csv`) back into the full sweep's CSV, byte for
 * byte what one machine writes, with the global best on stderr.
 *
 * Three steps: read and check every file on its own (scan_file), check that
 * they are the N shards of one sweep, each once (check_set), then the marks
 * that depend on every row (global_marks) and the output (write_merged). */
#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_guard.h"
#include "cli_options.h"
#include "sweep_shard.h"

static const char merge_usage[] =
    "usage: modal sweep --merge FILE... [-o OUT] [--minimize CRIT | --maximize CRIT]\n"
    "\n"
    "Put the shard files of one sweep (written with --shard I/N --format csv) back\n"
    "together: the full sweep's CSV, exactly as one machine writes it, and the best\n"
    "option on stderr.  The files may be given in any order; every shard 1..N must be\n"
    "there once, complete, and from the same sweep (same parameters, --vary ranges,\n"
    "road, speed, band and step options).  The best is chosen by the shards' own\n"
    "criterion unless --minimize or --maximize names another column of the CSV\n"
    "(then from the CSV's 10 digits).  The shards' constraints and Pareto axes (on\n"
    "their first lines) hold for the merge: the best is the best feasible option,\n"
    "the closest option is named when none is feasible, and the pareto column is\n"
    "filled in over every row, as one machine does.  Bad shard files stop with\n"
    "status 2 and no output.\n";

/* Where a file's columns are (from its header). */
typedef struct shard_cols {
    size_t naxes;            /* the varied keys come first */
    long crit;               /* the merge criterion */
    long cons[CLI_MAX_CONSTRAINTS], feasible; /* with constraints */
    long pareto[CLI_MAX_PARETO], mark;        /* with Pareto axes: their columns, the mark */
} shard_cols;

typedef struct shard_file {
    const char *path;
    sweep_shard head;    /* its first line */
    sweep_shard_end end; /* its last line */
    char *header;        /* the CSV header line, newline included */
    char *units;         /* its "# units: ..." line (cli_units.h), or NULL */
    size_t header_line;  /* 3 after a units line, 2 without */
    shard_cols col;
    long rows_at;        /* byte offset of its first row */
    size_t rows;
    double *vals;        /* the merge criterion of each row, NaN where empty */
    double *cv, *pv, *kv;/* per row: constraint values, Pareto axes, keys (as written) */
} shard_file;

typedef struct merge {
    shard_file *files;
    size_t nfiles;
    const char *output;
    const char *crit_name; /* --minimize/--maximize, NULL: the shards' */
    int maximize;
    int crit;              /* criterion id (-1 until known) */
    sweep_choice ch;       /* the shards' constraints and Pareto axes, the merge criterion */
    int have_best;         /* the global marks */
    size_t best;           /* option number (0-based) */
    double best_value;
    sweep_tally tally;
    sweep_front front;
} merge;

/* ---- messages -------------------------------------------------------------------- */

static int bad_file(const shard_file *f, const char *fmt, ...)
#if defined(__GNUC__)
    __attribute__((format(printf, 2, 3)))
#endif
    ;

static int bad_file(const shard_file *f, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    fprintf(stderr, "modal: error: shard file '%s': ", f->path);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
    va_end(ap);
    return 2;
}

static void range_text(const sweep_shard *h, char *buf, size_t cap)
{
    if (h->n == 0)
        snprintf(buf, cap, "no options");
    else
        snprintf(buf, cap, "options %zu-%zu", h->first + 1, h->first + h->n);
}

/* ---- options ----------------------------------------------------------------------- */

int sweep_merge_requested(int argc, char **argv)
{
    for (int i = 1; i < argc; i++)
        if (strcmp(argv[i], "--merge") == 0)
            return 1;
    return 0;
}

static int merge_option(merge *m, int argc, char **argv, int *i)
{
    static const char *const names[] = {"-o", "--output", "--minimize", "--maximize",
                                        "--format"};
    size_t k = 0;
    const char *v = NULL;
    int rc = cli_option_value(argc, argv, i, names, 5, &k, &v);
    if (rc <= 0)
        return rc;
    if (k <= 1) {
        if (!v[0]) {
            cli_usage_error("%s '': expected the name of a file (- for standard output)",
                            names[k]);
            return -2;
        }
        m->output = v;
    } else if (k <= 3) {
        if (m->crit_name && m->maximize != (k == 3)) {
            cli_usage_error("%s %s and %s %s: give one goal, not both",
                            m->maximize ? "--maximize" : "--minimize", m->crit_name, names[k], v);
            return -2;
        }
        m->crit_name = v;
        m->maximize = k == 3;
    } else if (strcmp(v, "csv") != 0) {
        cli_usage_error("--merge --format '%s': a merge writes CSV (--format csv)", v);
        return -2;
    }
    return 1;
}

static int parse_args(merge *m, int argc, char **argv)
{
    m->files = calloc((size_t)argc, sizeof *m->files);
    if (!m->files)
        return cli_usage_error("out of memory");
    for (int i = 1; i < argc;) {
        const char *a = argv[i];
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            fputs(merge_usage, stdout);
            return -1;
        }
        if (strcmp(a, "--merge") == 0) {
            i++;
            continue;
        }
        int rc = merge_option(m, argc, argv, &i);
        if (rc < 0)
            return 2;
        if (rc > 0)
            continue;
        if (a[0] == '-' && a[1] != '\0') {
            static const char *const opts[] = {"-o", "--output", "--minimize", "--maximize",
                                               "--format", "--help"};
            size_t d = 0;
            const char *near = modal_closest(a, opts, sizeof opts / sizeof opts[0], &d);
            if (near && modal_near_miss(a, d))
                return cli_usage_error("--merge: unknown option '%s' (did you mean '%s'?)", a,
                                       near);
            return cli_usage_error("--merge: unknown option '%s' (a merge takes shard files, "
                                   "-o FILE and --minimize/--maximize CRIT)", a);
        }
        if (cli_input_add(a, "a shard file") != 0)
            return 1;
        m->files[m->nfiles++].path = a;
        i++;
    }
    if (m->nfiles == 0)
        return cli_usage_error("--merge: give the shard files, e.g. modal sweep --merge "
                               "part*.csv -o sweep.csv");
    return cli_output_guard(m->output, NULL);
}

/* ---- one file ---------------------------------------------------------------------- */

static size_t count_fields(const char *line)
{
    size_t n = 1;
    for (; *line && *line != '\n'; line++)
        n += *line == ',';
    return n;
}

/* Column `col` of a CSV line (no quoting in sweep CSVs) into buf. */
static void field_text(const char *line, size_t col, char *buf, size_t cap)
{
    for (; col > 0 && *line; line++)
        col -= *line == ',';
    size_t n = strcspn(line, ",\n");
    if (n >= cap)
        n = cap - 1;
    memcpy(buf, line, n);
    buf[n] = '\0';
}

/* Index of column `name` in the header, or -1. */
static long header_column(const char *header, const char *name)
{
    char buf[128];
    size_t n = count_fields(header);
    for (size_t c = 0; c < n; c++) {
        field_text(header, c, buf, sizeof buf);
        if (strcmp(buf, name) == 0)
            return (long)c;
    }
    return -1;
}

/* The varied keys are the header's columns before the first result column. */
static size_t header_naxes(const char *header)
{
    char buf[128];
    size_t n = count_fields(header);
    for (size_t c = 0; c < n; c++) {
        field_text(header, c, buf, sizeof buf);
        if (modal_sweep_criterion_lookup(buf) >= 0)
            return c;
    }
    return n;
}

/* The columns of the constraints, the Pareto axes and the two marks. */
static int resolve_marks(shard_file *f)
{
    const sweep_choice *ch = &f->head.choice;
    f->col.naxes = header_naxes(f->header);
    f->col.feasible = header_column(f->header, "feasible");
    f->col.mark = header_column(f->header, "pareto");
    const char *miss = NULL;
    for (size_t k = 0; k < ch->ncons && !miss; k++)
        if ((f->col.cons[k] = header_column(f->header,
                                            modal_sweep_criterion_name(ch->cons[k].crit))) < 0)
            miss = modal_sweep_criterion_name(ch->cons[k].crit);
    for (size_t k = 0; k < ch->npareto && !miss; k++)
        if ((f->col.pareto[k] = header_column(f->header,
                                              modal_sweep_criterion_name(ch->pareto[k]))) < 0)
            miss = modal_sweep_criterion_name(ch->pareto[k]);
    if (!miss && ch->ncons && f->col.feasible < 0)
        miss = "feasible";
    if (!miss && ch->npareto && f->col.mark != (long)count_fields(f->header) - 1)
        miss = "pareto (last)";
    if (miss)
        return bad_file(f, "line 2: its first line names constraints or Pareto axes, but the "
                           "header has no column %s", miss);
    return 0;
}

/* The merge criterion: --minimize/--maximize, else the first file's. */
static int resolve_criterion(merge *m, const shard_file *f, long *col)
{
    if (m->crit < 0 && !m->crit_name) {
        m->crit = f->head.choice.crit;
        m->maximize = f->head.choice.maximize;
    } else if (m->crit < 0) {
        /* the shared criterion check; a merge can choose any column it finds */
        cli_opts co;
        memset(&co, 0, sizeof co);
        co.criterion = m->crit_name;
        co.maximize = m->maximize;
        co.with_step = 1;
        modal_error err;
        modal_error_clear(&err);
        if (cli_opts_criterion(&co, &m->crit, &err) != MODAL_OK)
            return cli_fail(&err, MODAL_EINPUT);
    }
    const char *name = modal_sweep_criterion_name(m->crit);
    *col = header_column(f->header, name);
    if (*col < 0)
        return bad_file(f, "it has no column %s to choose the best option by%s", name,
                        m->crit == modal_sweep_criterion_lookup("head_acc_peak")
                            ? " (its sweep ran without --with-step)" : "");
    return 0;
}

static int read_head(merge *m, shard_file *f, FILE *in, char **line, size_t *cap, long *col)
{
    ssize_t len = getline(line, cap, in);
    if (len < 0 && ferror(in))
        return bad_file(f, "cannot read it: %s", strerror(errno));
    if (len <= 0 || (*line)[len - 1] != '\n' || sweep_shard_parse_head(*line, &f->head) != 0)
        return bad_file(f, "not a shard file of modal sweep: its first line is not "
                           "'# modal sweep shard I/N: ...' (shards are written by modal sweep "
                           "--shard I/N --format csv)");
    size_t first = 0, n = 0;
    modal_sweep_shard_range(f->head.total, f->head.index, f->head.count, &first, &n);
    if (f->head.total > MODAL_SWEEP_MAXVALUES || n != f->head.n ||
        (n > 0 && first != f->head.first))
        return bad_file(f, "line 1: the options it names are not those of shard %zu/%zu of %zu "
                           "options", f->head.index, f->head.count, f->head.total);
    len = getline(line, cap, in);
    f->header_line = 2;
    if (len > 0 && (*line)[len - 1] == '\n' && strncmp(*line, "# units: ", 9) == 0) {
        if (!(f->units = strdup(*line)))
            return cli_usage_error("out of memory");
        len = getline(line, cap, in);
        f->header_line = 3;
    }
    if (len <= 0 || (*line)[len - 1] != '\n' || (*line)[0] == '#')
        return bad_file(f, "line %zu: expected the CSV header%s", f->header_line,
                        len <= 0 || (*line)[len - 1] != '\n' ? " (the file is truncated)" : "");
    f->header = strdup(*line);
    if (!f->header)
        return cli_usage_error("out of memory");
    int rc = resolve_marks(f);
    return rc != 0 ? rc : resolve_criterion(m, f, col);
}

/* Field `col` of a row as a number (empty: NaN). */
static int field_number(const shard_file *f, const char *line, size_t lineno, long col,
                        double *v)
{
    char buf[64], *end = NULL;
    field_text(line, (size_t)col, buf, sizeof buf);
    *v = NAN;
    if (!buf[0])
        return 0;
    *v = strtod(buf, &end);
    if (*end != '\0')
        return bad_file(f, "line %zu: column %ld '%s' is not a number", lineno, col + 1, buf);
    return 0;
}

/* The values the global marks need; the feasible column must be what the
 * constraints say, the pareto column empty (the merge marks). */
static int read_marks(shard_file *f, const char *line, size_t lineno)
{
    const sweep_choice *ch = &f->head.choice;
    size_t r = f->rows;
    int rc = 0;
    for (size_t a = 0; rc == 0 && a < f->col.naxes; a++)
        rc = field_number(f, line, lineno, (long)a, &f->kv[r * f->col.naxes + a]);
    for (size_t k = 0; rc == 0 && k < ch->ncons; k++)
        rc = field_number(f, line, lineno, f->col.cons[k], &f->cv[r * ch->ncons + k]);
    for (size_t k = 0; rc == 0 && k < ch->npareto; k++)
        rc = field_number(f, line, lineno, f->col.pareto[k], &f->pv[r * ch->npareto + k]);
    if (rc != 0)
        return rc;
    char buf[16];
    if (ch->ncons) {
        field_text(line, (size_t)f->col.feasible, buf, sizeof buf);
        int want = sweep_feasible(ch, &f->cv[r * ch->ncons]);
        if (strcmp(buf, want ? "1" : "0") != 0)
            return bad_file(f, "line %zu: feasible '%s', but its values %s the constraints",
                            lineno, buf, want ? "meet" : "do not meet");
    }
    if (ch->npareto) {
        field_text(line, (size_t)f->col.mark, buf, sizeof buf);
        if (buf[0])
            return bad_file(f, "line %zu: a pareto mark '%s' in a shard (shards leave it empty: "
                               "it needs every row)", lineno, buf);
    }
    return 0;
}

/* One data row (line `lineno`): its field count and its criterion value. */
static int read_row(shard_file *f, const char *line, size_t lineno, long col)
{
    size_t want = count_fields(f->header), got = count_fields(line);
    if (f->rows == f->head.n)
        return bad_file(f, "line %zu: more rows than its %zu options", lineno, f->head.n);
    if (got != want)
        return bad_file(f, "line %zu: %zu fields, expected %zu as in its header", lineno, got,
                        want);
    double v = NAN;
    int rc = field_number(f, line, lineno, col, &v);
    if (rc == 0)
        rc = read_marks(f, line, lineno);
    if (rc == 0)
        f->vals[f->rows++] = v;
    return rc;
}

/* The end line; nothing may follow it. */
static int read_end(merge *m, shard_file *f, FILE *in, const char *line, size_t lineno)
{
    if (sweep_shard_parse_end(line, &f->head, &f->end) != 0)
        return bad_file(f, "line %zu: not a valid end line of shard %zu/%zu", lineno,
                        f->head.index, f->head.count);
    int c = fgetc(in);
    if (c != EOF)
        return bad_file(f, "line %zu: text after the end line", lineno + 1);
    if (f->end.interrupted)
        return bad_file(f, "the run of shard %zu/%zu was interrupted after %zu of %zu options: "
                           "run it again", f->head.index, f->head.count, f->end.rows, f->head.n);
    if (f->end.rows != f->rows)
        return bad_file(f, "its end line counts %zu rows, the file has %zu", f->end.rows, f->rows);
    if (f->end.have_best && (f->end.best < f->head.first ||
                             f->end.best >= f->head.first + f->head.n))
        return bad_file(f, "line %zu: its best option %zu is not one of its options", lineno,
                        f->end.best + 1);
    /* the exact best must be the row's value as the CSV prints it */
    if (f->end.have_best && m->crit == f->head.choice.crit) {
        char txt[64];
        snprintf(txt, sizeof txt, "%.10g", f->end.value);
        if (strtod(txt, NULL) != f->vals[f->end.best - f->head.first])
            return bad_file(f, "line %zu: its best value does not match row %zu", lineno,
                            f->end.best - f->head.first + 1);
    }
    return 0;
}

static int read_rows(merge *m, shard_file *f, FILE *in, char **line, size_t *cap, long col)
{
    size_t n = f->head.n + 1;
    f->vals = malloc(n * sizeof *f->vals);
    f->kv = malloc(n * (f->col.naxes + 1) * sizeof *f->kv);
    f->cv = malloc(n * (f->head.choice.ncons + 1) * sizeof *f->cv);
    f->pv = malloc(n * (f->head.choice.npareto + 1) * sizeof *f->pv);
    if (!f->vals || !f->kv || !f->cv || !f->pv)
        return cli_usage_error("out of memory");
    for (size_t lineno = f->header_line + 1;; lineno++) {
        errno = 0;
        ssize_t len = getline(line, cap, in);
        if (len < 0) {
            if (ferror(in))
                return bad_file(f, "cannot read it: %s", strerror(errno));
            break;
        }
        if ((*line)[len - 1] != '\n')
            return bad_file(f, "line %zu is incomplete: the file is truncated", lineno);
        if (sweep_shard_is_end(*line))
            return read_end(m, f, in, *line, lineno);
        if ((*line)[0] == '#')
            return bad_file(f, "line %zu: a comment line among the rows (two files joined?)",
                            lineno);
        int rc = read_row(f, *line, lineno, col);
        if (rc != 0)
            return rc;
    }
    char range[64];
    range_text(&f->head, range, sizeof range);
    return bad_file(f, "truncated: no end line after %zu of its %zu rows (%s)", f->rows,
                    f->head.n, range);
}

static int scan_file(merge *m, shard_file *f)
{
    FILE *in = fopen(f->path, "r");
    if (!in)
        return bad_file(f, "cannot read it: %s", strerror(errno));
    char *line = NULL;
    size_t cap = 0;
    long col = -1;
    f->rows_at = -1;
    int rc = read_head(m, f, in, &line, &cap, &col);
    if (rc == 0) {
        f->rows_at = ftell(in);
        rc = read_rows(m, f, in, &line, &cap, col);
    }
    free(line);
    fclose(in);
    return rc;
}

/* ---- the set of files ---------------------------------------------------------------- */

/* Every file against the first one given: the same sweep, split the same way. */
static int check_same_sweep(const merge *m, const shard_file *f)
{
    const shard_file *f0 = &m->files[0];
    if (f->head.id != f0->head.id || strcmp(f->head.version, f0->head.version) != 0 ||
        f->head.total != f0->head.total)
        return bad_file(f, "from another sweep: sweep %016llx (modal %s, %zu options), but "
                           "'%s' is sweep %016llx (modal %s, %zu options)",
                        (unsigned long long)f->head.id, f->head.version, f->head.total,
                        f0->path, (unsigned long long)f0->head.id, f0->head.version,
                        f0->head.total);
    if (f->head.count != f0->head.count)
        return bad_file(f, "shard %zu/%zu, but '%s' is shard %zu/%zu: the shards must come "
                           "from one split into N", f->head.index, f->head.count, f0->path,
                        f0->head.index, f0->head.count);
    if (strcmp(f->header, f0->header) != 0)
        return bad_file(f, "its CSV header differs from that of '%s'", f0->path);
    const sweep_choice *c = &f->head.choice, *c0 = &f0->head.choice;
    if (!m->crit_name && (c->crit != c0->crit || c->maximize != c0->maximize))
        return bad_file(f, "its best is by %s %s, that of '%s' by %s %s: give --minimize or "
                           "--maximize", c->maximize ? "maximize" : "minimize",
                        modal_sweep_criterion_name(c->crit), f0->path,
                        c0->maximize ? "maximize" : "minimize",
                        modal_sweep_criterion_name(c0->crit));
    return 0;
}

static int by_shard(const void *a, const void *b)
{
    const shard_file *x = a, *y = b;
    return (x->head.index > y->head.index) - (x->head.index < y->head.index);
}

/* Shards 1..N each once; then the files are in option order. */
static int check_set(merge *m)
{
    for (size_t k = 1; k < m->nfiles; k++) {
        int rc = check_same_sweep(m, &m->files[k]);
        if (rc != 0)
            return rc;
    }
    qsort(m->files, m->nfiles, sizeof *m->files, by_shard);
    const sweep_shard *h0 = &m->files[0].head;
    for (size_t k = 1; k < m->nfiles; k++)
        if (m->files[k].head.index == m->files[k - 1].head.index)
            return cli_usage_error("shard %zu/%zu is given twice: '%s' and '%s'",
                                   m->files[k].head.index, h0->count, m->files[k - 1].path,
                                   m->files[k].path);
    for (size_t k = 0; k < h0->count; k++)
        if (k >= m->nfiles || m->files[k].head.index != k + 1)
            return cli_usage_error("shard %zu/%zu of sweep %016llx is missing (%zu of %zu "
                                   "shard files given)", k + 1, h0->count,
                                   (unsigned long long)h0->id, m->nfiles, h0->count);
    return 0;
}

/* ---- marks over all rows, and the output ---------------------------------------------- */

static int better(const merge *m, double v)
{
    return !isnan(v) && (!m->have_best || (m->maximize ? v > m->best_value : v < m->best_value));
}

/* Marks that depend on every row of the sweep are computed here, once, over
 * all shards in option order, never per shard: the tally of the
 * constraints (feasible counts, the closest option when none is feasible),
 * the best feasible option (the first of the best values, as
 * modal_sweep_run's caller keeps it) and the Pareto marks, from the values
 * as the CSV writes them, as the single-machine sweep compares them.  By the
 * shards' own criterion the best comes from their end lines, exact to the
 * bit; by another one from the CSV's digits. */
static int global_marks(merge *m)
{
    m->ch = m->files[0].head.choice;
    m->ch.crit = m->crit;
    m->ch.maximize = m->maximize;
    int exact = 1;
    for (size_t k = 0; k < m->nfiles; k++)
        exact &= m->crit == m->files[k].head.choice.crit &&
                 m->maximize == m->files[k].head.choice.maximize;
    m->have_best = 0;
    for (size_t k = 0; k < m->nfiles; k++) {
        const shard_file *f = &m->files[k];
        if (exact && f->end.have_best && better(m, f->end.value)) {
            m->have_best = 1;
            m->best = f->end.best;
            m->best_value = f->end.value;
        }
        size_t nk = f->col.naxes < MODAL_SWEEP_MAXAXES ? f->col.naxes : MODAL_SWEEP_MAXAXES;
        for (size_t r = 0; r < f->rows; r++) {
            char keys[MODAL_SWEEP_MAXAXES][SWEEP_KEYTEXT], name[MODAL_SWEEP_KEY_MAX];
            for (size_t a = 0; a < nk; a++) {
                field_text(f->header, a, name, sizeof name);
                snprintf(keys[a], SWEEP_KEYTEXT, "%s=%.10g", name, f->kv[r * f->col.naxes + a]);
            }
            int feasible = sweep_tally_row(&m->tally, &m->ch, f->head.first + r,
                                           &f->cv[r * m->ch.ncons],
                                           (const char (*)[SWEEP_KEYTEXT])keys, nk);
            if (!exact && feasible && better(m, f->vals[r])) {
                m->have_best = 1;
                m->best = f->head.first + r;
                m->best_value = f->vals[r];
            }
            if (m->ch.npareto &&
                sweep_front_add(&m->front, &m->ch, &f->pv[r * m->ch.npareto], feasible) != 0)
                return cli_usage_error("out of memory");
        }
    }
    modal_error err;
    modal_error_clear(&err);
    if (m->ch.npareto && sweep_front_mark(&m->front, &m->ch, &err) != MODAL_OK)
        return cli_fail(&err, err.status);
    return 0;
}

/* Copy the file's rows to out (the Pareto mark filled in from option
 * `done` on). */
static int copy_rows(const merge *m, const shard_file *f, FILE *out, size_t done)
{
    FILE *in = fopen(f->path, "r");
    char *line = NULL;
    size_t cap = 0;
    size_t r = 0;
    if (in && fseek(in, f->rows_at, SEEK_SET) == 0) {
        for (; r < f->rows; r++) {
            ssize_t len = getline(&line, &cap, in);
            if (len <= 0 || line[len - 1] != '\n' || line[0] == '#')
                break;
            if (m->ch.npareto) {
                line[len - 1] = '\0';
                fprintf(out, "%s%d\n", line, m->front.mark[done + r]);
            } else {
                fputs(line, out);
            }
        }
    }
    free(line);
    if (in)
        fclose(in);
    if (r == f->rows)
        return 0;
    fprintf(stderr, "modal: error: shard file '%s' changed while it was merged\n", f->path);
    return 1;
}

/* The best as the single-machine sweep prints it (sweep_choice_report). */
static void print_best(const merge *m)
{
    sweep_best b;
    memset(&b, 0, sizeof b);
    b.have = m->have_best;
    b.option = m->best;
    b.value = m->best_value;
    const shard_file *f0 = &m->files[0];
    b.nkeys = f0->col.naxes < SWEEP_MAXKEYS ? f0->col.naxes : SWEEP_MAXKEYS;
    char names[SWEEP_MAXKEYS][MODAL_SWEEP_KEY_MAX];
    for (size_t a = 0; a < b.nkeys; a++) {
        field_text(f0->header, a, names[a], sizeof names[a]);
        b.key[a] = names[a];
        double lo = INFINITY, hi = -INFINITY, v = NAN;
        for (size_t k = 0; k < m->nfiles; k++) {
            const shard_file *f = &m->files[k];
            for (size_t r = 0; r < f->rows; r++) {
                double x = f->kv[r * f->col.naxes + a];
                lo = fmin(lo, x);
                hi = fmax(hi, x);
                if (f->head.first + r == m->best)
                    v = x;
            }
        }
        snprintf(b.keytext[a], SWEEP_KEYTEXT, "%.10g", v);
        b.edge[a] = sweep_edge(v, lo, hi);
    }
    sweep_choice_report(stderr, "modal: ", &m->ch, &b, &m->tally);
}

static int write_merged(const merge *m)
{
    cli_output out;
    int rc = cli_output_open(&out, m->output);
    if (rc != 0)
        return rc;
    if (m->files[0].units)
        fputs(m->files[0].units, out.f);
    fputs(m->files[0].header, out.f);
    size_t done = 0;
    for (size_t k = 0; rc == 0 && k < m->nfiles; k++) {
        rc = copy_rows(m, &m->files[k], out.f, done);
        done += m->files[k].rows;
    }
    if (rc != 0) {
        cli_output_abort(&out);
        return rc;
    }
    rc = cli_output_commit(&out);
    if (rc == 0)
        print_best(m);
    return rc;
}

int cmd_sweep_merge(int argc, char **argv)
{
    merge m;
    memset(&m, 0, sizeof m);
    m.crit = -1;
    int rc = parse_args(&m, argc, argv);
    for (size_t k = 0; rc == 0 && k < m.nfiles; k++)
        rc = scan_file(&m, &m.files[k]);
    if (rc == 0)
        rc = check_set(&m);
    if (rc == 0)
        rc = global_marks(&m);
    if (rc == 0)
        rc = write_merged(&m);
    for (size_t k = 0; k < m.nfiles; k++) {
        free(m.files[k].header);
        free(m.files[k].units);
        free(m.files[k].vals);
        free(m.files[k].kv);
        free(m.files[k].cv);
        free(m.files[k].pv);
    }
    sweep_front_free(&m.front);
    free(m.files);
    return rc < 0 ? 0 : rc;
}
