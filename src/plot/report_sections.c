/* report_sections.c - the sections of `modal report` (contract in
 * report_sections.h). */
#include "report_sections.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "modal/ride.h"

static void fmt(char *buf, size_t size, double x)
{
    if (isnan(x))
        snprintf(buf, size, "\u2014"); /* not computed, or no peak: see the notes */
    else
        snprintf(buf, size, "%.4g", x);
}

/* The value of parameter `id` as text: one value, or one per instance when
 * they differ ("1: 15000, 2: 12000, ..."). */
static void param_value(const modal_params *p, const modal_param_def *def, char *buf,
                        size_t size)
{
    int ninst = def->scope == MODAL_SCOPE_WHEEL ? MODAL_NWHEELS
              : def->scope == MODAL_SCOPE_SEAT  ? MODAL_NSEATS : 0;
    double v0 = modal_params_value(p, def->id, ninst ? 1 : 0);
    int same = 1;
    for (int k = 2; k <= ninst; k++)
        same &= modal_params_value(p, def->id, k) == v0;
    size_t n = 0;
    buf[0] = '\0';
    for (int k = same ? (ninst ? 1 : 0) : 1; k <= (same ? (ninst ? 1 : 0) : ninst) && n < size;
         k++) {
        double v = modal_params_value(p, def->id, k);
        char num[48];
        if (def->kind == MODAL_KIND_BOOL)
            snprintf(num, sizeof num, "%s", v != 0 ? "true" : "false");
        else
            snprintf(num, sizeof num, "%.10g", v);
        if (same)
            n += (size_t)snprintf(buf + n, size - n, "%s", num);
        else
            n += (size_t)snprintf(buf + n, size - n, "%s%d: %s", k > 1 ? ", " : "", k, num);
    }
}

static void section_parameters(doc *d, const cli_plot_job *job)
{
    doc_heading(d, 3, "Vehicle parameters");
    char text[1024];
    snprintf(text, sizeof text,
             "The values used (parameter file %s%s), as modal defaults lists them; "
             "per-wheel and per-seat values are listed separately where they differ "
             "(wheels and seats 1 front left, 2 rear left, 3 rear right, 4 front right).",
             !job->common.param_path ? "none: the paper's values"
             : cli_is_stdin(job->common.param_path) ? "read from standard input"
                                                    : job->common.param_path,
             job->common.opts.nsets ? ", with the --set overrides" : "");
    doc_para(d, text);
    static const char *const head[] = { "parameter", "value", "unit", "symbol", "meaning" };
    doc_table_head(d, head, "lrlll");
    for (int id = 0; id < MODAL_NPARAMS; id++) {
        const modal_param_def *def = modal_param_def_get(id);
        if (!def)
            continue;
        char name[128], value[512];
        snprintf(name, sizeof name, "%s.%s", def->section, def->key);
        param_value(job->common.params, def, value, sizeof value);
        const char *cells[] = { name, value, def->unit ? def->unit : "",
                                def->symbol ? def->symbol : "", def->doc ? def->doc : "" };
        doc_table_row(d, cells, "lrlll");
    }
    doc_table_end(d);
}

static int is_key_group(const char *g)
{
    return !strcmp(g, "body_bounce") || !strcmp(g, "pitch") || !strcmp(g, "roll") ||
           !strcmp(g, "seat") || !strcmp(g, "head");
}

