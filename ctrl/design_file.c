/* Design files (design_file.h): the loader, the digest check and the default location. No
 * LAPACK here: this is the target's side. */
#include "ctrl/design_file.h"

#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "common/paths.h"
#include "model/vehicle_cfg.h"

/* ---- the file's schema: a struct of its own, with the counts the loader fills */
typedef struct {
    double A[DESIGN_MAXN * DESIGN_MAXN]; /**< design model, row-major [1/s, ...] */
    size_t nA;
    double B[DESIGN_MAXN]; /**< input column [per s per rad of fin, ...] */
    size_t nB;
    double K[DESIGN_MAXN]; /**< feedback with one pole at zero */
    size_t nK;
    double S[DESIGN_MAXN]; /**< sliding surface, psi or z coefficient 1 */
    size_t nS;
    double SB;                  /**< S'B [unit of sigma per s per rad] */
    double x_trim[DESIGN_MAXN]; /**< the plane's states at trim [m/s, rad/s, -, rad] */
    size_t n_trim;
    double u_trim;              /**< the fin at trim [rad] */
    double eig_re[DESIGN_MAXN]; /**< eig(A - BK), real parts [1/s] */
    size_t n_re;
    double eig_im[DESIGN_MAXN]; /**< imaginary parts [1/s] */
    size_t n_im;
} dplane_t;

typedef struct {
    dplane_t heading, depth;
} dsmc_t;

typedef struct {
    pid_gains_t heading, pitch, depth;
} dpid_t;

typedef struct {
    int format;
    int type;                /**< ctrl_type_t */
    char controller[64];     /**< the controller's name, for messages */
    double design_speed;     /**< [m/s] */
    char vehicle_digest[72]; /**< hex */
    char controller_digest[72];
    dsmc_t smc;
    dpid_t pid;
    int has_smc, has_pid; /**< set by the validator from the counts */
} dfile_t;

#define DVEC(m, cnt, k, u)                                                                         \
    {                                                                                              \
        .key = (k), .type = CFG_T_DARRAY, .off = offsetof(dplane_t, m),                            \
        .count_off = offsetof(dplane_t, cnt),                                                      \
        .max_elems = sizeof(((dplane_t *)0)->m) / sizeof(double), .unit = (u)                      \
    }

static int plane_validate(const void *obj, cfg_invalid_t *inv)
{
    const dplane_t *p = obj;
    const size_t n = p->nB;
    const struct {
        const char *key;
        size_t have, want;
    } c[] = {{"A", p->nA, n * n},      {"K", p->nK, n},        {"S", p->nS, n},
             {"x_trim", p->n_trim, n}, {"eig_re", p->n_re, n}, {"eig_im", p->n_im, n}};
    if (n < 3 || n > 4) {
        snprintf(inv->key, sizeof inv->key, "B");
        snprintf(inv->reason, sizeof inv->reason, "%zu numbers: a plane has 3 or 4 states", n);
        return -1;
    }
    for (size_t i = 0; i < sizeof c / sizeof c[0]; i++)
        if (c[i].have != c[i].want) {
            snprintf(inv->key, sizeof inv->key, "%s", c[i].key);
            snprintf(inv->reason, sizeof inv->reason, "%zu numbers, %zu expected (B has %zu)",
                     c[i].have, c[i].want, n);
            return -1;
        }
    if (!(fabs(p->SB) > 1e-9)) {
        snprintf(inv->key, sizeof inv->key, "SB");
        snprintf(inv->reason, sizeof inv->reason, "%g: the fin cannot move sigma", p->SB);
        return -1;
    }
    return 0;
}

