/* cmd_frf.c - `modal frf`: transmissibility road -> seats, heads, body and
 * any DOF, by modal superposition (default) or the direct complex solve. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_json.h"
#include "cli_notes.h"
#include "cli_number.h"
#include "cli_table.h"
#include "cmds.h"
#include "modal/frf.h"
#include "modal/noise.h"

const char cmd_frf_usage[] =
    "usage: modal frf params.ini [--outputs LIST|all] [--fmin F] [--fmax F] [--points N]\n"
    "                 [--spacing log|lin|third-octave] [--road-case same|independent]\n"
    "                 [--speed V] [--method modal|direct] [--quantity disp|vel|acc]\n"
    "                 [--db] [--unwrap]\n"
    "                 [--format csv|text|json] [-o FILE] [--set K=V]...\n"
    "\n"
    "Frequency response of the model to road displacement: magnitude = output\n"
    "displacement per road displacement (= acceleration per road acceleration),\n"
    "pitch and roll in rad/m, phase in degrees.  Rear wheels see the road delayed\n"
    "by (d1+d2)/v, applied exactly as e^(-i w tau).\n"
    "\n"
    "  --outputs LIST   comma-separated: seat1..4 (the seat frame mass below the\n"
    "                   cushion: the model has no seat-pad point), head1..4,\n"
    "                   body_bounce, pitch (r_y), roll (r_x), any DOF name (wheel2,\n"
    "                   p3_thorax), floorN (the body at seat N's mount), seat_travelN\n"
    "                   (seatN - floorN), suspensionN (body corner - wheelN),\n"
    "                   tyre_forceN (k_t (x_w - u) + c_t (x_w' - u'), N/m, positive\n"
    "                   when the tyre unloads), seat_to_head1..4 (head over seat), or\n"
    "                   `all` (every DOF).  Default: seat1..4, head1..4, body_bounce,\n"
    "                   pitch, roll.\n"
    "  --fmin, --fmax   frequency range in Hz (default 0.1, 100)\n"
    "  --points N       number of frequencies for log/lin spacing (default 500)\n"
    "  --spacing S      log (default), lin, or third-octave: the band centres\n"
    "                   10^(x/10) Hz inside [fmin, fmax]\n"
    "  --road-case C    same: one profile under both tracks (default); independent:\n"
    "                   uncorrelated left/right tracks, columns <name>_left_* and\n"
    "                   <name>_right_* per track\n"
    "  --speed V        vehicle speed in m/s for the rear-wheel delay (default\n"
    "                   vehicle.speed)\n"
    "  --method M       modal (damped complex modes, default) or direct (one complex\n"
    "                   solve per frequency, the reference)\n"
    "  --quantity Q     disp: displacement per road displacement, the transmissibility\n"
    "                   (default); vel, acc: velocity (m/s per m) or acceleration\n"
    "                   (m/s^2 per m) per road displacement.  A seat_to_head ratio is\n"
    "                   the same for every quantity.\n"
    "  --db             magnitudes in dB (20 log10 |H|, re 1 of the magnitude's unit):\n"
    "                   columns <name>_mag_db instead of <name>_mag (a magnitude of 0\n"
    "                   has no dB: empty in CSV, null in JSON)\n"
    "  --unwrap         phases unwrapped along frequency (continuous: each differs from\n"
    "                   the one before by at most 180 deg) instead of in (-180, 180]\n"
    "  --force          write an output beyond 1 GB (refused otherwise, with the\n"
    "                   estimate); --points is at most 1000001\n"
    "CSV header: frequency_hz,<name>_mag,<name>_phase_deg,... (units in the '# units:'\n"
    "line above it).\n";

enum { METHOD_MODAL = 0, METHOD_DIRECT = 1 };

/* The options of `modal frf` besides the shared ones (cli_options.h). */
typedef struct frf_opts {
    int spacing, method, deriv;
    int db, unwrap; /* --db, --unwrap */
} frf_opts;

