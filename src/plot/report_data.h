/* report_data.h - what `modal report` collects from the files the commands
 * wrote into the report's directory: the key figures of modes.csv and
 * comfort.csv, and the step run's JSON summary (read with jansson). */
#ifndef MODAL_REPORT_DATA_H
#define MODAL_REPORT_DATA_H

#include <stddef.h>

#define REPORT_STEP_FIELDS 8
#define REPORT_COMFORT_FIELDS 6
#define REPORT_NOTES_MAX 8

/* One channel of `modal step --summary --format json`. */
typedef struct report_channel {
    char name[64];
    /* peak_x, peak_x_time, peak_v, peak_v_time, peak_a, peak_a_time,
     * settling_time, final_x; NaN where absent */
    double value[REPORT_STEP_FIELDS];
    /* time-domain comfort (`--comfort`): aw, mtvv, vdv, crest_factor,
     * mtvv_ratio, msdv_wf; NaN where absent (msdv_wf: vertical channels) */
    int have_comfort;
    char comfort_unit[16];      /* "m/s^2" or "rad/s^2" */
    double comfort[REPORT_COMFORT_FIELDS];
} report_channel;

typedef struct report_step {
    char road[256];             /* "" if absent */
    double speed, duration, dt; /* NaN if absent */
    report_channel *channels;   /* nchannels of them (malloc'd) */
    size_t nchannels;
    char *notes[REPORT_NOTES_MAX]; /* the summary's "notes" (malloc'd) */
    size_t nnotes;
} report_step;

/* The JSON keys of the channel fields, in order. */
extern const char *const report_step_keys[REPORT_STEP_FIELDS];
extern const char *const report_comfort_keys[REPORT_COMFORT_FIELDS];

/* Read the summary at path.  0, or 1 after a message naming the file (not
 * readable, not JSON, no channel summaries). */
int report_step_read(const char *path, report_step *s);
void report_step_free(report_step *s);

/* The key figures: lowest body bounce and seat mode (NaN if none), the
 * worst seat and head location (row of comfort.csv, -1 if none). */
typedef struct report_summary {
    double f_body, f_seat;
    char worst_name[2][64];     /* seat, head */
    char worst_comfort[2][96];
    double worst_aw[2];
    int have_worst[2];
} report_summary;

/* From DIR/modes.csv and DIR/comfort.csv.  0 or an exit status after a
 * message. */
int report_summary_read(const char *dir, report_summary *s);

#endif