static const cfg_field_t plane_fields[] = {
    DVEC(A, nA, "A", ""),
    DVEC(B, nB, "B", ""),
    DVEC(K, nK, "K", ""),
    DVEC(S, nS, "S", ""),
    CFG_DBL(dplane_t, SB, "SB", CFG_REQ, 0.0, 0.0, 0.0, ""),
    DVEC(x_trim, n_trim, "x_trim", ""),
    CFG_DBL(dplane_t, u_trim, "u_trim", CFG_REQ, 0.0, 0.0, 0.0, "rad"),
    DVEC(eig_re, n_re, "eig_re", "1/s"),
    DVEC(eig_im, n_im, "eig_im", "1/s"),
};
static const cfg_schema_t plane_schema = CFG_SCHEMA("design plane", plane_fields, plane_validate);

static const cfg_field_t smc_fields[] = {
    CFG_SUBF(dsmc_t, heading, "heading", CFG_REQ, plane_schema),
    CFG_SUBF(dsmc_t, depth, "depth", CFG_REQ, plane_schema),
};
static const cfg_schema_t smc_schema = CFG_SCHEMA("design smc", smc_fields, NULL);

static const cfg_field_t gains_fields[] = {
    CFG_DBL(pid_gains_t, kp, "kp", CFG_REQ, 0.0, 0.0, 0.0, ""),
    CFG_DBL(pid_gains_t, ki, "ki", CFG_REQ, 0.0, 0.0, 0.0, ""),
    CFG_DBL(pid_gains_t, kd, "kd", CFG_REQ, 0.0, 0.0, 0.0, ""),
};
static const cfg_schema_t gains_schema = CFG_SCHEMA("design pid loop", gains_fields, NULL);

static const cfg_field_t pid_fields[] = {
    CFG_SUBF(dpid_t, heading, "heading", CFG_REQ, gains_schema),
    CFG_SUBF(dpid_t, pitch, "pitch", CFG_REQ, gains_schema),
    CFG_SUBF(dpid_t, depth, "depth", CFG_REQ, gains_schema),
};
static const cfg_schema_t pid_schema = CFG_SCHEMA("design pid", pid_fields, NULL);

static const char *const type_names[] = {"pid", "fpdc", "smc", NULL};

static int file_validate(const void *obj, cfg_invalid_t *inv)
{
    const dfile_t *f = obj;
    uint8_t d[CFG_DIGEST_BYTES];
    const char *bad = cfg_digest_parse(f->vehicle_digest, d) != 0      ? "vehicle_digest"
                      : cfg_digest_parse(f->controller_digest, d) != 0 ? "controller_digest"
                                                                       : NULL;
    if (bad != NULL) {
        snprintf(inv->key, sizeof inv->key, "%s", bad);
        snprintf(inv->reason, sizeof inv->reason, "expected 64 lowercase hex digits");
        return -1;
    }
    /* the block of the type must be there (its required keys then are), the other not */
    const int smc = f->smc.heading.nB > 0, pid = f->pid.heading.kp != 0.0 || f->pid.pitch.kp != 0.0;
    const char *want = f->type == CTRL_TYPE_SMC ? "smc" : f->type == CTRL_TYPE_PID ? "pid" : NULL;
    if ((f->type == CTRL_TYPE_SMC && !smc) || (f->type == CTRL_TYPE_PID && !pid)) {
        snprintf(inv->key, sizeof inv->key, "%s", want);
        snprintf(inv->reason, sizeof inv->reason, "type is %s but the %s block is missing", want,
                 want);
        return -1;
    }
    if ((f->type != CTRL_TYPE_SMC && smc) || (f->type != CTRL_TYPE_PID && pid)) {
        snprintf(inv->key, sizeof inv->key, "%s", smc ? "smc" : "pid");
        snprintf(inv->reason, sizeof inv->reason, "a %s block in a design of type %s",
                 smc ? "smc" : "pid", type_names[f->type]);
        return -1;
    }
    if (f->type == CTRL_TYPE_SMC && (f->smc.heading.nB != 3 || f->smc.depth.nB != 4)) {
        snprintf(inv->key, sizeof inv->key, "smc.%s.B",
                 f->smc.heading.nB != 3 ? "heading" : "depth");
        snprintf(inv->reason, sizeof inv->reason, "the heading plane has 3 states, depth 4");
        return -1;
    }
    return 0;
}

