/* cli_options.c - the shared option table of the `modal` tool (contract in
 * cli_options.h). */
#include "cli_options.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_error.h"
#include "cli_range.h"
#include "modal/frf.h"
#include "modal/iso2631.h"
#include "modal/iso8608.h"
#include "modal/parse.h"

/* ---- one value, one way ---- */

int cli_value_number(const char *opt, const char *text, double *out, modal_error *err)
{
    int fault = modal_parse_double(text, out);
    if (fault == MODAL_NUMBER_OK)
        return MODAL_OK;
    return modal_error_set(err, MODAL_EINPUT, "%s '%s': expected a finite number%s%s%s", opt,
                           text, fault == MODAL_NUMBER_SYNTAX ? "" : " (",
                           fault == MODAL_NUMBER_SYNTAX ? "" : modal_number_fault_text(fault),
                           fault == MODAL_NUMBER_SYNTAX ? "" : ")");
}

int cli_value_positive(const char *opt, const char *text, const char *unit, double *out,
                       modal_error *err)
{
    double v = 0.0;
    int st = cli_value_number(opt, text, &v, err);
    if (st == MODAL_OK && !(v > 0.0))
        st = modal_error_set(err, MODAL_EINPUT, "%s '%s': must be > 0%s%s", opt, text,
                             unit[0] ? " " : "", unit);
    if (st == MODAL_OK)
        *out = v;
    return st;
}

int cli_value_count(const char *opt, const char *text, size_t lo, size_t hi, size_t *out,
                    modal_error *err)
{
    uint64_t v = 0;
    if (modal_parse_uint(text, &v) != MODAL_NUMBER_OK || v < lo || v > hi)
        return modal_error_set(err, MODAL_EINPUT, "%s '%s': expected an integer from %zu to %zu",
                               opt, text, lo, hi);
    *out = (size_t)v;
    return MODAL_OK;
}

int cli_value_choice(const char *opt, const char *text, const char *const *names, int n,
                     int *out, modal_error *err)
{
    for (int k = 0; k < n; k++)
        if (strcmp(text, names[k]) == 0) {
            *out = k;
            return MODAL_OK;
        }
    char list[256];
    size_t len = 0;
    list[0] = '\0';
    for (int k = 0; k < n && len < sizeof list; k++)
        len += (size_t)snprintf(list + len, sizeof list - len, "%s%s",
                                k == 0 ? "" : (k + 1 == n ? " or " : ", "), names[k]);
    return modal_error_set(err, MODAL_EINPUT, "%s '%s': expected %s", opt, text, list);
}

/* ---- the options ---- */

typedef int (*opt_setter)(cli_opts *o, const char *opt, const char *v, modal_error *err);

typedef struct opt_def {
    const char *name;     /* as written on the command line */
    const char *alias;    /* a second spelling, or NULL */
    int flag;             /* 1: takes no value */
    opt_setter set;
} opt_def;

static int set_output(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    if (!v[0])
        return modal_error_set(err, MODAL_EINPUT, "%s '': expected the name of a file or "
                               "directory (- for standard output)", opt);
    o->output = v;
    return MODAL_OK;
}

static int set_set(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    (void)opt;
    const char **s = realloc(o->sets, (size_t)(o->nsets + 1) * sizeof *s);
    if (!s)
        return modal_error_set(err, MODAL_ENOMEM, "out of memory");
    o->sets = s;
    o->sets[o->nsets++] = v;
    return MODAL_OK;
}

static int set_format(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    static const char *const names[] = {"text", "csv", "json"};
    return cli_value_choice(opt, v, names, 3, &o->format, err);
}

static int set_road(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    double gd = modal_iso8608_class_gd(v);
    if (gd < 0.0 || strlen(v) != 1)
        return modal_error_set(err, MODAL_EINPUT, "%s '%s': %s", opt, v, o->road_why);
    o->gd0 = gd;
    o->road_class[0] = (char)(v[0] & ~0x20); /* upper case */
    o->road_class[1] = '\0';
    return MODAL_OK;
}

static int set_road_gd(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    int st = cli_value_positive(opt, v, "m^3", &o->gd0, err);
    if (st == MODAL_OK)
        o->road_class[0] = '\0';
    return st;
}

static int set_road_w(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    return cli_value_number(opt, v, &o->waviness, err);
}

