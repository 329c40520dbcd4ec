/**
 * @file ctrl.h
 * @brief One interface for the four heading/depth controllers (PID, FPDC, SMC, GA-tuned SMC).
 *
 * Every controller is a table of functions over its own `self` struct (Crazyflie style):
 * init (from the config, the vehicle and the design the offline tools made: see
 * ctrl_design.h; it may log and allocates nothing),
 * reset (back to the initial state, bumpless), and a pure step that takes the reference,
 * the measured state and dt, and writes its output last. A step never allocates, prints,
 * locks or reads a clock. Conventional and GA-tuned SMC are one implementation with two
 * parameter files.
 *
 * Sign conventions (the reference file): positive rudder turns to port (psi decreases),
 * positive elevator pitches nose down (dives). Depth z is positive down.
 */
#ifndef AUV_CTRL_H
#define AUV_CTRL_H

#include <stddef.h>
#include <stdint.h>

#include "common/cfg.h"
#include "ctrl/ctrl_cfg.h"
#include "model/model.h"
/* the controllers' self structs, public so that a caller can hold one in static storage */
#include "ctrl/ctrl_fpdc.h"
#include "ctrl/ctrl_pid.h"
#include "ctrl/ctrl_smc.h"

#define CTRL_MAX_INTERNAL 6

/** What the vehicle should do now (from the reference generator). */
typedef struct {
    double psi_d;      /**< desired heading [rad] */
    double r_d;        /**< desired yaw rate [rad/s] */
    double z_d;        /**< desired depth [m] */
    double zdot_d;     /**< desired depth rate [m/s] */
    double theta_d;    /**< desired pitch, feed-forward of a depth change [rad] */
    double thetadot_d; /**< its rate [rad/s] */
    double u_d;        /**< desired surge speed [m/s] */
    double theta_max;  /**< pitch command limit, Table II [rad] */
} ctrl_ref_t;

enum {
    CTRL_SAT_RUDDER = 1u << 0,   /**< rudder command clipped at the fin limit */
    CTRL_SAT_ELEVATOR = 1u << 1, /**< elevator command clipped at the fin limit */
    CTRL_SAT_THRUST = 1u << 2,   /**< thrust clipped at its limits */
    CTRL_SAT_PITCH = 1u << 3,    /**< cascade pitch command clipped at theta_max */
    CTRL_NONFINITE = 1u << 4,    /**< a non-finite command was replaced by a safe value */
    CTRL_FAILSAFE = 1u << 5      /**< the command is the failsafe (neutral) command */
};

/** A controller's output for one sample. */
typedef struct {
    double rudder;    /**< rudder command, within the fin limit [rad] */
    double elevator;  /**< elevator command, within the fin limit [rad] */
    double thrust;    /**< thrust command, within the thrust limits [N] */
    double theta_cmd; /**< pitch the depth loop asks for (cascades) or theta_d [rad] */
    unsigned flags;   /**< CTRL_* */
    double internal[CTRL_MAX_INTERNAL]; /**< logged intermediates, see ops->internal_names */
} ctrl_out_t;

/**
 * What the linear design made for a controller: the SMC's design models and sliding surfaces,
 * or the PID's gains. Made offline (ctrl_design.h, LAPACKE), by the tools in-process or by
 * auv-design into a design file that the target loads (design_file.h): the target links no
 * LAPACK. The digests name the inputs it was made from (cfg_digest of the vehicle document and
 * of the controller's design inputs), so that a design is never used for another vehicle.
 */
typedef struct {
    int type;            /**< ctrl_type_t it was made for */
    double design_speed; /**< surge speed of the design model [m/s] */
    smc_plane_t smc[2];  /**< SMC: heading and depth planes (eta, phi unused: from the config) */
    pid_gains_t pid[3];  /**< PID: heading, pitch and depth loop gains */
    uint8_t vehicle_digest[CFG_DIGEST_BYTES];    /**< of the vehicle document */
    uint8_t controller_digest[CFG_DIGEST_BYTES]; /**< of ctrl_design_inputs() */
} ctrl_design_t;

/** The function table of one controller type. */
typedef struct {
    const char *name;
    size_t n_internal;
    const char *const *internal_names; /**< CSV column names of out->internal[] */
    /** Prepares the controller from its config and design (NULL for FPDC). 0, or a negative
     * code with one message logged. */
    int (*init)(void *self, const ctrl_config_t *cfg, const ctrl_design_t *design,
                const model_params_t *vehicle);
    /** Clears integrators, filters and memories (bumpless restart). */
    void (*reset)(void *self);
    /** Computes rudder, elevator and theta_cmd (thrust is the speed loop's). */
    void (*step)(void *self, const ctrl_ref_t *ref, const double x[MODEL_NX], double dt,
                 ctrl_out_t *out);
} ctrl_ops_t;

extern const ctrl_ops_t ctrl_pid_ops;
extern const ctrl_ops_t ctrl_fpdc_ops;
extern const ctrl_ops_t ctrl_smc_ops;

/** The surge speed PI loop on thrust shared by all controllers. */
typedef struct {
    speed_params_t p;
    double X_prop;     /**< thrust feed-forward at the trim speed [N] */
    double u_trim;     /**< [m/s] */
    double tmin, tmax; /**< thrust limits [N] */
    double integ;      /**< integral of the speed error [m] */
} speed_loop_t;

/** A ready controller: the chosen table, its state, and the speed loop. */
typedef struct {
    const ctrl_ops_t *ops;
    union {
        ctrl_pid_t pid;
        ctrl_fpdc_t fpdc;
        ctrl_smc_t smc;
    } u;
    speed_loop_t speed;
    double fin_limit; /**< [rad] */
} ctrl_t;

/**
 * Prepares the controller of `cfg` for `vehicle` from its design (NULL for FPDC), which must
 * be of the same type (ctrl_design_check() tells whether it was made for these inputs).
 * @return 0, or a negative code (logged once).
 */
int ctrl_init(ctrl_t *self, const ctrl_config_t *cfg, const speed_params_t *speed,
              const model_params_t *vehicle, const ctrl_design_t *design);
/** Whether a controller type needs a design (PID, SMC) or none (FPDC). */
int ctrl_needs_design(int type);
void ctrl_reset(ctrl_t *self);
/** One sample: heading/depth law, speed loop, limits and the non-finite guard. */
void ctrl_step(ctrl_t *self, const ctrl_ref_t *ref, const double x[MODEL_NX], double dt,
               ctrl_out_t *out);

/** Clamps v to [-lim, lim]; sets `flag` in *flags when it clipped. */
double ctrl_clamp(double v, double lim, unsigned flag, unsigned *flags);

/** The gain of a first-order filter x_f += a (x - x_f) over dt [s] with time constant tf [s]
 * (backward Euler, a = dt / (tf + dt)); 1 (no filter) when tf is not positive. The PID's
 * derivative filter and the SMC's measurement filter. */
double ctrl_lowpass_gain(double dt, double tf);

#endif
