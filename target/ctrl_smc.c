/* Sliding mode control (seed Eqs. 5-25). Per plane: the design model (A, B) linearised from
 * the vehicle at trim (or given explicitly, e.g. the seed's a11..b21), K placing one pole at
 * zero and the others as configured, S the left eigenvector of A - BK for the zero
 * eigenvalue (Eqs. 20-21), and the control of Eqs. 12, 15, 16 and 22:
 *   u = -(S'B)^-1 [ S'(A x - xdot_d) + eta sw(sigma / phi) ],  sigma = S'(x - x_d). */
#include <errno.h>
#include <math.h>
#include <string.h>

#include "ctrl.h"
#include "log.h"

static const char *const smc_internal[] = {"sigma_heading", "sigma_depth", "usw_heading",
                                           "usw_depth"};

double smc_switch(int kind, double s)
{
    switch (kind) {
    case SMC_SIGN:
        return s > 0.0 ? 1.0 : s < 0.0 ? -1.0 : 0.0;
    case SMC_TANH:
        return tanh(s);
    default: /* Eq. 14 */
        return s > 1.0 ? 1.0 : s < -1.0 ? -1.0 : s;
    }
}

int smc_design_plane(smc_plane_t *pl, plane_t plane, const smc_params_t *p,
                     const smc_plane_params_t *pp, const model_params_t *vehicle)
{
    const char *name = plane == PLANE_HEADING ? "heading" : "depth";
    const int n = design_plane_n(plane);
    memset(pl, 0, sizeof *pl);
    pl->n = n;
    pl->plane = plane;
    if (p->design_model == SMC_MODEL_EXPLICIT) {
        memcpy(pl->A, pp->A, (size_t)(n * n) * sizeof *pl->A);
        memcpy(pl->B, pp->B, (size_t)n * sizeof *pl->B);
    } else {
        const double U = isnan(p->design_speed) ? model_trim_speed(vehicle) : p->design_speed;
        if (design_linearize_plane(vehicle, U, plane, pl->A, pl->B) != 0) {
            log_error("smc: %s plane: linearising the vehicle failed", name);
            return -EINVAL;
        }
    }
    if (pp->n_lqr_q > 0) {
        /* LQR (Eqs. 17-19) on the plane without psi / z: those states have zero columns in A
         * and stay unweighted and unfed, which keeps the pole at zero that Eq. 20 needs */
        double Ar[DESIGN_MAXN * DESIGN_MAXN], Br[DESIGN_MAXN], Kr[DESIGN_MAXN];
        const int m = n - 1;
        for (int i = 0, ii = 0; i < n; i++) {
            if (i == 2)
                continue;
            for (int j = 0, jj = 0; j < n; j++) {
                if (j == 2)
                    continue;
                Ar[m * ii + jj++] = pl->A[n * i + j];
            }
            Br[ii++] = pl->B[i];
        }
        if (design_lqr(Ar, Br, m, pp->lqr_q, pp->lqr_r, Kr) != 0) {
            log_error("smc: %s plane: the Riccati equation has no stabilising solution for "
                      "these LQR weights",
                      name);
            return -EINVAL;
        }
        for (int j = 0, jj = 0; j < n; j++)
            pl->K[j] = j == 2 ? 0.0 : Kr[jj++];
    } else {
        double poles[DESIGN_MAXN] = {0.0}; /* one pole at zero, Eq. 20 */
        for (int i = 0; i < n - 1; i++)
            poles[i + 1] = pp->poles[i];
        if (design_place(pl->A, pl->B, n, poles, pl->K) != 0) {
            log_error("smc: %s plane: the design model is not controllable from its fin", name);
            return -EINVAL;
        }
    }
    double Acl[DESIGN_MAXN * DESIGN_MAXN], lambda;
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            Acl[n * i + j] = pl->A[n * i + j] - pl->B[i] * pl->K[j];
    if (design_eig(Acl, n, pl->eig_re, pl->eig_im) != 0 ||
        design_left_null(Acl, n, pl->S, &lambda) != 0) {
        log_error("smc: %s plane: LAPACKE_dgeev on A - BK failed", name);
        return -EINVAL;
    }
    /* scale S so that the psi (heading) or z (depth) coefficient is 1: sigma then reads as
     * a heading error in rad or a depth error in m, and phi and eta have those units */
    const double s_pos = pl->S[2];
    if (fabs(s_pos) < 1e-12) {
        log_error("smc: %s plane: the sliding surface does not contain the %s error", name,
                  plane == PLANE_HEADING ? "heading" : "depth");
        return -EINVAL;
    }
    for (int i = 0; i < n; i++)
        pl->S[i] /= s_pos;
    pl->SB = 0.0;
    for (int i = 0; i < n; i++)
        pl->SB += pl->S[i] * pl->B[i];
    if (fabs(pl->SB) < 1e-9) {
        log_error("smc: %s plane: S'B = %g, the fin cannot move sigma", name, pl->SB);
        return -EINVAL;
    }
    pl->eta = pp->eta;
    pl->phi = pp->phi;
    pl->switching = pp->switching;
    return 0;
}

