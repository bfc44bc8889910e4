/* cli.c - shared command-line layer: parsing a command's arguments, loading
 * the parameters, building the model, atomic output files, progress. */
#include "cli.h"

#include <errno.h>
#include <math.h>
#include <signal.h>
#include <time.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <unistd.h>

#include "cli_fault.h"
#include "cli_guard.h"
#include "cli_signal.h"

int cli_common_init(cli_common *c, const cli_opts *opts)
{
    memset(c, 0, sizeof *c);
    if (opts)
        c->opts = *opts;
    else
        cli_opts_init(&c->opts, 0);
    c->opts.takes |= CLI_COMMON_OPTS;
    c->params = modal_params_create();
    if (!c->params) {
        fprintf(stderr, "modal: error: out of memory\n");
        return 1;
    }
    return 0;
}

void cli_common_free(cli_common *c)
{
    modal_params_destroy(c->params);
    cli_opts_free(&c->opts);
    c->params = NULL;
}

int cli_option_value(int argc, char **argv, int *i, const char *const *names, size_t nnames,
                     size_t *which, const char **value)
{
    const char *a = argv[*i];
    for (size_t k = 0; k < nnames; k++) {
        size_t len = strlen(names[k]);
        if (strncmp(a, names[k], len) != 0 || (a[len] != '\0' && a[len] != '='))
            continue;
        if (a[len] == '=') {
            *value = a + len + 1;
        } else if (*i + 1 < argc) {
            *value = argv[++*i];
        } else {
            cli_usage_error("%s needs a value", names[k]);
            return -2;
        }
        (*i)++;
        *which = k;
        return 1;
    }
    return 0;
}

/* The options a usage text spells ("--fmin", "-o"): a word that starts
 * with '-' after a space, '[' or '|', up to a character that cannot be in
 * an option name.  At most cap of them, pointing into buf. */
static size_t usage_options(const char *usage, char *buf, size_t size, const char **opt,
                            size_t cap)
{
    size_t n = 0, used = 0;
    for (const char *p = usage; usage && *p && n < cap; p++) {
        int start = p[0] == '-' && (p == usage || strchr(" [|(,", p[-1])) &&
                    (p[1] == '-' ? (p[2] >= 'a' && p[2] <= 'z') : (p[1] >= 'a' && p[1] <= 'z'));
        if (!start)
            continue;
        size_t len = strspn(p, "-abcdefghijklmnopqrstuvwxyz0123456789");
        if (used + len + 1 > size)
            break;
        memcpy(buf + used, p, len);
        buf[used + len] = '\0';
        int dup = 0;
        for (size_t k = 0; k < n && !dup; k++)
            dup = strcmp(opt[k], buf + used) == 0;
        if (!dup) {
            opt[n++] = buf + used;
            used += len + 1;
        }
        p += len - 1;
    }
    return n;
}

int cli_unknown_option(const char *arg, const char *usage, unsigned takes)
{
    char buf[4096], word[96];
    const char *opt[256];
    size_t n = usage_options(usage, buf, sizeof buf, opt, 200);
    for (int k = 0; k < CLI_NOPTS && n + 2 <= sizeof opt / sizeof opt[0]; k++)
        if (takes & CLI_TAKES(k))
            for (int alias = 0; alias < 2; alias++)
                if (cli_opts_name(k, alias))
                    opt[n++] = cli_opts_name(k, alias);
    snprintf(word, sizeof word, "%.*s", (int)strcspn(arg, "="), arg); /* --opt=value */
    size_t d = 0;
    const char *near = modal_closest(word, opt, n, &d);
    /* a near miss: a typo, not another word */
    if (near && modal_near_miss(word, d) && strcmp(near, word) != 0)
        return cli_usage_error("unknown option '%s' (did you mean '%s'?)", arg, near);
    char cmd[32] = "";
    if (usage && strncmp(usage, "usage: modal ", 13) == 0) /* "usage: modal [modes] ..." */
        snprintf(cmd, sizeof cmd, " %.*s", (int)strcspn(usage + 13 + (usage[13] == '['), " ]\n"),
                 usage + 13 + (usage[13] == '['));
    return cli_usage_error("unknown option '%s' (see modal help%s)", arg, cmd);
}

