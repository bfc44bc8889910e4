/* cmd_comfort.c - `modal comfort`: ISO 2631-1 weighted RMS acceleration at
 * every seat and head on an ISO 8608 road, with the Annex C comfort labels,
 * at one speed or against speed. */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_json.h"
#include "cli_notes.h"
#include "cli_number.h"
#include "cmds.h"
#include "modal/comfort.h"
#include "modal/frf.h"
#include "modal/iso2631.h"
#include "modal/iso8608.h"
#include "modal/noise.h"

const char cmd_comfort_usage[] =
    "usage: modal comfort params.ini [--road A..H | --road-gd G [--road-w W]]\n"
    "                     [--speed V | --speeds FROM:TO:N] [--road-case same|independent]\n"
    "                     [--weighting Wk|Wd|Wf|Wc|We|Wj|none] [--outputs LIST]\n"
    "                     [--fmin F] [--fmax F] [--points N]\n"
    "                     [--format text|csv|json] [-o FILE] [--set K=V]...\n"
    "\n"
    "Ride comfort by ISO 2631-1: a_w^2 = integral of |W(f)|^2 |H_a(f)|^2 G(f) df over\n"
    "0.5-80 Hz, where H_a is the acceleration response per road displacement (modal\n"
    "superposition, rear wheels delayed exactly by (d1+d2)/v) and G the ISO 8608\n"
    "temporal road PSD at speed v.  Also the unweighted RMS over the same band and the\n"
    "comfort reaction of ISO 2631-1 Annex C (overlapping bands given as both).\n"
    "\n"
    "  --road C          ISO 8608 class A..H: Gd(0.1 cycles/m) = 16e-6 * 4^k m^3, w = 2\n"
    "                    (default C)\n"
    "  --road-gd G       custom Gd(n0) in m^3 at n0 = 0.1 cycles/m; --road-w W the\n"
    "                    waviness (default 2)\n"
    "  --speed V         m/s (default vehicle.speed); --speeds FROM:TO:N gives N speeds\n"
    "                    evenly from FROM to TO (comfort against speed)\n"
    "  --road-case C     same (one profile under both tracks, default) or independent\n"
    "                    (uncorrelated left/right tracks: their PSDs add)\n"
    "  --weighting W     ISO 2631-1 weighting for every location (default Wk, vertical\n"
    "                    at the seat); none: unweighted; Wf (motion sickness)\n"
    "                    integrates over 0.1-0.5 Hz unless --fmin/--fmax are given\n"
    "  --outputs LIST    locations (default seat1..4 and head1..4 of occupied seats):\n"
    "                    DOF names, seatN, headN, floorN (the body at seat N's mount)\n"
    "  --fmin, --fmax    integration band in Hz (default 0.5, 80)\n"
    "  --points N        log-grid points of the Simpson rule, odd (default 1025,\n"
    "                    at most 1000001)\n"
    "CSV header: location,aw_rms,rms,comfort (speed,location,aw_rms,rms,comfort with\n"
    "--speeds); a_w and rms in m/s^2 (rad/s^2 for pitch and roll).  The Annex C label\n"
    "(comfort) is given for seatN with Wk only, as the standard relates it to the seat's\n"
    "vertical a_w; other rows leave it empty (null in JSON).  seatN is the seat frame\n"
    "mass below the cushion (the model has no seat-pad point).  The whole ride picture\n"
    "(total value, SEAT %, health, motion sickness, travel, tyre load): `modal ride`.\n";

/* The options of `modal comfort`: all of them shared (cli_options.h). */
static void comfort_options(cli_opts *o)
{
    cli_opts_init(o, CLI_ROAD_OPTS | CLI_BAND_OPTS | CLI_TAKES(CLI_OPT_WEIGHTING) |
                     CLI_TAKES(CLI_OPT_SPEED) | CLI_TAKES(CLI_OPT_SPEEDS) |
                     CLI_TAKES(CLI_OPT_OUTPUTS));
    o->weighting_none = 1;
}

/* Wf is the motion-sickness weighting: its band is 0.1-0.5 Hz (ISO 2631-1
 * clauses 1 and 9) unless --fmin / --fmax say otherwise. */
static int wf_band(cli_opts *o)
{
    if (o->weighting != MODAL_WF)
        return 0;
    if (!cli_opts_given(o, CLI_OPT_FMIN))
        o->fmin = 0.1;
    if (!cli_opts_given(o, CLI_OPT_FMAX))
        o->fmax = 0.5;
    modal_error err;
    modal_error_clear(&err);
    return cli_opts_check(o, &err) == MODAL_OK ? 0 : cli_fail(&err, MODAL_EINPUT);
}

