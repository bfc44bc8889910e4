/* cmd_ride.c - `modal ride`: the ride picture of one ISO 8608 road and
 * speed (modal/ride.h): per occupant comfort, health and motion sickness by
 * ISO 2631-1, the seat's isolation and travel; per wheel the suspension
 * travel and the road holding. */
#include <jansson.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_notes.h"
#include "cli_number.h"
#include "cmds.h"
#include "modal/comfort.h"
#include "modal/frf.h"
#include "modal/iso8608.h"
#include "modal/noise.h"
#include "modal/ride.h"

const char cmd_ride_usage[] =
    "usage: modal ride params.ini [--road A..H | --road-gd G [--road-w W]] [--speed V]\n"
    "                  [--road-case same|independent] [--fmin F] [--fmax F] [--points N]\n"
    "                  [--exposure DURATION] [--format text|csv|json] [-o FILE]\n"
    "                  [--set K=V]...\n"
    "\n"
    "The ride picture of one road and speed, by ISO 2631-1:1997 (frequency domain,\n"
    "one modal frequency response over every output it needs).  Per occupied seat:\n"
    "  aw_z at seatN, headN, floorN   Wk-weighted r.m.s. acceleration (m/s^2);\n"
    "                                 floorN is the body under seat N's mount\n"
    "  aw_rx, aw_ry                   We-weighted roll (r_x) and pitch (r_y) of the\n"
    "                                 body (rad/s^2)\n"
    "  av_total                       vibration total value (8.2, Eq. 10):\n"
    "                                 sqrt(aw_z^2 + (0.63 aw_rx)^2 + (0.4 aw_ry)^2\n"
    "                                 + (0.4 aw_z,floor)^2), feet = the floor\n"
    "  seat_pct                       SEAT % = 100 aw_z(seat) / aw_z(floor) (ISO 10326-1)\n"
    "  a8, hgcz                       A(8) = aw_z(seat) sqrt(T / 8 h) and its zone of\n"
    "                                 Annex B (Eq. B.1): 0 below, 1 inside, 2 above the\n"
    "                                 health guidance caution zone 0.43-0.86 m/s^2\n"
    "  vdv_est                        1.4 aw_z(seat) T^(1/4) (6.3.2; the zone's VDV is\n"
    "                                 8.5-17 m/s^1.75)\n"
    "  msdv                           motion sickness dose a_w(Wf) sqrt(T) (Annex D),\n"
    "                                 Wf over 0.1-0.5 Hz whatever the band\n"
    "  seat_travel_rms                r.m.s. of seat_travelN = seatN - floorN (m)\n"
    "and per wheel: suspension_rms (body corner - wheel, m), tyre_load_rms (the\n"
    "dynamic tyre force, N) and tyre_load_ratio (its r.m.s. over the static tyre\n"
    "load: the wheel lifts off whenever the dynamic load exceeds the static one).\n"
    "Unweighted figures are r.m.s. over the band.  seatN is the seat frame mass\n"
    "below the cushion (the model has no seat-pad point): every seat figure is\n"
    "computed there.  Annex C comfort labels go with the seat's vertical a_w and\n"
    "the total value only.\n"
    "\n"
    "  --road, --road-gd, --road-w, --road-case, --speed, --fmin, --fmax, --points\n"
    "                    as `modal comfort` (default class C, vehicle.speed,\n"
    "                    0.5-80 Hz, 1025 points)\n"
    "  --exposure T      daily exposure: a number with a unit h, min or s (8h,\n"
    "                    90min, 600s; default 8h)\n"
    "CSV: long format, header quantity,location,value,unit; quantities aw_z,\n"
    "aw_rx, aw_ry, av_total, seat_pct, a8, hgcz, vdv_est, msdv, seat_travel_rms at\n"
    "seatN (aw_z also at headN and floorN), suspension_rms, tyre_load_rms,\n"
    "tyre_load_ratio at wheelN.  Empty seats have no rows, nor has a figure that is\n"
    "not defined (the load ratio of a free body, which has no statics).  JSON:\n"
    "everything (null where not defined), with the static sags and tyre loads.\n";

/* Seat and wheel positions, 1..4 (MODEL-NOTES.md). */
static const char *const position[4] = {"front left", "rear left", "rear right", "front right"};