static int frf_option(void *ctx, int argc, char **argv, int *i)
{
    static const char *const opts[] = {"--spacing", "--method", "--quantity"};
    static const char *const spacings[] = {"log", "lin", "third-octave"};
    static const char *const methods[] = {"modal", "direct"};
    static const char *const quantities[] = {"disp", "vel", "acc"};
    frf_opts *o = ctx;
    if (strcmp(argv[*i], "--db") == 0 || strcmp(argv[*i], "--unwrap") == 0) {
        *(argv[*i][2] == 'd' ? &o->db : &o->unwrap) = 1;
        (*i)++;
        return 1;
    }
    size_t k = 0;
    const char *v = NULL;
    int rc = cli_option_value(argc, argv, i, opts, sizeof opts / sizeof opts[0], &k, &v);
    if (rc <= 0)
        return rc;
    modal_error err;
    modal_error_clear(&err);
    int st = k == 0   ? cli_value_choice(opts[k], v, spacings, 3, &o->spacing, &err)
             : k == 1 ? cli_value_choice(opts[k], v, methods, 2, &o->method, &err)
                      : cli_value_choice(opts[k], v, quantities, 3, &o->deriv, &err);
    if (st != MODAL_OK) {
        cli_fail(&err, st);
        return -2;
    }
    if (k == 0)
        o->spacing = modal_frf_spacing_lookup(spacings[o->spacing]);
    return 1;
}

/* The shared options of `modal frf`: the band is checked after parsing, by
 * the rule of the spacing (frf_band_check). */
static void frf_options(cli_opts *o)
{
    cli_opts_init(o, CLI_BAND_OPTS | CLI_TAKES(CLI_OPT_SPEED) | CLI_TAKES(CLI_OPT_ROAD_CASE) |
                     CLI_TAKES(CLI_OPT_OUTPUTS) | CLI_TAKES(CLI_OPT_FORCE));
    o->fmin = 0.1;
    o->fmax = 100.0;
    o->points = 500;
    o->band_fmin_zero = 1;
    o->band_min_points = 0;
    o->band_odd_points = 0;
}

/* The band by the rule of the spacing: fmin > 0 unless linear, at least two
 * points unless third-octave bands. */
static int frf_band_check(cli_opts *o, const frf_opts *f)
{
    modal_error err;
    modal_error_clear(&err);
    o->band_fmin_zero = f->spacing == MODAL_SPACING_LIN;
    o->band_min_points = f->spacing == MODAL_SPACING_THIRD ? 0 : 2;
    int st = cli_opts_check(o, &err);
    return st == MODAL_OK ? 0 : cli_fail(&err, st);
}

/* Everything computed, ready to write. */
typedef struct frf_result {
    modal_frf_output *out;
    size_t nout, nf, ninp, ndof;
    double *f;
    modal_output *rows;   /* ndof responses computed: every output's row, then refs */
    size_t *ia, *ib;      /* nout: column of an output's dof and of its ref */
    double complex *H;    /* nf x ndof x ninp */
    unsigned char *zero;  /* nf x nout x ninp: at the noise floor, written as 0 */
    double *mag;          /* nf x nout x ninp: |computed|, taken once (cabs is a call) */
    size_t ref[3];        /* columns of body_bounce, pitch, roll: the scale of the floor */
    size_t nref;
    int db;               /* magnitudes written in dB */
    double *phase;        /* nf x nout x ninp unwrapped phases (deg), or NULL */
} frf_result;

static void result_free(frf_result *r)
{
    free(r->out);
    free(r->f);
    free(r->rows);
    free(r->ia);
    free(r->ib);
    free(r->H);
    free(r->zero);
    free(r->mag);
    free(r->phase);
}

/* Index of output o at frequency k, input t in zero, mag and phase. */
static size_t at(const frf_result *r, size_t k, size_t o, size_t t)
{
    return (k * r->nout + o) * r->ninp + t;
}

/* Output o at frequency k, input t: a response, or the ratio of two. */
static double complex computed(const frf_result *r, size_t k, size_t o, size_t t)
{
    double complex a = r->H[(k * r->ndof + r->ia[o]) * r->ninp + t];
    if (!r->out[o].ratio)
        return a;
    double complex b = r->H[(k * r->ndof + r->ib[o]) * r->ninp + t];
    return b == 0.0 ? NAN : a / b;
}

/* What is written: the computed value, or 0 at the noise floor. */
static double complex value(const frf_result *r, size_t k, size_t o, size_t t)
{
    if (r->zero && r->zero[at(r, k, o, t)])
        return 0.0;
    return computed(r, k, o, t);
}

