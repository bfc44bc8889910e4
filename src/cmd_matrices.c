/* cmd_matrices.c - `modal matrices`: M, C, K, K_t, C_t for other tools. */
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>

#include "cli.h"
#include "cmds.h"
#include "cli_json.h"
#include "modal/sim.h"

const char cmd_matrices_usage[] =
    "usage: modal matrices params.ini [--format mm|csv] (-o DIR | --matrix NAME [-o FILE])\n"
    "                     [--state-space [--outputs LIST]] [--set K=V]...\n"
    "\n"
    "Write the linearised model matrices of M q'' + C q' + K q = Kt u + Ct u'\n"
    "(q from static equilibrium; u the four tyre road inputs, road1..road4).\n"
    "  --format mm    Matrix Market (default): coordinate real, symmetric for\n"
    "                 M, C, K (lower triangle), general for the others; 1-based\n"
    "                 indices in the order of the names files\n"
    "  --format csv   dense CSV with a header row of column names (the unit of\n"
    "                 the entries on a '# units:' line above it); the first\n"
    "                 column names the row\n"
    "  -o DIR         write every matrix (.mtx or .csv) and the names files into DIR:\n"
    "                 M, C, K, Kt, Ct and dofs.csv\n"
    "  --matrix NAME  write one matrix to stdout (or -o FILE): M, C, K, Kt, Ct, or\n"
    "                 with --state-space A, B, C, D, E\n"
    "  --state-space  instead, the first-order model for ss/lsim:\n"
    "                   z' = A z + B u,   y = C z + D u   (+ E u', see below)\n"
    "                 z = [q; w] (78 states with four occupants): q the DOF\n"
    "                 displacements, then w = q' - M^-1 Ct u, which keeps the tyre\n"
    "                 dampers' u' out of the state equation (the wheel velocity\n"
    "                 jumps at a road step as it should); u = road1..road4, the\n"
    "                 road height under each tyre (the rear ones see the road\n"
    "                 (d1+d2)/v later: delay those inputs yourself); y = for each\n"
    "                 output its displacement x, velocity v and acceleration a\n"
    "                 (m, m/s, m/s^2; rad for pitch and roll), the columns of\n"
    "                 `modal step`.  E is zero but on the acceleration of a wheel:\n"
    "                 there C z + D u is q'' less the tyre damper's c_t/m u'.\n"
    "                 Files: A, B, C, D, E and states.csv, inputs.csv, outputs.csv\n"
    "  --outputs LIST with --state-space: the outputs (DOF names, seatN, headN; default\n"
    "                 seat1..4, head1..4, body_bounce, pitch, roll)\n";

typedef struct matrices_opts {
    int csv;
    int state_space;
    const char *one;
} matrices_opts;

static int matrices_option(void *ctx, int argc, char **argv, int *i)
{
    static const char *const names[] = {"--format", "--matrix"};
    matrices_opts *o = ctx;
    if (strcmp(argv[*i], "--state-space") == 0) {
        o->state_space = 1;
        (*i)++;
        return 1;
    }
    size_t k = 0;
    const char *v = NULL;
    int rc = cli_option_value(argc, argv, i, names, 2, &k, &v);
    if (rc <= 0)
        return rc;
    if (k == 1)
        o->one = v;
    else if (strcmp(v, "mm") == 0 || strcmp(v, "csv") == 0)
        o->csv = strcmp(v, "csv") == 0;
    else
        return cli_usage_error("--format '%s': expected mm or csv", v), -2;
    return 1;
}

/* One matrix to write: column-major rows x cols, with its row and column
 * names (for CSV) and whether it is symmetric (Matrix Market). */
typedef struct matrix {
    const char *name;
    const double *a;
    size_t rows, cols;
    int sym;
    const char *corner;            /* CSV name of the first column */
    const char *const *rownames, *const *colnames;
    const char *what;              /* Matrix Market comment */
    const char *unit;              /* of the entries: the CSV's units line */
} matrix;