/* ---- computation ---------------------------------------------------------- */

typedef struct comfort_run {
    modal_frf_output *loc;
    modal_output *rows;
    size_t nloc, nspeed;
    double *speed;
    modal_comfort_result *res; /* nspeed x nloc */
    double gd0, waviness;
} comfort_run;

static void run_free(comfort_run *r)
{
    free(r->loc);
    free(r->rows);
    free(r->speed);
    free(r->res);
}

static int resolve_locations(const modal_model *m, const char *list, comfort_run *r,
                             modal_error *err)
{
    size_t cap = m->n + 3 * MODAL_NSEATS + 3;
    for (const char *p = list; p && *p; p++)
        cap += *p == ',';
    r->loc = malloc(cap * sizeof *r->loc);
    r->rows = malloc(cap * sizeof *r->rows);
    if (!r->loc || !r->rows)
        return modal_error_set(err, MODAL_ENOMEM, "out of memory");
    if (list && !list[0])
        return modal_error_set(err, MODAL_EINPUT, "--outputs: empty list");
    int st = modal_frf_parse_outputs(m, list, r->loc, cap, &r->nloc, err);
    if (st != MODAL_OK) {
        cli_error_prefix(err, "--outputs: ");
        return st;
    }
    if (!list) { /* default: the occupants' seats and heads, not the body */
        size_t k = 0;
        for (size_t i = 0; i < r->nloc; i++)
            if (strncmp(r->loc[i].name, "seat", 4) == 0 || strncmp(r->loc[i].name, "head", 4) == 0)
                r->loc[k++] = r->loc[i];
        r->nloc = k;
    }
    for (size_t i = 0; i < r->nloc; i++) {
        const modal_output *y = &r->loc[i].y;
        if (r->loc[i].ratio)
            return modal_error_set(err, MODAL_EINPUT,
                                   "--outputs: '%s' is a ratio, not a location for comfort",
                                   r->loc[i].name);
        if (y->kind == MODAL_OUTPUT_RELATIVE || y->kind == MODAL_OUTPUT_FORCE)
            return modal_error_set(err, MODAL_EINPUT,
                                   "--outputs: '%s' is a %s, not a location for comfort (its "
                                   "r.m.s. is in `modal ride`)", r->loc[i].name,
                                   y->kind == MODAL_OUTPUT_FORCE ? "force"
                                                                 : "relative displacement");
        r->rows[i] = *y;
    }
    if (r->nloc == 0)
        return modal_error_set(err, MODAL_EINPUT, "comfort: no location to evaluate");
    return MODAL_OK;
}

/* The speeds: --speeds, --speed, or vehicle.speed. */
static int pick_speeds(const modal_model *m, const cli_opts *o, comfort_run *r)
{
    r->nspeed = o->nspeeds ? o->nspeeds : 1;
    r->speed = malloc(r->nspeed * sizeof *r->speed);
    if (!r->speed)
        return MODAL_ENOMEM;
    if (o->nspeeds)
        memcpy(r->speed, o->speeds, r->nspeed * sizeof *r->speed);
    else
        r->speed[0] = o->speed > 0.0 ? o->speed : m->speed;
    return MODAL_OK;
}

static int compute(const modal_model *m, const modal_modes *md, const cli_opts *o,
                   comfort_run *r, modal_error *err)
{
    int st = resolve_locations(m, o->outputs, r, err);
    if (st != MODAL_OK)
        return st;
    modal_comfort_opts co;
    cli_opts_comfort(o, &co);
    if (pick_speeds(m, o, r) != MODAL_OK)
        return modal_error_set(err, MODAL_ENOMEM, "out of memory");
    r->res = malloc(r->nspeed * r->nloc * sizeof *r->res);
    modal_comfort_ws *ws = r->res ? modal_comfort_ws_create(m->n, r->nloc, &co) : NULL;
    if (!ws) {
        st = modal_comfort_opts_check(&co, err);
        return st != MODAL_OK ? st : modal_error_set(err, MODAL_ENOMEM, "out of memory");
    }
    r->gd0 = o->gd0;
    r->waviness = o->waviness;
    for (size_t s = 0; s < r->nspeed && st == MODAL_OK; s++) {
        st = modal_comfort_evaluate_outputs(m, md, r->rows, r->nloc, r->gd0, r->waviness,
                                            r->speed[s], r->res + s * r->nloc, ws, err);
        cli_progress("comfort", s + 1, r->nspeed);
    }
    modal_comfort_ws_destroy(ws);
    return st;
}