/* The output that is DOF d's own response (not a ratio), or nout. */
static size_t output_of_dof(const frf_result *r, int d)
{
    for (size_t o = 0; o < r->nout; o++)
        if (!r->out[o].ratio && r->out[o].y.kind == MODAL_OUTPUT_DOF && r->out[o].y.dof == d)
            return o;
    return r->nout;
}

/* The responses to compute: each output's DOF, and the denominators of the
 * ratio outputs after them. */
static int response_columns(const modal_model *m, frf_result *r)
{
    r->rows = malloc((2 * r->nout + 3) * sizeof *r->rows);
    r->ia = malloc(r->nout * sizeof *r->ia);
    r->ib = malloc(r->nout * sizeof *r->ib);
    if (!r->rows || !r->ia || !r->ib)
        return MODAL_ENOMEM;
    r->ndof = 0;
    for (size_t o = 0; o < r->nout; o++) {
        r->ia[o] = r->ndof;
        r->rows[r->ndof++] = r->out[o].y;
    }
    for (size_t o = 0; o < r->nout; o++) {
        r->ib[o] = r->ndof;
        if (r->out[o].ratio)
            r->rows[r->ndof++] = r->out[o].yref;
    }
    static const char *const body[3] = {"body_bounce", "pitch", "roll"};
    r->nref = 0;
    for (int b = 0; b < 3; b++) { /* computed for the noise floor's scale, not written */
        int d = modal_model_dof_index(m, body[b]);
        size_t o = d >= 0 ? output_of_dof(r, d) : r->nout;
        if (o < r->nout) { /* an output already: its column (the standard 11 have all three) */
            r->ref[r->nref++] = r->ia[o];
        } else if (d >= 0 && modal_output_of_dof(m, d, &r->rows[r->ndof], NULL) == MODAL_OK) {
            r->ref[r->nref++] = r->ndof;
            r->ndof++;
        }
    }
    return MODAL_OK;
}

static double phase_deg(double complex h)
{
    return atan2(cimag(h), creal(h)) * (180.0 / M_PI);
}

/* The magnitude written: |H|, or 20 log10 |H| with --db (NaN for 0). */
static double mag_of(const frf_result *r, size_t k, size_t o, size_t t)
{
    size_t i = at(r, k, o, t);
    double a = r->zero[i] ? 0.0 : r->mag[i];
    return !r->db ? a : (a > 0.0 ? 20.0 * log10(a) : NAN);
}

/* The phase written (deg): in (-180, 180], or unwrapped along frequency. */
static double phase_of(const frf_result *r, size_t k, size_t o, size_t t)
{
    if (r->phase)
        return r->phase[at(r, k, o, t)];
    return phase_deg(value(r, k, o, t));
}

/* --unwrap: each phase within 180 deg of the one at the frequency before. */
static int unwrap_phases(frf_result *r)
{
    r->phase = malloc((r->nf * r->nout * r->ninp + 1) * sizeof *r->phase);
    if (!r->phase)
        return cli_fail(NULL, MODAL_ENOMEM);
    for (size_t o = 0; o < r->nout; o++)
        for (size_t t = 0; t < r->ninp; t++) {
            double prev = 0.0;
            for (size_t k = 0; k < r->nf; k++) {
                double p = phase_deg(value(r, k, o, t));
                if (k > 0 && isfinite(p) && isfinite(prev))
                    p -= 360.0 * round((p - prev) / 360.0);
                r->phase[at(r, k, o, t)] = p;
                if (isfinite(p))
                    prev = p;
            }
        }
    return 0;
}

static const char *track_suffix(const frf_result *r, size_t t)
{
    if (r->ninp == 1)
        return "";
    return t == 0 ? "_left" : "_right";
}

/* Column header of output o, input t, field 0 (mag) or 1 (phase). */
static void column_name(const frf_result *r, size_t o, size_t t, int field, char *buf, size_t cap)
{
    snprintf(buf, cap, "%s%s_%s", r->out[o].name, track_suffix(r, t),
             field ? "phase_deg" : (r->db ? "mag_db" : "mag"));
}