static const cfg_field_t file_fields[] = {
    CFG_INTF(dfile_t, format, "format", CFG_REQ | CFG_RANGE, DESIGN_FILE_FORMAT, DESIGN_FILE_FORMAT,
             0),
    CFG_ENUMF(dfile_t, type, "type", CFG_REQ, type_names, 0),
    CFG_STRF(dfile_t, controller, "controller", CFG_REQ),
    CFG_DBL(dfile_t, design_speed, "design_speed", CFG_REQ | CFG_POS, 0.0, 0.0, 0.0, "m/s"),
    CFG_STRF(dfile_t, vehicle_digest, "vehicle_digest", CFG_REQ),
    CFG_STRF(dfile_t, controller_digest, "controller_digest", CFG_REQ),
    CFG_SUBF(dfile_t, smc, "smc", 0, smc_schema),
    CFG_SUBF(dfile_t, pid, "pid", 0, pid_schema),
};
static const cfg_schema_t file_schema = CFG_SCHEMA("design", file_fields, file_validate);

static void to_plane(const dplane_t *s, plane_t which, smc_plane_t *pl)
{
    memset(pl, 0, sizeof *pl);
    pl->n = (int)s->nB;
    pl->plane = which;
    memcpy(pl->A, s->A, s->nA * sizeof *s->A);
    memcpy(pl->B, s->B, s->nB * sizeof *s->B);
    memcpy(pl->K, s->K, s->nK * sizeof *s->K);
    memcpy(pl->S, s->S, s->nS * sizeof *s->S);
    pl->SB = s->SB;
    memcpy(pl->x_trim, s->x_trim, s->n_trim * sizeof *s->x_trim);
    pl->u_trim = s->u_trim;
    memcpy(pl->eig_re, s->eig_re, s->n_re * sizeof *s->eig_re);
    memcpy(pl->eig_im, s->eig_im, s->n_im * sizeof *s->eig_im);
}

static int from_file(const dfile_t *f, ctrl_design_t *out);

int design_file_load(const char *path, ctrl_design_t *out, cfg_error_t *err)
{
    static dfile_t f; /* 1.5 kB: not on a real-time thread's stack */
    memset(out, 0, sizeof *out);
    if (cfg_load_file(path, "design", &file_schema, &f, NULL, err) != 0)
        return -1;
    return from_file(&f, out);
}

int design_file_load_string(const char *name, const char *text, size_t len, ctrl_design_t *out,
                            cfg_error_t *err)
{
    static dfile_t f;
    memset(out, 0, sizeof *out);
    if (cfg_load_string(name, text, len, "design", &file_schema, &f, NULL, err) != 0)
        return -1;
    return from_file(&f, out);
}

static int from_file(const dfile_t *f, ctrl_design_t *out)
{
    out->type = f->type;
    out->design_speed = f->design_speed;
    cfg_digest_parse(f->vehicle_digest, out->vehicle_digest);
    cfg_digest_parse(f->controller_digest, out->controller_digest);
    if (f->type == CTRL_TYPE_SMC) {
        to_plane(&f->smc.heading, PLANE_HEADING, &out->smc[0]);
        to_plane(&f->smc.depth, PLANE_DEPTH, &out->smc[1]);
    } else if (f->type == CTRL_TYPE_PID) {
        out->pid[0] = f->pid.heading;
        out->pid[1] = f->pid.pitch;
        out->pid[2] = f->pid.depth;
    }
    return 0;
}

void design_file_inputs(const ctrl_config_t *cfg, ctrl_config_t *out)
{
    *out = *cfg;
    memset(out->name, 0, sizeof out->name);
    /* the SMC's switching law and measurement filter and the PID's filter act at run time,
     * not in the design */
    smc_plane_params_t *pl[2] = {&out->smc.heading, &out->smc.depth};
    for (int k = 0; k < 2; k++) {
        pl[k]->eta = 0.0;
        pl[k]->phi = 0.0;
        pl[k]->switching = 0;
    }
    out->smc.measurement_filter = 0.0;
    memset(&out->smc.provenance, 0, sizeof out->smc.provenance);
    out->pid.derivative_filter = 0.0;
    /* the FPDC's rules are its design and are never designed offline */
    memset(&out->fpdc, 0, sizeof out->fpdc);
}

