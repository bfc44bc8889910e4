/* cmd_shapes.c - `modal shapes`: mode shapes per named DOF. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_json.h"
#include "cli_notes.h"
#include "cli_number.h"
#include "cli_range.h"
#include "cli_table.h"
#include "cmds.h"
#include "modal/noise.h"

const char cmd_shapes_usage[] =
    "usage: modal shapes params.ini [--modes LIST] [--format csv|json|text] [-o FILE]\n"
    "                   [--set K=V]...\n"
    "\n"
    "Undamped mode shapes, mass-normalised (Phi^T M Phi = I), one row per DOF.\n"
    "Each shape's sign is fixed so that its largest entry is positive.\n"
    "  --modes LIST  the modes to write, 1-based, sorted by frequency: numbers and\n"
    "                ranges A-B separated by commas, e.g. 1,3,5-8 (default all)\n"
    "CSV (the default format): header dof,mode1,mode3,... (the mode numbers, so the\n"
    "header does not change with the parameters), then a row f_undamped_hz with each\n"
    "mode's undamped frequency (Hz), then one row per DOF.  Shapes are displacement\n"
    "per modal coordinate: m/(kg^0.5 m) for translations, rad/(kg^0.5 m) for pitch\n"
    "and roll.\n";

typedef struct shapes_opts {
    const char *modes; /* --modes LIST, NULL for all */
} shapes_opts;

static int shapes_option(void *ctx, int argc, char **argv, int *i)
{
    static const char *const names[] = {"--modes"};
    shapes_opts *o = ctx;
    size_t k = 0;
    return cli_option_value(argc, argv, i, names, 1, &k, &o->modes);
}

/* The modes to write (0-based) into *list, *n: --modes LIST against the
 * model's modes, or all of them.  0 or an exit code. */
static int pick_modes(const shapes_opts *o, size_t nmodes, size_t **list, size_t *n)
{
    modal_error err;
    modal_error_clear(&err);
    if (!o->modes) {
        *list = malloc(nmodes * sizeof **list);
        if (!*list)
            return cli_fail(NULL, MODAL_ENOMEM);
        for (size_t k = 0; k < nmodes; k++)
            (*list)[k] = k + 1;
        *n = nmodes;
    } else if (cli_index_list_parse(o->modes, nmodes, list, n, &err) != MODAL_OK) {
        char prefix[160];
        snprintf(prefix, sizeof prefix, "--modes '%.60s' (the model has %zu modes): ", o->modes,
                 nmodes);
        cli_error_prefix(&err, prefix);
        return cli_fail(&err, err.status);
    }
    for (size_t j = 0; j < *n; j++)
        (*list)[j]--;
    return 0;
}

static int abs_gt(double a, double b)
{
    return (a < 0 ? -a : a) > (b < 0 ? -b : b);
}

/* Value of DOF i in mode k with the sign convention applied. */
static double shape(const modal_modes *md, size_t i, size_t k, const double *sign)
{
    double v = sign[k] * md->phi[i + md->n * k];
    return v == 0.0 ? 0.0 : v; /* an entry zeroed at the noise floor: 0, not -0 */
}

/* The noise floor (modal/noise.h): an entry of a shape below 1e-8 of the
 * largest entry of the mode (rotations through the body's arm) is written
 * as 0 (roll in a bounce mode of a car symmetric left to right). */
static void shapes_noise(const modal_model *m, modal_modes *md, const size_t *list, size_t nk,
                         cli_notes *nt)
{
    size_t n = md->n, hit = 0, first = 0;
    double arm = modal_noise_arm(m);
    for (size_t j = 0; j < nk; j++) {
        double *phi = md->phi + n * list[j], big[2] = {0, 0}, scale[2];
        for (size_t i = 0; i < n; i++)
            big[m->dofs[i].rotational] = fmax(big[m->dofs[i].rotational], fabs(phi[i]));
        modal_noise_scales(big[0], big[1], arm, &scale[0], &scale[1]);
        for (size_t i = 0; i < n; i++)
            if (modal_noise_below(phi[i], scale[m->dofs[i].rotational])) {
                if (phi[i] != 0.0 && !hit++)
                    first = i + n * list[j];
                phi[i] = 0.0;
            }
    }
    if (hit) {
        char what[160];
        snprintf(what, sizeof what, "%zu entries of the %zu shapes (the first: %s in mode %zu)",
                 hit, nk, m->dofs[first % n].name, first / n + 1);
        cli_notes_noise(nt, what, "the largest entry of the mode (a rotation times the body's "
                                  "arm)");
    }
}

static json_t *shape_json(const modal_modes *md, size_t k, const double *sign, double *buf)
{
    json_t *j = json_object();
    int bad = !j;
    bad |= cli_json_set_int(j, "mode", (long long)k + 1);
    bad |= cli_json_set_num(j, "f_undamped_hz", md->f_hz[k], NULL);
    bad |= cli_json_set_str(j, "group", modal_group_name(md->group[k]));
    for (size_t i = 0; i < md->n; i++)
        buf[i] = shape(md, i, k, sign);
    bad |= cli_json_set_nums(j, "shape", buf, md->n, 1, NULL);
    return cli_json_done(j, bad);
}