/* The unit of output o's magnitude (of |H|: dB re 1 of it with --db). */
static const char *mag_unit(const modal_model *m, const frf_result *r, size_t o, int deriv)
{
    static const char *const db[2][2][3] = {
        {{"dB re 1 m/m", "dB re 1 m/s per m", "dB re 1 m/s^2 per m"},
         {"dB re 1 rad/m", "dB re 1 rad/s per m", "dB re 1 rad/s^2 per m"}},
        {{"dB re 1", "dB re 1", "dB re 1"}, {"dB re 1", "dB re 1", "dB re 1"}}};
    static const char *const db_force[3] = {"dB re 1 N/m", "dB re 1 N/s per m",
                                            "dB re 1 N/s^2 per m"};
    (void)m;
    const modal_output *y = &r->out[o].y;
    int ratio = r->out[o].ratio, d = deriv < 0 || deriv > 2 ? 0 : deriv;
    if (r->db)
        return !ratio && y->kind == MODAL_OUTPUT_FORCE ? db_force[d] : db[ratio][y->rotational][d];
    return ratio ? "1" : cli_unit_output(y, deriv, 1);
}

/* The unit group of output o: 0 translational, 1 rotational, 2 a ratio,
 * 3 a force. */
static int unit_group(const modal_model *m, const frf_result *r, size_t o)
{
    (void)m;
    if (r->out[o].ratio)
        return 2;
    return r->out[o].y.kind == MODAL_OUTPUT_FORCE ? 3 : r->out[o].y.rotational;
}

/* The noise floor (modal/noise.h): at each frequency and input, an output
 * below 1e-8 of the scale of its kind is written as 0; translations and
 * rotations (the outputs' and the body's, computed for this) share a scale
 * through the body's arm, ratios have their own.  A note names each output
 * it touched. */
static int noise_floor(const modal_model *m, frf_result *r, cli_notes *nt)
{
    size_t n = r->nf * r->nout * r->ninp;
    size_t *count = calloc(r->nout ? r->nout : 1, sizeof *count);
    r->zero = calloc(n ? n : 1, 1);
    r->mag = malloc((n ? n : 1) * sizeof *r->mag);
    if (!count || !r->zero || !r->mag) {
        free(count);
        return cli_fail(NULL, MODAL_ENOMEM);
    }
    for (size_t k = 0; k < r->nf; k++)
        for (size_t o = 0; o < r->nout; o++)
            for (size_t t = 0; t < r->ninp; t++)
                r->mag[at(r, k, o, t)] = cabs(computed(r, k, o, t));
    double arm = modal_noise_arm(m);
    for (size_t k = 0; k < r->nf; k++)
        for (size_t t = 0; t < r->ninp; t++) {
            double big[4] = {0, 0, 0, 0}, scale[4];
            for (size_t o = 0; o < r->nout; o++)
                big[unit_group(m, r, o)] = fmax(big[unit_group(m, r, o)],
                                                r->mag[at(r, k, o, t)]);
            for (size_t b = 0; b < r->nref; b++) {
                size_t col = r->ref[b];
                int g = r->rows[col].rotational;
                big[g] = fmax(big[g], cabs(r->H[(k * r->ndof + col) * r->ninp + t]));
            }
            modal_noise_scales(big[0], big[1], arm, &scale[0], &scale[1]);
            scale[2] = big[2];
            scale[3] = big[3];
            for (size_t o = 0; o < r->nout; o++) {
                double a = r->mag[at(r, k, o, t)];
                unsigned char *z = &r->zero[at(r, k, o, t)];
                *z = (unsigned char)modal_noise_below(a, scale[unit_group(m, r, o)]);
                count[o] += *z && a != 0.0;
            }
        }
    for (size_t o = 0; o < r->nout; o++)
        if (count[o]) {
            char what[160], scale[160];
            snprintf(what, sizeof what, "%s (at %zu of %zu frequencies, magnitude and phase)",
                     r->out[o].name, count[o], r->nf);
            snprintf(scale, sizeof scale, "%s at the same frequency%s",
                     unit_group(m, r, o) == 2   ? "the largest ratio"
                     : unit_group(m, r, o) == 3 ? "the largest force"
                                                : "the largest response (a rotation times the body's arm)",
                     r->ninp > 1 ? " and track" : "");
            cli_notes_noise(nt, what, scale);
        }
    free(count);
    return 0;
}

