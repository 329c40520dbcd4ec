/* The controllers' linear design (offline, LAPACKE) and the writer of design files.
 * SMC, per plane: the design model (A, B) linearised from the vehicle at trim (or given
 * explicitly, e.g. the seed's a11..b21), K placing one pole at zero and the others as
 * configured (or LQR, Eqs. 17-19), S the left eigenvector of A - BK for the zero eigenvalue
 * (Eqs. 20-21), scaled so that sigma reads as a heading error in rad or a depth error in m.
 * PID: pole placement per loop on the design model (design_pid). */
#include "design/ctrl_design.h"

#include <errno.h>
#include <math.h>
#include <pthread.h>
#include <stdio.h>
#include <string.h>

#include "ctrl/design_file.h"
#include "common/log.h"
#include "common/num.h"
#include "common/paths.h"
#include "common/version.h"

/* OpenBLAS, where it provides LAPACK, chooses its code path by its thread count, so that a
 * process bound to one core (under mpirun) and one with two cores got different last bits.
 * One thread everywhere: the same numbers in every setting, and no BLAS thread woken for
 * these 5x5 problems. Weak: absent with the reference BLAS, where the calls are skipped.
 *
 * Setting the count is not enough: OpenBLAS starts its worker threads in its library
 * constructor, before main, and an idle worker spins in sched_yield for about 2^28 cycles
 * before it sleeps. In auv-sim's 0.1 s runs on two cores that worker took a core from the
 * CSV writer (a quarter of a run's samples in sched_yield). The environment comes too late
 * to stop it too: the variable must be set before the constructor, and glibc resets environ
 * after an executable's .preinit_array runs. So the pool is shut down here, once the count
 * is 1: blas_thread_shutdown_ is what OpenBLAS's own fork handler calls (it joins the
 * workers). Once per process (pthread_once: the GA and auv-mc design in several threads at
 * once): openblas_set_num_threads starts the pool again where it finds it shut down, so
 * calling both at every design made and joined a thread per design (25 threads made by 20
 * runs of auv-mc against 9). With the count at 1, no later LAPACK call uses the pool.
 * That is OpenBLAS's pthreads build (openblas_get_parallel() == 1, Debian's default). Its
 * OpenMP build keeps the count per calling thread (omp_set_num_threads), so there every
 * design sets it in its own thread, as before, and no pool is shut down; its serial build
 * has no threads to set. */
extern void openblas_set_num_threads(int n) __attribute__((weak));
extern int openblas_get_parallel(void) __attribute__((weak));
extern int blas_thread_shutdown_(void) __attribute__((weak));

static void blas_pool_down(void)
{
    openblas_set_num_threads(1);
    if (blas_thread_shutdown_ != NULL)
        blas_thread_shutdown_();
}

static void blas_one_thread(void)
{
    static pthread_once_t once = PTHREAD_ONCE_INIT;
    if (openblas_set_num_threads == NULL)
        return; /* not OpenBLAS */
    const int parallel = openblas_get_parallel != NULL ? openblas_get_parallel() : -1;
    if (parallel == 1)
        pthread_once(&once, blas_pool_down);
    else if (parallel != 0)
        openblas_set_num_threads(1); /* OpenMP (2), or a build that does not say */
}

int smc_design_trim(const smc_params_t *p, const model_params_t *vehicle, design_trim_t *t)
{
    const double U = isnan(p->design_speed) ? model_trim_speed(vehicle) : p->design_speed;
    if (p->trim == SMC_TRIM_NONE) { /* straight flight, fins at zero, nominal thrust */
        memset(t, 0, sizeof *t);
        t->x[MX_U] = U;
        t->thrust = vehicle->prop.X_prop;
        return 0;
    }
    if (design_trim(vehicle, U, t) != 0) {
        log_error("smc: no trim of level flight at %.4f m/s: Newton's method stopped with a "
                  "residual of %g after %d steps",
                  U, t->residual, t->iterations);
        return -EINVAL;
    }
    const double lim = vehicle->fins.limit;
    if (fabs(t->rudder) > lim || fabs(t->elevator) > lim) {
        log_error("smc: level flight at %.4f m/s needs a rudder of %.2f deg and an elevator of "
                  "%.2f deg, beyond the fin limit of %.2f deg",
                  U, t->rudder / NUM_DEG, t->elevator / NUM_DEG, lim / NUM_DEG);
        return -EINVAL;
    }
    return 0;
}