static int set_road_case(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    static const char *const names[] = {"same", "independent"};
    int k = 0;
    int st = cli_value_choice(opt, v, names, 2, &k, err);
    if (st == MODAL_OK)
        o->road_case = modal_road_case_lookup(names[k]);
    return st;
}

static int set_fmin(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    return cli_value_number(opt, v, &o->fmin, err);
}

static int set_fmax(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    return cli_value_number(opt, v, &o->fmax, err);
}

static int set_points(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    return cli_value_count(opt, v, 1, CLI_POINTS_MAX, &o->points, err);
}

static int set_weighting(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    const char *names[MODAL_NWEIGHTINGS + 1];
    for (int w = 0; w < MODAL_NWEIGHTINGS; w++)
        names[w] = modal_weighting_get(w)->name;
    names[MODAL_NWEIGHTINGS] = "none";
    int w = modal_weighting_lookup(v);
    if (w >= 0 || (o->weighting_none && strcmp(v, "none") == 0)) {
        o->weighting = w;
        return MODAL_OK;
    }
    return cli_value_choice(opt, v, names, MODAL_NWEIGHTINGS + o->weighting_none, &w, err);
}

static int set_speed(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    return cli_value_positive(opt, v, "m/s", &o->speed, err);
}

/* A range of speeds > 0 m/s, ascending. */
static int set_speeds(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    double *s = NULL;
    size_t n = 0;
    int st = cli_range_parse(v, o->speeds_form, CLI_SPEEDS_MAX, &s, &n, err);
    if (st != MODAL_OK) {
        char prefix[160];
        snprintf(prefix, sizeof prefix, "%s '%.120s': ", opt, v);
        cli_error_prefix(err, prefix);
        return st;
    }
    for (size_t k = 0; st == MODAL_OK && k < n; k++)
        if (!(s[k] > 0.0) || (k > 0 && s[k] < s[k - 1]))
            st = modal_error_set(err, MODAL_EINPUT, "%s '%s': expected speeds > 0 m/s from "
                                 "low to high (0 < FROM <= TO)", opt, v);
    if (st != MODAL_OK) {
        free(s);
        return st;
    }
    free(o->speeds);
    o->speeds = s;
    o->nspeeds = n;
    return MODAL_OK;
}

static int set_outputs(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    (void)opt;
    (void)err;
    o->outputs = v;
    return MODAL_OK;
}

static int set_shard(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    (void)opt;
    return cli_shard_parse(v, &o->shard_index, &o->shard_count, err);
}

static int set_criterion(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    (void)err; /* both --minimize and --maximize: cli_opts_check refuses them, named */
    o->criterion = v;
    o->maximize = strcmp(opt, "--maximize") == 0;
    return MODAL_OK;
}

static int set_threads(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    size_t n = 0;
    int st = cli_value_count(opt, v, 1, 64, &n, err);
    if (st == MODAL_OK)
        o->threads = (int)n;
    return st;
}

static int set_with_step(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    (void)opt;
    (void)v;
    (void)err;
    o->with_step = 1;
    return MODAL_OK;
}

static int set_force(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    (void)opt;
    (void)v;
    (void)err;
    o->force = 1;
    return MODAL_OK;
}

static int set_step_height(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    return cli_value_number(opt, v, &o->step_height, err);
}

static int set_step_duration(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    return cli_value_positive(opt, v, "s", &o->step_duration, err);
}

static int set_dt(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    return cli_value_positive(opt, v, "s", &o->dt, err);
}

static int set_duration(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    return cli_value_positive(opt, v, "s", &o->duration, err);
}

static int set_subject_to(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    if (o->nconstraints == CLI_MAX_CONSTRAINTS)
        return modal_error_set(err, MODAL_EINPUT, "%s '%s': at most %d constraints", opt, v,
                               CLI_MAX_CONSTRAINTS);
    int st = modal_constraint_parse(v, &o->constraints[o->nconstraints], err);
    if (st != MODAL_OK) {
        char prefix[32];
        snprintf(prefix, sizeof prefix, "%s: ", opt);
        cli_error_prefix(err, prefix);
        return st;
    }
    o->nconstraints++;
    return MODAL_OK;
}

/* One criterion name of a list option: "unknown criterion (did you mean)". */
static int list_criterion(const char *opt, const char *v, const char *name, int *id,
                          modal_error *err)
{
    char hint[128];
    *id = modal_sweep_criterion_lookup(name);
    if (*id < 0)
        return modal_error_set(err, MODAL_EINPUT, "%s '%s': unknown criterion '%s' (%s)", opt, v,
                               name, modal_did_you_mean(hint, sizeof hint,
                                                        modal_sweep_criterion_suggest(name)));
    return MODAL_OK;
}