/* The noise floor (modal/noise.h): at each speed, a location whose a_w (or
 * r.m.s.) is below 1e-8 of the scale of the locations' (rotations and
 * translations through the body's arm) is written as 0, its peak frequency
 * as none; a note names it. */
static void noise_floor(const modal_model *m, comfort_run *r, cli_notes *nt)
{
    double arm = modal_noise_arm(m);
    for (size_t l = 0; l < r->nloc; l++) {
        size_t hit = 0;
        int rot = r->rows[l].rotational;
        for (size_t s = 0; s < r->nspeed; s++) {
            modal_comfort_result *row = r->res + s * r->nloc, *x = row + l;
            double aw[2] = {0, 0}, rms[2] = {0, 0}, sa[2], sr[2];
            for (size_t j = 0; j < r->nloc; j++) {
                int g = r->rows[j].rotational;
                aw[g] = fmax(aw[g], row[j].aw);
                rms[g] = fmax(rms[g], row[j].rms);
            }
            modal_noise_scales(aw[0], aw[1], arm, &sa[0], &sa[1]);
            modal_noise_scales(rms[0], rms[1], arm, &sr[0], &sr[1]);
            int za = modal_noise_below(x->aw, sa[rot]), zr = modal_noise_below(x->rms, sr[rot]);
            hit += (za && x->aw != 0.0) || (zr && x->rms != 0.0);
            if (za) {
                x->aw = 0.0;
                x->f_peak = NAN;
            }
            if (zr)
                x->rms = 0.0;
        }
        if (hit) {
            char what[128];
            snprintf(what, sizeof what, "%s: a_w and r.m.s. (at %zu of %zu speeds)",
                     r->loc[l].name, hit, r->nspeed);
            cli_notes_noise(nt, what, "the largest of the locations at that speed (a rotation "
                                      "times the body's arm)");
        }
    }
}

/* ---- writers ---------------------------------------------------------------- */

/* The Annex C label of location l, or NULL: the reactions of ISO 2631-1
 * Annex C belong to a seat's vertical a_w with Wk (C.2.3, 8.2), so heads,
 * other weightings and unweighted values carry none. */
static const char *label_of(const modal_model *m, const cli_opts *o, const comfort_run *r,
                            size_t l, double aw, char *buf, size_t cap)
{
    const modal_output *y = &r->rows[l];
    int seat = y->kind == MODAL_OUTPUT_DOF && m->dofs[y->dof].group == MODAL_G_SEAT;
    return seat && o->weighting == MODAL_WK ? modal_comfort_label(aw, buf, cap) : NULL;
}

static const char label_note[] =
    "note: Annex C labels belong to a seat's vertical a_w with Wk (ISO 2631-1 C.2.3,\n"
    "8.2): heads, body points, rotations, other weightings and unweighted values carry\n"
    "none.  seatN is the seat frame mass below the cushion (no seat-pad point).\n";

static void road_text(FILE *f, const cli_opts *o, const comfort_run *r)
{
    if (!o->road_class[0])
        fprintf(f, "road: custom, Gd(n0) = %.4g m^3 at n0 = 0.1 cycles/m, w = %g", r->gd0,
                r->waviness);
    else
        fprintf(f, "road: ISO 8608 class %c, Gd(n0) = %.4g m^3 at n0 = 0.1 cycles/m, w = %g",
                o->road_class[0], r->gd0, r->waviness);
}

static const char *weighting_name(int w)
{
    const modal_weighting_def *d = modal_weighting_get(w);
    return d ? d->name : "none";
}