static int smc_init(void *vself, const ctrl_config_t *cfg, const model_params_t *vehicle)
{
    ctrl_smc_t *self = vself;
    memset(self, 0, sizeof *self);
    if (smc_design_plane(&self->heading, PLANE_HEADING, &cfg->smc, &cfg->smc.heading, vehicle) ||
        smc_design_plane(&self->depth, PLANE_DEPTH, &cfg->smc, &cfg->smc.depth, vehicle))
        return -EINVAL;
    self->fin_limit = vehicle->fins.limit;
    return 0;
}

static void smc_reset(void *vself)
{
    (void)vself; /* the law has no memory */
}

/* u = u_eq + u_sw for one plane; x, xd, xd_dot in the plane's coordinates. */
static double plane_law(const smc_plane_t *pl, const double *x, const double *e,
                        const double *xd_dot, double *sigma, double *usw)
{
    double s = 0.0, seq = 0.0;
    for (int i = 0; i < pl->n; i++) {
        double ax = 0.0;
        for (int j = 0; j < pl->n; j++)
            ax += pl->A[pl->n * i + j] * x[j];
        seq += pl->S[i] * (ax - xd_dot[i]);
        s += pl->S[i] * e[i];
    }
    *sigma = s;
    *usw = -pl->eta * smc_switch(pl->switching, s / pl->phi) / pl->SB; /* Eq. 22 */
    return -seq / pl->SB + *usw;                                       /* Eqs. 15-16 */
}

static void smc_step(void *vself, const ctrl_ref_t *ref, const double x[MODEL_NX], double dt,
                     ctrl_out_t *out)
{
    ctrl_smc_t *self = vself;
    unsigned f = 0;
    double sh, sd, uh, ud;
    (void)dt;
    /* heading, Eqs. 5-8: x = [v r psi], x_d = [0 r_d psi_d] */
    const double xh[3] = {x[MX_V], x[MX_R], x[MX_PSI]};
    const double eh[3] = {x[MX_V], x[MX_R] - ref->r_d, ctrl_wrap(x[MX_PSI] - ref->psi_d)};
    const double dh[3] = {0.0, 0.0, ref->r_d};
    const double rud = plane_law(&self->heading, xh, eh, dh, &sh, &uh);
    /* depth, Eqs. 24-25: x = [w q z theta], x_d = [0 thetadot_d z_d theta_d] */
    const double xv[4] = {x[MX_W], x[MX_Q], x[MX_Z], x[MX_THETA]};
    const double ev[4] = {x[MX_W], x[MX_Q] - ref->thetadot_d, x[MX_Z] - ref->z_d,
                          x[MX_THETA] - ref->theta_d};
    const double dv[4] = {0.0, 0.0, ref->zdot_d, ref->thetadot_d};
    const double ele = plane_law(&self->depth, xv, ev, dv, &sd, &ud);
    out->rudder = ctrl_clamp(rud, self->fin_limit, CTRL_SAT_RUDDER, &f);
    out->elevator = ctrl_clamp(ele, self->fin_limit, CTRL_SAT_ELEVATOR, &f);
    out->theta_cmd = ref->theta_d;
    out->flags |= f;
    out->internal[0] = sh;
    out->internal[1] = sd;
    out->internal[2] = uh;
    out->internal[3] = ud;
}

const ctrl_ops_t ctrl_smc_ops = {
    .name = "smc",
    .n_internal = 4,
    .internal_names = smc_internal,
    .init = smc_init,
    .reset = smc_reset,
    .step = smc_step,
};
