/* cli_range.c - ranges, --vary KEY=RANGE and --shard I/N (contract in
 * cli_range.h). */
#include "cli_range.h"
#include "cli_options.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_error.h"
#include "modal/params.h"
#include "modal/parse.h"

static int range_error(modal_error *err, const char *form, const char *why)
{
    return modal_error_set(err, MODAL_EINPUT, "%s (expected %s, log:%s or a list a,b,c)", why,
                           form, form);
}

/* The number in [s, end) into *out, or a message quoting it. */
static int range_number(const char *s, const char *end, const char *form, double *out,
                        modal_error *err)
{
    char buf[128];
    size_t len = (size_t)(end - s);
    snprintf(buf, sizeof buf, "%.*s", (int)(len < sizeof buf ? len : sizeof buf - 1), s);
    int fault = len < sizeof buf ? modal_parse_double(buf, out) : MODAL_NUMBER_SYNTAX;
    if (fault == MODAL_NUMBER_OK)
        return MODAL_OK;
    char why[256];
    snprintf(why, sizeof why, "'%s' is not a finite number%s%s", buf,
             fault == MODAL_NUMBER_SYNTAX ? "" : ": ",
             fault == MODAL_NUMBER_SYNTAX ? "" : modal_number_fault_text(fault));
    return range_error(err, form, why);
}

static int parse_list(const char *spec, const char *form, size_t max, double **values,
                      size_t *n, modal_error *err)
{
    size_t cap = 1;
    for (const char *c = spec; *c; c++)
        cap += *c == ',';
    if (cap > max) {
        char why[64];
        snprintf(why, sizeof why, "more than %zu values", max);
        return range_error(err, form, why);
    }
    double *v = malloc(cap * sizeof *v);
    if (!v)
        return modal_error_set(err, MODAL_ENOMEM, "out of memory for range '%s'", spec);
    const char *s = spec;
    for (size_t i = 0; i < cap; i++) {
        const char *e = strchr(s, ',');
        if (!e)
            e = s + strlen(s);
        if (range_number(s, e, form, &v[i], err) != MODAL_OK) {
            free(v);
            return MODAL_EINPUT;
        }
        s = e + 1;
    }
    *values = v;
    *n = cap;
    return MODAL_OK;
}

/* "start:stop:count" after an optional "log:" prefix. */
static int parse_span(const char *spec, const char *form, size_t max, double **values,
                      size_t *n, modal_error *err)
{
    int geometric = strncmp(spec, "log:", 4) == 0;
    const char *s = geometric ? spec + 4 : spec;
    const char *c1 = strchr(s, ':');
    const char *c2 = c1 ? strchr(c1 + 1, ':') : NULL;
    if (!c1 || !c2 || strchr(c2 + 1, ':') || strchr(s, ','))
        return range_error(err, form, "malformed range");
    double a, b;
    modal_error ignore;
    if (range_number(s, c1, form, &a, &ignore) != MODAL_OK ||
        range_number(c1 + 1, c2, form, &b, &ignore) != MODAL_OK)
        return range_error(err, form, "start and stop must be finite numbers");
    uint64_t cnt = 0;
    if (modal_parse_uint(c2 + 1, &cnt) != MODAL_NUMBER_OK || cnt > max ||
        (cnt < 2 && !(cnt == 1 && a == b))) {
        char why[96];
        snprintf(why, sizeof why, "count must be an integer from 2 to %zu (1 if start = stop)",
                 max);
        return range_error(err, form, why);
    }
    if (geometric && (a <= 0.0 || b <= 0.0))
        return range_error(err, form, "a log range needs start > 0 and stop > 0");
    double *v = malloc((size_t)cnt * sizeof *v);
    if (!v)
        return modal_error_set(err, MODAL_ENOMEM, "out of memory for range '%s'", spec);
    for (size_t i = 0; i < cnt; i++) {
        double t = cnt > 1 ? (double)i / (double)(cnt - 1) : 0.0;
        v[i] = geometric ? exp(log(a) + t * (log(b) - log(a))) : a + t * (b - a);
    }
    v[0] = a; /* endpoints exactly as written */
    v[cnt - 1] = b;
    *values = v;
    *n = (size_t)cnt;
    return MODAL_OK;
}