static void write_text(FILE *f, const modal_model *m, const cli_opts *o, const comfort_run *r,
                       const char *src)
{
    char label[96];
    fprintf(f, "modal comfort: %s, %zu DOF\n", src, m->n);
    road_text(f, o, r);
    fprintf(f, "; %s\n", o->road_case == MODAL_ROAD_SAME
                             ? "same profile under both tracks"
                             : "independent left and right tracks");
    fprintf(f, "ISO 2631-1: weighting %s, band %g-%g Hz; a_w and rms in m/s^2\n",
            weighting_name(o->weighting), o->fmin, o->fmax);
    if (r->nspeed == 1) {
        double tau[MODAL_NROAD];
        modal_model_road_delays(m, r->speed[0], tau, NULL); /* speed checked in compute */
        fprintf(f, "speed: %g m/s (rear wheels delayed %.4g s)\n\n", r->speed[0],
                fmax(tau[1], tau[2]));
        fprintf(f, "%-14s %10s %10s %10s  %s\n", "location", "a_w", "rms", "peak (Hz)",
                "comfort (ISO 2631-1 Annex C)");
        for (size_t l = 0; l < r->nloc; l++) {
            const char *lab = label_of(m, o, r, l, r->res[l].aw, label, sizeof label);
            char peak[32] = "-";
            if (!isnan(r->res[l].f_peak))
                snprintf(peak, sizeof peak, "%.3f", r->res[l].f_peak);
            fprintf(f, "%-14s %10.4f %10.4f %10s%s%s\n", r->loc[l].name, r->res[l].aw,
                    r->res[l].rms, peak, lab ? "  " : "", lab ? lab : "");
        }
        fprintf(f, "\n%s", label_note);
        return;
    }
    /* the worst labelled location (a seat with Wk) and its label, else the
     * worst location */
    int labelled = 0;
    for (size_t l = 0; l < r->nloc; l++)
        labelled |= label_of(m, o, r, l, 1.0, label, sizeof label) != NULL;
    fprintf(f, "\na_w (m/s^2) against speed:\n%10s", "speed m/s");
    for (size_t l = 0; l < r->nloc; l++)
        fprintf(f, " %9s", r->loc[l].name);
    fprintf(f, "  %s\n", labelled ? "worst seat: comfort" : "worst location");
    for (size_t s = 0; s < r->nspeed; s++) {
        const modal_comfort_result *row = r->res + s * r->nloc;
        size_t worst = r->nloc;
        fprintf(f, "%10.3g", r->speed[s]);
        for (size_t l = 0; l < r->nloc; l++) {
            fprintf(f, " %9.4f", row[l].aw);
            if (labelled && !label_of(m, o, r, l, 1.0, label, sizeof label))
                continue;
            if (worst == r->nloc || row[l].aw > row[worst].aw * (1.0 + 1e-9)) /* ties: first */
                worst = l;
        }
        const char *lab = label_of(m, o, r, worst, row[worst].aw, label, sizeof label);
        fprintf(f, "  %s%s%s\n", r->loc[worst].name, lab ? ": " : "", lab ? lab : "");
    }
    fprintf(f, "\n%s", label_note);
}

static void write_csv(FILE *f, const modal_model *m, const cli_opts *o, const comfort_run *r,
                      const cli_notes *nt)
{
    char label[96];
    int multi = r->nspeed > 1, rot = 0;
    for (size_t l = 0; l < r->nloc; l++)
        rot |= r->rows[l].rotational;
    const char *acc = rot ? "m/s^2 (rad/s^2 for pitch and roll)" : "m/s^2";
    cli_units u = {0};
    if (multi)
        cli_units_add(&u, "m/s", "speed");
    cli_units_add(&u, acc, "aw_rms");
    cli_units_add(&u, acc, "rms");
    cli_units_write(f, &u); /* three short names */
    cli_notes_csv(f, nt);
    fprintf(f, "%slocation,aw_rms,rms,comfort\n", multi ? "speed," : "");
    for (size_t s = 0; s < r->nspeed; s++)
        for (size_t l = 0; l < r->nloc; l++) {
            const modal_comfort_result *x = r->res + s * r->nloc + l;
            if (multi) {
                cli_put_g10(f, r->speed[s]);
                fputc(',', f);
            }
            const char *lab = label_of(m, o, r, l, x->aw, label, sizeof label);
            fprintf(f, "%s,", r->loc[l].name);
            cli_put_g10(f, x->aw);
            fputc(',', f);
            cli_put_g10(f, x->rms);
            fprintf(f, ",%s\n", lab ? lab : "");
        }
}

static json_t *location_json(const modal_model *m, const cli_opts *o, const comfort_run *r,
                             const modal_comfort_result *x, size_t l)
{
    char label[96];
    json_t *j = json_object();
    int bad = !j;
    bad |= cli_json_set_str(j, "location", r->loc[l].name);
    bad |= cli_json_set_num(j, "aw_rms", x->aw, NULL);
    bad |= cli_json_set_num(j, "rms", x->rms, NULL);
    bad |= cli_json_set_num(j, "f_peak_hz", x->f_peak,
                            "a_w at the noise floor: no peak (see notes)");
    const char *lab = label_of(m, o, r, l, x->aw, label, sizeof label);
    bad |= cli_json_set_str(j, "comfort", lab);
    if (!lab)
        bad |= cli_json_set_str(j, "comfort_null_reason",
                                "Annex C labels belong to a seat's vertical a_w with Wk");
    return cli_json_done(j, bad);
}