/* ---- --exposure ------------------------------------------------------------ */

/* "8h", "90min", "600s": a positive finite number and its unit. */
static int parse_exposure(const char *opt, const char *text, double *seconds, modal_error *err)
{
    static const struct { const char *unit; double s; } units[] = {
        {"h", 3600.0}, {"min", 60.0}, {"s", 1.0}};
    size_t len = strlen(text), k = 0;
    while (k < len && (strchr("0123456789.+-eE", text[len - 1 - k]) == NULL))
        k++;
    char num[64];
    const char *unit = text + len - k;
    for (size_t u = 0; u < sizeof units / sizeof units[0]; u++) {
        if (strcmp(unit, units[u].unit) != 0 || len - k == 0 || len - k >= sizeof num)
            continue;
        memcpy(num, text, len - k);
        num[len - k] = '\0';
        double v = 0.0;
        if (cli_value_number(opt, num, &v, NULL) != MODAL_OK)
            break;
        if (!(v > 0.0) || !isfinite(v * units[u].s))
            return modal_error_set(err, MODAL_EINPUT, "%s '%s': the exposure must be > 0", opt,
                                   text);
        *seconds = v * units[u].s;
        return MODAL_OK;
    }
    return modal_error_set(err, MODAL_EINPUT, "%s '%s': expected a duration > 0 with a unit h, "
                           "min or s (8h, 90min, 600s)", opt, text);
}

typedef struct ride_cli {
    double exposure_s;
    const char *quantities, *locations; /* the lists as given, NULL: all */
    unsigned char want_q[MODAL_RIDE_NQUANTITIES];
    unsigned figures;
    char loc[2 * MODAL_NSEATS * 3][16]; /* the --locations names */
    size_t nloc;
} ride_cli;

static int ride_option(void *ctx, int argc, char **argv, int *i)
{
    static const char *const names[] = {"--exposure", "--quantities", "--locations"};
    ride_cli *r = ctx;
    size_t k = 0;
    const char *v = NULL;
    int rc = cli_option_value(argc, argv, i, names, 3, &k, &v);
    if (rc <= 0)
        return rc;
    if (k == 1) {
        r->quantities = v;
        return 1;
    }
    if (k == 2) {
        r->locations = v;
        return 1;
    }
    modal_error err;
    modal_error_clear(&err);
    if (parse_exposure(names[k], v, &r->exposure_s, &err) != MODAL_OK) {
        cli_fail(&err, MODAL_EINPUT);
        return -2;
    }
    return 1;
}

/* The next comma-separated entry of *p into buf; 0 at the end, -1 if
 * empty or too long. */
static int next_entry(const char **p, char *buf, size_t cap)
{
    if (!*p)
        return 0;
    const char *e = strchr(*p, ',');
    size_t len = e ? (size_t)(e - *p) : strlen(*p);
    if (len == 0 || len >= cap)
        return -1;
    memcpy(buf, *p, len);
    buf[len] = '\0';
    *p = e ? e + 1 : NULL;
    return 1;
}

/* --quantities: the figures to compute and the rows to write. */
static int parse_quantities(ride_cli *r)
{
    memset(r->want_q, r->quantities ? 0 : 1, sizeof r->want_q);
    r->figures = r->quantities ? 0u : (unsigned)MODAL_RIDE_ALL;
    const char *p = r->quantities;
    char name[64];
    int got;
    while ((got = next_entry(&p, name, sizeof name)) != 0) {
        modal_error err;
        modal_error_clear(&err);
        unsigned bits = 0;
        if (got < 0)
            return cli_usage_error("--quantities '%s': empty or overlong name", r->quantities);
        if (modal_ride_quantity_lookup(name, &bits, &err) != MODAL_OK) {
            cli_error_prefix(&err, "--quantities: ");
            return cli_fail(&err, MODAL_EINPUT);
        }
        for (int q = 0; q < MODAL_RIDE_NQUANTITIES; q++)
            if (strcmp(modal_ride_quantity_name(q), name) == 0)
                r->want_q[q] = 1;
        r->figures |= bits;
    }
    return 0;
}

