/* cmd_modes.c - `modal modes`: every mode, sorted by frequency, with the body,
 * seat and head modes picked out above the table. */
#include <math.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"
#include "cli_json.h"
#include "cli_notes.h"
#include "cli_number.h"
#include "modal/noise.h"
#include "cmds.h"

const char cmd_modes_usage[] =
    "usage: modal [modes] params.ini [--format text|csv|json] [--energy] [-o FILE] [--set K=V]...\n"
    "\n"
    "Undamped modes (K phi = w^2 M phi, mass-normalised) and damped modes of the\n"
    "state matrix, each matched to its undamped mode.  `group` is the DOF group\n"
    "holding the largest share of the mode's kinetic energy (summed over\n"
    "repeated-frequency clusters, so it does not depend on the eigenbasis).\n"
    "\n"
    "Three frequencies of a mode, and its damping ratio:\n"
    "  f_undamped_hz  f_n = w/2pi of the undamped problem K phi = w^2 M phi: the\n"
    "                 natural frequency of the car without its dampers\n"
    "  wn_hz          |lambda|/2pi of the damped eigenvalue lambda matched to the\n"
    "                 mode: the natural frequency of the damped mode (what\n"
    "                 MATLAB/Octave `damp` calls Wn)\n"
    "  f_damped_hz    f_d = Im(lambda)/2pi = wn sqrt(1 - zeta^2): the frequency at\n"
    "                 which the free motion oscillates\n"
    "  damping_ratio  zeta = -Re(lambda)/|lambda|\n"
    "The damping here is not proportional to M or K, so a damped mode is not the\n"
    "undamped shape slowed down: wn differs from f_n, and f_d may exceed f_n; this\n"
    "is physics, not an error.  Overdamped modes (two real eigenvalues -s1, -s2)\n"
    "have no f_d: they are reported with their two decay rates, wn = sqrt(s1 s2)/2pi\n"
    "and the equivalent zeta = (s1 + s2)/(2 sqrt(s1 s2)) >= 1 (the roots of\n"
    "s^2 + 2 zeta wn s + wn^2).\n"
    "\n"
    "  --energy   CSV/JSON/text: add the energy share of every group\n"
    "CSV header: mode,f_undamped_hz,f_damped_hz,wn_hz,damping_ratio,group,energy_share\n"
    "(f_damped_hz is empty for overdamped and rigid-body modes, wn_hz and\n"
    "damping_ratio for rigid-body modes).\n";

typedef struct modes_opts {
    int energy;
} modes_opts;

static int modes_option(void *ctx, int argc, char **argv, int *i)
{
    (void)argc;
    modes_opts *o = ctx;
    if (strcmp(argv[*i], "--energy") == 0) {
        o->energy = 1;
        (*i)++;
        return 1;
    }
    return 0;
}

static double share(const modal_modes *md, size_t k)
{
    return md->energy[k * MODAL_NGROUPS + (size_t)md->group[k]];
}

/* The two largest groups of a mode, "head 62% + back 20%". */
static void describe(const modal_modes *md, size_t k, char *buf, size_t size)
{
    const double *e = md->energy + k * MODAL_NGROUPS;
    int a = md->group[k], b = -1;
    for (int g = 0; g < MODAL_NGROUPS; g++)
        if (g != a && (b < 0 || e[g] > e[b]))
            b = g;
    if (b >= 0 && e[b] >= 0.05)
        snprintf(buf, size, "%s %.0f%% + %s %.0f%%", modal_group_name(a), 100 * e[a],
                 modal_group_name(b), 100 * e[b]);
    else
        snprintf(buf, size, "%s %.0f%%", modal_group_name(a), 100 * e[a]);
}

/* Fixed-width "wn  f_d  zeta  decay rates" columns of one mode. */
static void damped_text(const modal_modes *md, size_t k, char *buf, size_t size)
{
    char rates[40] = "";
    if (md->f_hz[k] == 0.0) {
        snprintf(buf, size, "%10s %10s %8s %-20s", "-", "rigid", "-", "");
        return;
    }
    if (md->overdamped[k]) {
        snprintf(rates, sizeof rates, "%.3g, %.3g", md->decay[2 * k], md->decay[2 * k + 1]);
        snprintf(buf, size, "%10.4f %10s %8.3f %-20s", md->wn_hz[k], "overdamped", md->zeta[k],
                 rates);
    } else {
        snprintf(buf, size, "%10.4f %10.4f %8.4f %-20s", md->wn_hz[k], md->f_damped_hz[k],
                 md->zeta[k], rates);
    }
}

