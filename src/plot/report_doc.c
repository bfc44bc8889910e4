/* report_doc.c - the two writers of `modal report`: Markdown and HTML side
 * by side, the text escaped for each (contract in report_doc.h). */
#include "report_doc.h"

#include <ctype.h>
#include <string.h>


static void html_char(FILE *f, char c)
{
    switch (c) {
    case '&': fputs("&amp;", f); break;
    case '<': fputs("&lt;", f); break;
    case '>': fputs("&gt;", f); break;
    case '"': fputs("&quot;", f); break;
    case '\'': fputs("&#39;", f); break;
    default: fputc(c, f);
    }
}

/* The length of an exponent after a unit's '^' ("2" of m/s^2, "1.75" of
 * m/s^1.75), 0 if none. */
static size_t exponent_len(const char *s, const char *start)
{
    if (s == start || !isalpha((unsigned char)s[-1]) || !isdigit((unsigned char)s[1]))
        return 0;
    size_t n = 1;
    while (isdigit((unsigned char)s[n]) || (s[n] == '.' && isdigit((unsigned char)s[n + 1])))
        n++;
    return n - 1;
}

/* "a_w" and "a_v" as words: the symbols of ISO 2631-1. */
static int symbol_at(const char *s, const char *start)
{
    return s[0] == 'a' && s[1] == '_' && (s[2] == 'w' || s[2] == 'v') &&
           (s == start || !isalnum((unsigned char)s[-1])) && !isalnum((unsigned char)s[3]) &&
           s[3] != '_';
}

/* Units with their exponents raised (m/s<sup>2</sup>), a_w subscripted and
 * `commands` as code (a backtick without a partner stays); everything else
 * escaped. */
static void html_text(FILE *f, const char *s)
{
    int code = 0; /* inside `a command` */
    for (const char *p = s; *p; p++) {
        if (*p == '`' && (code || strchr(p + 1, '`'))) {
            fputs(code ? "</code>" : "<code>", f);
            code = !code;
            continue;
        }
        size_t e = *p == '^' ? exponent_len(p, s) : 0;
        if (e) {
            fprintf(f, "<sup>%.*s</sup>", (int)e, p + 1);
            p += e;
        } else if (symbol_at(p, s)) {
            fprintf(f, "a<sub>%c</sub>", p[2]);
            p += 2;
        } else {
            html_char(f, *p);
        }
    }
}

/* Markdown: backslash-escape what could start markup or end a table cell. */
static void md_text(FILE *f, const char *s)
{
    for (; *s; s++) {
        if (strchr("\\`*_[]<>|#", *s))
            fputc('\\', f);
        if (*s == '\n')
            fputc(' ', f);
        else
            fputc(*s, f);
    }
}

void doc_heading(doc *d, int level, const char *text)
{
    fprintf(d->md, "\n%.*s ", level, "######");
    md_text(d->md, text);
    fputs("\n\n", d->md);
    char id[64];
    size_t n = 0;
    for (const char *p = text; *p && n < sizeof id - 1; p++)
        id[n++] = isalnum((unsigned char)*p) ? (char)tolower((unsigned char)*p) : '-';
    id[n] = '\0';
    fprintf(d->html, "<h%d id=\"%s\">", level, id);
    html_text(d->html, text);
    fprintf(d->html, "</h%d>\n", level);
}

void doc_para(doc *d, const char *text)
{
    md_text(d->md, text);
    fputs("\n\n", d->md);
    fputs("<p>", d->html);
    html_text(d->html, text);
    fputs("</p>\n", d->html);
}

void doc_image(doc *d, const char *file, const char *alt)
{
    fputs("![", d->md);
    md_text(d->md, alt);
    fprintf(d->md, "](%s)\n\n", file);
    fputs("<figure><a href=\"", d->html);
    html_text(d->html, file);
    fputs("\"><img src=\"", d->html);
    html_text(d->html, file);
    fputs("\" alt=\"", d->html);
    html_text(d->html, alt);
    fputs("\"></a><figcaption>", d->html);
    html_text(d->html, alt);
    fputs("</figcaption></figure>\n", d->html);
}

/* A list of links to the data files (relative names). */
void doc_files(doc *d, const char *const *files, size_t n)
{
    fputs("Data: ", d->md);
    fputs("<p class=\"files\">Data: ", d->html);
    for (size_t k = 0; k < n; k++) {
        fprintf(d->md, "%s[", k ? ", " : "");
        md_text(d->md, files[k]);
        fprintf(d->md, "](%s)", files[k]);
        fprintf(d->html, "%s<a href=\"", k ? ", " : "");
        html_text(d->html, files[k]);
        fputs("\">", d->html);
        html_text(d->html, files[k]);
        fputs("</a>", d->html);
    }
    fputs("\n\n", d->md);
    fputs("</p>\n", d->html);
}

