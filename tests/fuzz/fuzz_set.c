/* fuzz_set.c - the --set assignment syntax and parameter names, one per
 * input line: modal_params_assign, modal_param_lookup, modal_param_suggest.
 * An accepted assignment can be read back under its name; every refusal
 * says why; a suggestion, where there is one (a near miss), is a valid name. */
#include "fuzz_util.h"
#include "modal/params.h"

static void check_name(const char *name)
{
    int inst = -1;
    int id = modal_param_lookup(name, &inst);
    if (id >= 0) {
        FUZZ_CHECK(id < MODAL_NPARAMS && inst >= 0 && inst <= MODAL_NSEATS, "'%s': id %d, "
                   "instance %d", name, id, inst);
        FUZZ_CHECK(inst == 0 || modal_param_def_get(id)->scope != MODAL_SCOPE_GLOBAL,
                   "'%s': an instance of a global parameter", name);
    }
    const char *s = modal_param_suggest(name);
    FUZZ_CHECK(!s || modal_param_lookup(s, NULL) >= 0, "'%s': suggestion '%s' is no name", name,
               s);
}

static void check_assign(modal_params *p, const char *line)
{
    modal_error err;
    modal_error_clear(&err);
    int st = modal_params_assign(p, line, &err);
    FUZZ_CHECK(st == MODAL_OK || (st == MODAL_EINPUT && err.msg[0]), "'%s': status %d, '%s'",
               line, st, err.msg);
    const char *eq = strchr(line, '=');
    if (st != MODAL_OK || !eq)
        return;
    char name[128];
    FUZZ_CHECK((size_t)(eq - line) < sizeof name, "'%s' accepted with a long name", line);
    memcpy(name, line, (size_t)(eq - line));
    name[eq - line] = '\0';
    double v = NAN;
    FUZZ_CHECK(modal_params_get(p, name, &v, &err) == MODAL_OK, "'%s' set, but '%s' is "
               "unknown: %s", line, name, err.msg);
    FUZZ_CHECK(isfinite(v), "'%s' gives %g", line, v);
    int st2 = modal_params_validate(p, &err);
    FUZZ_CHECK(st2 == MODAL_OK || err.msg[0], "validation %d without a message", st2);
    if (st2 == MODAL_OK) { /* an accepted value sets back to itself */
        FUZZ_CHECK(modal_params_set(p, name, v, &err) == MODAL_OK, "'%s' = %.17g refused on "
                   "the way back: %s", name, v, err.msg);
    }
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    char *text = fuzz_text(data, size);
    modal_params *p = modal_params_create();
    FUZZ_CHECK(text && p, "out of memory");
    char *save = NULL;
    for (char *line = strtok_r(text, "\n", &save); line; line = strtok_r(NULL, "\n", &save)) {
        check_name(line);
        check_assign(p, line);
    }
    modal_params_destroy(p);
    free(text);
    return 0;
}
