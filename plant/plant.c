#include "plant/plant.h"

#include <errno.h>
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>

#include "common/fmtd.h"
#include "common/log.h"

static int plant_rhs(double t, const double *y, double *ydot, void *user)
{
    plant_t *s = user;
    model_input_t in;
    double tau[2];
    in.rudder = s->lag ? y[MODEL_NX] : s->servo.rudder;
    in.elevator = s->lag ? y[MODEL_NX + 1] : s->servo.elevator;
    /* fault injection: a NaN input reaches model_rhs, whose finiteness check must catch it */
    in.thrust = s->fault_nan && t >= s->fault_nan_t ? NAN : s->servo.thrust;
    dist_eval(&s->dist, t, tau);
    in.tau_d[0] = tau[0];
    in.tau_d[1] = tau[1];
    in.tau_d[2] = in.tau_d[3] = in.tau_d[4] = in.tau_d[5] = 0.0;
    memcpy(in.current_ned, s->current_ned, sizeof in.current_ned);
    if (model_rhs(&s->model, y, &in, ydot) != 0) {
        /* non-finite: stop rather than let CVODE grind to CV_TOO_MUCH_WORK. Kept, because
         * CVODE does not always say so: depending on where its step stands it reports this
         * as CV_RHSFUNC_FAIL or, having cut h to nothing, as CV_CONV_FAILURE. */
        if (isnan(s->rhs_bad_t))
            s->rhs_bad_t = t;
        return -1;
    }
    if (s->lag) {
        const double tc = s->model.p.fins.time_constant;
        ydot[MODEL_NX] = (s->servo.rudder - y[MODEL_NX]) / tc;
        ydot[MODEL_NX + 1] = (s->servo.elevator - y[MODEL_NX + 1]) / tc;
    }
    return 0;
}

int plant_init(plant_t *self, const model_params_t *vehicle, const plant_settings_t *set,
               const plant_env_t *env, double t0, const double x0[MODEL_NX])
{
    memset(self, 0, sizeof *self);
    int rc = model_init(&self->model, vehicle, &env->unc);
    if (rc != 0)
        return rc;
    self->set = *set;
    memcpy(self->current_ned, env->current_ned, sizeof self->current_ned);
    const fin_cmd_t neutral = {0.0, 0.0, vehicle->prop.X_prop};
    actuator_init(&self->act, vehicle, &neutral);
    self->servo = neutral;
    self->cmd = neutral;
    dist_init(&self->dist, &env->dist);
    noise_init(&self->noise, &env->noise);
    self->rhs_bad_t = NAN;
    self->lag = vehicle->fins.time_constant > 0.0;
    self->n = MODEL_NX + (self->lag ? 2 : 0);
    memcpy(self->y, x0, MODEL_NX * sizeof *x0);
    self->t0 = self->t = t0;
    integ_params_t ip = set->integ;
    if (ip.max_step <= 0.0)
        ip.max_step = set->sample_period;
    rc = integ_init(&self->integ, &ip, self->n, plant_rhs, self, t0, self->y);
    if (rc != 0)
        return rc;
    self->u_prev[0] = neutral.rudder;
    self->u_prev[1] = neutral.elevator;
    self->u_prev[2] = neutral.thrust;
    return 0;
}

static void describe_state(const plant_t *s, char *buf, size_t n)
{
    const double *x = s->y;
    snprintf(buf, n,
             "x=%.6g y=%.6g z=%.6g phi=%.6g theta=%.6g psi=%.6g u=%.6g v=%.6g w=%.6g "
             "p=%.6g q=%.6g r=%.6g",
             x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8], x[9], x[10], x[11]);
}

