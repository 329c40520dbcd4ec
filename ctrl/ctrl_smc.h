/**
 * @file ctrl_smc.h
 * @brief Sliding mode control of heading and depth (seed Eqs. 5-25), one plane at a time.
 */
#ifndef AUV_CTRL_SMC_H
#define AUV_CTRL_SMC_H

#include "ctrl/ctrl_cfg.h"
#include "ctrl/design_types.h"

/** One designed plane: model, gains, surface. */
typedef struct {
    int n; /**< states: 3 (heading) or 4 (depth) */
    plane_t plane;
    double A[DESIGN_MAXN * DESIGN_MAXN]; /**< design model, row-major [1/s, ...] */
    double B[DESIGN_MAXN];               /**< input column [per rad of fin] */
    double K[DESIGN_MAXN];               /**< feedback with one pole at zero (pole placement) */
    double S[DESIGN_MAXN];      /**< sliding surface, S'(A - BK) = 0, psi or z coefficient 1 */
    double SB;                  /**< S'B [unit of sigma per s per rad] */
    double x_trim[DESIGN_MAXN]; /**< the plane's states at trim, about which A and B hold:
                                     heading [v r psi] [m/s, rad/s, -], depth [w q z theta]
                                     [m/s, rad/s, -, rad]; psi and z enter as 0 */
    double u_trim;              /**< the fin at trim, the law's feed-forward [rad] */
    double eig_re[DESIGN_MAXN], eig_im[DESIGN_MAXN]; /**< eig(A - BK) */
    double eta;                                      /**< switching gain [unit of sigma / s] */
    double phi;    /**< boundary layer thickness [unit of sigma] */
    int switching; /**< smc_switching_t */
} smc_plane_t;

typedef struct {
    smc_plane_t heading; /**< x = [v r psi], sigma in rad */
    smc_plane_t depth;   /**< x = [w q z theta], sigma in m */
    double fin_limit;    /**< [rad] */
    double tf;           /**< measurement filter's time constant [s]; 0 = none */
    double xh_f[3];      /**< filtered heading states [v r psi] [m/s, rad/s, rad]; NaN: empty */
    double xv_f[4]; /**< filtered depth states [w q z theta] [m/s, rad/s, m, rad]; NaN: empty */
} ctrl_smc_t;

/** The switching function of Eq. 14: sat, sign or tanh of sigma / phi. */
double smc_switch(int kind, double s);

#endif