static void modes_table(doc *d, const cli_csv *m, int key_only)
{
    static const char *const head[] = { "mode", "f undamped (Hz)", "wn (Hz)", "f damped (Hz)",
                                        "damping ratio", "dominant group", "energy share" };
    int cm = cli_csv_col(m, "mode"), cf = cli_csv_col(m, "f_undamped_hz");
    int cd = cli_csv_col(m, "f_damped_hz"), cz = cli_csv_col(m, "damping_ratio");
    int cw = cli_csv_col(m, "wn_hz");
    int cg = cli_csv_col(m, "group"), ce = cli_csv_col(m, "energy_share");
    doc_table_head(d, head, "rrrrrlr");
    for (size_t r = 0; r < m->nrow; r++) {
        const char *g = cli_csv_get(m, r, cg);
        if (key_only && !is_key_group(g))
            continue;
        char f[32], wn[32], fd[32], z[48], e[32];
        fmt(f, sizeof f, cli_csv_num(m, r, cf));
        fmt(wn, sizeof wn, cli_csv_num(m, r, cw));
        double fdv = cli_csv_num(m, r, cd), zv = cli_csv_num(m, r, cz);
        if (isnan(fdv))
            snprintf(fd, sizeof fd, "overdamped");
        else
            fmt(fd, sizeof fd, fdv);
        fmt(z, sizeof z, zv);
        snprintf(e, sizeof e, "%.0f %%", 100 * cli_csv_num(m, r, ce));
        const char *cells[] = { cli_csv_get(m, r, cm), f, wn, fd, z, g, e };
        doc_table_row(d, cells, "rrrrrlr");
    }
    doc_table_end(d);
}

const char *report_design_name(const report_ctx *r)
{
    const char *p = r->job.common.param_path;
    return !p ? "the paper's vehicle" : cli_is_stdin(p) ? CLI_STDIN_NAME : p;
}

void report_run_title(const report_ctx *r, char *buf, size_t size)
{
    if (r->job.run_road)
        snprintf(buf, size, "Run over %s", r->job.run_road);
    else
        snprintf(buf, size, "Step run");
}

static const char *road_class(const report_ctx *r)
{
    return r->job.road ? r->job.road : PLOT_DEFAULT_ROAD;
}

/* ------------------------------------------------------------ summary */

int report_section_summary(doc *d, report_ctx *r)
{
    char text[1024];
    report_summary sum;
    int rc = report_summary_read(r->job.dir, &sum);
    if (rc != 0)
        return rc;
    doc_heading(d, 2, "Summary");
    const report_figures *base = r->baseline ? &r->base_fig : NULL;
    report_verdict_text(d, &r->targets, &r->fig, base, r->baseline);
    size_t n = (size_t)snprintf(text, sizeof text,
                                "On an ISO 8608 class %s road at %g m/s.  Lowest body bounce "
                                "mode %.3g Hz, lowest seat mode %.3g Hz.",
                                road_class(r), r->job.speed_value, sum.f_body, sum.f_seat);
    for (int h = 0; h < 2 && n < sizeof text; h++)
        if (sum.have_worst[h])
            n += (size_t)snprintf(text + n, sizeof text - n,
                                  " Largest a_w at a %s: %s, %.3g m/s^2%s%s%s.",
                                  h ? "head" : "seat", sum.worst_name[h], sum.worst_aw[h],
                                  sum.worst_comfort[h][0] ? " (" : "", sum.worst_comfort[h],
                                  sum.worst_comfort[h][0] ? ")" : "");
    doc_para(d, text);
    doc_heading(d, 3, "Verdict");
    report_verdict_table(d, &r->targets, &r->fig, base);
    if (r->baseline) {
        snprintf(text, sizeof text,
                 "The baseline is %s as it is (with --speed, without the --set overrides), "
                 "run through the same `modal comfort` and `modal ride` on the same road and "
                 "speed; change = 100 (this design - baseline) / baseline.",
                 r->baseline);
        doc_para(d, text);
        static const char *const files[] = {"baseline_comfort.csv", "baseline_ride.csv"};
        doc_files(d, files, 2);
    }
    doc_heading(d, 3, "Targets");
    report_targets_explain(d, &r->targets);
    return 0;
}

/* ------------------------------------------------------------ pictures */