/* seatN, headN, floorN of an occupied seat, wheelN. */
static int valid_location(const modal_model *m, const char *name, char *why, size_t cap)
{
    static const char *const kinds[] = {"seat", "head", "floor", "wheel"};
    for (int k = 0; k < 4; k++) {
        size_t len = strlen(kinds[k]);
        const char *d = name + len;
        if (strncmp(name, kinds[k], len) != 0 || d[0] < '1' || d[0] > '4' || d[1])
            continue;
        if (k < 3 && !m->occupied[d[0] - '1']) {
            snprintf(why, cap, "seat %c is empty (no occupant, no rows)", d[0]);
            return 0;
        }
        return 1;
    }
    snprintf(why, cap, "unknown location (expected seatN, headN, floorN of an occupied seat "
             "or wheelN, N = 1..4)");
    return 0;
}

static int parse_locations(const modal_model *m, ride_cli *r)
{
    const char *p = r->locations;
    int got;
    r->nloc = 0;
    while (r->nloc < sizeof r->loc / sizeof r->loc[0] &&
           (got = next_entry(&p, r->loc[r->nloc], sizeof r->loc[0])) != 0) {
        char why[160];
        if (got < 0)
            return cli_usage_error("--locations '%s': empty or overlong name", r->locations);
        if (!valid_location(m, r->loc[r->nloc], why, sizeof why))
            return cli_usage_error("--locations '%s': %s", r->loc[r->nloc], why);
        r->nloc++;
    }
    if (p)
        return cli_usage_error("--locations '%s': more than %zu names", r->locations,
                               sizeof r->loc / sizeof r->loc[0]);
    return 0;
}

/* The row of quantity q at location loc (e.g. "seat2") is written. */
static int wanted(const ride_cli *r, int q, const char *loc)
{
    if (!r->want_q[q])
        return 0;
    if (!r->locations)
        return 1;
    for (size_t i = 0; i < r->nloc; i++)
        if (strcmp(r->loc[i], loc) == 0)
            return 1;
    return 0;
}

/* ---- computation ------------------------------------------------------------ */

static int compute(const modal_model *m, const modal_modes *md, const cli_opts *co,
                   const ride_cli *rc, double speed, modal_ride_result *res, modal_error *err)
{
    modal_ride_opts o;
    modal_ride_opts_default(&o);
    o.fmin = co->fmin;
    o.fmax = co->fmax;
    o.points = co->points;
    o.road_case = co->road_case;
    o.exposure_s = rc->exposure_s;
    o.figures = rc->figures;
    int st = modal_ride_opts_check(&o, err);
    if (st != MODAL_OK)
        return st;
    modal_ride_ws *ws = modal_ride_ws_create(m->n, &o);
    if (!ws)
        return modal_error_set(err, MODAL_ENOMEM, "out of memory");
    st = modal_ride_evaluate(m, md, co->gd0, co->waviness, speed, res, ws, err);
    modal_ride_ws_destroy(ws);
    return st;
}

/* The noise floor (modal/noise.h): a seat's roll or pitch a_w below 1e-8
 * of the largest a_w of the ride (rotations and translations through the
 * body's arm: the roll of a car symmetric left to right on one profile)
 * is written as 0; a note says so. */
static void noise_floor(const modal_model *m, modal_ride_result *r, cli_notes *nt)
{
    double trans = 0.0, rot = 0.0, st, sr;
    for (int a = 0; a < MODAL_NSEATS; a++) {
        const modal_ride_seat *s = &r->seat[a];
        if (!s->occupied)
            continue;
        trans = fmax(trans, fmax(s->aw_seat, fmax(s->aw_head, s->aw_floor)));
        rot = fmax(rot, fmax(s->aw_rx, s->aw_ry));
    }
    modal_noise_scales(trans, rot, modal_noise_arm(m), &st, &sr);
    for (int k = 0; k < 2; k++) {
        char what[96];
        int hit = 0;
        for (int a = 0; a < MODAL_NSEATS; a++) {
            double *v = k ? &r->seat[a].aw_ry : &r->seat[a].aw_rx;
            if (r->seat[a].occupied && *v != 0.0 && modal_noise_below(*v, sr)) {
                *v = 0.0;
                hit++;
            }
        }
        snprintf(what, sizeof what, "%s a_w (We) at %d seat%s", k ? "pitch" : "roll", hit,
                 hit == 1 ? "" : "s");
        if (hit)
            cli_notes_noise(nt, what, "the largest a_w of the ride (a rotation times the "
                                      "body's arm)");
    }
}