int cli_common_positional(cli_common *c, const char *arg)
{
    if (arg[0] == '-' && arg[1] != '\0') {
        cli_unknown_option(arg, NULL, c->opts.takes);
        return -2;
    }
    if (c->param_path) {
        cli_usage_error("unexpected argument '%s': the parameter file is already '%s'", arg,
                        c->param_path);
        return -2;
    }
    c->param_path = arg;
    return 0;
}

/* Standard input, read once (a second "-" in one process sees the same text). */
static char *stdin_text;

char *cli_slurp(FILE *f, size_t max, size_t *len, int *why)
{
    size_t cap = 4096, n = 0;
    char *buf = malloc(cap);
    *why = buf ? CLI_SLURP_OK : CLI_SLURP_NOMEM;
    while (buf) {
        n += fread(buf + n, 1, cap - n - 1, f);
        if (n < cap - 1)
            break;
        char *nb = cap < max ? realloc(buf, 2 * cap) : NULL;
        if (!nb) {
            *why = cap < max ? CLI_SLURP_NOMEM : CLI_SLURP_TOO_BIG;
            free(buf);
            return NULL;
        }
        buf = nb;
        cap *= 2;
    }
    if (buf && ferror(f)) {
        *why = CLI_SLURP_READ;
        free(buf);
        return NULL;
    }
    if (buf) {
        buf[n] = '\0';
        *len = n;
    }
    return buf;
}

const char *cli_stdin_text(modal_error *err)
{
    if (stdin_text)
        return stdin_text;
    size_t n = 0;
    int why = 0;
    char *buf = cli_slurp(stdin, CLI_STDIN_MAX, &n, &why);
    if (!buf) {
        if (why == CLI_SLURP_TOO_BIG)
            modal_error_set(err, MODAL_EINPUT, "%s: more than %d MiB of parameters",
                            CLI_STDIN_NAME, CLI_STDIN_MAX >> 20);
        else if (why == CLI_SLURP_READ)
            modal_error_set(err, MODAL_EINPUT, "cannot read the parameters from %s: %s",
                            CLI_STDIN_NAME, strerror(errno));
        else
            modal_error_set(err, MODAL_ENOMEM, "out of memory reading %s", CLI_STDIN_NAME);
        return NULL;
    }
    if (strlen(buf) != n) {
        free(buf);
        modal_error_set(err, MODAL_EINPUT, "%s: a NUL byte in the parameters: expected an INI "
                        "text", CLI_STDIN_NAME);
        return NULL;
    }
    return stdin_text = buf;
}

int cli_stdin_copy(char *path, size_t size)
{
    modal_error err;
    modal_error_clear(&err);
    const char *text = cli_stdin_text(&err);
    if (!text)
        return cli_fail(&err, err.status);
    const char *tmp = getenv("TMPDIR");
    snprintf(path, size, "%s/modal-stdin-XXXXXX",
             tmp && *tmp && strlen(tmp) + 20 < size ? tmp : "/tmp");
    int fd = mkstemp(path);
    if (fd < 0) {
        int e = errno;
        path[0] = '\0';
        return cli_usage_error("cannot keep the parameters of standard input in a temporary "
                               "file: %s", strerror(e));
    }
    size_t len = strlen(text), done = 0;
    while (done < len) {
        ssize_t w = write(fd, text + done, len - done);
        if (w < 0 && errno == EINTR)
            continue;
        if (w <= 0)
            break;
        done += (size_t)w;
    }
    int bad = done < len;
    bad |= close(fd) != 0;
    if (bad) {
        fprintf(stderr, "modal: error: cannot write '%s': %s\n", path, strerror(errno));
        unlink(path);
        path[0] = '\0';
        return 1;
    }
    return 0;
}

int cli_is_stdin(const char *path)
{
    return path && strcmp(path, "-") == 0;
}

static int load_path(modal_params *p, const char *path, modal_error *err)
{
    if (!path)
        return MODAL_OK;
    if (!cli_is_stdin(path))
        return modal_params_load_file(p, path, err);
    const char *text = cli_stdin_text(err);
    return text ? modal_params_load_string(p, text, CLI_STDIN_NAME, err)
                : (err && err->status ? err->status : MODAL_EINPUT);
}