int smc_design_plane(smc_plane_t *pl, plane_t plane, const smc_params_t *p,
                     const smc_plane_params_t *pp, const model_params_t *vehicle)
{
    const char *name = plane == PLANE_HEADING ? "heading" : "depth";
    const int n = design_plane_n(plane);
    memset(pl, 0, sizeof *pl);
    pl->n = n;
    pl->plane = plane;
    design_trim_t trim;
    if (smc_design_trim(p, vehicle, &trim) != 0)
        return -EINVAL;
    if (p->design_model == SMC_MODEL_EXPLICIT) {
        memcpy(pl->A, pp->A, (size_t)(n * n) * sizeof *pl->A);
        memcpy(pl->B, pp->B, (size_t)n * sizeof *pl->B);
    } else if (design_linearize_plane_at(vehicle, &trim, plane, pl->A, pl->B) != 0) {
        log_error("smc: %s plane: linearising the vehicle failed", name);
        return -EINVAL;
    }
    /* the operating point: the law acts on the deviations from it (A and B hold there) and
     * feeds the trim fin forward; psi and z do not enter the model (zero columns) */
    for (int i = 0; i < n; i++) {
        const int k = design_plane_index(plane, i);
        pl->x_trim[i] = k == MX_PSI || k == MX_Z ? 0.0 : trim.x[k];
    }
    pl->u_trim = plane == PLANE_HEADING ? trim.rudder : trim.elevator;
    if (pp->n_lqr_q > 0) {
        /* LQR (Eqs. 17-19) on the plane without psi / z: those states have zero columns in A
         * and stay unweighted and unfed, which keeps the pole at zero that Eq. 20 needs */
        double Ar[DESIGN_MAXN * DESIGN_MAXN], Br[DESIGN_MAXN], Kr[DESIGN_MAXN];
        const int m = n - 1;
        for (int i = 0, ii = 0; i < n; i++) {
            if (i == 2)
                continue;
            for (int j = 0, jj = 0; j < n; j++) {
                if (j == 2)
                    continue;
                Ar[m * ii + jj++] = pl->A[n * i + j];
            }
            Br[ii++] = pl->B[i];
        }
        if (design_lqr(Ar, Br, m, pp->lqr_q, pp->lqr_r, Kr) != 0) {
            log_error("smc: %s plane: the Riccati equation has no stabilising solution for "
                      "these LQR weights",
                      name);
            return -EINVAL;
        }
        for (int j = 0, jj = 0; j < n; j++)
            pl->K[j] = j == 2 ? 0.0 : Kr[jj++];
    } else {
        double poles[DESIGN_MAXN] = {0.0}; /* one pole at zero, Eq. 20 */
        for (int i = 0; i < n - 1; i++)
            poles[i + 1] = pp->poles[i];
        if (design_place(pl->A, pl->B, n, poles, pl->K) != 0) {
            log_error("smc: %s plane: the design model is not controllable from its fin", name);
            return -EINVAL;
        }
    }
    double Acl[DESIGN_MAXN * DESIGN_MAXN];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++)
            Acl[n * i + j] = pl->A[n * i + j] - pl->B[i] * pl->K[j];
    if (design_eig(Acl, n, pl->eig_re, pl->eig_im) != 0) {
        log_error("smc: %s plane: LAPACKE_dgeev on A - BK failed", name);
        return -EINVAL;
    }
    /* S: the left null vector of A - BK (Eq. 21) with the psi (heading) or z (depth)
     * coefficient 1: sigma then reads as a heading error in rad or a depth error in m, and
     * phi and eta have those units */
    if (design_left_null(Acl, n, 2, pl->S) != 0) {
        log_error("smc: %s plane: A - BK has no left null vector with a %s coefficient (it is "
                  "not singular, or its null space is not one line): no sliding surface",
                  name, plane == PLANE_HEADING ? "heading" : "depth");
        return -EINVAL;
    }
    pl->SB = 0.0;
    for (int i = 0; i < n; i++)
        pl->SB += pl->S[i] * pl->B[i];
    if (fabs(pl->SB) < 1e-9) {
        log_error("smc: %s plane: S'B = %g, the fin cannot move sigma", name, pl->SB);
        return -EINVAL;
    }
    pl->eta = pp->eta;
    pl->phi = pp->phi;
    pl->switching = pp->switching;
    return 0;
}