static int csv_units(FILE *f, const modal_model *m, const frf_result *r, int deriv)
{
    char name[MODAL_FRF_NAME_MAX + 32];
    cli_units u = {0};
    cli_units_add(&u, "Hz", "frequency_hz");
    for (size_t o = 0; o < r->nout; o++)
        for (size_t t = 0; t < r->ninp; t++)
            for (int fld = 0; fld < 2; fld++) {
                column_name(r, o, t, fld, name, sizeof name);
                cli_units_add(&u, fld ? "deg" : mag_unit(m, r, o, deriv), "%s", name);
            }
    return cli_units_write(f, &u) == 0 ? 0 : cli_fail(NULL, MODAL_ENOMEM);
}

static int write_csv(FILE *f, const frf_result *r)
{
    char name[MODAL_FRF_NAME_MAX + 32];
    fputs("frequency_hz", f);
    for (size_t o = 0; o < r->nout; o++)
        for (size_t t = 0; t < r->ninp; t++)
            for (int fld = 0; fld < 2; fld++) {
                column_name(r, o, t, fld, name, sizeof name);
                fprintf(f, ",%s", name);
            }
    fputc('\n', f);
    /* a row at a time: a stdio call per number was a fifth of the command */
    char *line = malloc((1 + 2 * r->nout * r->ninp) * (CLI_G10_MAX + 1) + 1);
    if (!line)
        return cli_fail(NULL, MODAL_ENOMEM);
    for (size_t k = 0; k < r->nf; k++) {
        char *p = line + cli_g10(line, r->f[k]);
        for (size_t o = 0; o < r->nout; o++)
            for (size_t t = 0; t < r->ninp; t++) {
                double a = mag_of(r, k, o, t), ph = phase_of(r, k, o, t);
                *p++ = ',';
                if (isfinite(a))
                    p += cli_g10(p, a);
                *p++ = ',';
                if (isfinite(ph))
                    p += cli_g10(p, ph);
            }
        *p++ = '\n';
        fwrite(line, 1, (size_t)(p - line), f);
    }
    free(line);
    return 0;
}

/* The same columns as an aligned table, the units under the names. */
static int write_text(FILE *f, const modal_model *m, const frf_result *r, int deriv)
{
    char name[MODAL_FRF_NAME_MAX + 32];
    cli_table t;
    cli_table_init(&t, 1 + 2 * r->nout * r->ninp, "r");
    cli_table_cell(&t, "frequency_hz");
    for (size_t o = 0; o < r->nout; o++)
        for (size_t t2 = 0; t2 < r->ninp; t2++)
            for (int fld = 0; fld < 2; fld++) {
                column_name(r, o, t2, fld, name, sizeof name);
                cli_table_cell(&t, "%s", name);
            }
    cli_table_cell(&t, "(Hz)");
    for (size_t o = 0; o < r->nout; o++)
        for (size_t t2 = 0; t2 < r->ninp; t2++) {
            cli_table_cell(&t, "(%s)", mag_unit(m, r, o, deriv));
            cli_table_cell(&t, "(deg)");
        }
    for (size_t k = 0; k < r->nf; k++) {
        cli_table_cell(&t, "%.6g", r->f[k]);
        for (size_t o = 0; o < r->nout; o++)
            for (size_t t2 = 0; t2 < r->ninp; t2++) {
                double a = mag_of(r, k, o, t2), p = phase_of(r, k, o, t2);
                cli_table_cell(&t, isfinite(a) ? "%.6g" : "-", a);
                cli_table_cell(&t, isfinite(p) ? "%.2f" : "-", p);
            }
    }
    int rc = cli_table_print(f, &t, "") == 0 ? 0 : cli_fail(NULL, MODAL_ENOMEM);
    cli_table_free(&t);
    return rc;
}

static const char *const track_names[] = {"left", "right"};