static void write_mm(FILE *f, const matrix *x)
{
    size_t nnz = 0;
    for (size_t j = 0; j < x->cols; j++)
        for (size_t i = x->sym ? j : 0; i < x->rows; i++)
            nnz += x->a[i + x->rows * j] != 0.0;
    fprintf(f, "%%%%MatrixMarket matrix coordinate real %s\n", x->sym ? "symmetric" : "general");
    fprintf(f, "%% modal: %s %s\n%zu %zu %zu\n", x->name, x->what, x->rows, x->cols, nnz);
    for (size_t j = 0; j < x->cols; j++)
        for (size_t i = x->sym ? j : 0; i < x->rows; i++)
            if (x->a[i + x->rows * j] != 0.0)
                fprintf(f, "%zu %zu %.17g\n", i + 1, j + 1, x->a[i + x->rows * j]);
}

static void write_csv(FILE *f, const matrix *x)
{
    cli_units u = {0};
    cli_units_add(&u, x->unit, "%s", x->name);
    cli_units_write(f, &u);
    fputs(x->corner, f);
    for (size_t j = 0; j < x->cols; j++)
        fprintf(f, ",%s", x->colnames[j]);
    fputc('\n', f);
    for (size_t i = 0; i < x->rows; i++) {
        fputs(x->rownames[i], f);
        for (size_t j = 0; j < x->cols; j++)
            fprintf(f, ",%.17g", x->a[i + x->rows * j]);
        fputc('\n', f);
    }
}

static int write_matrix(const matrix *x, int csv, const char *path)
{
    cli_output out;
    int rc = cli_output_open(&out, path);
    if (rc != 0)
        return rc;
    if (csv)
        write_csv(out.f, x);
    else
        write_mm(out.f, x);
    return cli_output_commit(&out);
}

/* Every name list the matrices need, in one block. */
typedef struct names {
    const char **dof, **road, **state, **output;
    char *buf;
} names;

static void names_free(names *nm)
{
    free(nm->dof);
    free(nm->road);
    free(nm->state);
    free(nm->output);
    free(nm->buf);
}

/* dof: the model's DOF names; road: road1..4; state: <dof>_q, <dof>_w;
 * output: <name>_x, _v, _a of the outputs. */
static int names_make(names *nm, const modal_model *m, const char *const *out, size_t nout)
{
    size_t n = m->n, len = 16 * (MODAL_NROAD + 2 * n + 3 * nout);
    for (size_t i = 0; i < nout; i++)
        len += 3 * strlen(out[i]);
    for (size_t i = 0; i < n; i++)
        len += 2 * strlen(m->dofs[i].name);
    nm->dof = malloc((n ? n : 1) * sizeof *nm->dof);
    nm->road = malloc(MODAL_NROAD * sizeof *nm->road);
    nm->state = malloc(2 * (n ? n : 1) * sizeof *nm->state);
    nm->output = malloc(3 * (nout ? nout : 1) * sizeof *nm->output);
    char *p = nm->buf = malloc(len);
    if (!nm->dof || !nm->road || !nm->state || !nm->output || !p)
        return cli_fail(NULL, MODAL_ENOMEM);
    for (size_t i = 0; i < n; i++)
        nm->dof[i] = m->dofs[i].name;
    for (size_t r = 0; r < MODAL_NROAD; r++, p += strlen(p) + 1)
        nm->road[r] = p, sprintf(p, "road%zu", r + 1);
    for (size_t k = 0; k < 2 * n; k++, p += strlen(p) + 1)
        nm->state[k] = p, sprintf(p, "%s_%s", m->dofs[k % n].name, k < n ? "q" : "w");
    static const char q[3] = {'x', 'v', 'a'};
    for (size_t k = 0; k < 3 * nout; k++, p += strlen(p) + 1)
        nm->output[k] = p, sprintf(p, "%s_%c", out[k / 3], q[k % 3]);
    return 0;
}

/* ---- M, C, K, Kt, Ct ---- */