/* ---- text ---------------------------------------------------------------------- */

static void exposure_text(char *buf, size_t cap, double T)
{
    if (fmod(T, 3600.0) == 0.0)
        snprintf(buf, cap, "%g h", T / 3600.0);
    else if (fmod(T, 60.0) == 0.0)
        snprintf(buf, cap, "%g min", T / 60.0);
    else
        snprintf(buf, cap, "%g s", T);
}

static void road_line(FILE *f, const cli_opts *o)
{
    if (o->road_class[0])
        fprintf(f, "road: ISO 8608 class %c, Gd(n0) = %.4g m^3 at n0 = 0.1 cycles/m, w = %g",
                o->road_class[0], o->gd0, o->waviness);
    else
        fprintf(f, "road: custom, Gd(n0) = %.4g m^3 at n0 = 0.1 cycles/m, w = %g", o->gd0,
                o->waviness);
    fprintf(f, "; %s\n", o->road_case == MODAL_ROAD_SAME ? "same profile under both tracks"
                                                         : "independent left and right tracks");
}

static const char *vdv_zone(double vdv)
{
    return vdv < MODAL_VDV_LO ? "below" : vdv <= MODAL_VDV_HI ? "inside" : "above";
}

/* One figure of the report: label, value, unit, comment; nothing for a
 * figure not computed (--quantities). */
static void figure(FILE *f, const char *label, double v, const char *fmtv, const char *unit,
                   const char *comment)
{
    if (!isfinite(v))
        return;
    fprintf(f, "    %-34s ", label);
    fprintf(f, fmtv, v);
    if (comment && comment[0])
        fprintf(f, " %-9s%s\n", unit, comment);
    else
        fprintf(f, " %s\n", unit);
}

/* Location KIND (seat, head, floor, wheel) N is asked for (--locations). */
static int loc_wanted(const ride_cli *rc, const char *kind, int n)
{
    if (!rc->locations)
        return 1;
    char loc[16];
    snprintf(loc, sizeof loc, "%s%d", kind, n);
    for (size_t i = 0; i < rc->nloc; i++)
        if (strcmp(rc->loc[i], loc) == 0)
            return 1;
    return 0;
}

/* An occupant's block: the figures of the locations asked for (--locations
 * head1 prints the head's line only); nothing if none is. */
static void seat_text(FILE *f, int a, const modal_ride_seat *s, const ride_cli *rc)
{
    int ws = loc_wanted(rc, "seat", a), wh = loc_wanted(rc, "head", a);
    int wf = loc_wanted(rc, "floor", a);
    if (!ws && !wh && !wf)
        return;
    char lab[96], lab2[96], z[160], vz[96];
    fprintf(f, "\noccupant %d (seat %d, %s)\n", a, a, position[a - 1]);
    fprintf(f, "  comfort (ISO 2631-1 8.2, Annex C)\n");
    if (ws)
        figure(f, "seat a_w,z (Wk)", s->aw_seat, "%10.4f", "m/s^2",
               modal_comfort_label(s->aw_seat, lab, sizeof lab));
    if (wh)
        figure(f, "head a_w,z (Wk)", s->aw_head, "%10.4f", "m/s^2", NULL);
    if (wf)
        figure(f, "floor a_w,z (Wk, feet)", s->aw_floor, "%10.4f", "m/s^2", NULL);
    if (!ws)
        return;
    figure(f, "roll a_w,rx (We)", s->aw_rx, "%10.4f", "rad/s^2", NULL);
    figure(f, "pitch a_w,ry (We)", s->aw_ry, "%10.4f", "rad/s^2", NULL);
    figure(f, "total value a_v", s->av_total, "%10.4f", "m/s^2",
           modal_comfort_label(s->av_total, lab2, sizeof lab2));
    fprintf(f, "  seat\n");
    figure(f, "SEAT % (ISO 10326-1)", s->seat_pct, "%10.1f", "%", NULL);
    figure(f, "seat travel r.m.s.", 1e3 * s->travel_rms, "%10.2f", "mm", NULL);
    figure(f, "static sag of the seat mount", 1e3 * s->sag, "%10.2f", "mm", NULL);
    fprintf(f, "  health (ISO 2631-1 Annex B)\n");
    snprintf(z, sizeof z, "%s (%.2f-%.2f m/s^2)",
             s->hgcz >= 0 ? modal_ride_hgcz_name(s->hgcz) : "", MODAL_HGCZ_LO, MODAL_HGCZ_HI);
    figure(f, "A(8)", s->a8, "%10.4f", "m/s^2", z);
    snprintf(vz, sizeof vz, "%s the zone's VDV %.1f-%.0f m/s^1.75", vdv_zone(s->vdv_est),
             MODAL_VDV_LO, MODAL_VDV_HI);
    figure(f, "VDV, estimated (6.3.2)", s->vdv_est, "%10.3f", "m/s^1.75", vz);
    fprintf(f, "  motion sickness (ISO 2631-1 Annex D, Wf 0.1-0.5 Hz)\n");
    figure(f, "MSDV", s->msdv, "%10.4f", "m/s^1.5", NULL);
}