/* One output's magnitudes and phases for road input t. */
static json_t *output_json(const frf_result *r, size_t o, size_t t, double *buf)
{
    json_t *j = json_object();
    int bad = !j;
    bad |= cli_json_set_str(j, "name", r->out[o].name);
    bad |= cli_json_set_str(j, "track", r->ninp == 1 ? "both" : track_names[t]);
    const char *why = r->out[o].ratio ? "the reference response is 0 at this frequency"
                      : r->db            ? "a magnitude of 0 has no dB"
                                         : NULL;
    for (size_t k = 0; k < r->nf; k++)
        buf[k] = mag_of(r, k, o, t);
    bad |= cli_json_set_nums(j, r->db ? "mag_db" : "mag", buf, r->nf, 1, why);
    for (size_t k = 0; k < r->nf; k++)
        buf[k] = phase_of(r, k, o, t);
    bad |= cli_json_set_nums(j, "phase_deg", buf, r->nf, 1, why);
    return cli_json_done(j, bad);
}

static int write_json(FILE *f, const modal_model *m, const frf_result *r, const char *src,
                      int road_case, double speed, int deriv, const cli_notes *nt)
{
    static const char *const units[][2] = {
        {"speed", "m/s"}, {"frequency_hz", "Hz"}, {"phase_deg", "deg"}};
    json_t *doc = cli_json_doc("frf"), *list = json_array();
    double *buf = malloc((r->nf ? r->nf : 1) * sizeof *buf);
    int bad = !doc || !list || !buf;
    bad |= cli_json_units(doc, units, sizeof units / sizeof units[0]);
    for (size_t o = 0; !bad && o < r->nout; o++)
        bad |= cli_json_unit_of(doc, r->db ? "mag_db" : "mag", r->out[o].name,
                                mag_unit(m, r, o, deriv));
    bad |= cli_json_set_str(doc, "source", src);
    bad |= cli_json_set_str(doc, "road_case", modal_road_case_name(road_case));
    bad |= cli_json_set_num(doc, "speed", speed, NULL);
    bad |= cli_json_set_nums(doc, "frequency_hz", r->f, r->nf, 1, NULL);
    for (size_t o = 0; !bad && o < r->nout; o++)
        for (size_t t = 0; t < r->ninp; t++)
            bad |= json_array_append_new(list, output_json(r, o, t, buf));
    bad |= cli_json_set_new(doc, "outputs", list);
    bad |= cli_notes_json(doc, nt);
    free(buf);
    return cli_json_emit(f, doc, bad);
}

/* Every value written must be finite: a ratio output over a DOF that does
 * not move at some frequency is undefined there (bad input: another output
 * or band), anything else not finite is a failure of the computation. */
static int check_finite(const frf_result *r, modal_error *err)
{
    for (size_t k = 0; k < r->nf; k++)
        for (size_t o = 0; o < r->nout; o++)
            for (size_t t = 0; t < r->ninp; t++) {
                double complex h = value(r, k, o, t);
                if (isfinite(creal(h)) && isfinite(cimag(h)))
                    continue;
                if (r->out[o].ratio)
                    return modal_error_set(err, MODAL_EINPUT, "--outputs %s at %g Hz: the "
                                           "denominator of the ratio does not move there (its "
                                           "response is 0): the ratio is undefined",
                                           r->out[o].name, r->f[k]);
                return modal_error_set(err, MODAL_EINTERNAL, "frf: the response of %s at %g Hz "
                                       "is not finite", r->out[o].name, r->f[k]);
            }
    return MODAL_OK;
}