static int model_matrix(const modal_model *m, const names *nm, const char *name, matrix *x)
{
    static const char *const all[] = {"M", "C", "K", "Kt", "Ct"};
    /* rows are forces (moments for pitch and roll), columns displacements
     * (rotations) of the DOFs, or the road heights */
    static const char *const unit[] = {
        "kg (kg m^2 for pitch and roll)",
        "N s/m (N m s/rad for pitch and roll rows and columns, N s/rad or N m s/m across)",
        "N/m (N m/rad for pitch and roll rows and columns, N/rad or N m/m across)",
        "N/m (N m/m for pitch and roll rows)", "N s/m (N m s/m for pitch and roll rows)"};
    const double *a[] = {m->M, m->C, m->K, m->Kt, m->Ct};
    for (size_t k = 0; k < 5; k++)
        if (strcmp(name, all[k]) == 0) {
            *x = (matrix){all[k], a[k], m->n, k < 3 ? m->n : MODAL_NROAD, k < 3, "dof",
                          nm->dof, k < 3 ? nm->dof : nm->road,
                          "of the linearised model; rows/columns in the order of dofs.csv",
                          unit[k]};
            return 0;
        }
    return cli_usage_error("--matrix '%s': expected M, C, K, Kt or Ct", name);
}

static int write_dofs(const modal_model *m, const char *dir)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/dofs.csv", dir);
    cli_output out;
    int rc = cli_output_open(&out, path);
    if (rc != 0)
        return rc;
    cli_units u = {0};
    cli_units_add(&u, "kg (kg m^2 for pitch and roll)", "mass");
    cli_units_write(out.f, &u);
    fprintf(out.f, "index,dof,group,unit,mass\n");
    for (size_t i = 0; i < m->n; i++)
        fprintf(out.f, "%zu,%s,%s,%s,%.17g\n", i + 1, m->dofs[i].name,
                modal_group_name(m->dofs[i].group), m->dofs[i].rotational ? "rad" : "m",
                m->dofs[i].mass);
    return cli_output_commit(&out);
}

static int make_dir(const char *dir)
{
    if (mkdir(dir, 0777) != 0) {
        struct stat st;
        if (stat(dir, &st) != 0 || !S_ISDIR(st.st_mode))
            return cli_usage_error("-o '%s': cannot create the output directory", dir);
    }
    return 0;
}

/* The matrices x[0..nx) into DIR/<name>.mtx or .csv. */
static int write_set(const matrix *x, size_t nx, int csv, const char *dir)
{
    int rc = 0;
    for (size_t k = 0; rc == 0 && k < nx; k++) {
        char path[4096];
        snprintf(path, sizeof path, "%s/%s.%s", dir, x[k].name, csv ? "csv" : "mtx");
        rc = write_matrix(&x[k], csv, path);
    }
    return rc;
}

static int model_matrices(const modal_model *m, const matrices_opts *o, const char *output)
{
    static const char *const all[] = {"M", "C", "K", "Kt", "Ct"};
    names nm = {0};
    matrix x[5];
    int rc = names_make(&nm, m, NULL, 0);
    for (size_t k = 0; rc == 0 && k < (o->one ? 1 : 5); k++)
        rc = model_matrix(m, &nm, o->one ? o->one : all[k], &x[k]);
    if (rc == 0 && o->one)
        rc = write_matrix(&x[0], o->csv, output);
    else if (rc == 0 && (rc = make_dir(output)) == 0 && (rc = write_dofs(m, output)) == 0)
        rc = write_set(x, 5, o->csv, output);
    names_free(&nm);
    return rc;
}

/* ---- the state-space model ---- */