void report_section_pictures(doc *d, const report_ctx *r)
{
    char text[768], title[512];
    doc_heading(d, 2, "Pictures");
    doc_heading(d, 3, "Transmissibility road to seat and head");
    snprintf(text, sizeof text,
             "Acceleration of each seat (the seat mass) and each occupant's head per road "
             "acceleration, the same profile under both tracks, rear wheels delayed by "
             "(d1+d2)/v at %g m/s.  Dashed lines: the underdamped body bounce and seat "
             "modes; dotted: the ISO 2631-1 Wk weighting (right axis).", r->job.speed_value);
    doc_para(d, text);
    doc_image(d, "frf.png", "Transmissibility road -> seat and road -> head per occupant");
    doc_heading(d, 3, "Comfort on the road and against speed");
    doc_image(d, "comfort.png", "a_w per seat and head against the ISO 2631-1 comfort bands");
    doc_para(d, "ISO 2631-1 Annex C bands (they overlap; a value in an overlap carries both "
                "labels): below 0.315 m/s^2 not uncomfortable; 0.315-0.63 a little "
                "uncomfortable; 0.5-1 fairly uncomfortable; 0.8-1.6 uncomfortable; "
                "1.25-2.5 very uncomfortable; above 2 extremely uncomfortable.");
    doc_image(d, "comfort_speed.png", "a_w at every seat and head against vehicle speed");
    report_run_title(r, title, sizeof title);
    snprintf(text, sizeof text, "%s: time response", title);
    doc_heading(d, 3, text);
    doc_image(d, "step.png", r->job.run_road
                                 ? "Position, velocity and acceleration of body, seats and heads"
                                 : "Position, velocity and acceleration of body, seats and heads "
                                   "until every channel has settled (cf. the paper's Figure 13)");
    if (r->job.step_full)
        doc_image(d, "step_full.png", "The whole run");
    doc_image(d, "road.png", r->job.run_road ? "Road input at each tyre"
                                             : "Road input at each tyre (cf. the paper's Figure 12)");
    doc_para_class(d, "note", "The pictures of the time response are drawn from step.csv "
                              "decimated: per time bucket (about one pixel of a panel) the "
                              "smallest and largest value of every channel, so every peak is "
                              "drawn; the whole run is what `modal step` or `modal run` "
                              "writes.");
    doc_heading(d, 3, "Modes and energy");
    doc_image(d, "modes.png", "Frequency and damping ratio of every mode, coloured by group");
    doc_image(d, "energy.png", "Kinetic energy shares of the body, seat and head modes");
    if (r->job.nvary) {
        doc_heading(d, 3, "Parameter sweep");
        doc_para(d, "a_w at every seat and head and the lowest body bounce, seat and head mode "
                    "frequencies against the swept parameter(s); the option with the lowest "
                    "head a_w is marked.");
        doc_image(d, "sweep.png", "Sweep: comfort and mode frequencies against the swept "
                                  "parameter");
        static const char *const files[] = {"sweep.csv"};
        doc_files(d, files, 1);
    }
}

/* ------------------------------------------------------------ details */

/* The notes of a CSV the tool wrote ("# note: ..." lines above its header:
 * values it wrote as 0 at the noise floor), each prefixed with where. */
static void csv_notes(report_ctx *r, const char *path, const char *where)
{
    FILE *f = fopen(path, "r");
    char line[2048];
    if (!f)
        return;
    while (fgets(line, sizeof line, f) && line[0] == '#') {
        line[strcspn(line, "\n")] = '\0';
        if (strncmp(line, "# note: ", 8) == 0)
            cli_notes_add(&r->notes, "%s: %s", where, line + 8);
    }
    fclose(f);
}

static int details_comfort(doc *d, report_ctx *r)
{
    char path[4200], text[768];
    plot_path(&r->job, "comfort.csv", path, sizeof path);
    cli_csv t;
    int rc = cli_csv_read(path, &t);
    if (rc != 0)
        return rc;
    csv_notes(r, path, "Comfort table");
    doc_heading(d, 3, "Comfort (ISO 2631-1)");
    snprintf(text, sizeof text,
             "Frequency-weighted r.m.s. acceleration a_w (Wk, 0.5-80 Hz) and the unweighted "
             "r.m.s. at every seat and head on an ISO 8608 class %s road at %g m/s, with the "
             "likely reaction of ISO 2631-1:1997 Annex C at the seats (the standard relates "
             "it to the seat's vertical a_w: heads carry no label).",
             road_class(r), r->job.speed_value);
    doc_para(d, text);
    static const char *const head[] = {"location", "a_w (m/s^2)", "r.m.s. (m/s^2)",
                                       "ISO 2631-1 Annex C"};
    int cl = cli_csv_col(&t, "location"), ca = cli_csv_col(&t, "aw_rms");
    int cr = cli_csv_col(&t, "rms"), cc = cli_csv_col(&t, "comfort");
    doc_table_head(d, head, "lrrl");
    for (size_t k = 0; k < t.nrow; k++) {
        char a[32], s[32];
        fmt(a, sizeof a, cli_csv_num(&t, k, ca));
        fmt(s, sizeof s, cli_csv_num(&t, k, cr));
        const char *cells[] = {cli_csv_get(&t, k, cl), a, s, cli_csv_get(&t, k, cc)};
        doc_table_row(d, cells, "lrrl");
    }
    doc_table_end(d);
    static const char *const files[] = {"comfort.csv", "comfort_speed.csv"};
    doc_files(d, files, 2);
    cli_csv_free(&t);
    return 0;
}