static int design_loop(const char *name, const double *A, const double *B, int n, int pos, int rate,
                       int method, const pid_loop_design_t *d, pid_gains_t *g)
{
    double k[3], re[DESIGN_MAXN] = {NAN}, im[DESIGN_MAXN] = {NAN};
    if (method == PID_LQR) {
        if (design_pid_lqr(A, B, n, pos, rate, d->lqr_q, d->lqr_r, k, re, im) != 0) {
            log_error("pid: %s loop: LQR gives no stabilising PID for these weights (the "
                      "Riccati equation has no solution, or the PID part alone of its gains "
                      "leaves a pole at %g%+gj)",
                      name, re[0], im[0]);
            return -EINVAL;
        }
    } else if (design_pid(A, B, n, pos, rate, d->zeta, d->omega_n, d->real_pole_ratio, k, re, im) !=
               0) {
        log_error("pid: %s loop: pole placement for zeta %g, omega_n %g rad/s leaves an "
                  "unstable or singular closed loop (a pole at %g%+gj); choose a lower omega_n",
                  name, d->zeta, d->omega_n, re[0], im[0]);
        return -EINVAL;
    }
    g->kp = k[0];
    g->ki = k[1];
    g->kd = k[2];
    return 0;
}

static int pid_design(const pid_params_t *p, const model_params_t *vehicle, double U,
                      pid_gains_t g[3])
{
    double A[16], B[4];
    /* heading: [v r psi], rudder; kp on psi (2), kd on r (1) */
    if (design_linearize_plane(vehicle, U, PLANE_HEADING, A, B) != 0 ||
        design_loop("heading", A, B, 3, 2, 1, p->method, &p->heading, &g[0]) != 0)
        return -EINVAL;
    /* pitch: [w q theta] of the depth plane without z, elevator; kp on theta, kd on q */
    double Ad[16], Bd[4], Ap[9], Bp[3];
    if (design_linearize_plane(vehicle, U, PLANE_DEPTH, Ad, Bd) != 0)
        return -EINVAL;
    const int keep[3] = {0, 1, 3}; /* w q theta of [w q z theta] */
    for (int i = 0; i < 3; i++) {
        for (int j = 0; j < 3; j++)
            Ap[3 * i + j] = Ad[4 * keep[i] + keep[j]];
        Bp[i] = Bd[keep[i]];
    }
    if (design_loop("pitch", Ap, Bp, 3, 2, 1, p->method, &p->pitch, &g[1]) != 0)
        return -EINVAL;
    /* depth: the outer loop on the kinematics zdot = -U theta (the inner loop is faster) */
    const double Az[1] = {0.0}, Bz[1] = {-U};
    if (design_loop("depth", Az, Bz, 1, 0, -1, p->method, &p->depth, &g[2]) != 0)
        return -EINVAL;
    return 0;
}

int ctrl_design(const ctrl_config_t *cfg, const model_params_t *vehicle, ctrl_design_t *out)
{
    memset(out, 0, sizeof *out);
    out->type = cfg->type;
    if (design_file_digests(cfg, vehicle, out->vehicle_digest, out->controller_digest) != 0) {
        log_error("ctrl_design: sodium_init failed: cannot digest the inputs");
        return -EIO;
    }
    blas_one_thread();
    if (cfg->type == CTRL_TYPE_SMC) {
        const smc_params_t *p = &cfg->smc;
        out->design_speed = isnan(p->design_speed) ? model_trim_speed(vehicle) : p->design_speed;
        if (smc_design_plane(&out->smc[0], PLANE_HEADING, p, &p->heading, vehicle) != 0 ||
            smc_design_plane(&out->smc[1], PLANE_DEPTH, p, &p->depth, vehicle) != 0)
            return -EINVAL;
    } else if (cfg->type == CTRL_TYPE_PID) {
        const pid_params_t *p = &cfg->pid;
        out->design_speed = isnan(p->design_speed) ? model_trim_speed(vehicle) : p->design_speed;
        if (pid_design(p, vehicle, out->design_speed, out->pid) != 0)
            return -EINVAL;
    }
    return 0;
}