/* The outputs: --outputs LIST (DOF names, seatN, headN) or the named ones. */
static int ss_outputs(const modal_model *m, const char *list, int *dof, const char **name,
                      size_t cap, size_t *n, char **copy)
{
    *n = 0;
    if (!list) {
        *n = modal_model_named_outputs(m, dof, name, cap);
        return 0;
    }
    if (!(*copy = strdup(list)))
        return cli_fail(NULL, MODAL_ENOMEM);
    char *save = NULL;
    for (char *t = strtok_r(*copy, ",", &save); t; t = strtok_r(NULL, ",", &save)) {
        int d = modal_model_output_index(m, t);
        if (d < 0 || *n >= cap)
            return cli_usage_error("--outputs: unknown output '%s' (DOF names, seatN, headN)", t);
        dof[*n] = d;
        name[(*n)++] = t;
    }
    if (*n == 0 || list[strlen(list) - 1] == ',' || list[0] == ',' || strstr(list, ",,"))
        return cli_usage_error("--outputs '%s': an empty entry", list);
    return 0;
}

static int write_names_file(const char *dir, const char *file, const char *header,
                            const char *const *lines, size_t n)
{
    char path[4096];
    snprintf(path, sizeof path, "%s/%s", dir, file);
    cli_output out;
    int rc = cli_output_open(&out, path);
    if (rc != 0)
        return rc;
    fprintf(out.f, "%s\n", header);
    for (size_t i = 0; i < n; i++)
        fprintf(out.f, "%zu,%s\n", i + 1, lines[i]);
    return cli_output_commit(&out);
}

/* states.csv, inputs.csv, outputs.csv: index, name, and what it is. */
static int ss_names(const modal_model *m, const names *nm, const int *dof, size_t nout,
                    const double *E, const char *dir)
{
    size_t n = m->n, ny = 3 * nout, len = 0;
    for (size_t k = 0; k < 2 * n; k++)
        len += strlen(nm->state[k]) + 64;
    for (size_t k = 0; k < ny; k++)
        len += strlen(nm->output[k]) + 64;
    len += 64 * MODAL_NROAD;
    char *buf = malloc(len), *p = buf;
    const char **line = malloc((2 * n + ny + MODAL_NROAD) * sizeof *line);
    if (!buf || !line) {
        free(buf);
        free(line);
        return cli_fail(NULL, MODAL_ENOMEM);
    }
    static const char *const qty[3] = {"displacement", "velocity", "acceleration"};
    for (size_t k = 0; k < 2 * n; k++, p += strlen(p) + 1) {
        const modal_dof *d = &m->dofs[k % n];
        line[k] = p;
        sprintf(p, "%s,%s,%s,%s", nm->state[k], d->name, k < n ? "q" : "w",
                cli_unit_motion(d->rotational, k < n ? 0 : 1, 0));
    }
    const char **in = line + 2 * n, **outl = in + MODAL_NROAD;
    for (size_t r = 0; r < MODAL_NROAD; r++, p += strlen(p) + 1) {
        in[r] = p;
        sprintf(p, "%s,wheel%zu,%s,m", nm->road[r], r + 1,
                m->road_offset[r] > 0.0 ? "rear" : "front");
    }
    for (size_t k = 0; k < ny; k++, p += strlen(p) + 1) {
        const modal_dof *d = &m->dofs[dof[k / 3]];
        int ut = 0;
        for (size_t r = 0; r < MODAL_NROAD; r++)
            ut |= E[r * ny + k] != 0.0;
        outl[k] = p;
        sprintf(p, "%s,%s,%s,%s,%d", nm->output[k], d->name, qty[k % 3],
                cli_unit_motion(d->rotational, (int)(k % 3), 0), ut);
    }
    int rc = write_names_file(dir, "states.csv", "index,state,dof,kind,unit", line, 2 * n);
    if (rc == 0)
        rc = write_names_file(dir, "inputs.csv", "index,input,tyre,axle,unit", in, MODAL_NROAD);
    if (rc == 0)
        rc = write_names_file(dir, "outputs.csv", "index,output,dof,quantity,unit,road_rate_term",
                              outl, ny);
    free(buf);
    free(line);
    return rc;
}