/* The comma-separated fields of v (at most max, each < 64 characters). */
static int split_list(const char *opt, const char *v, char (*field)[64], size_t max, size_t *n,
                      modal_error *err)
{
    *n = 0;
    for (const char *p = v;; p++) {
        size_t len = strcspn(p, ",");
        if (len == 0 || len >= 64)
            return modal_error_set(err, MODAL_EINPUT, "%s '%s': expected criterion names "
                                   "separated by commas", opt, v);
        if (*n == max)
            return modal_error_set(err, MODAL_EINPUT, "%s '%s': expected at most %zu criteria",
                                   opt, v, max);
        memcpy(field[*n], p, len);
        field[(*n)++][len] = '\0';
        p += len;
        if (*p == '\0')
            return MODAL_OK;
    }
}

static int set_pareto(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    char field[CLI_MAX_PARETO][64];
    size_t n = 0;
    int st = split_list(opt, v, field, CLI_MAX_PARETO, &n, err);
    if (st == MODAL_OK && n < 2)
        st = modal_error_set(err, MODAL_EINPUT, "%s '%s': expected two or three criteria, "
                             "e.g. head_aw_max,seat_travel_rms_max (max:CRIT to maximize one)",
                             opt, v);
    for (size_t k = 0; st == MODAL_OK && k < n; k++) {
        int mx = strncmp(field[k], "max:", 4) == 0, mn = strncmp(field[k], "min:", 4) == 0;
        st = list_criterion(opt, v, field[k] + (mx || mn ? 4 : 0), &o->pareto[k], err);
        o->pareto_max[k] = mx;
        for (size_t j = 0; st == MODAL_OK && j < k; j++)
            if (o->pareto[j] == o->pareto[k])
                st = modal_error_set(err, MODAL_EINPUT, "%s '%s': %s given twice", opt, v,
                                     modal_sweep_criterion_name(o->pareto[k]));
    }
    o->npareto = st == MODAL_OK ? n : 0;
    return st;
}

static int set_columns(cli_opts *o, const char *opt, const char *v, modal_error *err)
{
    int nc = modal_sweep_ncriteria();
    if (strcmp(v, "all") == 0) {
        o->columns = nc >= 64 ? ~UINT64_C(0) : (UINT64_C(1) << nc) - 1;
        return MODAL_OK;
    }
    char field[64][64];
    size_t n = 0;
    int st = split_list(opt, v, field, 64, &n, err);
    for (size_t k = 0; st == MODAL_OK && k < n; k++) {
        int id = -1;
        st = list_criterion(opt, v, field[k], &id, err);
        if (st == MODAL_OK)
            o->columns |= UINT64_C(1) << id;
    }
    return st;
}

/* Indexed by enum cli_opt.  --road-gd, --road-w and --road-case come before
 * --road only in matching order, which is by whole name. */
static const opt_def table[CLI_NOPTS] = {
    [CLI_OPT_OUTPUT] = {"-o", "--output", 0, set_output},
    [CLI_OPT_SET] = {"--set", NULL, 0, set_set},
    [CLI_OPT_FORMAT] = {"--format", NULL, 0, set_format},
    [CLI_OPT_ROAD] = {"--road", NULL, 0, set_road},
    [CLI_OPT_ROAD_GD] = {"--road-gd", NULL, 0, set_road_gd},
    [CLI_OPT_ROAD_W] = {"--road-w", NULL, 0, set_road_w},
    [CLI_OPT_ROAD_CASE] = {"--road-case", NULL, 0, set_road_case},
    [CLI_OPT_FMIN] = {"--fmin", NULL, 0, set_fmin},
    [CLI_OPT_FMAX] = {"--fmax", NULL, 0, set_fmax},
    [CLI_OPT_POINTS] = {"--points", NULL, 0, set_points},
    [CLI_OPT_WEIGHTING] = {"--weighting", NULL, 0, set_weighting},
    [CLI_OPT_SPEED] = {"--speed", NULL, 0, set_speed},
    [CLI_OPT_SPEEDS] = {"--speeds", NULL, 0, set_speeds},
    [CLI_OPT_OUTPUTS] = {"--outputs", NULL, 0, set_outputs},
    [CLI_OPT_SHARD] = {"--shard", NULL, 0, set_shard},
    [CLI_OPT_MINIMIZE] = {"--minimize", NULL, 0, set_criterion},
    [CLI_OPT_MAXIMIZE] = {"--maximize", NULL, 0, set_criterion},
    [CLI_OPT_THREADS] = {"--threads", NULL, 0, set_threads},
    [CLI_OPT_WITH_STEP] = {"--with-step", NULL, 1, set_with_step},
    [CLI_OPT_STEP_HEIGHT] = {"--step-height", NULL, 0, set_step_height},
    [CLI_OPT_STEP_DURATION] = {"--step-duration", NULL, 0, set_step_duration},
    [CLI_OPT_DT] = {"--dt", NULL, 0, set_dt},
    [CLI_OPT_DURATION] = {"--duration", NULL, 0, set_duration},
    [CLI_OPT_FORCE] = {"--force", NULL, 1, set_force},
    [CLI_OPT_SUBJECT_TO] = {"--subject-to", NULL, 0, set_subject_to},
    [CLI_OPT_PARETO] = {"--pareto", NULL, 0, set_pareto},
    [CLI_OPT_COLUMNS] = {"--columns", NULL, 0, set_columns},
};

