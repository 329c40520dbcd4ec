/**
 * @file plant.h
 * @brief The simulated vehicle advanced one sample period at a time.
 *
 * Used by auv-sim, the GA's fitness runs and auv-plant alike: the model (model.h) with plant
 * uncertainty, the actuator stage, the seeded disturbance and sensor noise, and the
 * integrator. Commands are held over each period (ZOH).
 */
#ifndef AUV_PLANT_H
#define AUV_PLANT_H

#include <stdio.h>

#include "plant/actuator.h"
#include "common/cfg.h"
#include "common/fmtd.h"
#include "plant/disturbance.h"
#include "plant/integrator.h"
#include "model/model.h"
#include "plant/noise.h"
#include "plant/plant_cfg.h"

/** One logged sample: what the CSV holds. */
typedef struct {
    double t;           /**< [s] */
    double x[MODEL_NX]; /**< true state [m, rad, m/s, rad/s] */
    double rudder;      /**< applied rudder angle [rad] */
    double elevator;    /**< applied stern plane angle [rad] */
    double thrust;      /**< applied thrust [N] */
    fin_cmd_t cmd;      /**< command as issued [rad, rad, N] */
    double d_surge;     /**< disturbance force at t [N] */
    double d_sway;      /**< [N] */
    unsigned act_flags; /**< ACT_* of the last sample */
} plant_sample_t;

typedef struct {
    model_t model;
    actuator_t act;
    dist_t dist;
    noise_t noise;
    integ_t integ;
    plant_settings_t set;
    double current_ned[3];
    int lag;      /**< 1 when the fins have servo lag (ODE states 12, 13) */
    int n;        /**< ODE dimension, 12 or 14 */
    long k;       /**< samples completed */
    double t0, t; /**< start and current time [s] */
    double y[MODEL_NX + 2];
    fin_cmd_t cmd;   /**< last command issued */
    fin_cmd_t servo; /**< actuator output held over the current period */
    unsigned act_flags;
    double u_prev[5];   /**< held inputs of the previous period, for re-init decisions */
    char err[1152];     /**< why the last plant_step failed (its parts fit: 1,115 at most) */
    int fault_nan;      /**< fault injection (tests): the thrust is NaN from fault_nan_t on */
    double fault_nan_t; /**< [s] */
    double rhs_bad_t;   /**< first time the right-hand side was not finite [s]; NaN: never */
} plant_t;

/**
 * @param x0 initial state; fins start at zero, thrust at X_prop.
 * @return 0, or a negative code (logged at the failing call).
 */
int plant_init(plant_t *self, const model_params_t *vehicle, const plant_settings_t *set,
               const plant_env_t *env, double t0, const double x0[MODEL_NX]);
/**
 * Holds `cmd` (through the actuator stage) over [t, t + dt] and integrates.
 * @return 0, or -1 with self->err naming the time, the integrator's flag and the state.
 */
int plant_step(plant_t *self, const fin_cmd_t *cmd);
/** The current true state and inputs. */
void plant_sample(const plant_t *self, plant_sample_t *out);
/** The measured state (true state plus sensor noise). */
void plant_measure(plant_t *self, double y[MODEL_NX]);
void plant_free(plant_t *self);

/** CSV of a run: header `t,x,y,z,phi,theta,psi,u,v,w,p,q,r,rudder,elevator,thrust,...`. */
void plant_csv_header(FILE *fp);
void plant_csv_row(FILE *fp, const plant_sample_t *s);
/** The same columns without the line end, for writers that append their own columns. */
void plant_csv_header_fields(FILE *fp);
void plant_csv_fields(FILE *fp, const plant_sample_t *s);
/** The plant's columns: 21 doubles, then act_flags (an unsigned integer). */
#define PLANT_CSV_NCOLS 22
/** Room for the fields of one row (22 numbers, their commas). */
#define PLANT_CSV_ROW_MAX (PLANT_CSV_NCOLS * (FMTD_MAX + 1))
/** The values of one row, in the columns' order (act_flags as a double, exactly). */
void plant_csv_values(double v[PLANT_CSV_NCOLS], const plant_sample_t *s);
/**
 * Writes the fields of one row at p (no line end, no NUL): every double as the shortest
 * decimal that reads back to it (common/fmtd.h); returns the end.
 */
char *plant_csv_put(char *p, const plant_sample_t *s);

#endif
