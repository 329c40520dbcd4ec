#include "ctrl/ctrl.h"

#include <errno.h>
#include <math.h>
#include <string.h>

#include "common/log.h"

double ctrl_lowpass_gain(double dt, double tf)
{
    return tf > 0.0 ? dt / (tf + dt) : 1.0;
}

double ctrl_clamp(double v, double lim, unsigned flag, unsigned *flags)
{
    if (v > lim) {
        *flags |= flag;
        return lim;
    }
    if (v < -lim) {
        *flags |= flag;
        return -lim;
    }
    return v;
}

int ctrl_needs_design(int type)
{
    return type == CTRL_TYPE_PID || type == CTRL_TYPE_SMC;
}

int ctrl_init(ctrl_t *self, const ctrl_config_t *cfg, const speed_params_t *speed,
              const model_params_t *vehicle, const ctrl_design_t *design)
{
    static const ctrl_ops_t *const table[] = {&ctrl_pid_ops, &ctrl_fpdc_ops, &ctrl_smc_ops};
    memset(self, 0, sizeof *self);
    if (cfg->type < 0 || cfg->type > CTRL_TYPE_SMC) {
        log_error("ctrl_init: unknown controller type %d", cfg->type);
        return -EINVAL;
    }
    if (ctrl_needs_design(cfg->type) && (design == NULL || design->type != cfg->type)) {
        log_error("ctrl_init: controller '%s' (%s) needs its design%s", cfg->name,
                  cfg->type == CTRL_TYPE_PID ? "pid" : "smc",
                  design == NULL ? "" : ", and the design given is of another type");
        return -EINVAL;
    }
    self->ops = table[cfg->type];
    self->fin_limit = vehicle->fins.limit;
    int rc = self->ops->init(&self->u, cfg, design, vehicle);
    if (rc != 0)
        return rc;
    self->speed.p = *speed;
    self->speed.X_prop = vehicle->prop.X_prop;
    self->speed.u_trim = model_trim_speed(vehicle);
    self->speed.tmin = vehicle->prop.thrust_min;
    self->speed.tmax = vehicle->prop.thrust_max;
    return 0;
}

void ctrl_reset(ctrl_t *self)
{
    self->ops->reset(&self->u);
    self->speed.integ = 0.0;
}

/* Surge speed PI on thrust around the trim thrust; the integral stops while thrust saturates. */
static double speed_step(speed_loop_t *s, double u_d, double u, double dt, unsigned *flags)
{
    const double e = u_d - u;
    double th = s->X_prop + s->p.kp * e + s->p.ki * s->integ;
    const int sat_hi = th > s->tmax, sat_lo = th < s->tmin;
    if (!((sat_hi && e > 0) || (sat_lo && e < 0))) {
        s->integ += e * dt;
        if (s->p.ki > 0.0) {
            const double lim = s->p.i_limit / s->p.ki;
            s->integ = s->integ > lim ? lim : s->integ < -lim ? -lim : s->integ;
        }
    }
    if (sat_hi || sat_lo) {
        *flags |= CTRL_SAT_THRUST;
        th = sat_hi ? s->tmax : s->tmin;
    }
    return th;
}

void ctrl_step(ctrl_t *self, const ctrl_ref_t *ref, const double x[MODEL_NX], double dt,
               ctrl_out_t *out)
{
    ctrl_out_t o;
    memset(&o, 0, sizeof o);
    self->ops->step(&self->u, ref, x, dt, &o);
    const double u_d = isfinite(ref->u_d) ? ref->u_d : self->speed.u_trim;
    o.thrust = speed_step(&self->speed, u_d, x[MX_U], dt, &o.flags);
    /* A non-finite command (from a non-finite measurement, say) becomes the neutral command
     * and raises a flag; the fin limits hold whatever the law computed. */
    if (!isfinite(o.rudder) || !isfinite(o.elevator) || !isfinite(o.thrust)) {
        o.rudder = isfinite(o.rudder) ? o.rudder : 0.0;
        o.elevator = isfinite(o.elevator) ? o.elevator : 0.0;
        o.thrust = isfinite(o.thrust) ? o.thrust : self->speed.X_prop;
        o.flags |= CTRL_NONFINITE;
    }
    o.rudder = ctrl_clamp(o.rudder, self->fin_limit, CTRL_SAT_RUDDER, &o.flags);
    o.elevator = ctrl_clamp(o.elevator, self->fin_limit, CTRL_SAT_ELEVATOR, &o.flags);
    *out = o;
}
