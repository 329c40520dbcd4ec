/* PID heading and cascaded depth/pitch control, gains by pole placement on the design model
 * linearised from the vehicle (design_pid): the designer states damping ratio and natural
 * frequency per loop in config/controller/pid.yaml. */
#include <errno.h>
#include <math.h>
#include <string.h>

#include "ctrl.h"
#include "design.h"
#include "log.h"

static const char *const pid_internal[] = {"i_heading", "i_pitch", "i_depth"};

static int design_loop(const char *name, const double *A, const double *B, int n, int pos, int rate,
                       const pid_loop_design_t *d, pid_gains_t *g)
{
    double k[3], re[DESIGN_MAXN], im[DESIGN_MAXN];
    if (design_pid(A, B, n, pos, rate, d->zeta, d->omega_n, d->real_pole_ratio, k, re, im) != 0) {
        log_error("pid: %s loop: pole placement for zeta %g, omega_n %g rad/s leaves an "
                  "unstable or singular closed loop (a pole at %g%+gj); choose a lower omega_n",
                  name, d->zeta, d->omega_n, re[0], im[0]);
        return -EINVAL;
    }
    g->kp = k[0];
    g->ki = k[1];
    g->kd = k[2];
    return 0;
}

static int pid_init(void *vself, const ctrl_config_t *cfg, const model_params_t *vehicle)
{
    ctrl_pid_t *self = vself;
    const pid_params_t *p = &cfg->pid;
    memset(self, 0, sizeof *self);
    const double U = isnan(p->design_speed) ? model_trim_speed(vehicle) : p->design_speed;
    double A[16], B[4];
    /* heading: [v r psi], rudder; kp on psi (2), kd on r (1) */
    if (design_linearize_plane(vehicle, U, PLANE_HEADING, A, B) != 0 ||
        design_loop("heading", A, B, 3, 2, 1, &p->heading, &self->heading) != 0)
        return -EINVAL;
    /* pitch: [w q theta] of the depth plane without z, elevator; kp on theta, kd on q */
    double Ad[16], Bd[4], Ap[9], Bp[3];
    if (design_linearize_plane(vehicle, U, PLANE_DEPTH, Ad, Bd) != 0)
        return -EINVAL;
    const int keep[3] = {0, 1, 3}; /* w q theta of [w q z theta] */
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++)
            Ap[3 * i + j] = Ad[4 * keep[i] + keep[j]];
        Bp[i] = Bd[keep[i]];
    }
    if (design_loop("pitch", Ap, Bp, 3, 2, 1, &p->pitch, &self->pitch) != 0)
        return -EINVAL;
    /* depth: the outer loop on the kinematics zdot = -U theta (the inner loop is faster) */
    const double Az[1] = {0.0}, Bz[1] = {-U};
    if (design_loop("depth", Az, Bz, 1, 0, -1, &p->depth, &self->depth) != 0)
        return -EINVAL;
    self->tf = p->derivative_filter;
    self->fin_limit = vehicle->fins.limit;
    return 0;
}

static void pid_reset(void *vself)
{
    ctrl_pid_t *self = vself;
    self->i_heading = self->i_pitch = self->i_depth = 0.0;
    self->started = 0;
}

/* Integrates e unless the output is saturated and integrating would push it further. */
static void integrate(double *I, double e, double dt, double ki, double u_unsat, int saturated)
{
    if (saturated && u_unsat * (-ki * e) > 0.0)
        return;
    *I += e * dt;
}

static void pid_step(void *vself, const ctrl_ref_t *ref, const double x[MODEL_NX], double dt,
                     ctrl_out_t *out)
{
    ctrl_pid_t *self = vself;
    if (!self->started) { /* seed the filters with the measurement: no derivative kick */
        self->r_f = x[MX_R];
        self->q_f = x[MX_Q];
        self->started = 1;
    }
    const double a = self->tf > 0.0 ? dt / (self->tf + dt) : 1.0;
    self->r_f += a * (x[MX_R] - self->r_f);
    self->q_f += a * (x[MX_Q] - self->q_f);

    /* heading */
    const pid_gains_t *h = &self->heading;
    const double e_psi = ctrl_wrap(x[MX_PSI] - ref->psi_d);
    const double ur = -(h->kp * e_psi + h->ki * self->i_heading + h->kd * self->r_f);
    unsigned f = 0;
    out->rudder = ctrl_clamp(ur, self->fin_limit, CTRL_SAT_RUDDER, &f);
    integrate(&self->i_heading, e_psi, dt, h->ki, ur, (f & CTRL_SAT_RUDDER) != 0);

    /* depth (outer): theta command around the reference's feed-forward pitch */
    const pid_gains_t *d = &self->depth;
    const double e_z = x[MX_Z] - ref->z_d;
    const double th = ref->theta_d - (d->kp * e_z + d->ki * self->i_depth);
    out->theta_cmd = ctrl_clamp(th, ref->theta_max, CTRL_SAT_PITCH, &f);
    integrate(&self->i_depth, e_z, dt, d->ki, th - ref->theta_d, (f & CTRL_SAT_PITCH) != 0);

    /* pitch (inner) */
    const pid_gains_t *p = &self->pitch;
    const double e_th = x[MX_THETA] - out->theta_cmd;
    const double ue = -(p->kp * e_th + p->ki * self->i_pitch + p->kd * self->q_f);
    out->elevator = ctrl_clamp(ue, self->fin_limit, CTRL_SAT_ELEVATOR, &f);
    integrate(&self->i_pitch, e_th, dt, p->ki, ue, (f & CTRL_SAT_ELEVATOR) != 0);

    out->flags |= f;
    out->internal[0] = self->i_heading;
    out->internal[1] = self->i_pitch;
    out->internal[2] = self->i_depth;
}

const ctrl_ops_t ctrl_pid_ops = {
    .name = "pid",
    .n_internal = 3,
    .internal_names = pid_internal,
    .init = pid_init,
    .reset = pid_reset,
    .step = pid_step,
};