/* The long CSV of `modal ride` as one table: a row per quantity and kind
 * of location, a column per seat or wheel 1..4 ("-": an empty seat). */
static void ride_table(doc *d, const cli_csv *t)
{
    static const char *const head[] = {"figure", "unit", "1", "2", "3", "4"};
    int cq = cli_csv_col(t, "quantity"), cl = cli_csv_col(t, "location");
    int cv = cli_csv_col(t, "value"), cu = cli_csv_col(t, "unit");
    char done[64][48];
    size_t ndone = 0;
    doc_table_head(d, head, "llrrrr");
    for (size_t k = 0; k < t->nrow && ndone < 64; k++) {
        const char *loc = cli_csv_get(t, k, cl);
        char key[48], val[4][32];
        snprintf(key, sizeof key, "%s at %.*s", cli_csv_get(t, k, cq),
                 (int)(strlen(loc) ? strlen(loc) - 1 : 0), loc);
        size_t j = 0;
        while (j < ndone && strcmp(done[j], key) != 0)
            j++;
        if (j < ndone)
            continue;
        snprintf(done[ndone++], sizeof done[0], "%s", key);
        for (int i = 0; i < 4; i++)
            snprintf(val[i], sizeof val[i], "-");
        for (size_t k2 = k; k2 < t->nrow; k2++) {
            const char *l2 = cli_csv_get(t, k2, cl);
            size_t n2 = strlen(l2);
            if (n2 == 0 || strcmp(cli_csv_get(t, k2, cq), cli_csv_get(t, k, cq)) != 0 ||
                n2 != strlen(loc) || strncmp(l2, loc, n2 - 1) != 0 || l2[n2 - 1] < '1' ||
                l2[n2 - 1] > '4')
                continue;
            fmt(val[l2[n2 - 1] - '1'], sizeof val[0], cli_csv_num(t, k2, cv));
        }
        const char *cells[] = {key, cli_csv_get(t, k, cu), val[0], val[1], val[2], val[3]};
        doc_table_row(d, cells, "llrrrr");
    }
    doc_table_end(d);
}

static int details_ride(doc *d, report_ctx *r)
{
    char path[4200], text[1024];
    plot_path(&r->job, "ride.csv", path, sizeof path);
    cli_csv t;
    int rc = cli_csv_read(path, &t);
    if (rc != 0)
        return rc;
    csv_notes(r, path, "Ride table");
    doc_heading(d, 3, "Ride (ISO 2631-1)");
    snprintf(text, sizeof text,
             "The ride figures of `modal ride` on the same road and speed (8 h exposure), "
             "per seat and per wheel: a_w,z (Wk) at the seat, the head and the floor under "
             "the seat; roll and pitch a_w (We); the total value a_v (8.2: seat z, 0.63 "
             "m/rad r_x, 0.4 m/rad r_y, 0.4 feet z); SEAT %% = 100 a_w(seat)/a_w(floor) "
             "(ISO 10326-1); A(8) and its Annex B caution zone (hgcz: 0 below, 1 inside "
             "%.2f-%.2f m/s^2, 2 above); the estimated VDV; the motion sickness dose MSDV "
             "(Wf, 0.1-0.5 Hz); the r.m.s. seat travel, suspension travel and dynamic tyre "
             "load, and that load over the static one.  seatN is the seat frame mass below "
             "the cushion.", MODAL_HGCZ_LO, MODAL_HGCZ_HI);
    doc_para(d, text);
    ride_table(d, &t);
    static const char *const files[] = {"ride.csv"};
    doc_files(d, files, 1);
    cli_csv_free(&t);
    return 0;
}

