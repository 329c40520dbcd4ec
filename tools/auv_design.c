/*
 * auv-design: what a controller file designs for a vehicle, before running it.
 * Prints YAML: per plane the design model A and B, the gains, the sliding surface S, the
 * closed-loop eigenvalues and S'B (SMC), or each PID loop's gains and closed-loop poles.
 */
#include <getopt.h>
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "cfg.h"
#include "ctrl.h"
#include "design.h"
#include "log.h"
#include "paths.h"
#include "vehicle_cfg.h"

static void vec(const char *key, const double *v, int n, const char *ind)
{
    printf("%s%s: [", ind, key);
    for (int i = 0; i < n; i++)
        printf("%s%.6g", i ? ", " : "", v[i]);
    printf("]\n");
}

static void mat(const char *key, const double *A, int n, const char *ind)
{
    printf("%s%s:\n", ind, key);
    for (int i = 0; i < n; i++) {
        printf("%s  - [", ind);
        for (int j = 0; j < n; j++)
            printf("%s%.6g", j ? ", " : "", A[n * i + j]);
        printf("]\n");
    }
}

static void eigs(const char *key, const double *re, const double *im, int n, const char *ind)
{
    printf("%s%s: [", ind, key);
    for (int i = 0; i < n; i++) {
        if (im[i] == 0.0)
            printf("%s%.6g", i ? ", " : "", re[i]);
        else
            printf("%s\"%.6g%+.6gj\"", i ? ", " : "", re[i], im[i]);
    }
    printf("]\n");
}

static void usage(FILE *f)
{
    fputs("Usage: auv-design --controller FILE [--vehicle FILE] [--set DOC.KEY=VALUE ...]\n"
          "\n"
          "Designs the controller of FILE for the vehicle and prints it as YAML: for SMC per\n"
          "plane the design model A, B, the gain K (one pole at zero), the sliding surface S,\n"
          "eig(A - BK) and S'B; for PID each loop's gains and closed-loop poles; for FPDC the\n"
          "universes and the rule tables. SI units and radians.\n",
          f);
}

int main(int argc, char **argv)
{
    static const struct option opts[] = {
        {"controller", required_argument, NULL, 'c'}, {"vehicle", required_argument, NULL, 'v'},
        {"set", required_argument, NULL, 's'},        {"help", no_argument, NULL, 'h'},
        {"version", no_argument, NULL, 'V'},          {NULL, 0, NULL, 0}};
    static cfg_overrides_t ovr;
    const char *cfile = NULL, *vfile = NULL;
    char vb[512];
    cfg_error_t err;
    int c;
    log_set_program("auv-design");
    while ((c = getopt_long(argc, argv, "hV", opts, NULL)) != -1) {
        if (c == 'c')
            cfile = optarg;
        else if (c == 'v')
            vfile = optarg;
        else if (c == 's') {
            if (cfg_overrides_add(&ovr, optarg, &err) != 0) {
                log_error("%s", err.msg);
                return 2;
            }
        } else if (c == 'h') {
            usage(stdout);
            return 0;
        } else if (c == 'V') {
            printf("auv-design %s\n", auv_version());
            return 0;
        } else {
            usage(stderr);
            return 2;
        }
    }
    if (optind < argc || cfile == NULL) {
        log_error(optind < argc ? "unexpected argument (see --help)"
                                : "--controller FILE is required (see --help)");
        return 2;
    }
    if (vfile == NULL)
        vfile = paths_config("vehicle/remus100.yaml", vb, sizeof vb);
    static model_params_t v;
    static ctrl_config_t cfg;
    if (vehicle_load(vfile, &v, &ovr, &err) != 0 ||
        cfg_load_file(cfile, "controller", &ctrl_schema, &cfg, &ovr, &err) != 0 ||
        cfg_overrides_check_used(&ovr, "vehicle, controller", &err) != 0) {
        log_error("%s", err.msg);
        return 2;
    }
    printf("controller: \"%s\"\nvehicle: %s\n", cfg.name, v.name);
    if (cfg.type == CTRL_TYPE_SMC) {
        const double U = isnan(cfg.smc.design_speed) ? model_trim_speed(&v) : cfg.smc.design_speed;
        printf("design_model: %s\ndesign_speed: %.6g  # m/s\n",
               cfg.smc.design_model == SMC_MODEL_EXPLICIT ? "explicit" : "linearized", U);
        const char *names[2] = {"heading", "depth"};
        const char *states[2] = {"[v, r, psi]", "[w, q, z, theta]"};
        for (int k = 0; k < 2; k++) {
            smc_plane_t pl;
            if (smc_design_plane(&pl, (plane_t)k, &cfg.smc, k ? &cfg.smc.depth : &cfg.smc.heading,
                                 &v) != 0)
                return 1;
            printf("%s:\n  states: %s\n", names[k], states[k]);
            mat("A", pl.A, pl.n, "  ");
            vec("B", pl.B, pl.n, "  ");
            vec("K", pl.K, pl.n, "  ");
            vec("S", pl.S, pl.n, "  ");
            eigs("closed_loop_eigenvalues", pl.eig_re, pl.eig_im, pl.n, "  ");
            printf("  SB: %.6g\n  eta: %.6g\n  phi: %.6g\n", pl.SB, pl.eta, pl.phi);
        }
    } else if (cfg.type == CTRL_TYPE_PID) {
        static ctrl_t ctl;
        speed_params_t sp;
        cfg_defaults(&speed_schema, &sp);
        if (ctrl_init(&ctl, &cfg, &sp, &v) != 0)
            return 1;
        const ctrl_pid_t *p = &ctl.u.pid;
        const struct {
            const char *name;
            const pid_gains_t *g;
        } loops[3] = {{"heading", &p->heading}, {"pitch", &p->pitch}, {"depth", &p->depth}};
        for (int k = 0; k < 3; k++)
            printf("%s: {kp: %.6g, ki: %.6g, kd: %.6g}\n", loops[k].name, loops[k].g->kp,
                   loops[k].g->ki, loops[k].g->kd);
    } else {
        static ctrl_t ctl;
        speed_params_t sp;
        cfg_defaults(&speed_schema, &sp);
        if (ctrl_init(&ctl, &cfg, &sp, &v) != 0)
            return 1;
        const fis_t *f[3] = {&ctl.u.fpdc.heading, &ctl.u.fpdc.depth, &ctl.u.fpdc.pitch};
        const char *names[3] = {"heading", "depth", "pitch"};
        static const char *const terms[7] = {"BN", "N", "SN", "ZE", "SP", "P", "BP"};
        for (int k = 0; k < 3; k++) {
            printf("%s:\n  error_range: %.6g\n  rate_range: %.6g\n  output_range: %.6g\n", names[k],
                   f[k]->e_range, f[k]->r_range, f[k]->o_range);
            printf("  rules:  # rate term: output per error term BN..BP\n");
            const char *rn[3] = {"N", "Z", "P"};
            for (int j = 0; j < 3; j++) {
                printf("    %s: \"", rn[j]);
                for (int i = 0; i < 7; i++)
                    printf("%s%s", i ? " " : "", terms[f[k]->rule[j][i]]);
                printf("\"\n");
            }
        }
    }
    return 0;
}
