/* Parameters in flight (ctrl_tune.h). */
#include "ctrl/ctrl_tune.h"

#include <stdio.h>
#include <string.h>

static int starts(const char *s, const char *prefix)
{
    return strncmp(s, prefix, strlen(prefix)) == 0;
}

/* the last component of a key path */
static const char *leaf(const char *path)
{
    const char *d = strrchr(path, '.');
    return d ? d + 1 : path;
}

int ctrl_tunable(int type, const char *doc, const char *path, char *why, size_t n)
{
    static const char *const block[] = {"pid", "fpdc", "smc"};
    if (strcmp(doc, "speed") == 0)
        return 1;
    if (strcmp(doc, "controller") != 0) {
        snprintf(why, n, "no such document in flight (controller, speed)");
        return 0;
    }
    if (strcmp(path, "type") == 0 || strcmp(path, "name") == 0) {
        snprintf(why, n, "changes the controller itself: restart the target with another file");
        return 0;
    }
    const char *own = block[type];
    for (int i = 0; i < 3; i++)
        if (i != type && (starts(path, block[i]) &&
                          (path[strlen(block[i])] == '.' || path[strlen(block[i])] == '\0'))) {
            snprintf(why, n, "the running controller is %s: %s keys do not apply", own, block[i]);
            return 0;
        }
    if (type == CTRL_TYPE_FPDC)
        return 1; /* the rules are the design, rebuilt in place */
    if (type == CTRL_TYPE_PID) {
        if (strcmp(path, "pid.derivative_filter") == 0)
            return 1;
        snprintf(why, n,
                 "needs a new design (the PID gains come from pole placement): auv-design, then "
                 "restart the target");
        return 0;
    }
    /* SMC */
    const char *l = leaf(path);
    const int plane = starts(path, "smc.heading.") || starts(path, "smc.depth.");
    if (plane && (strcmp(l, "eta") == 0 || strcmp(l, "phi") == 0 || strcmp(l, "switching") == 0) &&
        strchr(strchr(path + 4, '.') + 1, '.') == NULL)
        return 1;
    if (strcmp(path, "smc.measurement_filter") == 0)
        return 1;
    if (starts(path, "smc.provenance")) {
        snprintf(why, n, "is the GA's record of the tuning, not a parameter");
        return 0;
    }
    snprintf(why, n,
             "needs a new design (K and S come from the poles, LQR weights, design model and "
             "trim): auv-design, then restart the target");
    return 0;
}

int ctrl_retune(ctrl_t *self, const ctrl_config_t *cfg, const speed_params_t *speed)
{
    self->speed.p = *speed;
    if (self->ops == &ctrl_smc_ops) {
        smc_plane_t *pl[2] = {&self->u.smc.heading, &self->u.smc.depth};
        const smc_plane_params_t *pp[2] = {&cfg->smc.heading, &cfg->smc.depth};
        self->u.smc.tf = cfg->smc.measurement_filter;
        for (int i = 0; i < 2; i++) {
            pl[i]->eta = pp[i]->eta;
            pl[i]->phi = pp[i]->phi;
            pl[i]->switching = pp[i]->switching;
        }
    } else if (self->ops == &ctrl_pid_ops) {
        self->u.pid.tf = cfg->pid.derivative_filter;
    } else if (self->ops == &ctrl_fpdc_ops) {
        if (fis_init(&self->u.fpdc.heading, &cfg->fpdc.heading) != 0 ||
            fis_init(&self->u.fpdc.depth, &cfg->fpdc.depth) != 0 ||
            fis_init(&self->u.fpdc.pitch, &cfg->fpdc.pitch) != 0)
            return -1;
    }
    return 0;
}