int ctrl_design_init(ctrl_t *self, const ctrl_config_t *cfg, const speed_params_t *speed,
                     const model_params_t *vehicle)
{
    ctrl_design_t d;
    const int rc = ctrl_design(cfg, vehicle, &d);
    return rc != 0 ? rc : ctrl_init(self, cfg, speed, vehicle, &d);
}

static void put_vec(FILE *f, const char *ind, const char *key, const double *v, int n)
{
    fprintf(f, "%s%s: [", ind, key);
    for (int i = 0; i < n; i++)
        fprintf(f, "%s%.17g", i ? ", " : "", v[i]);
    fputs("]\n", f);
}

static void put_plane(FILE *f, const char *name, const char *states, const smc_plane_t *pl)
{
    const int n = pl->n;
    fprintf(f, "  %s:  # states %s\n", name, states);
    put_vec(f, "    ", "A", pl->A, n * n);
    put_vec(f, "    ", "B", pl->B, n);
    put_vec(f, "    ", "K", pl->K, n);
    put_vec(f, "    ", "S", pl->S, n);
    fprintf(f, "    SB: %.17g\n", pl->SB);
    put_vec(f, "    ", "x_trim", pl->x_trim, n);
    fprintf(f, "    u_trim: %.17g  # rad\n", pl->u_trim);
    put_vec(f, "    ", "eig_re", pl->eig_re, n);
    put_vec(f, "    ", "eig_im", pl->eig_im, n);
}

int design_file_write(const char *path, const ctrl_design_t *d, const char *controller_name,
                      const char *made_from)
{
    char tmp[1024], vh[2 * CFG_DIGEST_BYTES + 1], ch[2 * CFG_DIGEST_BYTES + 1];
    if (snprintf(tmp, sizeof tmp, "%s.tmp", path) >= (int)sizeof tmp) {
        log_error("design file name too long: %s", path);
        return -1;
    }
    FILE *f = fopen(tmp, "w");
    if (f == NULL) {
        log_error("cannot write %s: %s", tmp, strerror(errno));
        return -1;
    }
    cfg_digest_hex(d->vehicle_digest, vh);
    cfg_digest_hex(d->controller_digest, ch);
    static const char *const types[] = {"pid", "fpdc", "smc"};
    fprintf(f,
            "# Design file: the linear design of controller \"%s\", made offline by auv-design %s\n"
            "# (LAPACKE) for auv-target, which links no LAPACK. Generated: do not edit; redo with\n"
            "#   %s\n"
            "# The digests tie it to the vehicle and controller documents it was made from: the\n"
            "# target refuses it for any other. SI units and radians.\n",
            controller_name, auv_version(), made_from);
    fprintf(f, "format: %d\ntype: %s\ncontroller: \"%s\"\n", DESIGN_FILE_FORMAT, types[d->type],
            controller_name);
    fprintf(f, "design_speed: %.17g  # m/s\nvehicle_digest: \"%s\"\ncontroller_digest: \"%s\"\n",
            d->design_speed, vh, ch);
    if (d->type == CTRL_TYPE_SMC) {
        fputs("smc:\n", f);
        put_plane(f, "heading", "[v, r, psi]", &d->smc[0]);
        put_plane(f, "depth", "[w, q, z, theta]", &d->smc[1]);
    } else if (d->type == CTRL_TYPE_PID) {
        static const char *const loops[3] = {"heading", "pitch", "depth"};
        fputs("pid:\n", f);
        for (int k = 0; k < 3; k++)
            fprintf(f, "  %s: {kp: %.17g, ki: %.17g, kd: %.17g}\n", loops[k], d->pid[k].kp,
                    d->pid[k].ki, d->pid[k].kd);
    }
    if (ferror(f) | (fclose(f) != 0)) {
        log_error("writing %s failed: %s", tmp, strerror(errno));
        remove(tmp);
        return -1;
    }
    if (rename(tmp, path) != 0) {
        log_error("cannot rename %s to %s: %s", tmp, path, strerror(errno));
        remove(tmp);
        return -1;
    }
    return 0;
}