void cli_opts_init(cli_opts *o, unsigned takes)
{
    memset(o, 0, sizeof *o);
    o->takes = takes;
    o->road_why = "unknown ISO 8608 road class (expected A..H)";
    o->speeds_form = "FROM:TO:N";
    o->speeds_alone = 1;
    modal_comfort_opts c;
    modal_comfort_opts_default(&c);
    o->fmin = c.fmin;
    o->fmax = c.fmax;
    o->points = c.points;
    o->band_min_points = 3;
    o->band_odd_points = 1;
    o->road_case = c.road_case;
    o->weighting = c.weighting;
    o->road_class[0] = 'C';
    o->gd0 = modal_iso8608_class_gd("C");
    o->waviness = 2.0;
    modal_sim_opts s;
    modal_sim_opts_default(&s);
    o->step_height = 0.3;
    o->step_duration = s.duration;
    o->dt = s.dt;
    o->duration = s.duration;
}

void cli_opts_free(cli_opts *o)
{
    free(o->sets);
    free(o->speeds);
    o->sets = NULL;
    o->speeds = NULL;
    o->nsets = 0;
    o->nspeeds = 0;
}

int cli_opts_lookup(const char *name)
{
    for (int k = 0; k < CLI_NOPTS; k++)
        if (strcmp(name, table[k].name) == 0 ||
            (table[k].alias && strcmp(name, table[k].alias) == 0))
            return k;
    return -1;
}

const char *cli_opts_name(int opt, int alias)
{
    if (opt < 0 || opt >= CLI_NOPTS)
        return NULL;
    return alias ? table[opt].alias : table[opt].name;
}

int cli_opts_set(cli_opts *o, int opt, const char *value, modal_error *err)
{
    if (opt < 0 || opt >= CLI_NOPTS)
        return modal_error_set(err, MODAL_EINTERNAL, "unknown option %d", opt);
    int st = table[opt].set(o, table[opt].name, value, err);
    if (st == MODAL_OK) {
        o->given |= CLI_TAKES(opt);
        o->text[opt] = value;
    }
    return st;
}

/* The entry argv[*i] names among the taken options ("--opt" or "--opt=V"). */
static int match(const cli_opts *o, const char *a, const char **eqv)
{
    for (int k = 0; k < CLI_NOPTS; k++) {
        if (!(o->takes & CLI_TAKES(k)))
            continue;
        const char *names[2] = {table[k].name, table[k].alias};
        for (int j = 0; j < 2 && names[j]; j++) {
            size_t len = strlen(names[j]);
            if (strncmp(a, names[j], len) != 0 || (a[len] != '\0' && a[len] != '='))
                continue;
            *eqv = a[len] == '=' ? a + len + 1 : NULL;
            return k;
        }
    }
    return -1;
}

int cli_opts_arg(cli_opts *o, int argc, char **argv, int *i)
{
    const char *a = argv[*i], *v = NULL;
    int k = match(o, a, &v);
    if (k < 0 || (table[k].flag && v))
        return 0;
    if (!table[k].flag && !v) {
        if (*i + 1 >= argc) {
            cli_usage_error("%s needs a value", table[k].name);
            return -2;
        }
        v = argv[++*i];
    }
    (*i)++;
    modal_error err;
    modal_error_clear(&err);
    int st = cli_opts_set(o, k, v, &err);
    if (st != MODAL_OK) {
        cli_fail(&err, st);
        return -2;
    }
    return 1;
}