int cli_load_params(modal_params *p, const char *path, const cli_opts *opts, modal_error *err)
{
    int status = load_path(p, path, err);
    for (int k = 0; status == MODAL_OK && k < opts->nsets; k++) {
        char origin[160];
        snprintf(origin, sizeof origin, "--set '%.120s'", opts->sets[k]);
        status = modal_params_assign_from(p, opts->sets[k], origin, err);
    }
    if (status == MODAL_OK)
        status = modal_params_validate(p, err);
    if (status == MODAL_OK)
        cli_params_warnings(p);
    return status;
}

void cli_params_warnings(modal_params *p)
{
    size_t n = modal_params_nnotes(p);
    for (size_t i = 0; i < n && modal_params_note(p, i); i++)
        cli_warn("%s (the old name still works)", modal_params_note(p, i));
    if (n > MODAL_PARAMS_MAXNOTES)
        cli_warn("%zu more deprecated names", n - MODAL_PARAMS_MAXNOTES);
    modal_params_clear_notes(p);
}

int cli_common_load(cli_common *c)
{
    modal_error err;
    modal_error_clear(&err);
    int status = cli_load_params(c->params, c->param_path, &c->opts, &err);
    return status == MODAL_OK ? 0 : cli_fail(&err, status);
}

int cli_parse(cli_common *c, int argc, char **argv, const char *usage, const cli_opts *opts,
              cli_extra_fn extra, void *ctx)
{
    int rc = cli_common_init(c, opts);
    if (rc != 0)
        return rc;
    for (int i = 1; i < argc;) {
        if (strcmp(argv[i], "--help") == 0 || strcmp(argv[i], "-h") == 0) {
            fputs(usage, stdout);
            return CLI_DONE;
        }
        rc = extra ? extra(ctx, argc, argv, &i) : 0; /* a command may override */
        if (rc == 0)
            rc = cli_opts_arg(&c->opts, argc, argv, &i);
        if (rc < 0)
            return 2;
        if (rc > 0)
            continue;
        if (argv[i][0] == '-' && argv[i][1] != '\0')
            return cli_unknown_option(argv[i], usage, c->opts.takes);
        if (cli_common_positional(c, argv[i]) != 0)
            return 2;
        i++;
    }
    modal_error err;
    modal_error_clear(&err);
    if (cli_opts_check(&c->opts, &err) != MODAL_OK)
        return cli_fail(&err, MODAL_EINPUT);
    if ((rc = cli_common_load(c)) != 0 ||
        (rc = cli_input_add(c->param_path, "the parameter file")) != 0)
        return rc;
    return cli_output_guard(c->opts.output, NULL);
}

int cli_build(cli_common *c, modal_model **model, modal_modes **modes)
{
    return cli_build_modes(c, model, modes, CLI_MODES_FULL);
}

int cli_build_modes(cli_common *c, modal_model **model, modal_modes **modes,
                    cli_modes_kind kind)
{
    modal_error err;
    modal_error_clear(&err);
    *model = modal_model_create(c->params, &err);
    if (!*model)
        return cli_fail(&err, err.status ? err.status : MODAL_EINTERNAL);
    if (!(*model)->static_solved)
        fprintf(stderr, "modal: warning: the stiffness set leaves a free body (a rigid-body "
                        "mode); no static equilibrium under gravity, cubic springs linearised "
                        "at zero deflection\n");
    if (!modes)
        return 0;
    *modes = kind == CLI_MODES_UNDAMPED ? modal_modes_create_undamped(*model, &err)
             : kind == CLI_MODES_REPORT  ? modal_modes_create_no_inverse(*model, &err)
                                         : modal_modes_create(*model, &err);
    if (!*modes) {
        modal_model_destroy(*model);
        *model = NULL;
        return cli_fail(&err, err.status ? err.status : MODAL_EINTERNAL);
    }
    if ((*modes)->nrigid > 0)
        fprintf(stderr, "modal: warning: %d rigid-body mode(s) at 0 Hz: some mass is not held "
                        "by any spring (check stiffness values that are 0)\n", (*modes)->nrigid);
    return 0;
}