/* Tables: align is one letter per column, 'l' or 'r'. */
void doc_table_head(doc *d, const char *const *head, const char *align)
{
    size_t n = strlen(align);
    fputs("<table>\n<thead><tr>", d->html);
    for (size_t k = 0; k < n; k++) {
        fputs("| ", d->md);
        md_text(d->md, head[k]);
        fputc(' ', d->md);
        fprintf(d->html, "<th class=\"%c\">", align[k] == 'r' ? 'r' : 'l');
        html_text(d->html, head[k]);
        fputs("</th>", d->html);
    }
    fputs("|\n", d->md);
    for (size_t k = 0; k < n; k++)
        fputs(align[k] == 'r' ? "| ---: " : "| :--- ", d->md); /* 'v' too */
    fputs("|\n", d->md);
    fputs("</tr></thead>\n<tbody>\n", d->html);
}

void doc_table_row(doc *d, const char *const *cell, const char *align)
{
    size_t n = strlen(align);
    fputs("<tr>", d->html);
    for (size_t k = 0; k < n; k++) {
        fputs("| ", d->md);
        md_text(d->md, cell[k]);
        fputc(' ', d->md);
        if (align[k] == 'v') /* a verdict: coloured by its word */
            fprintf(d->html, "<td class=\"l %s\">", !strcmp(cell[k], "pass") ? "pass"
                                                    : !strcmp(cell[k], "fail") ? "fail" : "");
        else
            fprintf(d->html, "<td class=\"%c\">", align[k]);
        html_text(d->html, cell[k]);
        fputs("</td>", d->html);
    }
    fputs("|\n", d->md);
    fputs("</tr>\n", d->html);
}

void doc_table_end(doc *d)
{
    fputc('\n', d->md);
    fputs("</tbody>\n</table>\n", d->html);
}

/* Screen and print (A4, a page per section, tables and figures kept whole). */
static const char html_style[] =
    "body{font-family:sans-serif;max-width:72em;margin:1em auto;padding:0 1em;"
    "color:#222;line-height:1.4}\n"
    "h1{font-size:1.6em;border-bottom:2px solid #1f77b4}h2{margin-top:2em;"
    "border-bottom:1px solid #ccc}\n"
    "table{border-collapse:collapse;margin:0.5em 0 1em;font-size:0.9em}\n"
    "th,td{border:1px solid #ccc;padding:0.2em 0.6em}th{background:#eef3f8}\n"
    "td.r,th.r{text-align:right;font-variant-numeric:tabular-nums;white-space:nowrap}"
    "td.l,th.l{text-align:left}\n"
    "tbody tr:nth-child(even){background:#f7f7f7}\n"
    "td.pass{color:#1a7f37;font-weight:bold}td.fail{color:#c62828;font-weight:bold}\n"
    "p.verdict{font-size:1.1em;font-weight:bold}p.note{font-size:0.85em;color:#444}\n"
    "figure{margin:1em 0}img{max-width:100%;border:1px solid #ddd}\n"
    "figcaption{font-size:0.85em;color:#555}p.files{font-size:0.85em}\n"
    "nav{font-size:0.9em}\n"
    "@page{size:A4;margin:15mm}\n"
    "@media print{body{max-width:none;margin:0;padding:0;font-size:10pt}nav{display:none}"
    "h2{break-before:page;margin-top:0}h2#summary{break-before:auto}"
    "h2,h3{break-after:avoid}table,figure,tr{break-inside:avoid}"
    "a{color:inherit;text-decoration:none}img{border:none}}\n";

void doc_begin(doc *d, const char *title)
{
    fputs("<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>",
          d->html);
    html_text(d->html, title);
    fprintf(d->html, "</title>\n<style>\n%s</style>\n</head>\n<body>\n", html_style);
}


void doc_para_class(doc *d, const char *cls, const char *text)
{
    md_text(d->md, text);
    fputs("\n\n", d->md);
    fprintf(d->html, "<p class=\"%s\">", cls);
    html_text(d->html, text);
    fputs("</p>\n", d->html);
}

void doc_end(doc *d)
{
    fputs("</body>\n</html>\n", d->html);
}
