/* Sliding mode control (seed Eqs. 5-25), the law. Per plane, from the design
 * (ctrl_design.c, offline): the design model (A, B) about the trim (x*, u*) of level flight,
 * K with one pole at zero and S, the left eigenvector of A - BK for the zero eigenvalue
 * (Eqs. 20-21); from the config: eta, phi and the switching function. The control of
 * Eqs. 12, 15, 16 and 22, on the deviations from the trim that the design model describes:
 *   u = u* - (S'B)^-1 [ S'(A (x - x*) - xdot_d) + eta sw(sigma / phi) ],
 *   sigma = S'(x - x* - x_d).
 * Without the trim (x* = 0, u* = 0: `trim: none`) this is the seed's law as printed; with it,
 * the vehicle's standing needs (an elevator against its 7 N of buoyancy, a rudder and a roll
 * against the propeller torque) are fed forward instead of being held by a standing sigma
 * in the boundary layer, i.e. a standing depth error.
 *
 * The measurement filter (`measurement_filter`, issue 17): the law sees each measured state of
 * its planes through x_f += dt / (T_f + dt) (x - x_f), the PID's derivative filter applied to
 * every state it uses. Without it the thin boundary layer (eta/phi = 25 1/s in depth and
 * 100 1/s in heading in the conventional SMC) passes the sensor noise through S straight to the
 * fins, which then chatter between the +-20 deg limits about a -5.85 deg trim; clipped unevenly,
 * the noise rectifies into a standing depth error (-1.95 cm on test case 1, -1.84 cm on
 * scenario 1, without the filter). T_f = 0 is the law as printed, bit for bit. */
#include <errno.h>
#include <math.h>
#include <string.h>

#include "ctrl/ctrl.h"
#include "common/log.h"
#include "common/num.h"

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

/* The planes come from the design (model, K, S, S'B); eta, phi and the switching function
 * from the config, so that a GA-tuned file needs no other design than its surfaces. */
static void set_plane(smc_plane_t *pl, const smc_plane_t *designed, const smc_plane_params_t *pp)
{
    *pl = *designed;
    pl->eta = pp->eta;
    pl->phi = pp->phi;
    pl->switching = pp->switching;
}

/* The law's only memory is its measurement filter: empty (NaN) after init and reset, so that
 * the first measurement seeds it. */
static void smc_reset(void *vself)
{
    ctrl_smc_t *self = vself;
    for (int i = 0; i < 3; i++)
        self->xh_f[i] = NAN;
    for (int i = 0; i < 4; i++)
        self->xv_f[i] = NAN;
}

static int smc_init(void *vself, const ctrl_config_t *cfg, const ctrl_design_t *design,
                    const model_params_t *vehicle)
{
    ctrl_smc_t *self = vself;
    memset(self, 0, sizeof *self);
    if (design->smc[0].n != 3 || design->smc[1].n != 4 || !(fabs(design->smc[0].SB) > 0.0) ||
        !(fabs(design->smc[1].SB) > 0.0)) {
        log_error("smc: the design has no usable planes (heading n %d, depth n %d)",
                  design->smc[0].n, design->smc[1].n);
        return -EINVAL;
    }
    set_plane(&self->heading, &design->smc[0], &cfg->smc.heading);
    set_plane(&self->depth, &design->smc[1], &cfg->smc.depth);
    self->fin_limit = vehicle->fins.limit;
    self->tf = cfg->smc.measurement_filter;
    smc_reset(self);
    return 0;
}

/* One first-order filter step x_f += a (x - x_f) on n states; a state the filter does not
 * hold yet (NaN: after a reset, or after a non-finite sample, which is thus not kept) takes
 * the measurement, as do all with `copy` (no filter). psi's index (or -1) is filtered on the
 * circle. */
static void filter_states(double *xf, const double *x, int n, int i_psi, double a, int copy)
{
    for (int i = 0; i < n; i++) {
        if (copy || !isfinite(xf[i])) {
            xf[i] = x[i];
        } else if (i == i_psi) {
            xf[i] = num_wrap_pi(xf[i] + a * num_wrap_pi(x[i] - xf[i]));
        } else {
            xf[i] += a * (x[i] - xf[i]);
        }
    }
}

/* u = u* + u_eq + u_sw for one plane; x (the state), e (its error against the reference,
 * before the trim is taken off) and xd_dot in the plane's coordinates. */
static double plane_law(const smc_plane_t *pl, const double *x, const double *e,
                        const double *xd_dot, double *sigma, double *usw)
{
    double s = 0.0, seq = 0.0;
    for (int i = 0; i < pl->n; i++) {
        double ax = 0.0;
        for (int j = 0; j < pl->n; j++)
            ax += pl->A[pl->n * i + j] * (x[j] - pl->x_trim[j]);
        seq += pl->S[i] * (ax - xd_dot[i]);
        s += pl->S[i] * (e[i] - pl->x_trim[i]);
    }
    *sigma = s;
    *usw = -pl->eta * smc_switch(pl->switching, s / pl->phi) / pl->SB; /* Eq. 22 */
    return pl->u_trim - seq / pl->SB + *usw;                           /* Eqs. 15-16 */
}

static void smc_step(void *vself, const ctrl_ref_t *ref, const double x[MODEL_NX], double dt,
                     ctrl_out_t *out)
{
    ctrl_smc_t *self = vself;
    unsigned f = 0;
    double sh, sd, uh, ud;
    const double mh[3] = {x[MX_V], x[MX_R], x[MX_PSI]};
    const double mv[4] = {x[MX_W], x[MX_Q], x[MX_Z], x[MX_THETA]};
    const int copy = !(self->tf > 0.0); /* T_f = 0: the law as printed, bit for bit */
    const double a = ctrl_lowpass_gain(dt, self->tf);
    filter_states(self->xh_f, mh, 3, 2, a, copy);
    filter_states(self->xv_f, mv, 4, -1, a, copy);
    /* heading, Eqs. 5-8: x = [v r psi], x_d = [0 r_d psi_d] */
    const double *xh = self->xh_f;
    const double eh[3] = {xh[0], xh[1] - ref->r_d, num_wrap_pi(xh[2] - ref->psi_d)};
    const double dh[3] = {0.0, 0.0, ref->r_d};
    const double rud = plane_law(&self->heading, xh, eh, dh, &sh, &uh);
    /* depth, Eqs. 24-25: x = [w q z theta], x_d = [0 thetadot_d z_d theta_d] */
    const double *xv = self->xv_f;
    const double ev[4] = {xv[0], xv[1] - ref->thetadot_d, xv[2] - ref->z_d, xv[3] - ref->theta_d};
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