/* The step run keeps its peaks, settling times and final positions. */
static void step_table(doc *d, const report_step *st)
{
    char para[768];
    snprintf(para, sizeof para,
             "Time-domain run (exact state-space integration) over %s at %g m/s, %g s "
             "from rest, dt %g s: peak |x|, |v|, |a| of every channel and when they occur, "
             "the settling time (last time |x - x_final| exceeds 2 %% of its peak) and the "
             "final position.  Units m, m/s, m/s^2 (pitch and roll rad, rad/s, rad/s^2).",
             st->road[0] ? st->road : "the road", st->speed, st->duration, st->dt);
    doc_para(d, para);
    static const char *const head[] = {"channel", "peak |x|", "at (s)", "peak |v|", "at (s)",
                                       "peak |a|", "at (s)", "settling (s)", "final x"};
    doc_table_head(d, head, "lrrrrrrrr");
    for (size_t c = 0; c < st->nchannels; c++) {
        char cell[REPORT_STEP_FIELDS][32];
        const char *cells[REPORT_STEP_FIELDS + 1] = {st->channels[c].name};
        for (int k = 0; k < REPORT_STEP_FIELDS; k++) {
            fmt(cell[k], sizeof cell[k], st->channels[c].value[k]);
            cells[k + 1] = cell[k];
        }
        doc_table_row(d, cells, "lrrrrrrrr");
    }
    doc_table_end(d);
}

/* A random or measured road: the time-domain comfort of ISO 2631-1 (6.2.1,
 * 6.3): a_w, MTVV, VDV, crest factor, MTVV/a_w and the motion sickness dose,
 * the numbers a run over a road without an end state is judged by. */
static int run_table(doc *d, report_ctx *r)
{
    const report_step *st = &r->run;
    char para[1024];
    snprintf(para, sizeof para,
             "Time-domain run (exact state-space integration) over %s at %g m/s, %g s "
             "from rest, dt %g s, judged as ISO 2631-1 asks of a run: the weighted r.m.s. "
             "a_w (Wk vertical, We for pitch and roll), the maximum transient vibration value "
             "MTVV (1 s running r.m.s.), the vibration dose value VDV (m/s^1.75; rad/s^1.75 "
             "for pitch and roll), the crest factor (peak / a_w), MTVV/a_w (above 1.5 the "
             "standard asks for MTVV or VDV beside a_w, 6.3.3) and the motion sickness dose "
             "MSDV (Wf, m/s^1.5) of the vertical channels (\u2014 for pitch and roll).",
             st->road[0] ? st->road : "the road", st->speed, st->duration, st->dt);
    doc_para(d, para);
    static const char *const head[] = {"channel", "a_w", "MTVV", "VDV", "crest factor",
                                       "MTVV/a_w", "MSDV", "unit of a_w"};
    doc_table_head(d, head, "lrrrrrrl");
    for (size_t c = 0; c < st->nchannels; c++) {
        const report_channel *ch = &st->channels[c];
        if (!ch->have_comfort)
            continue;
        char cell[REPORT_COMFORT_FIELDS][32];
        const char *cells[REPORT_COMFORT_FIELDS + 2] = {ch->name};
        for (int k = 0; k < REPORT_COMFORT_FIELDS; k++) {
            fmt(cell[k], sizeof cell[k], ch->comfort[k]);
            cells[k + 1] = cell[k];
        }
        cells[REPORT_COMFORT_FIELDS + 1] = ch->comfort_unit;
        doc_table_row(d, cells, "lrrrrrrl");
    }
    doc_table_end(d);
    return 0;
}

