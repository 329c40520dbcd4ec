/**
 * @file design.h
 * @brief Linear design at init: the planes' design models from the one vehicle model, pole
 * placement (Ackermann), the sliding surface (seed Eqs. 20-21) and PID pole placement.
 *
 * LAPACK through LAPACKE does the eigenvalue problems and the LQR's Schur form; the linear
 * solves of the trim, pole placement and the sliding surface are a fixed-order elimination of
 * our own, so those designs are the same bits whatever BLAS LAPACK loads. Offline only: the
 * tools link it, the real-time target does not (it loads a design file, design_file.h).
 */
#ifndef AUV_DESIGN_H
#define AUV_DESIGN_H

#include "ctrl/design_types.h"
#include "model/model.h"

/** States of a plane: heading [v r psi] (n 3), depth [w q z theta] (n 4). */
int design_plane_n(plane_t plane);
/** Index into the 12-state vector of state i of the plane. */
int design_plane_index(plane_t plane, int i);

/** Straight and level flight at a surge speed: where the vehicle stays with constant inputs. */
typedef struct {
    double x[MODEL_NX]; /**< the state: u = U, and v [m/s], w [m/s], phi [rad], theta [rad];
                             positions, psi and the rates zero */
    double rudder;      /**< [rad] */
    double elevator;    /**< [rad] */
    double thrust;      /**< [N] */
    double residual;    /**< largest |derivative| left [m/s^2, rad/s^2, m/s] */
    int iterations;     /**< Newton steps taken */
} design_trim_t;

/**
 * The trim of straight, level flight at surge speed U: v, w, phi, theta, rudder, elevator and
 * thrust such that the six body accelerations and the depth rate are zero (the nonlinear
 * model, Prestero 2001 / seed Eq. 4, by Newton's method). A positively buoyant vehicle
 * (W < B) needs a pitch and an elevator for it; a propeller torque (K_prop) a roll and a
 * rudder.
 * @return 0, or -1 when Newton's method does not converge (t holds its last iterate).
 */
int design_trim(const model_params_t *vehicle, double U, design_trim_t *t);

/** As design_linearize_plane, at the trim t (its state and inputs). */
int design_linearize_plane_at(const model_params_t *vehicle, const design_trim_t *t, plane_t plane,
                              double *A, double *B);

/**
 * Linearises the vehicle at straight flight with surge speed U (fins zero, thrust X_prop)
 * and extracts the plane: A is n x n row-major, B is n (rudder or elevator column).
 * @return 0, or -1 when the right-hand side failed.
 */
int design_linearize_plane(const model_params_t *vehicle, double U, plane_t plane, double *A,
                           double *B);

/**
 * Single-input pole placement (Ackermann): K such that eig(A - B K) = poles (real).
 * @return 0, or -1 when (A, B) is not controllable.
 */
int design_place(const double *A, const double *B, int n, const double *poles, double *K);

/**
 * LQR: K = R^-1 B' P with P the stabilising solution of the algebraic Riccati equation
 * P A + A' P - P B R^-1 B' P + Q = 0 (seed Eqs. 17-19), Q = diag(q), R = r (single input).
 * Solved through the ordered real Schur form of the Hamiltonian (LAPACKE_dgees).
 * @return 0, or -1 when no stabilising solution exists.
 */
int design_lqr(const double *A, const double *B, int n, const double *q, double r, double *K);

/** Eigenvalues of an n x n matrix (LAPACKE_dgeev). 0, or -1. */
int design_eig(const double *A, int n, double *wr, double *wi);

/**
 * The left null vector of a singular A scaled to S_k = 1 (S' A = 0), by a fixed-order
 * elimination (the same bits whatever BLAS is loaded).
 * @return 0, or -1 when A has no left null vector with S_k != 0.
 */
int design_left_null(const double *A, int n, int k, double *S);

/** Characteristic polynomial det(sI - A) = s^n + c[n-1] s^(n-1) + ... + c[0] (c[n] = 1). */
void design_charpoly(const double *A, int n, double *c);

/**
 * PID by pole placement on the plane (A, b) plus the integral of the position state:
 * u = -(kp x[pos] + ki xi + kd x[rate]) with xi' = x[pos]; rate < 0 means no derivative term.
 * The closed loop gets a pair at (zeta, omega_n), with a derivative term one real pole at
 * -ratio * omega_n, and its remaining poles wherever the solve puts them.
 * @param eig_re,eig_im closed-loop eigenvalues (n + 1), may be NULL.
 * @return 0, or -1 when the system is singular or the remaining poles are unstable.
 */
int design_pid(const double *A, const double *b, int n, int pos, int rate, double zeta,
               double omega_n, double ratio, double gains[3], double *eig_re, double *eig_im);

/**
 * PID by LQR (seed Eqs. 17-19) on the same augmented plane as design_pid (the plant plus the
 * integral of the position state), Q = diag(q) with n + 1 weights (the integral's last), R =
 * r. The PID keeps the state-feedback gains on the position, the integral and the rate and
 * drops those on the other states; the closed loop with those three alone is checked.
 * @return 0, or -1 when the Riccati equation has no stabilising solution or the PID part
 * alone leaves the loop unstable.
 */
int design_pid_lqr(const double *A, const double *b, int n, int pos, int rate, const double *q,
                   double r, double gains[3], double *eig_re, double *eig_im);

#endif