static json_t *road_json(const cli_opts *o, const comfort_run *r)
{
    char cls[2] = {o->road_class[0], '\0'};
    json_t *j = json_object();
    int bad = !j;
    bad |= cli_json_set_str(j, "class", o->road_class[0] ? cls : NULL);
    bad |= cli_json_set_num(j, "gd0_m3", r->gd0, NULL);
    bad |= cli_json_set_num(j, "n0_cycles_per_m", MODAL_ISO8608_N0, NULL);
    bad |= cli_json_set_num(j, "waviness", r->waviness, NULL);
    return cli_json_done(j, bad);
}

static int write_json(FILE *f, const modal_model *m, const cli_opts *o, const comfort_run *r,
                      const char *src, const cli_notes *nt)
{
    static const char *const units[][2] = {
        {"gd0_m3", "m^3"}, {"n0_cycles_per_m", "cycles/m"}, {"waviness", "1"},
        {"band_hz", "Hz"}, {"speed", "m/s"}, {"f_peak_hz", "Hz"}};
    double band[2] = {o->fmin, o->fmax};
    json_t *doc = cli_json_doc("comfort"), *results = json_array();
    int bad = !doc || !results;
    bad |= cli_json_units(doc, units, sizeof units / sizeof units[0]);
    for (size_t l = 0; l < r->nloc; l++) {
        const char *u = cli_unit_motion(r->rows[l].rotational, MODAL_ACC, 0);
        bad |= cli_json_unit_of(doc, "aw_rms", r->loc[l].name, u);
        bad |= cli_json_unit_of(doc, "rms", r->loc[l].name, u);
    }
    bad |= cli_json_set_str(doc, "source", src);
    bad |= cli_json_set_new(doc, "road", road_json(o, r));
    bad |= cli_json_set_str(doc, "road_case", modal_road_case_name(o->road_case));
    bad |= cli_json_set_str(doc, "weighting", weighting_name(o->weighting));
    bad |= cli_json_set_nums(doc, "band_hz", band, 2, 1, NULL);
    for (size_t s = 0; !bad && s < r->nspeed; s++) {
        json_t *row = json_object(), *locs = json_array();
        bad |= cli_json_set_num(row, "speed", r->speed[s], NULL);
        for (size_t l = 0; l < r->nloc; l++)
            bad |= json_array_append_new(locs, location_json(m, o, r, r->res + s * r->nloc + l, l));
        bad |= cli_json_set_new(row, "locations", locs);
        bad |= json_array_append_new(results, row);
    }
    bad |= cli_json_set_new(doc, "results", results);
    bad |= cli_notes_json(doc, nt);
    return cli_json_emit(f, doc, bad);
}

int cmd_comfort(int argc, char **argv)
{
    cli_common c;
    cli_opts opts;
    comfort_run r = {0};
    cli_notes notes = {0};
    modal_model *m = NULL;
    modal_modes *md = NULL;
    cli_output out = {0};
    modal_error err;
    modal_error_clear(&err);
    comfort_options(&opts);
    int rc = cli_parse(&c, argc, argv, cmd_comfort_usage, &opts, NULL, NULL);
    if (rc == 0)
        rc = wf_band(&c.opts);
    if (rc == 0)
        rc = cli_build(&c, &m, &md);
    if (rc == 0) {
        int st = compute(m, md, &c.opts, &r, &err);
        if (st != MODAL_OK)
            rc = cli_fail(&err, st);
    }
    if (rc == 0) {
        noise_floor(m, &r, &notes);
        rc = cli_output_open(&out, c.opts.output);
    }
    if (rc == 0) {
        const char *src = modal_params_source(c.params);
        if (c.opts.format == CLI_CSV) {
            write_csv(out.f, m, &c.opts, &r, &notes);
        } else if (c.opts.format == CLI_JSON) {
            rc = write_json(out.f, m, &c.opts, &r, src, &notes);
        } else {
            write_text(out.f, m, &c.opts, &r, src);
            cli_notes_text(out.f, &notes);
        }
        if (rc == 0)
            rc = cli_output_commit(&out);
        else
            cli_output_abort(&out);
    }
    run_free(&r);
    cli_notes_free(&notes);
    modal_modes_destroy(md);
    modal_model_destroy(m);
    cli_common_free(&c);
    return rc;
}