static const char *output_name(const cli_output *o)
{
    return o->path ? o->path : "standard output";
}

/* The temporary file beside path, registered for the signal handler with
 * the signals blocked from its creation on.  0 or exit code. */
static int open_temporary(cli_output *o, const char *path)
{
    size_t len = strlen(path) + 16;
    o->path = strdup(path);
    o->tmp = malloc(len);
    if (!o->path || !o->tmp) {
        cli_output_abort(o);
        return cli_usage_error("out of memory");
    }
    snprintf(o->tmp, len, "%s.tmp.XXXXXX", path);
    sigset_t old;
    cli_signals_block(&old);
    o->fd = mkstemp(o->tmp);
    int e = errno;
    o->slot = o->fd >= 0 ? cli_temp_register(o->tmp) : -1;
    cli_signals_unblock(&old);
    if (o->fd < 0) {
        free(o->tmp);
        o->tmp = NULL;
        cli_output_abort(o);
        fprintf(stderr, "modal: error: cannot write output file '%s': %s\n", path, strerror(e));
        return 2;
    }
    o->f = o->slot >= 0 ? cli_fault_fdopen(o->fd) : NULL;
    if (!o->f) {
        close(o->fd);
        cli_output_abort(o);
        fprintf(stderr, "modal: error: cannot open output file '%s'%s\n", path,
                o->slot < 0 ? " (too many temporary files)" : "");
        return 1;
    }
    return 0;
}

int cli_output_open(cli_output *o, const char *path)
{
    memset(o, 0, sizeof *o);
    o->fd = -1;
    o->slot = -1;
    if (!path || strcmp(path, "-") == 0) {
        o->f = stdout;
        return 0;
    }
    int rc = cli_output_guard(path, NULL);
    if (rc != 0)
        return rc;
    struct stat st;
    if (stat(path, &st) == 0 && !S_ISREG(st.st_mode)) {
        /* a device or FIFO (-o /dev/null): write to it; renaming over it
         * would replace the device with a file */
        if (S_ISDIR(st.st_mode))
            return cli_usage_error("-o '%s' is a directory: expected a file", path);
        o->f = fopen(path, "w");
        if (!o->f) {
            fprintf(stderr, "modal: error: cannot write output file '%s': %s\n", path,
                    strerror(errno));
            return 2;
        }
        o->path = strdup(path); /* for messages only; NULL is handled */
        return 0;
    }
    return open_temporary(o, path);
}

int cli_output_commit(cli_output *o)
{
    if (!o->tmp) {
        int bad = fflush(o->f) != 0 || ferror(o->f);
        int e = errno;
        if (o->f != stdout && fclose(o->f) != 0) {
            bad = 1;
            e = errno;
        }
        o->f = NULL;
        if (bad)
            fprintf(stderr, "modal: error: cannot write to %s: %s\n", output_name(o),
                    strerror(e ? e : EIO));
        free(o->path);
        o->path = NULL;
        return bad ? 1 : 0;
    }
    /* mkstemp makes 0600 files; an output file gets the usual 0666 & ~umask */
    mode_t mask = umask(0);
    umask(mask);
    errno = 0;
    int bad = fflush(o->f) != 0 || ferror(o->f) || fchmod(o->fd, 0666 & ~mask) != 0;
    int e = errno;
    if (fclose(o->f) != 0 && !bad) {
        bad = 1;
        e = errno;
    }
    o->f = NULL;
    if (!bad && rename(o->tmp, o->path) != 0) {
        bad = 1;
        e = errno;
    }
    if (bad) {
        fprintf(stderr, "modal: error: cannot write output file '%s': %s\n", o->path,
                strerror(e ? e : EIO));
        cli_output_abort(o);
        return 1;
    }
    cli_temp_forget(o->slot);
    free(o->tmp);
    free(o->path);
    o->tmp = o->path = NULL;
    return 0;
}

void cli_output_abort(cli_output *o)
{
    if (o->tmp) {
        if (o->f)
            fclose(o->f);
        unlink(o->tmp);
        cli_temp_forget(o->slot); /* after the unlink: a signal between removes it too */
    } else if (o->f && o->f != stdout) {
        fclose(o->f); /* a device written in place */
    }
    free(o->tmp);
    free(o->path);
    memset(o, 0, sizeof *o);
    o->fd = -1;
    o->slot = -1;
}

