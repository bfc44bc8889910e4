/* sweep_shard.c - the identity of a sweep shard file: the sweep id, the first
 * and the end line (written and read here only; see sweep_shard.h). */
#include "sweep_shard.h"

#include <inttypes.h>
#include <stdlib.h>
#include <string.h>

#include "cli.h"

/* ---- the sweep id: FNV-1a 64 (Fowler, Noll, Vo) ------------------------------- */

#define FNV_OFFSET UINT64_C(0xcbf29ce484222325)
#define FNV_PRIME UINT64_C(0x100000001b3)

static uint64_t fnv_bytes(uint64_t h, const void *p, size_t n)
{
    const unsigned char *b = p;
    for (size_t i = 0; i < n; i++) {
        h ^= b[i];
        h *= FNV_PRIME;
    }
    return h;
}

/* Integers and doubles as 8 bytes, least significant first, so that the id
 * is the same on every machine of a cluster whatever its byte order. */
static uint64_t fnv_u64(uint64_t h, uint64_t v)
{
    unsigned char b[8];
    for (int i = 0; i < 8; i++)
        b[i] = (unsigned char)(v >> (8 * i));
    return fnv_bytes(h, b, 8);
}

static uint64_t fnv_double(uint64_t h, double v)
{
    uint64_t bits;
    memcpy(&bits, &v, sizeof bits);
    return fnv_u64(h, bits);
}

static uint64_t fnv_str(uint64_t h, const char *s)
{
    size_t n = strlen(s);
    return fnv_bytes(fnv_u64(h, n), s, n); /* length first: "ab"+"c" != "a"+"bc" */
}

static uint64_t fnv_int(uint64_t h, long long v)
{
    return fnv_u64(h, (uint64_t)v);
}

static uint64_t hash_opts(uint64_t h, const modal_sweep_opts *o)
{
    h = fnv_double(h, o->gd0);
    h = fnv_double(h, o->waviness);
    h = fnv_double(h, o->speed);
    h = fnv_double(h, o->comfort.fmin);
    h = fnv_double(h, o->comfort.fmax);
    h = fnv_int(h, (long long)o->comfort.points);
    h = fnv_int(h, o->comfort.road_case);
    h = fnv_int(h, o->comfort.weighting);
    h = fnv_int(h, o->with_step);
    if (o->ride_figures) /* hashed only when asked: the ids of plain sweeps stay */
        h = fnv_int(h, (long long)o->ride_figures);
    if (!o->with_step)
        return h; /* the step settings do not touch the rows then */
    h = fnv_double(h, o->step_height);
    h = fnv_double(h, o->sim.dt);
    h = fnv_double(h, o->sim.duration);
    h = fnv_int(h, o->sim.hold);
    h = fnv_int(h, o->sim.propagator);
    h = fnv_int(h, o->sim.nonlinear);
    return fnv_double(h, o->sim.rtol);
}

/* The constraints and Pareto axes, when given (the ids of plain sweeps stay). */
static uint64_t hash_choice(uint64_t h, const sweep_choice *ch)
{
    if (!ch || (ch->ncons == 0 && ch->npareto == 0))
        return h;
    h = fnv_int(h, (long long)ch->ncons);
    for (size_t k = 0; k < ch->ncons; k++) {
        h = fnv_str(h, modal_sweep_criterion_name(ch->cons[k].crit));
        h = fnv_int(h, ch->cons[k].op);
        h = fnv_double(h, ch->cons[k].bound);
    }
    h = fnv_int(h, (long long)ch->npareto);
    for (size_t k = 0; k < ch->npareto; k++) {
        h = fnv_str(h, modal_sweep_criterion_name(ch->pareto[k]));
        h = fnv_int(h, ch->pareto_max[k]);
    }
    return h;
}

int sweep_shard_id(const modal_params *base, const modal_sweep_axis *axes, size_t naxes,
                   const modal_sweep_opts *o, const sweep_choice *ch, uint64_t *id)
{
    char *text = NULL;
    size_t len = 0;
    FILE *mem = open_memstream(&text, &len);
    if (!mem)
        return 1;
    int st = modal_params_write(base, mem);
    if (fclose(mem) != 0 || st != MODAL_OK) {
        free(text);
        return 1;
    }
    uint64_t h = fnv_str(FNV_OFFSET, modal_version());
    h = fnv_u64(fnv_bytes(h, text, len), len);
    free(text);
    h = fnv_int(h, (long long)naxes);
    for (size_t a = 0; a < naxes; a++) {
        h = fnv_str(h, axes[a].key);
        h = fnv_int(h, (long long)axes[a].n);
        for (size_t k = 0; k < axes[a].n; k++)
            h = fnv_double(h, axes[a].values[k]);
    }
    *id = hash_choice(hash_opts(h, o), ch);
    return 0;
}

