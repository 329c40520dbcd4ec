/* PID heading and cascaded depth/pitch control, gains by pole placement on the design model
 * linearised from the vehicle (design_pid): the designer states damping ratio and natural
 * frequency per loop in config/controller/pid.yaml. */
#include <errno.h>
#include <math.h>
#include <string.h>

#include "ctrl/ctrl.h"
#include "common/log.h"
#include "common/num.h"

static const char *const pid_internal[] = {"i_heading", "i_pitch", "i_depth"};

static int pid_init(void *vself, const ctrl_config_t *cfg, const ctrl_design_t *design,
                    const model_params_t *vehicle)
{
    ctrl_pid_t *self = vself;
    memset(self, 0, sizeof *self);
    self->heading = design->pid[0];
    self->pitch = design->pid[1];
    self->depth = design->pid[2];
    self->tf = cfg->pid.derivative_filter;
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
    const double a = ctrl_lowpass_gain(dt, self->tf);
    self->r_f += a * (x[MX_R] - self->r_f);
    self->q_f += a * (x[MX_Q] - self->q_f);

    /* heading */
    const pid_gains_t *h = &self->heading;
    const double e_psi = num_wrap_pi(x[MX_PSI] - ref->psi_d);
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