int cli_range_parse(const char *spec, const char *form, size_t max, double **values, size_t *n,
                    modal_error *err)
{
    *values = NULL;
    *n = 0;
    if (!spec || !*spec)
        return range_error(err, form, "empty range");
    if (strchr(spec, ':'))
        return parse_span(spec, form, max, values, n, err);
    return parse_list(spec, form, max, values, n, err);
}

static int index_error(modal_error *err, const char *item, size_t len, size_t max,
                       const char *why)
{
    return modal_error_set(err, MODAL_EINPUT, "'%.*s': %s (a list such as 1,3,5-8 of numbers "
                           "from 1 to %zu)", (int)(len < 40 ? len : 40), item, why, max);
}

/* One index of an item: a whole number >= 1 (0), or not (-1). */
static int index_number(const char *s, size_t len, uint64_t *v)
{
    char buf[32];
    if (len == 0 || len >= sizeof buf)
        return -1;
    memcpy(buf, s, len);
    buf[len] = '\0';
    return modal_parse_uint(buf, v) == MODAL_NUMBER_OK && *v >= 1 ? 0 : -1;
}

/* The indices of one item "N" or "A-B" into *a, *b; the reason if bad. */
static const char *index_item(const char *s, size_t len, size_t max, uint64_t *a, uint64_t *b)
{
    const char *dash = memchr(s, '-', len);
    if (len == 0)
        return "empty item";
    if (dash ? index_number(s, (size_t)(dash - s), a) ||
                   index_number(dash + 1, len - (size_t)(dash - s) - 1, b)
             : index_number(s, len, a))
        return dash ? "expected A-B with whole numbers A, B >= 1" : "not a whole number >= 1";
    if (!dash)
        *b = *a;
    if (*b < *a)
        return "expected A-B with A <= B";
    if (*b > max)
        return "out of range";
    return NULL;
}

int cli_index_list_parse(const char *spec, size_t max, size_t **idx, size_t *n,
                         modal_error *err)
{
    *idx = NULL;
    *n = 0;
    if (!spec || !*spec)
        return index_error(err, "", 0, max, "empty list");
    size_t cap = 0, count = 0;
    size_t *v = NULL;
    for (const char *s = spec;; s++) {
        size_t len = strcspn(s, ",");
        uint64_t a = 0, b = 0;
        const char *why = index_item(s, len, max, &a, &b);
        if (why) {
            free(v);
            return index_error(err, s, len, max, why);
        }
        size_t need = count + (size_t)(b - a + 1);
        if (need > 16 * max + 64) {
            free(v);
            return index_error(err, spec, strlen(spec), max, "too many entries");
        }
        if (need > cap) {
            size_t *nv = realloc(v, 2 * need * sizeof *v);
            if (!nv) {
                free(v);
                return modal_error_set(err, MODAL_ENOMEM, "out of memory for list '%s'", spec);
            }
            v = nv;
            cap = 2 * need;
        }
        for (uint64_t k = a; k <= b; k++)
            v[count++] = (size_t)k;
        s += len;
        if (!*s)
            break;
    }
    *idx = v;
    *n = count;
    return MODAL_OK;
}

/* The KEY of "KEY=VALUE" into key (a parameter name); *value after '='. */
static int vary_key(const char *arg, const char *form, char *key, const char **value,
                    modal_error *err)
{
    const char *eq = arg ? strchr(arg, '=') : NULL;
    char prefix[2 * MODAL_SWEEP_KEY_MAX + 120];
    if (!eq || eq == arg)
        return modal_error_set(err, MODAL_EINPUT, "--vary '%s': expected %s", arg ? arg : "",
                               form);
    if ((size_t)(eq - arg) >= MODAL_SWEEP_KEY_MAX)
        return modal_error_set(err, MODAL_EINPUT, "--vary '%s': parameter name too long", arg);
    snprintf(key, MODAL_SWEEP_KEY_MAX, "%.*s", (int)(eq - arg), arg);
    char now[MODAL_SWEEP_KEY_MAX];
    if (modal_param_renamed(key, now, sizeof now)) { /* rows under the new name */
        cli_warn("--vary '%.100s': %s is deprecated: it is now %s (the old name still works)",
                 arg, key, now);
        snprintf(key, MODAL_SWEEP_KEY_MAX, "%s", now);
    }
    if (modal_param_lookup(key, NULL) < 0) { /* the library names the nearest key */
        modal_sweep_axis ax;
        modal_sweep_axis_set(&ax, key, NULL, 0, err);
        snprintf(prefix, sizeof prefix, "--vary '%.100s': ", arg);
        cli_error_prefix(err, prefix);
        return MODAL_EINPUT;
    }
    *value = eq + 1;
    return MODAL_OK;
}