int sweep_shard_init(sweep_shard *sh, size_t index, size_t count, const modal_params *base,
                     const modal_sweep_axis *axes, size_t naxes, const modal_sweep_opts *o,
                     const sweep_choice *ch)
{
    memset(sh, 0, sizeof *sh);
    sh->index = index;
    sh->count = count;
    sh->total = modal_sweep_noptions(axes, naxes);
    modal_sweep_shard_range(sh->total, sh->index, sh->count, &sh->first, &sh->n);
    sh->choice = *ch;
    sh->choice.ncols = 0; /* the header says which columns */
    snprintf(sh->version, sizeof sh->version, "%s", modal_version());
    if (sweep_shard_id(base, axes, naxes, o, ch, &sh->id) != 0) {
        fprintf(stderr, "modal: error: out of memory\n");
        return 1;
    }
    return 0;
}

/* ---- the two lines ------------------------------------------------------------- */

#define HEAD_PREFIX "# modal sweep shard "
#define END_PREFIX "# end of modal sweep shard "

static void head_text(char *buf, size_t cap, const sweep_shard *sh)
{
    char range[64];
    if (sh->n == 0)
        snprintf(range, sizeof range, "none");
    else
        snprintf(range, sizeof range, "%zu-%zu", sh->first + 1, sh->first + sh->n);
    char cons[1024] = "", pareto[256] = "";
    if (sh->choice.ncons) {
        sweep_constraints_text(&sh->choice, cons + 13, sizeof cons - 13);
        memcpy(cons, "; subject to ", 13);
    }
    if (sh->choice.npareto) {
        sweep_pareto_text(&sh->choice, pareto + 9, sizeof pareto - 9);
        memcpy(pareto, "; pareto ", 9);
    }
    snprintf(buf, cap, HEAD_PREFIX "%zu/%zu: options %s of %zu; sweep %016" PRIx64
             "; %s %s%s%s; modal %s", sh->index, sh->count, range, sh->total, sh->id,
             sh->choice.maximize ? "maximize" : "minimize",
             modal_sweep_criterion_name(sh->choice.crit), cons, pareto, sh->version);
}

static void end_text(char *buf, size_t cap, const sweep_shard *sh, const sweep_shard_end *e)
{
    int k = snprintf(buf, cap, END_PREFIX "%zu/%zu: %zu row%s%s; ", sh->index, sh->count,
                     e->rows, e->rows == 1 ? "" : "s", e->interrupted ? ", interrupted" : "");
    if (k < 0 || (size_t)k >= cap)
        return;
    if (e->have_best)
        snprintf(buf + k, cap - (size_t)k, "best option %zu, %s = %.17g", e->best + 1,
                 modal_sweep_criterion_name(sh->choice.crit), e->value);
    else
        snprintf(buf + k, cap - (size_t)k, "best: none");
}

void sweep_shard_write_head(FILE *f, const sweep_shard *sh)
{
    char line[1536];
    head_text(line, sizeof line, sh);
    fprintf(f, "%s\n", line);
}

void sweep_shard_write_end(FILE *f, const sweep_shard *sh, const sweep_shard_end *end)
{
    char line[512];
    end_text(line, sizeof line, sh, end);
    fprintf(f, "%s\n", line);
}

/* The line without its newline, in buf; -1 if too long. */
static int chomp(const char *line, char *buf, size_t cap)
{
    size_t n = strcspn(line, "\n");
    if (n >= cap)
        return -1;
    memcpy(buf, line, n);
    buf[n] = '\0';
    return 0;
}

/* The optional "; subject to A, B" and "; pareto C,D" parts of a first
 * line, read by the options' own parsers; -1 if one does not parse. */
