#include "openloop.h"

#include <math.h>
#include <stddef.h>
#include <string.h>

static const cfg_field_t initial_fields[] = {
    CFG_DBL(run_initial_t, x, "x", 0, 0.0, 0.0, 0.0, "m"),
    CFG_DBL(run_initial_t, y, "y", 0, 0.0, 0.0, 0.0, "m"),
    CFG_DBL(run_initial_t, z, "z", CFG_RANGE, 0.0, 11000.0, 0.0, "m"),
    CFG_DEGF(run_initial_t, phi, "phi_deg", CFG_RANGE, -180.0, 180.0, 0.0, "deg"),
    CFG_DEGF(run_initial_t, theta, "theta_deg", CFG_RANGE | CFG_LO_EXCL | CFG_HI_EXCL, -90.0, 90.0,
             0.0, "deg"),
    CFG_DEGF(run_initial_t, psi, "psi_deg", CFG_RANGE, -360.0, 360.0, 0.0, "deg"),
    CFG_DBL(run_initial_t, u, "u", CFG_RANGE, -5.0, 5.0, NAN, "m/s"),
};
const cfg_schema_t run_initial_schema = CFG_SCHEMA("initial", initial_fields, NULL);

static const char *const kind_names[] = {"direct", "zigzag", "turning", NULL};

static const cfg_field_t maneuver_fields[] = {
    CFG_ENUMF(maneuver_t, kind, "kind", CFG_REQ, kind_names, 0),
    CFG_DBL(maneuver_t, duration, "duration", CFG_REQ | CFG_POS | CFG_HAS_HI, 0.0, 86400.0, 0.0,
            "s"),
    CFG_DBL(maneuver_t, start, "start", CFG_NONNEG, 0.0, 0.0, 0.0, "s"),
    CFG_DEGF(maneuver_t, rudder, "rudder_deg", CFG_RANGE, -90.0, 90.0, 20.0, "deg"),
    CFG_DEGF(maneuver_t, elevator, "elevator_deg", CFG_RANGE, -90.0, 90.0, 0.0, "deg"),
    CFG_DEGF(maneuver_t, switch_heading, "switch_heading_deg", CFG_POS | CFG_HAS_HI, 0.0, 180.0,
             20.0, "deg"),
    CFG_SUBF(maneuver_t, initial, "initial", 0, run_initial_schema),
    CFG_SUBF(maneuver_t, plant, "plant", 0, plant_env_schema),
};
const cfg_schema_t maneuver_schema = CFG_SCHEMA("maneuver", maneuver_fields, NULL);

void run_initial_state(const run_initial_t *ini, const model_params_t *vehicle, double x0[MODEL_NX])
{
    memset(x0, 0, MODEL_NX * sizeof *x0);
    x0[MX_X] = ini->x;
    x0[MX_Y] = ini->y;
    x0[MX_Z] = ini->z;
    x0[MX_PHI] = ini->phi;
    x0[MX_THETA] = ini->theta;
    x0[MX_PSI] = ini->psi;
    x0[MX_U] = isnan(ini->u) ? model_trim_speed(vehicle) : ini->u;
}

void openloop_init(openloop_t *self, const maneuver_t *m, double thrust)
{
    memset(self, 0, sizeof *self);
    self->m = *m;
    self->thrust = thrust;
    self->rudder = m->rudder;
}

void openloop_step(openloop_t *self, double t, const double x[MODEL_NX], fin_cmd_t *cmd)
{
    const maneuver_t *m = &self->m;
    cmd->rudder = 0.0;
    cmd->elevator = 0.0;
    cmd->thrust = self->thrust;
    if (m->kind == OL_DIRECT || t < m->start)
        return;
    if (!self->started) {
        self->started = 1;
        self->psi0 = x[MX_PSI];
    }
    cmd->elevator = m->elevator;
    if (m->kind == OL_TURNING) {
        cmd->rudder = m->rudder;
        return;
    }
    /* Zig-zag: a positive rudder turns to port (psi decreases); toggle each time the
     * heading deviation reaches the switching angle on the side the rudder drives to. */
    const double dev = x[MX_PSI] - self->psi0;
    if (self->rudder > 0.0 && dev <= -m->switch_heading)
        self->rudder = -fabs(m->rudder);
    else if (self->rudder < 0.0 && dev >= m->switch_heading)
        self->rudder = fabs(m->rudder);
    cmd->rudder = self->rudder;
}
