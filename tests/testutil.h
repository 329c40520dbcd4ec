/* Helpers shared by the suites: the default vehicle and plant settings, short runs. */
#ifndef AUV_TESTUTIL_H
#define AUV_TESTUTIL_H

#include <check.h>
#include <string.h>

#include "cfg.h"
#include "plant.h"
#include "suites.h"
#include "vehicle_cfg.h"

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

#endif