/* The shapes of modes list[0..nk) (0-based). */
static int write_json(FILE *f, const modal_model *m, const modal_modes *md, const size_t *list,
                      size_t nk, const double *sign, const cli_notes *nt)
{
    json_t *doc = cli_json_doc("shapes"), *dofs = json_array(), *modes = json_array();
    double *buf = malloc(md->n * sizeof *buf);
    int bad = !doc || !dofs || !modes || !buf;
    bad |= cli_json_unit(doc, "f_undamped_hz", "Hz");
    for (size_t i = 0; i < m->n; i++) {
        bad |= json_array_append_new(dofs, cli_json_string(m->dofs[i].name));
        bad |= cli_json_unit_of(doc, "shape", m->dofs[i].name,
                                m->dofs[i].rotational ? "rad/(kg^0.5 m)" : "m/(kg^0.5 m)");
    }
    bad |= cli_json_set_new(doc, "dofs", dofs);
    for (size_t j = 0; buf && j < nk; j++)
        bad |= json_array_append_new(modes, shape_json(md, list[j], sign, buf));
    bad |= cli_json_set_new(doc, "modes", modes);
    bad |= cli_notes_json(doc, nt);
    free(buf);
    return cli_json_emit(f, doc, bad);
}

static int write_csv(FILE *f, const modal_model *m, const modal_modes *md, const size_t *list,
                     size_t nk, const double *sign, const cli_notes *nt)
{
    cli_units u = {0};
    for (size_t j = 0; j < nk; j++)
        cli_units_add(&u, "m/(kg^0.5 m) (rad/(kg^0.5 m) for pitch and roll; Hz in the row "
                          "f_undamped_hz)", "mode%zu", list[j] + 1);
    if (cli_units_write(f, &u) != 0)
        return cli_fail(NULL, MODAL_ENOMEM);
    cli_notes_csv(f, nt);
    fputs("dof", f);
    for (size_t j = 0; j < nk; j++)
        fprintf(f, ",mode%zu", list[j] + 1);
    fputs("\nf_undamped_hz", f);
    for (size_t j = 0; j < nk; j++) {
        fputc(',', f);
        cli_put_g10(f, md->f_hz[list[j]]);
    }
    fputc('\n', f);
    for (size_t i = 0; i < m->n; i++) {
        fputs(m->dofs[i].name, f);
        for (size_t j = 0; j < nk; j++) {
            fputc(',', f);
            cli_put_g10(f, shape(md, i, list[j], sign));
        }
        fputc('\n', f);
    }
    return 0;
}

static int write_text(FILE *f, const modal_model *m, const modal_modes *md, const size_t *list,
                      size_t nk, const double *sign, const cli_notes *nt)
{
    cli_table t;
    cli_table_init(&t, nk + 1, "l");
    cli_table_cell(&t, "dof");
    for (size_t j = 0; j < nk; j++)
        cli_table_cell(&t, "mode%zu", list[j] + 1);
    cli_table_cell(&t, "f_n (Hz)");
    for (size_t j = 0; j < nk; j++)
        cli_table_cell(&t, "%.4f", md->f_hz[list[j]]);
    for (size_t i = 0; i < m->n; i++) {
        cli_table_cell(&t, "%s", m->dofs[i].name);
        for (size_t j = 0; j < nk; j++)
            cli_table_cell(&t, "%.6g", shape(md, i, list[j], sign));
    }
    fprintf(f, "modal shapes: mass-normalised (Phi^T M Phi = I): m/(kg^0.5 m), pitch and "
               "roll rad/(kg^0.5 m)\n");
    int rc = cli_table_print(f, &t, "") == 0 ? 0 : cli_fail(NULL, MODAL_ENOMEM);
    cli_table_free(&t);
    cli_notes_text(f, nt);
    return rc;
}

int cmd_shapes(int argc, char **argv)
{
    cli_common c;
    shapes_opts o = {0};
    modal_model *m = NULL;
    modal_modes *md = NULL;
    cli_output out = {0};
    double *sign = NULL;
    size_t *list = NULL, nk = 0;
    cli_notes notes = {0};
    int rc = cli_parse(&c, argc, argv, cmd_shapes_usage, NULL, shapes_option, &o);
    if (rc == 0)
        rc = cli_build_modes(&c, &m, &md, CLI_MODES_UNDAMPED);
    if (rc == 0)
        rc = pick_modes(&o, md->n, &list, &nk);
    if (rc != 0)
        goto cleanup;
    size_t n = md->n;
    sign = malloc(n * sizeof *sign);
    if (!sign) {
        rc = cli_fail(NULL, MODAL_ENOMEM);
        goto cleanup;
    }
    for (size_t k = 0; k < n; k++) {
        size_t big = 0;
        for (size_t i = 1; i < n; i++)
            if (abs_gt(md->phi[i + n * k], md->phi[big + n * k]))
                big = i;
        sign[k] = md->phi[big + n * k] < 0 ? -1.0 : 1.0;
    }
    shapes_noise(m, md, list, nk, &notes);
    if ((rc = cli_output_open(&out, c.opts.output)) != 0)
        goto cleanup;
    if (c.opts.format == CLI_JSON)
        rc = write_json(out.f, m, md, list, nk, sign, &notes);
    else if (c.opts.format == CLI_TEXT && cli_opts_given(&c.opts, CLI_OPT_FORMAT))
        rc = write_text(out.f, m, md, list, nk, sign, &notes);
    else
        rc = write_csv(out.f, m, md, list, nk, sign, &notes);
    if (rc == 0)
        rc = cli_output_commit(&out);
    else
        cli_output_abort(&out);
cleanup:
    cli_notes_free(&notes);
    free(list);
    free(sign);
    modal_modes_destroy(md);
    modal_model_destroy(m);
    cli_common_free(&c);
    return rc;
}