int plant_step(plant_t *self, const fin_cmd_t *cmd)
{
    const double dt = self->set.sample_period;
    self->cmd = *cmd;
    self->act_flags = actuator_sample(&self->act, cmd, dt, &self->servo);
    dist_sample(&self->dist, self->t);

    /* Re-initialise CVODE only where a held input jumps (a step, a toggle, a disturbance
     * window or a fresh random draw); the middle of the period avoids the window edges. */
    double tau[2];
    dist_eval(&self->dist, self->t + 0.5 * dt, tau);
    const double u[5] = {self->servo.rudder, self->servo.elevator, self->servo.thrust, tau[0],
                         tau[1]};
    int jump = 0;
    if (!self->lag)
        jump |= fabs(u[0] - self->u_prev[0]) > self->set.integ.reinit_fin ||
                fabs(u[1] - self->u_prev[1]) > self->set.integ.reinit_fin;
    for (int i = 2; i < 5; i++)
        jump |= fabs(u[i] - self->u_prev[i]) > self->set.integ.reinit_force;
    memcpy(self->u_prev, u, sizeof u);
    if (jump && self->k > 0 && integ_reset(&self->integ, self->t, self->y) != 0) {
        snprintf(self->err, sizeof self->err,
                 "plant: re-initialising the integrator at t = %.6f s failed", self->t);
        return -1;
    }

    const double t_next = self->t0 + (double)(self->k + 1) * dt;
    char msg[400];
    double ynew[MODEL_NX + 2];
    if (integ_advance(&self->integ, t_next, ynew, msg, sizeof msg) != 0) {
        char st[300];
        describe_state(self, st, sizeof st);
        char why[64] = "";
        if (!isnan(self->rhs_bad_t))
            snprintf(why, sizeof why,
                     "the right-hand side was not finite at t = %.6f s: ", self->rhs_bad_t);
        snprintf(self->err, sizeof self->err, "plant: %s%s; last good state at t = %.6f s: %s", why,
                 msg, self->t, st);
        return -1;
    }
    memcpy(self->y, ynew, (size_t)self->n * sizeof *ynew);
    self->k++;
    self->t = t_next;
    return 0;
}

void plant_sample(const plant_t *self, plant_sample_t *out)
{
    double tau[2];
    out->t = self->t;
    memcpy(out->x, self->y, sizeof out->x);
    out->rudder = self->lag ? self->y[MODEL_NX] : self->servo.rudder;
    out->elevator = self->lag ? self->y[MODEL_NX + 1] : self->servo.elevator;
    out->thrust = self->servo.thrust;
    out->cmd = self->cmd;
    dist_eval(&self->dist, self->t, tau);
    out->d_surge = tau[0];
    out->d_sway = tau[1];
    out->act_flags = self->act_flags;
}

void plant_measure(plant_t *self, double y[MODEL_NX])
{
    noise_measure(&self->noise, self->y, y);
}

void plant_free(plant_t *self)
{
    integ_free(&self->integ);
}

/* The plant's columns, shared by every CSV a run writes (auv-sim, auv-table4, auv-plant). */
#define PLANT_CSV_COLUMNS                                                                          \
    "t,x,y,z,phi,theta,psi,u,v,w,p,q,r,rudder,elevator,thrust,rudder_cmd,elevator_cmd,"            \
    "thrust_cmd,d_surge,d_sway,act_flags"

void plant_csv_header_fields(FILE *fp)
{
    fputs(PLANT_CSV_COLUMNS, fp);
}

void plant_csv_header(FILE *fp)
{
    fputs(PLANT_CSV_COLUMNS "\n", fp);
}

void plant_csv_values(double v[PLANT_CSV_NCOLS], const plant_sample_t *s)
{
    v[0] = s->t;
    memcpy(v + 1, s->x, MODEL_NX * sizeof *v);
    const double in[8] = {s->rudder,       s->elevator,   s->thrust,  s->cmd.rudder,
                          s->cmd.elevator, s->cmd.thrust, s->d_surge, s->d_sway};
    memcpy(v + 1 + MODEL_NX, in, sizeof in);
    v[PLANT_CSV_NCOLS - 1] = (double)s->act_flags;
}

char *plant_csv_put(char *p, const plant_sample_t *s)
{
    double v[PLANT_CSV_NCOLS];
    plant_csv_values(v, s);
    for (int i = 0; i < PLANT_CSV_NCOLS - 1; i++) {
        p = fmtd_put(p, v[i]);
        *p++ = ',';
    }
    return fmtd_put_uint(p, s->act_flags);
}

void plant_csv_fields(FILE *f, const plant_sample_t *s)
{
    char line[PLANT_CSV_ROW_MAX];
    fwrite(line, 1, (size_t)(plant_csv_put(line, s) - line), f);
}

void plant_csv_row(FILE *f, const plant_sample_t *s)
{
    char line[PLANT_CSV_ROW_MAX + 1];
    char *e = plant_csv_put(line, s);
    *e++ = '\n';
    fwrite(line, 1, (size_t)(e - line), f);
}
