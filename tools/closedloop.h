/**
 * @file closedloop.h
 * @brief A closed-loop run in one process: scenario references, measured state, the same
 * controller code the target runs, the plant; optional CSV and an in-memory trace.
 */
#ifndef AUV_CLOSEDLOOP_H
#define AUV_CLOSEDLOOP_H

#include <stddef.h>
#include <signal.h>
#include <stdio.h>

#include "ctrl.h"
#include "plant.h"
#include "reference.h"

/** Per-sample record kept for metrics and tests. */
typedef struct {
    double t;                          /**< [s] */
    double psi, z, theta, u;           /**< true state [rad, m, rad, m/s] */
    double psi_d, z_d, theta_d;        /**< references [rad, m, rad] */
    double theta_cmd;                  /**< pitch the depth loop asked for [rad] */
    double rudder, elevator;           /**< commands [rad] */
    double sigma_heading, sigma_depth; /**< SMC surfaces (0 for others) [rad, m] */
    unsigned flags;                    /**< CTRL_* */
} cl_sample_t;

typedef struct {
    cl_sample_t *s; /**< n samples, malloc'd by closedloop_run */
    size_t n;
} cl_trace_t;

typedef struct {
    const model_params_t *vehicle;
    const plant_settings_t *settings;
    const scenario_t *scenario;
    const ctrl_config_t *controller;
    const speed_params_t *speed;
} cl_setup_t;

/**
 * Runs the scenario to its end (or until *stop becomes non-zero).
 * @param csv   CSV output (auv-sim columns, then references and internals), may be NULL
 * @param trace filled when not NULL; free with closedloop_free
 * @return 0, 1 when stopped early by *stop, or -1 with err set (init or integration failure).
 */
int closedloop_run(const cl_setup_t *setup, FILE *csv, cl_trace_t *trace,
                   volatile const sig_atomic_t *stop, char *err, size_t errsz);
void closedloop_free(cl_trace_t *trace);

#endif