/* A wheel table cell: the value or "-" (not computed). */
static void cell(FILE *f, double v, const char *fmtv, int width)
{
    if (isfinite(v))
        fprintf(f, fmtv, width, v);
    else
        fprintf(f, "%*s", width, "-");
}

static void write_text(FILE *f, const modal_model *m, const cli_opts *o,
                       const modal_ride_result *r, const ride_cli *rc, const cli_notes *nt,
                       const char *src)
{
    char T[32];
    exposure_text(T, sizeof T, r->exposure_s);
    fprintf(f, "modal ride: %s, %zu DOF\n", src, m->n);
    road_line(f, o);
    fprintf(f, "speed %g m/s; comfort band %g-%g Hz; daily exposure %s (%g s)\n", r->speed,
            o->fmin, o->fmax, T, r->exposure_s);
    int any = 0;
    for (int a = 1; a <= MODAL_NSEATS; a++)
        if (r->seat[a - 1].occupied) {
            seat_text(f, a, &r->seat[a - 1], rc);
            any = 1;
        }
    if (!any)
        fprintf(f, "\nno occupied seat\n");
    int wheels = 0;
    for (int w = 1; w <= MODAL_NWHEELS; w++)
        wheels |= loc_wanted(rc, "wheel", w);
    if (wheels)
        fprintf(f, "\nwheels           suspension r.m.s.  static sag  tyre load r.m.s.  "
                   "static load  ratio\n");
    for (int w = 1; w <= MODAL_NWHEELS; w++) {
        const modal_ride_wheel *h = &r->wheel[w - 1];
        if (!loc_wanted(rc, "wheel", w))
            continue;
        fprintf(f, "  %d %-12s", w, position[w - 1]);
        cell(f, 1e3 * h->suspension_rms, " %*.2f", 14);
        fputs(" mm", f);
        cell(f, 1e3 * h->suspension_sag, " %*.1f", 8);
        fputs(" mm", f);
        cell(f, h->tyre_load_rms, " %*.0f", 15);
        fputs(" N", f);
        cell(f, h->tyre_load, " %*.0f", 10);
        fputs(" N", f);
        cell(f, h->tyre_load_ratio, " %*.3f", 6);
        fputc('\n', f);
    }
    if (!isfinite(r->wheel[0].tyre_load))
        fprintf(f, "\nno static equilibrium (a free body): no static tyre load, load ratio or "
                   "sag\n");
    double nlow = MODAL_MSDV_FMIN / r->speed;
    fprintf(f, "\nnotes:\n"
               "  seatN is the seat frame mass below the cushion (the model has no seat-pad\n"
               "  point): every seat figure is computed there.\n"
               "  Annex C labels belong to a vertical seat a_w (Wk) and a total value: the\n"
               "  head, floor and rotations carry none.\n"
               "  The wheel lifts off whenever the dynamic tyre load exceeds the static one:\n"
               "  a ratio of 0.33 means lift-off about 0.1 %% of the time (Gaussian).\n");
    if (nlow < 0.011)
        fprintf(f, "  MSDV reaches %.3g cycles/m (0.1 Hz at %g m/s): below 0.011 the road PSD is\n"
                   "  the class formula extrapolated beyond ISO 8608's range.\n", nlow, r->speed);
    cli_notes_text(f, nt);
}