static void summary_line(FILE *f, const modal_modes *md, const char *label, int group)
{
    int k = modal_modes_first_of_group(md, group);
    if (k < 0)
        return;
    char d[96];
    damped_text(md, (size_t)k, d, sizeof d);
    for (size_t e = strlen(d); e > 0 && d[e - 1] == ' '; e--)
        d[e - 1] = '\0';
    fprintf(f, "  %-16s %4d %10.4f %s\n", label, k + 1, md->f_hz[k], d);
}

static void write_text(FILE *f, const modal_model *m, const modal_modes *md, const char *src,
                       int energy)
{
    fprintf(f, "modal: %s: %zu DOF, %zu modes", src, m->n, md->n);
    if (md->nrigid)
        fprintf(f, " (%d rigid-body)", md->nrigid);
    fprintf(f, "\n\nbody, seat and head modes (lowest mode of each group):\n");
    fprintf(f, "  %-16s %4s %10s %10s %10s %8s %s\n", "", "mode", "f_n (Hz)", "wn (Hz)",
            "f_d (Hz)", "zeta", "decay rates (1/s)");
    static const struct { const char *label; int group; } picks[] = {
        {"body bounce", MODAL_G_BOUNCE}, {"body pitch", MODAL_G_PITCH}, {"body roll", MODAL_G_ROLL},
        {"front wheel hop", MODAL_G_FRONT_WHEEL}, {"rear wheel hop", MODAL_G_REAR_WHEEL},
        {"seat", MODAL_G_SEAT}, {"occupant pelvis", MODAL_G_PELVIS}, {"occupant head", MODAL_G_HEAD}};
    for (size_t i = 0; i < sizeof picks / sizeof picks[0]; i++)
        summary_line(f, md, picks[i].label, picks[i].group);
    fprintf(f, "\nall modes:\n%4s %10s %10s %10s %8s %-20s %s\n", "mode", "f_n (Hz)", "wn (Hz)",
            "f_d (Hz)", "zeta", "decay rates (1/s)", "kinetic energy share");
    for (size_t k = 0; k < md->n; k++) {
        char d[96], e[96];
        damped_text(md, k, d, sizeof d);
        describe(md, k, e, sizeof e);
        fprintf(f, "%4zu %10.4f %s %s\n", k + 1, md->f_hz[k], d, e);
        if (!energy)
            continue;
        for (int g = 0; g < MODAL_NGROUPS; g++)
            if (md->energy[k * MODAL_NGROUPS + (size_t)g] >= 0.005)
                fprintf(f, "%67s %-16s %6.2f%%\n", "", modal_group_name(g),
                        100 * md->energy[k * MODAL_NGROUPS + (size_t)g]);
    }
}

/* The noise floor (modal/noise.h) of the energy shares, whose scale is 1
 * (a mode's shares sum to 1): those below 1e-8 are written as 0. */
static void energy_noise(modal_modes *md, cli_notes *nt)
{
    size_t n = md->n * MODAL_NGROUPS, hit = 0;
    unsigned char *below = malloc(n ? n : 1);
    hit = modal_noise_floor(md->energy, n, 1, 1.0, below);
    for (size_t i = 0; below && i < n; i++)
        if (below[i])
            md->energy[i] = 0.0;
    if (hit && below) {
        char what[96];
        snprintf(what, sizeof what, "%zu energy shares (of %zu modes x %d groups)", hit, md->n,
                 MODAL_NGROUPS);
        cli_notes_noise(nt, what, "1, the sum of a mode's shares");
    }
    free(below);
}

static int write_csv(FILE *f, const modal_modes *md, int energy, const cli_notes *nt)
{
    static const char *const cols[][2] = {{"f_undamped_hz", "Hz"}, {"f_damped_hz", "Hz"},
                                          {"wn_hz", "Hz"}, {"damping_ratio", "1"},
                                          {"energy_share", "1"}};
    cli_units u = {0};
    for (size_t k = 0; k < sizeof cols / sizeof cols[0]; k++)
        cli_units_add(&u, cols[k][1], "%s", cols[k][0]);
    for (int g = 0; energy && g < MODAL_NGROUPS; g++)
        cli_units_add(&u, "1", "e_%s", modal_group_name(g));
    if (cli_units_write(f, &u) != 0)
        return cli_fail(NULL, MODAL_ENOMEM);
    if (energy)
        cli_notes_csv(f, nt);
    fprintf(f, "mode,f_undamped_hz,f_damped_hz,wn_hz,damping_ratio,group,energy_share");
    if (energy)
        for (int g = 0; g < MODAL_NGROUPS; g++)
            fprintf(f, ",e_%s", modal_group_name(g));
    fputc('\n', f);
    for (size_t k = 0; k < md->n; k++) {
        fprintf(f, "%zu,", k + 1);
        cli_put_g10(f, md->f_hz[k]);
        fputc(',', f);
        if (!isnan(md->f_damped_hz[k]))
            cli_put_g10(f, md->f_damped_hz[k]);
        fputc(',', f);
        if (!isnan(md->wn_hz[k]))
            cli_put_g10(f, md->wn_hz[k]);
        fputc(',', f);
        if (!isnan(md->zeta[k]))
            cli_put_g10(f, md->zeta[k]);
        fprintf(f, ",%s,%.6f", modal_group_name(md->group[k]), share(md, k));
        if (energy)
            for (int g = 0; g < MODAL_NGROUPS; g++)
                fprintf(f, ",%.6f", md->energy[k * MODAL_NGROUPS + (size_t)g]);
        fputc('\n', f);
    }
    return 0;
}