int cli_bounds_parse(const char *arg, char *key, double *lo, double *hi, modal_error *err)
{
    static const char form[] = "KEY=START:STOP, e.g. seat.stiffness=8000:40000";
    const char *v = NULL;
    int st = vary_key(arg, form, key, &v, err);
    if (st != MODAL_OK)
        return st;
    const char *colon = strchr(v, ':');
    char a[64];
    if (!colon || strchr(colon + 1, ':') || (size_t)(colon - v) >= sizeof a)
        return modal_error_set(err, MODAL_EINPUT, "--vary '%s': expected %s (the bounds of "
                               "the search)", arg, form);
    snprintf(a, sizeof a, "%.*s", (int)(colon - v), v);
    if (cli_value_number("--vary START", a, lo, err) != MODAL_OK ||
        cli_value_number("--vary STOP", colon + 1, hi, err) != MODAL_OK)
        return MODAL_EINPUT;
    if (!(*lo < *hi))
        return modal_error_set(err, MODAL_EINPUT, "--vary '%s': bounds %s: expected START < "
                               "STOP", arg, *lo > *hi ? "reversed" : "equal");
    return MODAL_OK;
}

int cli_axis_parse(const char *arg, modal_sweep_axis *ax, modal_error *err)
{
    memset(ax, 0, sizeof *ax);
    char key[MODAL_SWEEP_KEY_MAX], prefix[2 * MODAL_SWEEP_KEY_MAX + 120];
    const char *range = NULL;
    int kst = vary_key(arg, "KEY=RANGE, e.g. seat.stiffness=8000:30000:23", key, &range, err);
    if (kst != MODAL_OK)
        return kst;
    double *values = NULL;
    size_t n = 0;
    if (cli_range_parse(range, "start:stop:count", MODAL_SWEEP_MAXVALUES, &values, &n, err) !=
        MODAL_OK) {
        snprintf(prefix, sizeof prefix, "--vary %s: range '%.60s': ", key, range);
        cli_error_prefix(err, prefix);
        return err ? err->status : MODAL_EINPUT;
    }
    int st = modal_sweep_axis_set(ax, key, values, n, err);
    free(values);
    if (st != MODAL_OK) {
        snprintf(prefix, sizeof prefix, "--vary %s: ", key);
        cli_error_prefix(err, prefix);
        return st;
    }
    return MODAL_OK;
}

int cli_shard_parse(const char *spec, size_t *index, size_t *count, modal_error *err)
{
    const char *slash = spec ? strchr(spec, '/') : NULL;
    uint64_t i = 0, n = 0;
    char head[32];
    int ok = slash && (size_t)(slash - spec) < sizeof head;
    if (ok) {
        snprintf(head, sizeof head, "%.*s", (int)(slash - spec), spec);
        ok = modal_parse_uint(head, &i) == MODAL_NUMBER_OK &&
             modal_parse_uint(slash + 1, &n) == MODAL_NUMBER_OK;
    }
    if (!ok || n < 1 || n > MODAL_SWEEP_MAXVALUES || i < 1 || i > n)
        return modal_error_set(err, MODAL_EINPUT,
                               "--shard '%s': expected I/N with 1 <= I <= N (e.g. 2/4)",
                               spec ? spec : "");
    *index = (size_t)i;
    *count = (size_t)n;
    return MODAL_OK;
}