/* Resolve outputs, grid and responses. */
static int compute(const modal_model *m, const modal_modes *md, const cli_opts *co,
                   const frf_opts *o, frf_result *r, modal_error *err)
{
    size_t cap = m->n + 3 * MODAL_NSEATS + 3;
    const char *list = co->outputs;
    if (list && !list[0])
        return modal_error_set(err, MODAL_EINPUT, "--outputs: empty list");
    /* Each entry of a list is one output at most; "all" gives m->n. */
    for (const char *p = list; p && *p; p++)
        cap += *p == ',';
    r->out = malloc(cap * sizeof *r->out);
    if (!r->out)
        return modal_error_set(err, MODAL_ENOMEM, "out of memory");
    int st = modal_frf_parse_outputs(m, list, r->out, cap, &r->nout, err);
    if (st != MODAL_OK) {
        cli_error_prefix(err, "--outputs: ");
        return st;
    }
    size_t count = modal_frf_grid_size(o->spacing, co->fmin, co->fmax, co->points);
    /* the output (two numbers of 17 bytes per output and track) and H */
    double cols = 1.0 + 2.0 * (double)r->nout * (double)modal_frf_ninputs(co->road_case);
    char how[96];
    snprintf(how, sizeof how, "%zu frequencies x %.0f columns", count, cols);
    st = cli_size_check(co, "the output", (double)count * cols * 17.0, 0.0, how,
                        "fewer --points or --outputs", err);
    if (st != MODAL_OK)
        return st;
    r->f = malloc((count ? count : 1) * sizeof *r->f);
    if (!r->f)
        return modal_error_set(err, MODAL_ENOMEM, "out of memory");
    st = modal_frf_grid(o->spacing, co->fmin, co->fmax, co->points, r->f, count, &r->nf, err);
    if (st != MODAL_OK) {
        char prefix[96];
        snprintf(prefix, sizeof prefix, "--fmin %g / --fmax %g: ", co->fmin, co->fmax);
        cli_error_prefix(err, prefix);
        return st;
    }
    r->ninp = modal_frf_ninputs(co->road_case);
    if (response_columns(m, r) != MODAL_OK)
        return modal_error_set(err, MODAL_ENOMEM, "out of memory");
    r->H = malloc(r->nf * r->ndof * r->ninp * sizeof *r->H);
    modal_frf_ws *ws = modal_frf_ws_create(m->n, r->ndof);
    if (!r->H || !ws) {
        modal_frf_ws_destroy(ws);
        return modal_error_set(err, MODAL_ENOMEM, "out of memory");
    }
    double tau[MODAL_NROAD];
    st = modal_model_road_delays(m, co->speed > 0.0 ? co->speed : m->speed, tau, err);
    if (st != MODAL_OK)
        return st;
    modal_frf_spec spec = {NULL, r->ndof, co->road_case, o->deriv, tau, r->rows};
    if (o->method == METHOD_DIRECT)
        st = modal_frf_direct(m, &spec, r->f, r->nf, r->H, ws, err);
    else
        st = modal_frf_modal(m, md, &spec, r->f, r->nf, r->H, ws, err);
    modal_frf_ws_destroy(ws);
    return st == MODAL_OK ? check_finite(r, err) : st;
}

int cmd_frf(int argc, char **argv)
{
    cli_common c;
    cli_opts opts;
    frf_opts o = {MODAL_SPACING_LOG, METHOD_MODAL, MODAL_DISP, 0, 0};
    frf_result r = {0};
    cli_notes notes = {0};
    modal_model *m = NULL;
    modal_modes *md = NULL;
    cli_output out = {0};
    modal_error err;
    modal_error_clear(&err);
    frf_options(&opts);
    int rc = cli_parse(&c, argc, argv, cmd_frf_usage, &opts, frf_option, &o);
    if (rc == 0)
        rc = frf_band_check(&c.opts, &o);
    if (rc == 0)
        rc = cli_build(&c, &m, o.method == METHOD_MODAL ? &md : NULL);
    if (rc == 0) {
        int st = compute(m, md, &c.opts, &o, &r, &err);
        if (st != MODAL_OK)
            rc = cli_fail(&err, st);
    }
    if (rc == 0)
        rc = noise_floor(m, &r, &notes);
    r.db = o.db;
    if (rc == 0 && o.unwrap)
        rc = unwrap_phases(&r);
    if (rc == 0)
        rc = cli_output_open(&out, c.opts.output);
    if (rc == 0) {
        if (c.opts.format == CLI_JSON) {
            rc = write_json(out.f, m, &r, modal_params_source(c.params), c.opts.road_case,
                            c.opts.speed > 0.0 ? c.opts.speed : m->speed, o.deriv, &notes);
        } else if (!cli_opts_given(&c.opts, CLI_OPT_FORMAT) || c.opts.format == CLI_CSV) {
            if ((rc = csv_units(out.f, m, &r, o.deriv)) == 0) {
                cli_notes_csv(out.f, &notes);
                rc = write_csv(out.f, &r);
            }
        } else if ((rc = write_text(out.f, m, &r, o.deriv)) == 0) {
            cli_notes_text(out.f, &notes);
        }
        if (rc == 0)
            rc = cli_output_commit(&out);
        else
            cli_output_abort(&out);
    }
    result_free(&r);
    cli_notes_free(&notes);
    modal_modes_destroy(md);
    modal_model_destroy(m);
    cli_common_free(&c);
    return rc;
}