/* Why a mode has no damped frequency or damping ratio. */
static const char *no_damped_reason(const modal_modes *md, size_t k)
{
    if (md->f_hz[k] == 0.0)
        return "rigid-body mode (0 Hz): no oscillation";
    if (md->overdamped[k])
        return "overdamped mode: two real eigenvalues (see decay_rates), no damped frequency";
    return "no damped eigenvalue matched to this mode";
}

static json_t *mode_json(const modal_modes *md, size_t k)
{
    json_t *o = json_object(), *e = json_object();
    if (!o || !e) {
        json_decref(o);
        json_decref(e);
        return NULL;
    }
    const char *why = no_damped_reason(md, k);
    int bad = cli_json_set_int(o, "mode", (long long)k + 1);
    bad |= cli_json_set_num(o, "f_undamped_hz", md->f_hz[k], NULL);
    bad |= cli_json_set_num(o, "f_damped_hz", md->f_damped_hz[k], why);
    bad |= cli_json_set_num(o, "wn_hz", md->wn_hz[k], "rigid-body mode (0 Hz): no oscillation");
    bad |= cli_json_set_num(o, "damping_ratio", md->zeta[k], why);
    bad |= cli_json_set_bool(o, "overdamped", md->overdamped[k]);
    bad |= cli_json_set_nums(o, "decay_rates", md->decay + 2 * k, md->overdamped[k] ? 2 : 0, 1,
                             NULL);
    bad |= cli_json_set_str(o, "group", modal_group_name(md->group[k]));
    bad |= cli_json_set_num(o, "energy_share", share(md, k), NULL);
    for (int g = 0; g < MODAL_NGROUPS; g++)
        bad |= cli_json_set_num(e, modal_group_name(g), md->energy[k * MODAL_NGROUPS + (size_t)g],
                                NULL);
    bad |= cli_json_set_new(o, "energy", e);
    return cli_json_done(o, bad);
}

static int write_json(FILE *f, const modal_model *m, const modal_modes *md, const char *src,
                      const cli_notes *nt)
{
    json_t *doc = cli_json_doc("modes"), *list = json_array();
    int bad = !doc || !list;
    if (!bad) {
        static const char *const units[][2] = {
            {"f_undamped_hz", "Hz"}, {"f_damped_hz", "Hz"}, {"wn_hz", "Hz"}, {"damping_ratio", "1"},
            {"decay_rates", "1/s"}, {"energy_share", "1"}, {"energy", "1"}};
        bad |= cli_json_units(doc, units, sizeof units / sizeof units[0]);
        bad |= cli_json_set_str(doc, "source", src);
        bad |= cli_json_set_int(doc, "ndof", (long long)m->n);
        bad |= cli_json_set_int(doc, "nrigid", md->nrigid);
        for (size_t k = 0; k < md->n; k++)
            bad |= json_array_append_new(list, mode_json(md, k));
        bad |= cli_json_set_new(doc, "modes", list);
        list = NULL;
    }
    json_decref(list);
    bad |= cli_notes_json(doc, nt);
    return cli_json_emit(f, doc, bad);
}

int cmd_modes(int argc, char **argv)
{
    cli_common c;
    modes_opts o = {0};
    modal_model *m = NULL;
    modal_modes *md = NULL;
    cli_output out = {0};
    cli_notes notes = {0};
    int rc = cli_parse(&c, argc, argv, cmd_modes_usage, NULL, modes_option, &o);
    if (rc == 0)
        rc = cli_build_modes(&c, &m, &md, CLI_MODES_REPORT);
    if (rc == 0) {
        energy_noise(md, &notes);
        rc = cli_output_open(&out, c.opts.output);
    }
    if (rc == 0) {
        if (c.opts.format == CLI_CSV)
            rc = write_csv(out.f, md, o.energy, &notes);
        else if (c.opts.format == CLI_JSON)
            rc = write_json(out.f, m, md, modal_params_source(c.params), &notes);
        else
            write_text(out.f, m, md, modal_params_source(c.params), o.energy);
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