/* ---- options together ---- */

int cli_opts_given(const cli_opts *o, int opt)
{
    return opt >= 0 && opt < CLI_NOPTS && (o->given & CLI_TAKES(opt)) != 0;
}

static int check_band(const cli_opts *o, modal_error *err)
{
    if (!(o->takes & CLI_TAKES(CLI_OPT_FMIN)))
        return MODAL_OK;
    if (!(o->fmin < o->fmax))
        return modal_error_set(err, MODAL_EINPUT, "--fmin %g / --fmax %g: expected --fmin below "
                               "--fmax (Hz)", o->fmin, o->fmax);
    if (o->fmin < 0.0 || (!o->band_fmin_zero && o->fmin <= 0.0))
        return modal_error_set(err, MODAL_EINPUT, "--fmin must be %s, got %g",
                               o->band_fmin_zero ? ">= 0 Hz" : "> 0 Hz for a logarithmic grid",
                               o->fmin);
    if (o->points < o->band_min_points)
        return modal_error_set(err, MODAL_EINPUT, "--points: expected at least %zu, got %zu",
                               o->band_min_points, o->points);
    if (o->band_odd_points && o->points % 2 == 0)
        return modal_error_set(err, MODAL_EINPUT, "--points %zu: expected an odd number "
                               "(Simpson's rule)", o->points);
    return MODAL_OK;
}

int cli_opts_check(const cli_opts *o, modal_error *err)
{
    if (cli_opts_given(o, CLI_OPT_ROAD) && cli_opts_given(o, CLI_OPT_ROAD_GD))
        return modal_error_set(err, MODAL_EINPUT, "--road and --road-gd: give one road, not both");
    if (o->speeds_alone && cli_opts_given(o, CLI_OPT_SPEED) && cli_opts_given(o, CLI_OPT_SPEEDS))
        return modal_error_set(err, MODAL_EINPUT, "--speed and --speeds: give one, not both");
    if (cli_opts_given(o, CLI_OPT_MINIMIZE) && cli_opts_given(o, CLI_OPT_MAXIMIZE))
        return modal_error_set(err, MODAL_EINPUT, "--minimize %s and --maximize %s: give one "
                               "goal, not both", o->text[CLI_OPT_MINIMIZE],
                               o->text[CLI_OPT_MAXIMIZE]);
    return check_band(o, err);
}

int cli_opts_criterion(const cli_opts *o, int *crit, modal_error *err)
{
    const char *opt = o->maximize ? "--maximize" : "--minimize";
    const char *name = o->criterion ? o->criterion : "head_aw_max";
    char hint[128];
    *crit = modal_sweep_criterion_lookup(name);
    if (*crit < 0)
        return modal_error_set(err, MODAL_EINPUT, "%s '%s': unknown criterion (%s); expected a "
                               "result column of modal sweep such as head_aw_max, "
                               "seat_travel_rms_max, f_head_hz", opt, name,
                               modal_did_you_mean(hint, sizeof hint,
                                                  modal_sweep_criterion_suggest(name)));
    if (strcmp(name, "head_acc_peak") == 0 && !o->with_step)
        return modal_error_set(err, MODAL_EINPUT, "%s head_acc_peak needs --with-step", opt);
    return MODAL_OK;
}

void cli_opts_comfort(const cli_opts *o, modal_comfort_opts *c)
{
    modal_comfort_opts_default(c);
    c->fmin = o->fmin;
    c->fmax = o->fmax;
    c->points = o->points;
    c->road_case = o->road_case;
    c->weighting = o->weighting;
}

void cli_opts_sweep(const cli_opts *o, modal_sweep_opts *s)
{
    modal_sweep_opts_default(s);
    s->gd0 = o->gd0;
    s->waviness = o->waviness;
    s->speed = o->speed;
    cli_opts_comfort(o, &s->comfort);
    s->with_step = o->with_step;
    s->step_height = o->step_height;
    s->sim.duration = o->step_duration;
    s->sim.dt = o->dt;
    s->nthreads = o->threads;
    snprintf(s->road_class, sizeof s->road_class, "%s", o->road_class);
}