/* ---- CSV ------------------------------------------------------------------------ */

/* The rows of the long format: quantity (modal_ride_quantity_name index),
 * where, unit, and the field (hgcz: the int). */
static const struct row_def {
    int q;
    const char *loc;  /* "seat", "head", "floor" (per occupied seat) or "wheel" */
    const char *unit;
    size_t off;       /* in modal_ride_seat or modal_ride_wheel */
} row_defs[] = {
    {0, "seat", "m/s^2", offsetof(modal_ride_seat, aw_seat)},
    {0, "head", "m/s^2", offsetof(modal_ride_seat, aw_head)},
    {0, "floor", "m/s^2", offsetof(modal_ride_seat, aw_floor)},
    {1, "seat", "rad/s^2", offsetof(modal_ride_seat, aw_rx)},
    {2, "seat", "rad/s^2", offsetof(modal_ride_seat, aw_ry)},
    {3, "seat", "m/s^2", offsetof(modal_ride_seat, av_total)},
    {4, "seat", "%", offsetof(modal_ride_seat, seat_pct)},
    {5, "seat", "m/s^2", offsetof(modal_ride_seat, a8)},
    {6, "seat", "1", offsetof(modal_ride_seat, hgcz)},
    {7, "seat", "m/s^1.75", offsetof(modal_ride_seat, vdv_est)},
    {8, "seat", "m/s^1.5", offsetof(modal_ride_seat, msdv)},
    {9, "seat", "m", offsetof(modal_ride_seat, travel_rms)},
    {10, "wheel", "m", offsetof(modal_ride_wheel, suspension_rms)},
    {11, "wheel", "N", offsetof(modal_ride_wheel, tyre_load_rms)},
    {12, "wheel", "1", offsetof(modal_ride_wheel, tyre_load_ratio)},
};
#define NROW_DEFS (sizeof row_defs / sizeof row_defs[0])

static double row_value(const struct row_def *d, const void *rec)
{
    const char *p = (const char *)rec + d->off;
    if (d->q == 6) {
        int z;
        memcpy(&z, p, sizeof z);
        return z >= 0 ? (double)z : NAN;
    }
    double v;
    memcpy(&v, p, sizeof v);
    return v;
}

static void write_csv(FILE *f, const modal_ride_result *r, const ride_cli *rc,
                      const cli_notes *nt)
{
    /* long format: each row carries its unit; the line is there as in every CSV */
    fputs("# units: value=the unit column of its row\n", f);
    cli_notes_csv(f, nt);
    fputs("quantity,location,value,unit\n", f);
    for (int pass = 0; pass < 2; pass++) /* the seats, then the wheels */
        for (int a = 1; a <= MODAL_NSEATS; a++) {
            if (pass == 0 && !r->seat[a - 1].occupied)
                continue;
            for (size_t k = 0; k < NROW_DEFS; k++) {
                const struct row_def *d = &row_defs[k];
                int wheel = strcmp(d->loc, "wheel") == 0;
                if (wheel != pass)
                    continue;
                char loc[16];
                snprintf(loc, sizeof loc, "%s%d", d->loc, a);
                double v = row_value(d, wheel ? (const void *)&r->wheel[a - 1]
                                              : (const void *)&r->seat[a - 1]);
                if (wanted(rc, d->q, loc) && isfinite(v)) {
                    fprintf(f, "%s,%s,", modal_ride_quantity_name(d->q), loc);
                    cli_put_g10(f, v);
                    fprintf(f, ",%s\n", d->unit);
                }
            }
        }
}

/* ---- JSON (jansson) ------------------------------------------------------------------ */

/* A number, or null for NaN (jansson refuses non-finite reals). */
static json_t *num(double v)
{
    return isfinite(v) ? json_real(v) : json_null();
}

static json_t *label(double aw)
{
    char buf[96];
    return isfinite(aw) ? json_string(modal_comfort_label(aw, buf, sizeof buf)) : json_null();
}

static json_t *pair(double a, double b)
{
    json_t *p = json_array();
    json_array_append_new(p, json_real(a));
    json_array_append_new(p, json_real(b));
    return p;
}