/* A note of `modal step`/`run` (values it wrote as 0) about what the table
 * shows: a road's table gives the time-domain comfort (the note `modal run`
 * words "comfort a_w, MTVV and VDV of ..."), a step's the peaks and finals. */
static int run_note_shown(const char *note, int run_road)
{
    return (strstr(note, ": comfort a_w") != NULL) == run_road;
}

static int details_run(doc *d, report_ctx *r)
{
    char title[512];
    report_run_title(r, title, sizeof title);
    doc_heading(d, 3, title);
    int rc = 0;
    if (r->job.run_road)
        rc = run_table(d, r);
    else
        step_table(d, &r->run);
    for (size_t k = 0; k < r->run.nnotes; k++) /* the tool's: values it wrote as 0 */
        if (run_note_shown(r->run.notes[k], r->job.run_road != NULL))
            cli_notes_add(&r->notes, "%s table: %s", title, r->run.notes[k]);
    static const char *const files[] = {"step.csv", "road.csv", "step_summary.json"};
    doc_files(d, files, 3);
    return rc;
}

static int details_modes(doc *d, const report_ctx *r, cli_csv *m)
{
    char path[4200];
    plot_path(&r->job, "modes.csv", path, sizeof path);
    int rc = cli_csv_read(path, m);
    if (rc != 0)
        return rc;
    doc_heading(d, 3, "Body, seat and head modes");
    doc_para(d, "Undamped natural frequencies (K phi = w^2 M phi) with the natural frequency "
                "wn = |lambda|/2pi, the damped frequency and the damping ratio of the matching "
                "state-space eigenvalues lambda; an overdamped "
                "mode (real eigenvalues) has no damped frequency and an equivalent damping "
                "ratio above 1.  The group is the one holding the largest share of the "
                "mode's kinetic energy (summed over repeated-frequency clusters).  Every mode: "
                "the appendix.");
    modes_table(d, m, 1);
    static const char *const files[] = {"modes.csv", "energy.csv"};
    doc_files(d, files, 2);
    return 0;
}

/* The one note on the noise floor, with where it applied. */
static void details_notes(doc *d, const report_ctx *r)
{
    doc_heading(d, 3, "Notes");
    doc_para_class(d, "note",
                   "A value shown as 0 is at the numerical noise floor of its channel: "
                   "|value| <= 1e-8 times the largest value of the same quantity in the same "
                   "problem (rotations and translations compared through the body's arm), "
                   "the accuracy the methods hold their results to.  Such values are exact "
                   "zeros in exact arithmetic (the roll of a car symmetric left to right, "
                   "driven by one profile under both tracks; the pitch a step run settles "
                   "to) which floating point gives as rounding noise; a time or a ratio of "
                   "such a value is shown as \u2014 (it has none).  The same rule writes them as 0 "
                   "in the tool's own tables and summaries; the time series of a run (step.csv) "
                   "keep the samples as computed.");
    for (size_t k = 0; k < r->notes.n; k++)
        doc_para_class(d, "note", r->notes.text[k]);
    if (!r->notes.n)
        doc_para_class(d, "note", "No value of this report is at the noise floor.");
}

int report_section_details(doc *d, report_ctx *r)
{
    cli_csv m;
    doc_heading(d, 2, "Details");
    int rc = details_comfort(d, r);
    if (rc == 0)
        rc = details_ride(d, r);
    if (rc != 0)
        return rc;
    if ((rc = details_run(d, r)) != 0 || (rc = details_modes(d, r, &m)) != 0)
        return rc;
    cli_csv_free(&m);
    details_notes(d, r);
    return 0;
}

/* ------------------------------------------------------------ appendix */

int report_section_appendix(doc *d, const report_ctx *r)
{
    char path[4200];
    plot_path(&r->job, "modes.csv", path, sizeof path);
    cli_csv m;
    int rc = cli_csv_read(path, &m);
    if (rc != 0)
        return rc;
    doc_heading(d, 2, "Appendix");
    section_parameters(d, &r->job);
    doc_heading(d, 3, "All modes");
    modes_table(d, &m, 0);
    cli_csv_free(&m);
    return 0;
}