static int parse_marks(const char *rest, sweep_shard *sh)
{
    cli_opts o;
    cli_opts_init(&o, 0);
    modal_error err;
    char part[1024];
    if (strncmp(rest, "; subject to ", 13) == 0) {
        rest += 13;
        size_t len = strcspn(rest, ";");
        for (size_t at = 0; at < len;) {
            size_t n = strcspn(rest + at, ",;");
            if (n >= sizeof part)
                return -1;
            memcpy(part, rest + at, n);
            part[n] = '\0';
            if (cli_opts_set(&o, CLI_OPT_SUBJECT_TO, part, &err) != MODAL_OK)
                return -1;
            at += n + (rest[at + n] == ',' ? 2 : 0); /* ", " between constraints */
        }
        rest += len;
    }
    if (strncmp(rest, "; pareto ", 9) == 0) {
        rest += 9;
        size_t len = strcspn(rest, ";");
        if (len >= sizeof part)
            return -1;
        memcpy(part, rest, len);
        part[len] = '\0';
        if (cli_opts_set(&o, CLI_OPT_PARETO, part, &err) != MODAL_OK)
            return -1;
        rest += len;
    }
    memcpy(sh->choice.cons, o.constraints, sizeof o.constraints);
    sh->choice.ncons = o.nconstraints;
    memcpy(sh->choice.pareto, o.pareto, sizeof o.pareto);
    memcpy(sh->choice.pareto_max, o.pareto_max, sizeof o.pareto_max);
    sh->choice.npareto = o.npareto;
    cli_opts_free(&o);
    return sscanf(rest, "; modal %31s", sh->version) == 1 ? 0 : -1;
}

/* The parsers read the fields with sscanf, then write the line again from
 * them: only a line that is exactly what the writer writes is accepted. */
int sweep_shard_parse_head(const char *line, sweep_shard *sh)
{
    char in[1536], range[64], goal[16], crit[32], again[1536];
    unsigned long long id = 0;
    int at = 0;
    if (chomp(line, in, sizeof in) != 0)
        return -1;
    memset(sh, 0, sizeof *sh);
    if (sscanf(in, HEAD_PREFIX "%zu/%zu: options %63s of %zu; sweep %16llx; %15s %31[^;]%n",
               &sh->index, &sh->count, range, &sh->total, &id, goal, crit, &at) != 7 ||
        parse_marks(in + at, sh) != 0)
        return -1;
    sh->id = id;
    sh->choice.crit = modal_sweep_criterion_lookup(crit);
    sh->choice.maximize = strcmp(goal, "maximize") == 0;
    size_t a = 0, b = 0;
    if (strcmp(range, "none") == 0) {
        sh->n = 0;
    } else if (sscanf(range, "%zu-%zu", &a, &b) == 2 && a >= 1 && b + 1 >= a) {
        sh->first = a - 1;
        sh->n = b + 1 - a;
    } else {
        return -1;
    }
    if (sh->choice.crit < 0 || sh->count < 1 || sh->index < 1 || sh->index > sh->count)
        return -1;
    head_text(again, sizeof again, sh);
    return strcmp(again, in) == 0 ? 0 : -1;
}

int sweep_shard_is_end(const char *line)
{
    return strncmp(line, END_PREFIX, strlen(END_PREFIX)) == 0;
}

int sweep_shard_parse_end(const char *line, const sweep_shard *sh, sweep_shard_end *end)
{
    char in[512], again[512], crit[32];
    size_t index = 0, count = 0;
    int at = 0;
    if (chomp(line, in, sizeof in) != 0)
        return -1;
    memset(end, 0, sizeof *end);
    if (sscanf(in, END_PREFIX "%zu/%zu: %zu row%n", &index, &count, &end->rows, &at) != 3 ||
        index != sh->index || count != sh->count)
        return -1;
    const char *rest = in + at + (in[at] == 's'); /* "1 row", "2 rows" */
    if (strncmp(rest, ", interrupted", 13) == 0) {
        end->interrupted = 1;
        rest += 13;
    }
    if (strcmp(rest, "; best: none") != 0) {
        end->have_best = 1;
        if (sscanf(rest, "; best option %zu, %31s = %lf", &end->best, crit, &end->value) != 3 ||
            end->best < 1 || strcmp(crit, modal_sweep_criterion_name(sh->choice.crit)) != 0)
            return -1;
        end->best--;
    }
    end_text(again, sizeof again, sh, end);
    return strcmp(again, in) == 0 ? 0 : -1;
}
