/* sweep_json.c - the JSON of evaluated options (contract in sweep_json.h). */
#include "sweep_json.h"

#include <string.h>

/* Why a criterion has no value (the sweep's NaN). */
static const char *no_value(const modal_sweep_result *r, int c)
{
    const char *n = modal_sweep_criterion_name(c);
    size_t len = strlen(n);
    if (strncmp(n, "f_", 2) == 0)
        return "the model has no mode of this group";
    if (r->aw_unresolved && len > 3 && strstr(n, "_aw"))
        return "a mode inside the band is not resolved by the grid (see the warning)";
    if (strncmp(n, "head", 4) == 0 && n[4] >= '1' && n[4] <= '9')
        return "this seat has no occupant";
    if (strncmp(n, "seat", 4) == 0 && n[4] >= '1' && n[4] <= '9')
        return "this seat has no occupant";
    if (strncmp(n, "wheel", 5) == 0)
        return "no static tyre load (a free body)";
    return "no occupied seat";
}

static int col_id(const int *cols, size_t c)
{
    return cols ? cols[c] : (int)c;
}

int sweep_json_criteria(json_t *obj, const modal_sweep_result *r, const int *cols, size_t ncols)
{
    int bad = 0;
    for (size_t c = 0; c < ncols; c++) {
        int id = col_id(cols, c);
        bad |= cli_json_set_num(obj, modal_sweep_criterion_name(id),
                                modal_sweep_criterion_value(r, id), no_value(r, id));
    }
    return bad;
}

const char *sweep_key_unit(const char *key)
{
    const modal_param_def *d = modal_param_def_get(modal_param_lookup(key, NULL));
    return d && d->unit[0] ? d->unit : "1";
}

int sweep_csv_units(FILE *f, const char *const *keys, size_t nkeys, const int *cols,
                    size_t ncols)
{
    cli_units u = {0};
    for (size_t a = 0; a < nkeys; a++)
        cli_units_add(&u, sweep_key_unit(keys[a]), "%s", keys[a]);
    for (size_t c = 0; c < ncols; c++)
        cli_units_add(&u, modal_sweep_criterion_unit(col_id(cols, c)), "%s",
                      modal_sweep_criterion_name(col_id(cols, c)));
    return cli_units_write(f, &u);
}

int sweep_json_units(json_t *doc, const int *cols, size_t ncols)
{
    static const char *const units[][2] = {{"gd0_m3", "m^3"}, {"waviness", "1"},
                                           {"speed", "m/s"}};
    int bad = cli_json_units(doc, units, sizeof units / sizeof units[0]);
    for (size_t c = 0; c < ncols; c++)
        bad |= cli_json_unit(doc, modal_sweep_criterion_name(col_id(cols, c)),
                             modal_sweep_criterion_unit(col_id(cols, c)));
    return bad;
}