int design_file_digests(const ctrl_config_t *cfg, const model_params_t *vehicle,
                        uint8_t vehicle_digest[CFG_DIGEST_BYTES],
                        uint8_t controller_digest[CFG_DIGEST_BYTES])
{
    static ctrl_config_t in; /* large: not on the stack */
    design_file_inputs(cfg, &in);
    return cfg_digest(&vehicle_schema, vehicle, vehicle_digest) != 0 ||
                   cfg_digest(&ctrl_schema, &in, controller_digest) != 0
               ? -1
               : 0;
}

int design_file_check(const ctrl_design_t *d, const char *path, const ctrl_config_t *cfg,
                      const model_params_t *vehicle, const char *cfile, const char *vfile,
                      const char *sets, cfg_error_t *err)
{
    static const char *const types[] = {"pid", "fpdc", "smc"};
    uint8_t vd[CFG_DIGEST_BYTES], cd[CFG_DIGEST_BYTES];
    if (design_file_digests(cfg, vehicle, vd, cd) != 0) {
        snprintf(err->msg, sizeof err->msg, "%s: cannot digest the inputs (sodium_init failed)",
                 path);
        return -1;
    }
    const char *what = NULL;
    if (d->type != cfg->type)
        what = "is a design of another controller type";
    else if (memcmp(cd, d->controller_digest, sizeof cd) != 0)
        what = "was made for other controller design inputs (poles, LQR weights, design model "
               "or speed): the controller file changed";
    else if (memcmp(vd, d->vehicle_digest, sizeof vd) != 0)
        what = "was made for another vehicle: the vehicle file changed";
    if (what == NULL)
        return 0;
    snprintf(err->msg, sizeof err->msg,
             "%s: design %s (%s %s, vehicle %s); redo it: auv-design --controller %s --vehicle "
             "%s%s%s --out %s",
             path, what, types[cfg->type], cfile, vfile, cfile, vfile, sets[0] ? " " : "", sets,
             path);
    return -1;
}

const char *design_file_find(const char *cfile, char *buf, size_t size)
{
    char stem[256], dir[512], bdir[512], cand[3][1024];
    const char *slash = strrchr(cfile, '/');
    const char *base = slash ? slash + 1 : cfile;
    snprintf(stem, sizeof stem, "%s", base);
    const size_t l = strlen(stem);
    if (l > 5 && strcmp(stem + l - 5, ".yaml") == 0)
        stem[l - 5] = '\0';
    snprintf(dir, sizeof dir, "%.*s", slash ? (int)(slash - cfile) : 1, slash ? cfile : ".");
    int nc = 0;
    snprintf(cand[nc++], sizeof cand[0], "%s/%s.design.yaml", dir, stem);
    /* a source tree's binary: its build folder's design/ (build/bin/auv-target finds
     * build/design/, a SAN build its own, wherever it is run from); then the installed ones */
    if (paths_build_dir(bdir, sizeof bdir) != NULL)
        snprintf(cand[nc++], sizeof cand[0], "%s/design/%s.design.yaml", bdir, stem);
    snprintf(cand[nc++], sizeof cand[0], "%s/design/%s.design.yaml", paths_datadir(), stem);
    for (int i = 0; i < nc; i++)
        if (access(cand[i], F_OK) == 0) {
            snprintf(buf, size, "%s", cand[i]);
            return buf;
        }
    if (nc == 3)
        snprintf(buf, size, "%s, %s or %s", cand[0], cand[1], cand[2]);
    else
        snprintf(buf, size, "%s or %s", cand[0], cand[1]);
    return NULL;
}