static json_t *units_object(void)
{
    static const char *const u[][2] = {
        {"aw_z", "m/s^2"}, {"aw_rx", "rad/s^2"}, {"aw_ry", "rad/s^2"}, {"av_total", "m/s^2"},
        {"seat_pct", "%"}, {"a8", "m/s^2"}, {"hgcz", "1"}, {"vdv_est", "m/s^1.75"},
        {"msdv", "m/s^1.5"}, {"seat_travel_rms", "m"}, {"seat_sag", "m"},
        {"suspension_rms", "m"}, {"suspension_sag", "m"}, {"tyre_load_rms", "N"},
        {"tyre_load_static", "N"}, {"tyre_load_ratio", "1"}, {"speed", "m/s"},
        {"exposure", "s"}, {"band", "Hz"}, {"gd0", "m^3"}, {"k_rx", "m/rad"}, {"k_ry", "m/rad"},
        {"k_feet", "1"}};
    json_t *o = json_object();
    for (size_t i = 0; i < sizeof u / sizeof u[0]; i++)
        json_object_set_new(o, u[i][0], json_string(u[i][1]));
    return o;
}

static json_t *seat_json(int a, const modal_ride_seat *s)
{
    json_t *o = json_object(), *aw = json_object();
    json_object_set_new(o, "seat", json_integer(a));
    json_object_set_new(o, "position", json_string(position[a - 1]));
    json_object_set_new(aw, "seat", num(s->aw_seat));
    json_object_set_new(aw, "head", num(s->aw_head));
    json_object_set_new(aw, "floor", num(s->aw_floor));
    json_object_set_new(o, "aw_z", aw);
    json_object_set_new(o, "comfort", label(s->aw_seat));
    json_object_set_new(o, "aw_rx", num(s->aw_rx));
    json_object_set_new(o, "aw_ry", num(s->aw_ry));
    json_object_set_new(o, "av_total", num(s->av_total));
    json_object_set_new(o, "av_total_comfort", label(s->av_total));
    json_object_set_new(o, "seat_pct", num(s->seat_pct));
    json_object_set_new(o, "a8", num(s->a8));
    json_object_set_new(o, "hgcz", s->hgcz >= 0 ? json_integer(s->hgcz) : json_null());
    json_object_set_new(o, "hgcz_text", s->hgcz >= 0 ? json_string(modal_ride_hgcz_name(s->hgcz))
                                                    : json_null());
    json_object_set_new(o, "vdv_est", num(s->vdv_est));
    json_object_set_new(o, "msdv", num(s->msdv));
    json_object_set_new(o, "seat_travel_rms", num(s->travel_rms));
    json_object_set_new(o, "seat_sag", num(s->sag));
    return o;
}

static json_t *wheel_json(int w, const modal_ride_wheel *h)
{
    json_t *o = json_object();
    json_object_set_new(o, "wheel", json_integer(w));
    json_object_set_new(o, "position", json_string(position[w - 1]));
    json_object_set_new(o, "suspension_rms", num(h->suspension_rms));
    json_object_set_new(o, "suspension_sag", num(h->suspension_sag));
    json_object_set_new(o, "tyre_load_rms", num(h->tyre_load_rms));
    json_object_set_new(o, "tyre_load_static", num(h->tyre_load));
    json_object_set_new(o, "tyre_load_ratio", num(h->tyre_load_ratio));
    return o;
}

static json_t *road_json(const cli_opts *o)
{
    json_t *r = json_object();
    char cls[2] = {o->road_class[0], '\0'};
    json_object_set_new(r, "class", o->road_class[0] ? json_string(cls) : json_null());
    json_object_set_new(r, "gd0", json_real(o->gd0));
    json_object_set_new(r, "n0_cycles_per_m", json_real(MODAL_ISO8608_N0));
    json_object_set_new(r, "waviness", json_real(o->waviness));
    json_object_set_new(r, "road_case", json_string(modal_road_case_name(o->road_case)));
    return r;
}

