/* report_data.c - the figures `modal report` collects (contract in
 * report_data.h). */
#include "report_data.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_json.h"
#include "plot_csv.h"

const char *const report_step_keys[REPORT_STEP_FIELDS] = {
    "peak_x", "peak_x_time", "peak_v", "peak_v_time", "peak_a", "peak_a_time",
    "settling_time", "final_x"};
const char *const report_comfort_keys[REPORT_COMFORT_FIELDS] = {
    "aw", "mtvv", "vdv", "crest_factor", "mtvv_ratio", "msdv_wf"};

static void read_comfort(const json_t *c, report_channel *ch)
{
    ch->have_comfort = json_is_object(c);
    for (int k = 0; k < REPORT_COMFORT_FIELDS; k++)
        ch->comfort[k] = ch->have_comfort ? cli_json_get_num(c, report_comfort_keys[k]) : NAN;
    snprintf(ch->comfort_unit, sizeof ch->comfort_unit, "%s",
             ch->have_comfort ? cli_json_get_str(c, "unit") : "");
}

static int read_notes(const json_t *list, report_step *s)
{
    for (size_t i = 0; i < json_array_size(list) && s->nnotes < REPORT_NOTES_MAX; i++) {
        const char *t = json_string_value(json_array_get(list, i));
        if (t && !(s->notes[s->nnotes++] = strdup(t)))
            return -1;
    }
    return 0;
}

static int read_channels(const json_t *list, report_step *s)
{
    size_t n = json_array_size(list);
    s->channels = calloc(n ? n : 1, sizeof *s->channels);
    if (!s->channels)
        return -1;
    for (size_t i = 0; i < n; i++) {
        const json_t *c = json_array_get(list, i);
        if (!json_is_object(c))
            continue;
        report_channel *ch = &s->channels[s->nchannels++];
        snprintf(ch->name, sizeof ch->name, "%s", cli_json_get_str(c, "name"));
        for (int k = 0; k < REPORT_STEP_FIELDS; k++)
            ch->value[k] = cli_json_get_num(c, report_step_keys[k]);
        read_comfort(json_object_get(c, "comfort"), ch);
    }
    return 0;
}

int report_step_read(const char *path, report_step *s)
{
    memset(s, 0, sizeof *s);
    json_t *root = cli_json_load(path);
    int rc = 0;
    if (!root)
        return 1;
    snprintf(s->road, sizeof s->road, "%s", cli_json_get_str(root, "road"));
    s->speed = cli_json_get_num(root, "speed");
    s->duration = cli_json_get_num(root, "duration");
    s->dt = cli_json_get_num(root, "dt");
    if (read_channels(json_object_get(root, "channels"), s) != 0 ||
        read_notes(json_object_get(root, "notes"), s) != 0) {
        fprintf(stderr, "modal: error: out of memory reading '%s'\n", path);
        rc = 1;
    } else if (s->nchannels == 0) {
        fprintf(stderr, "modal: error: '%s' holds no channel summaries\n", path);
        rc = 1;
    }
    json_decref(root);
    if (rc != 0)
        report_step_free(s);
    return rc;
}

void report_step_free(report_step *s)
{
    free(s->channels);
    s->channels = NULL;
    for (size_t k = 0; k < s->nnotes; k++)
        free(s->notes[k]);
    s->nnotes = 0;
    s->nchannels = 0;
}

/* Lowest undamped frequency of the body bounce and seat modes. */
static void lowest_modes(const cli_csv *m, report_summary *s)
{
    int cg = cli_csv_col(m, "group"), cf = cli_csv_col(m, "f_undamped_hz");
    s->f_body = s->f_seat = NAN;
    for (size_t r = 0; r < m->nrow; r++) {
        const char *g = cli_csv_get(m, r, cg);
        double f = cli_csv_num(m, r, cf);
        if (!strcmp(g, "body_bounce") && !(f >= s->f_body))
            s->f_body = f;
        if (!strcmp(g, "seat") && !(f >= s->f_seat))
            s->f_seat = f;
    }
}

/* The seat and the head with the largest a_w. */
static void worst_locations(const cli_csv *t, report_summary *s)
{
    int cl = cli_csv_col(t, "location"), ca = cli_csv_col(t, "aw_rms");
    int cc = cli_csv_col(t, "comfort");
    long worst[2] = {-1, -1}; /* seat, head */
    for (size_t r = 0; r < t->nrow; r++) {
        int h = strncmp(cli_csv_get(t, r, cl), "head", 4) == 0;
        if (worst[h] < 0 || cli_csv_num(t, r, ca) > cli_csv_num(t, (size_t)worst[h], ca))
            worst[h] = (long)r;
    }
    for (int h = 0; h < 2; h++) {
        s->have_worst[h] = worst[h] >= 0;
        if (!s->have_worst[h])
            continue;
        size_t r = (size_t)worst[h];
        snprintf(s->worst_name[h], sizeof s->worst_name[h], "%s", cli_csv_get(t, r, cl));
        snprintf(s->worst_comfort[h], sizeof s->worst_comfort[h], "%s", cli_csv_get(t, r, cc));
        s->worst_aw[h] = cli_csv_num(t, r, ca);
    }
}

int report_summary_read(const char *dir, report_summary *s)
{
    char path[4200];
    cli_csv m, t;
    memset(s, 0, sizeof *s);
    snprintf(path, sizeof path, "%s/modes.csv", dir);
    int rc = cli_csv_read(path, &m);
    if (rc != 0)
        return rc;
    snprintf(path, sizeof path, "%s/comfort.csv", dir);
    if ((rc = cli_csv_read(path, &t)) == 0) {
        lowest_modes(&m, s);
        worst_locations(&t, s);
        cli_csv_free(&t);
    }
    cli_csv_free(&m);
    return rc;
}
