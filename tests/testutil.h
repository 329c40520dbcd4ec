/* Helpers shared by the suites: the default vehicle and plant settings, short runs. */
#ifndef AUV_TESTUTIL_H
#define AUV_TESTUTIL_H

#include <check.h>
#include <string.h>

#include <stdio.h>

#include "common/cfg.h"
#include "eval/closedloop.h"
#include "ctrl/ctrl.h"
#include "ctrl/reference.h"
#include "plant/plant.h"
#include "suites.h"
#include "model/vehicle_cfg.h"

static inline void tu_vehicle(model_params_t *p)
{
    cfg_error_t err;
    ck_assert_msg(vehicle_load(CONFIG_DIR "/vehicle/remus100.yaml", p, NULL, &err) == 0, "%s",
                  err.msg);
}

static inline void tu_settings(plant_settings_t *s)
{
    cfg_error_t err;
    ck_assert_msg(cfg_load_file(CONFIG_DIR "/plant.yaml", "plant", &plant_settings_schema, s, NULL,
                                &err) == 0,
                  "%s", err.msg);
}

static inline void tu_env_none(plant_env_t *env)
{
    cfg_defaults(&plant_env_schema, env);
    cfg_defaults(&dist_schema, &env->dist);
}

/* Level flight at 30 m with surge speed u0. */
static inline void tu_x0(double x0[MODEL_NX], double u0)
{
    memset(x0, 0, MODEL_NX * sizeof *x0);
    x0[MX_Z] = 30.0;
    x0[MX_U] = u0;
}

/* A controller file from config/controller. */
static inline void tu_controller(const char *name, ctrl_config_t *c)
{
    cfg_error_t err;
    char path[256];
    snprintf(path, sizeof path, CONFIG_DIR "/controller/%s.yaml", name);
    ck_assert_msg(cfg_load_file(path, "controller", &ctrl_schema, c, NULL, &err) == 0, "%s",
                  err.msg);
}

static inline void tu_speed(speed_params_t *s)
{
    cfg_error_t err;
    ck_assert_msg(cfg_load_file(CONFIG_DIR "/controller/speed.yaml", "speed", &speed_schema, s,
                                NULL, &err) == 0,
                  "%s", err.msg);
}

static inline void tu_scenario(const char *name, sim_scenario_t *s)
{
    cfg_error_t err;
    char path[256];
    snprintf(path, sizeof path, CONFIG_DIR "/scenario/%s.yaml", name);
    ck_assert_msg(sim_scenario_load(path, s, NULL, &err) == 0, "%s", err.msg);
}

/* Runs a controller (as loaded, perhaps changed) on a scenario file, optionally without
 * sensor noise, with the shipped vehicle, plant settings and speed loop. */
static inline void tu_run_with(const ctrl_config_t *c, const char *scn, int no_noise,
                               cl_trace_t *tr, sim_scenario_t *s_out)
{
    model_params_t v;
    plant_settings_t set;
    speed_params_t sp;
    tu_vehicle(&v);
    tu_settings(&set);
    tu_speed(&sp);
    tu_scenario(scn, s_out);
    if (no_noise)
        cfg_defaults(&noise_schema, &s_out->plant.noise);
    const cl_setup_t su = {&v, &set, s_out, c, &sp};
    char err[512];
    ck_assert_msg(closedloop_run(&su, NULL, tr, NULL, err, sizeof err) == 0, "%s", err);
}

/* Runs a controller file on a scenario file (optionally without sensor noise). */
static inline void tu_run(const char *ctrl, const char *scn, int no_noise, cl_trace_t *tr,
                          sim_scenario_t *s_out)
{
    ctrl_config_t c;
    tu_controller(ctrl, &c);
    tu_run_with(&c, scn, no_noise, tr, s_out);
}

#endif
