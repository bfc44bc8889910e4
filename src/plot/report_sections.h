/* report_sections.h - the sections of `modal report`, in the order a reader
 * needs them: the summary with the verdict, the pictures, the details
 * (comfort, ride, the time-domain run, the key modes, the notes), and an
 * appendix (parameters, every mode).  Each reads what the commands wrote
 * into the job's directory; each returns 0 or an exit status after a
 * message. */
#ifndef MODAL_REPORT_SECTIONS_H
#define MODAL_REPORT_SECTIONS_H

#include "cli_notes.h"
#include "plot_job.h"
#include "report_data.h"
#include "report_doc.h"
#include "report_verdict.h"

typedef struct report_ctx {
    cli_plot_job job;
    report_targets_set targets;
    const char *baseline;       /* --baseline FILE, or NULL */
    report_figures fig, base_fig;
    report_step run;            /* the time-domain run's summary */
    cli_notes notes;            /* values the report writes as 0, said once */
} report_ctx;

/* The name of the design ("the paper's vehicle", the file). */
const char *report_design_name(const report_ctx *r);
/* The title of the time-domain run: "Step run" or "Run over SPEC". */
void report_run_title(const report_ctx *r, char *buf, size_t size);

int report_section_summary(doc *d, report_ctx *r);
void report_section_pictures(doc *d, const report_ctx *r);
int report_section_details(doc *d, report_ctx *r);
int report_section_appendix(doc *d, const report_ctx *r);

#endif