int cli_output_failed(cli_output *o, int e)
{
    /* without the writer's errno, a second flush of what is buffered says
     * why, else it is an I/O error */
    if (e == 0) {
        errno = 0;
        e = o->f && fflush(o->f) != 0 && errno ? errno : EIO;
    }
    fprintf(stderr, "modal: error: cannot write %s%s%s: %s\n", o->path ? "output file '" : "",
            output_name(o), o->path ? "'" : "", strerror(e));
    if (o->f == stdout)
        o->f = NULL;
    cli_output_abort(o);
    return 1;
}

static void size_text(double bytes, char *buf, size_t cap)
{
    static const char *const units[] = {"bytes", "kB", "MB", "GB", "TB", "PB"};
    int u = 0;
    while (bytes >= 1000.0 && u < 5) {
        bytes /= 1000.0;
        u++;
    }
    snprintf(buf, cap, "%.3g %s", bytes, units[u]);
}

int cli_size_check(const cli_opts *o, const char *what, double bytes, double samples,
                   const char *how, const char *fix, modal_error *err)
{
    if (o->force || (bytes <= CLI_OUTPUT_MAX && samples <= CLI_SAMPLES_MAX))
        return MODAL_OK;
    char size[32], limit[32];
    size_text(bytes, size, sizeof size);
    size_text(CLI_OUTPUT_MAX, limit, sizeof limit);
    if (samples > CLI_SAMPLES_MAX)
        return modal_error_set(err, MODAL_EINPUT, "a run of %.4g samples: more than the limit "
                               "of %.0e samples; give %s, or --force to run it anyway",
                               samples, CLI_SAMPLES_MAX, fix);
    return modal_error_set(err, MODAL_EINPUT, "%s would be about %s (%s): more than the limit "
                           "of %s; give %s, or --force to write it anyway", what, size, how,
                           limit, fix);
}

void cli_progress_format(char *buf, size_t size, const char *what, size_t done, size_t total,
                         double elapsed)
{
    int width = 30, filled = total ? (int)((double)width * (double)done / (double)total) : 0;
    double pct = total ? 100.0 * (double)done / (double)total : 0.0;
    int n = snprintf(buf, size, "%s [%.*s%*s] %3.0f%% %zu/%zu", what, filled,
                     "##############################", width - filled, "", pct, done, total);
    if (n < 0 || (size_t)n >= size)
        return;
    if (elapsed <= 0.0 || done == 0) {
        snprintf(buf + n, size - (size_t)n, "  ...");
        return;
    }
    double rate = (double)done / elapsed;
    char r[32]; /* 3 digits, but never in e-notation: "248/s", "3430/s" */
    snprintf(r, sizeof r, rate < 1000.0 ? "%.3g" : "%.0f", rate);
    if (done >= total) {
        snprintf(buf + n, size - (size_t)n, "  %s/s  done in %.1f s", r, elapsed);
        return;
    }
    double left = (double)(total - done) / rate;
    if (left < 60.0)
        snprintf(buf + n, size - (size_t)n, "  %s/s  %.0f s left", r, ceil(left));
    else if (left < 3600.0)
        snprintf(buf + n, size - (size_t)n, "  %s/s  %d min %02d s left", r,
                 (int)(left / 60.0), (int)fmod(left, 60.0));
    else
        snprintf(buf + n, size - (size_t)n, "  %s/s  %.1f h left", r, left / 3600.0);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void cli_progress(const char *what, size_t done, size_t total)
{
    static double start, last;
    static size_t last_total;
    if (!isatty(STDERR_FILENO) || total == 0)
        return;
    double t = now_s();
    if (done <= 1 || total != last_total) { /* a new bar */
        start = t;
        last = 0.0;
        last_total = total;
    }
    if (done < total && t - last < 0.1) /* at most ten lines a second */
        return;
    last = t;
    char line[256];
    cli_progress_format(line, sizeof line, what, done, total, t - start);
    fprintf(stderr, "\r%s\033[K", line);
    if (done >= total)
        fputc('\n', stderr);
    fflush(stderr);
}
