/* report_doc.h - writing a report twice at once: Markdown (report.md) and
 * self-contained HTML (report.html: inline style, no network), every text
 * escaped for each (HTML entities; Markdown markup characters backslashed).
 * In the HTML a unit's exponent is raised (m/s^2 as m/s<sup>2</sup>) and
 * the symbols a_w, a_v are subscripted. */
#ifndef MODAL_REPORT_DOC_H
#define MODAL_REPORT_DOC_H

#include <stddef.h>
#include <stdio.h>

typedef struct doc {
    FILE *md, *html;
} doc;

/* The HTML head with the title and the style, and the end of the body. */
void doc_begin(doc *d, const char *title);
void doc_end(doc *d);

/* A heading of `level` (1..6); the HTML one gets an id from its text. */
void doc_heading(doc *d, int level, const char *text);
void doc_para(doc *d, const char *text);
/* A paragraph with an HTML class ("verdict", "note"). */
void doc_para_class(doc *d, const char *cls, const char *text);
/* A picture (relative file name) with its caption. */
void doc_image(doc *d, const char *file, const char *alt);
/* A line of links to data files (relative names). */
void doc_files(doc *d, const char *const *files, size_t n);
/* A table: align is one letter per column, 'l' or 'r', or 'v' for a verdict
 * (left, "pass" and "fail" coloured in HTML). */
void doc_table_head(doc *d, const char *const *head, const char *align);
void doc_table_row(doc *d, const char *const *cell, const char *align);
void doc_table_end(doc *d);

#endif