static int state_space(const modal_model *m, const matrices_opts *o, const cli_opts *co)
{
    int dof[4 * 39 + 16];
    const char *oname[sizeof dof / sizeof dof[0]];
    size_t nout = 0, ns = 2 * m->n;
    char *copy = NULL;
    names nm = {0};
    modal_sim *s = NULL;
    double *A = NULL;
    modal_error err;
    modal_error_clear(&err);
    int rc = ss_outputs(m, co->outputs, dof, oname, sizeof dof / sizeof dof[0], &nout, &copy);
    if (rc != 0)
        goto cleanup;
    size_t ny = 3 * nout, nr = MODAL_NROAD;
    modal_sim_opts so;
    modal_sim_opts_default(&so);
    so.speed = m->speed;
    s = modal_sim_create(m, &so, &err);
    A = malloc((ns * ns + ns * nr + ny * ns + 2 * ny * nr) * sizeof *A);
    if (!s || !A) {
        rc = cli_fail(&err, err.status ? err.status : MODAL_ENOMEM);
        goto cleanup;
    }
    double *B = A + ns * ns, *C = B + ns * nr, *D = C + ny * ns, *E = D + ny * nr;
    if (modal_sim_state_space(s, dof, nout, A, B, C, D, E, &err) != MODAL_OK ||
        (rc = names_make(&nm, m, oname, nout)) != 0) {
        rc = rc ? rc : cli_fail(&err, err.status);
        goto cleanup;
    }
    const char *what = "of the state-space model z' = A z + B u, y = C z + D u + E u' "
                       "(states.csv, inputs.csv, outputs.csv)";
    /* an entry's unit: its row's over its column's (states.csv, inputs.csv and
     * outputs.csv give each), per second in the state equation */
    matrix x[5] = {
        {"A", A, ns, ns, 0, "state", nm.state, nm.state, what,
         "1/s times the row's unit over the column's (states.csv)"},
        {"B", B, ns, nr, 0, "state", nm.state, nm.road, what,
         "1/s times the row's unit (states.csv) over m"},
        {"C", C, ny, ns, 0, "output", nm.output, nm.state, what,
         "the row's unit (outputs.csv) over the column's (states.csv)"},
        {"D", D, ny, nr, 0, "output", nm.output, nm.road, what,
         "the row's unit (outputs.csv) over m"},
        {"E", E, ny, nr, 0, "output", nm.output, nm.road, what,
         "the row's unit (outputs.csv) over m/s"}};
    if (o->one) {
        size_t k = 0;
        while (k < 5 && strcmp(o->one, x[k].name) != 0)
            k++;
        rc = k < 5 ? write_matrix(&x[k], o->csv, co->output)
                   : cli_usage_error("--matrix '%s': expected A, B, C, D or E with "
                                     "--state-space", o->one);
    } else if ((rc = make_dir(co->output)) == 0 && (rc = write_set(x, 5, o->csv, co->output)) == 0) {
        rc = ss_names(m, &nm, dof, nout, E, co->output);
    }
cleanup:
    free(A);
    names_free(&nm);
    modal_sim_destroy(s);
    free(copy);
    return rc;
}

int cmd_matrices(int argc, char **argv)
{
    cli_common c;
    cli_opts opts;
    cli_opts_init(&opts, CLI_TAKES(CLI_OPT_OUTPUTS));
    matrices_opts o = {0};
    modal_model *m = NULL;
    int rc = cli_parse(&c, argc, argv, cmd_matrices_usage, &opts, matrices_option, &o);
    if (rc == 0 && !o.one && !c.opts.output)
        rc = cli_usage_error("matrices: give -o DIR for all matrices, or --matrix NAME");
    if (rc == 0 && !o.state_space && cli_opts_given(&c.opts, CLI_OPT_OUTPUTS))
        rc = cli_usage_error("--outputs: only with --state-space (M, C, K are over every DOF)");
    if (rc == 0)
        rc = cli_build(&c, &m, NULL);
    if (rc == 0)
        rc = o.state_space ? state_space(m, &o, &c.opts) : model_matrices(m, &o, c.opts.output);
    modal_model_destroy(m);
    cli_common_free(&c);
    return rc;
}