static int write_json(FILE *f, const cli_opts *o, const modal_ride_result *r,
                      const cli_notes *nt, const char *src)
{
    json_t *root = json_object(), *seats = json_array(), *wheels = json_array();
    json_t *factors = json_object();
    json_object_set_new(root, "modal_version", json_string(MODAL_VERSION));
    json_object_set_new(root, "command", json_string("ride"));
    json_object_set_new(root, "units", units_object());
    json_object_set_new(root, "source", json_string(src));
    json_object_set_new(root, "road", road_json(o));
    json_object_set_new(root, "speed", json_real(r->speed));
    json_object_set_new(root, "band", pair(o->fmin, o->fmax));
    json_object_set_new(root, "msdv_band", pair(MODAL_MSDV_FMIN, MODAL_MSDV_FMAX));
    json_object_set_new(root, "exposure", json_real(r->exposure_s));
    modal_ride_opts d;
    modal_ride_opts_default(&d); /* the command uses the standard's factors */
    json_object_set_new(factors, "k_rx", json_real(d.k_rx));
    json_object_set_new(factors, "k_ry", json_real(d.k_ry));
    json_object_set_new(factors, "k_feet", json_real(d.k_feet));
    json_object_set_new(root, "factors", factors);
    json_object_set_new(root, "hgcz_bounds_a8", pair(MODAL_HGCZ_LO, MODAL_HGCZ_HI));
    json_object_set_new(root, "hgcz_bounds_vdv", pair(MODAL_VDV_LO, MODAL_VDV_HI));
    for (int a = 1; a <= MODAL_NSEATS; a++)
        if (r->seat[a - 1].occupied)
            json_array_append_new(seats, seat_json(a, &r->seat[a - 1]));
    for (int w = 1; w <= MODAL_NWHEELS; w++)
        json_array_append_new(wheels, wheel_json(w, &r->wheel[w - 1]));
    json_object_set_new(root, "seats", seats);
    json_object_set_new(root, "wheels", wheels);
    int bad = cli_notes_json(root, nt) != 0;
    bad |= json_dumpf(root, f, JSON_INDENT(1) | JSON_REAL_PRECISION(10)) != 0;
    bad |= fputc('\n', f) == EOF;
    json_decref(root);
    return bad ? cli_fail(NULL, MODAL_EIO) : 0;
}

/* ---- the command ---------------------------------------------------------------------- */

static void ride_options(cli_opts *o)
{
    cli_opts_init(o, CLI_ROAD_OPTS | CLI_BAND_OPTS | CLI_TAKES(CLI_OPT_SPEED));
}

int cmd_ride(int argc, char **argv)
{
    cli_common c;
    cli_opts opts;
    ride_cli rcli = {.exposure_s = MODAL_RIDE_T8};
    modal_ride_result res;
    modal_model *m = NULL;
    modal_modes *md = NULL;
    cli_output out = {0};
    cli_notes notes = {0};
    modal_error err;
    modal_error_clear(&err);
    ride_options(&opts);
    int rc = cli_parse(&c, argc, argv, cmd_ride_usage, &opts, ride_option, &rcli);
    if (rc == 0)
        rc = parse_quantities(&rcli);
    if (rc == 0)
        rc = cli_build(&c, &m, &md);
    if (rc == 0)
        rc = parse_locations(m, &rcli);
    double speed = rc == 0 && c.opts.speed > 0.0 ? c.opts.speed : m ? m->speed : 0.0;
    if (rc == 0) {
        int st = compute(m, md, &c.opts, &rcli, speed, &res, &err);
        if (st != MODAL_OK)
            rc = cli_fail(&err, st);
        else
            noise_floor(m, &res, &notes);
    }
    if (rc == 0)
        rc = cli_output_open(&out, c.opts.output);
    if (rc == 0) {
        const char *src = modal_params_source(c.params);
        if (c.opts.format == CLI_CSV)
            write_csv(out.f, &res, &rcli, &notes);
        else if (c.opts.format == CLI_JSON)
            rc = write_json(out.f, &c.opts, &res, &notes, src);
        else
            write_text(out.f, m, &c.opts, &res, &rcli, &notes, src);
        if (rc == 0)
            rc = cli_output_commit(&out);
        else
            cli_output_abort(&out);
    }
    cli_notes_free(&notes);
    modal_modes_destroy(md);
    modal_model_destroy(m);
    cli_common_free(&c);
    return rc;
}
