#include "design/design.h"

#include <lapacke.h>
#include <math.h>
#include <string.h>

static const int heading_idx[3] = {MX_V, MX_R, MX_PSI};
static const int depth_idx[4] = {MX_W, MX_Q, MX_Z, MX_THETA};

int design_plane_n(plane_t plane)
{
    return plane == PLANE_HEADING ? 3 : 4;
}

int design_plane_index(plane_t plane, int i)
{
    return plane == PLANE_HEADING ? heading_idx[i] : depth_idx[i];
}

/* J z = F (N x N, row-major), Gaussian elimination with partial pivoting, in place (F
 * becomes z). Written out rather than LAPACKE_dgesv for every solve that makes the shipped
 * controllers (the trim's Newton step, Ackermann's C^-T e_n, the PID's gains by pole
 * placement, the sliding surface; the LQR designs still use LAPACK's Schur form): the
 * BLAS that LAPACK happens to load (OpenBLAS, or the reference BLAS) must not choose their last
 * ulp, which the closed loop carries into the 12th digit of its figures (the trim's goes
 * through finite differences into A and B). This loop's order of operations is fixed, so the
 * designs are the same bits everywhere. Returns -1 on a zero pivot. */
static int solve_fixed(double *J, double *F, int N)
{
    for (int c = 0; c < N; c++) {
        int p = c;
        for (int r = c + 1; r < N; r++)
            if (fabs(J[N * r + c]) > fabs(J[N * p + c]))
                p = r;
        if (J[N * p + c] == 0.0)
            return -1;
        if (p != c) {
            for (int k = 0; k < N; k++) {
                const double tmp = J[N * c + k];
                J[N * c + k] = J[N * p + k];
                J[N * p + k] = tmp;
            }
            const double tmp = F[c];
            F[c] = F[p];
            F[p] = tmp;
        }
        for (int r = c + 1; r < N; r++) {
            const double f = J[N * r + c] / J[N * c + c];
            for (int k = c; k < N; k++)
                J[N * r + k] -= f * J[N * c + k];
            F[r] -= f * F[c];
        }
    }
    for (int c = N - 1; c >= 0; c--) {
        double s = F[c];
        for (int k = c + 1; k < N; k++)
            s -= J[N * c + k] * F[k];
        F[c] = s / J[N * c + c];
    }
    return 0;
}

int design_trim(const model_params_t *vehicle, double U, design_trim_t *t)
{
    model_t m;
    memset(t, 0, sizeof *t);
    if (model_init(&m, vehicle, NULL) != 0)
        return -1;
    /* unknowns z = [v w phi theta rudder elevator thrust], equations: the six body
     * accelerations and zdot zero (p = q = r = 0: the attitude is constant, so the Euler angle
     * rates are zero too; psi, x, y, z do not enter). Newton on the model's own right-hand
     * side, the Jacobian from model_linearize: 7 x 7, square. */
    static const int rows[7] = {MX_U, MX_V, MX_W, MX_P, MX_Q, MX_R, MX_Z};
    static const int cols[4] = {MX_V, MX_W, MX_PHI, MX_THETA};
    double z[7] = {0, 0, 0, 0, 0, 0, vehicle->prop.X_prop};
    double prev = INFINITY; /* residual of the previous iterate, N or N m (scaled), 1/s */
    int polish = 4;         /* Newton steps allowed after the tolerance is met */
    design_trim_t best;
    memset(&best, 0, sizeof best);
    for (int it = 0; it <= 50; it++) {
        double x[MODEL_NX] = {0}, f[MODEL_NX], Af[MODEL_NX * MODEL_NX], Bf[MODEL_NX * 3];
        x[MX_U] = U;
        for (int k = 0; k < 4; k++)
            x[cols[k]] = z[k];
        model_input_t in;
        memset(&in, 0, sizeof in);
        in.rudder = z[4];
        in.elevator = z[5];
        in.thrust = z[6];
        if (model_rhs(&m, x, &in, f) != 0)
            return -1;
        double F[7], res = 0.0;
        for (int i = 0; i < 7; i++) {
            F[i] = -f[rows[i]];
            res = fmax(res, fabs(F[i]));
        }
        memcpy(t->x, x, sizeof t->x);
        t->rudder = in.rudder;
        t->elevator = in.elevator;
        t->thrust = in.thrust;
        t->residual = res;
        t->iterations = it;
        /* Converged: Newton then runs on to the rounding floor (the residual stops falling
         * by half), so the trim does not depend on where the tolerance cut the last
         * quadratic step, and the LAPACK build's rounding (OpenBLAS against the reference
         * BLAS) moves it by a few ulps only, not by the step's size. */
        if (res < 1e-11 && (polish == 0 || res >= 0.5 * prev)) {
            if (res > prev) { /* the last step added rounding: keep the better iterate */
                memcpy(t, &best, sizeof *t);
            }
            return 0;
        }
        if (res < 1e-11)
            polish--;
        if (res <= prev)
            memcpy(&best, t, sizeof best);
        prev = res;
        if (it == 50 || model_linearize(&m, x, &in, Af, Bf) != 0)
            break;
        double J[49];
        for (int i = 0; i < 7; i++) {
            for (int k = 0; k < 4; k++)
                J[7 * i + k] = Af[MODEL_NX * rows[i] + cols[k]];
            for (int k = 0; k < 3; k++)
                J[7 * i + 4 + k] = Bf[3 * rows[i] + k];
        }
        if (solve_fixed(J, F, 7) != 0)
            break;
        for (int k = 0; k < 7; k++)
            z[k] += F[k];
    }
    return -1;
}

int design_linearize_plane_at(const model_params_t *vehicle, const design_trim_t *t, plane_t plane,
                              double *A, double *B)
{
    model_t m;
    if (model_init(&m, vehicle, NULL) != 0)
        return -1;
    double Af[MODEL_NX * MODEL_NX], Bf[MODEL_NX * 3];
    model_input_t in;
    memset(&in, 0, sizeof in);
    in.rudder = t->rudder;
    in.elevator = t->elevator;
    in.thrust = t->thrust;
    if (model_linearize(&m, t->x, &in, Af, Bf) != 0)
        return -1;
    const int n = design_plane_n(plane), col = plane == PLANE_HEADING ? 0 : 1;
    for (int i = 0; i < n; i++) {
        const int r = design_plane_index(plane, i);
        for (int j = 0; j < n; j++)
            A[n * i + j] = Af[MODEL_NX * r + design_plane_index(plane, j)];
        B[i] = Bf[3 * r + col];
    }
    return 0;
}

int design_linearize_plane(const model_params_t *vehicle, double U, plane_t plane, double *A,
                           double *B)
{
    design_trim_t zero; /* straight flight with the fins at zero and the nominal thrust */
    memset(&zero, 0, sizeof zero);
    zero.x[MX_U] = U;
    zero.thrust = vehicle->prop.X_prop;
    return design_linearize_plane_at(vehicle, &zero, plane, A, B);
}

static void matmul(const double *X, const double *Y, int n, double *Z)
{
    double T[DESIGN_MAXN * DESIGN_MAXN];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            double s = 0;
            for (int k = 0; k < n; k++)
                s += X[n * i + k] * Y[n * k + j];
            T[n * i + j] = s;
        }
    memcpy(Z, T, (size_t)(n * n) * sizeof *Z);
}

/* Coefficients of prod (s - p_i), c[n] = 1. */
static void poly_from_roots(const double *p, int n, double *c)
{
    double t[DESIGN_MAXN + 1] = {1.0};
    int deg = 0;
    for (int i = 0; i < n; i++) {
        double u[DESIGN_MAXN + 1] = {0};
        for (int k = 0; k <= deg; k++) {
            u[k + 1] += t[k];
            u[k] -= p[i] * t[k];
        }
        deg++;
        memcpy(t, u, sizeof t);
    }
    memcpy(c, t, (size_t)(n + 1) * sizeof *c);
}

int design_place(const double *A, const double *B, int n, const double *poles, double *K)
{
    double C[DESIGN_MAXN * DESIGN_MAXN], v[DESIGN_MAXN], w[DESIGN_MAXN];
    /* controllability matrix C = [B, AB, ..., A^(n-1) B], stored transposed for the solve */
    memcpy(v, B, (size_t)n * sizeof *v);
    for (int j = 0; j < n; j++) {
        for (int i = 0; i < n; i++)
            C[n * j + i] = v[i]; /* row j of C^T = column j of C */
        double nv[DESIGN_MAXN];
        for (int i = 0; i < n; i++) {
            nv[i] = 0;
            for (int k = 0; k < n; k++)
                nv[i] += A[n * i + k] * v[k];
        }
        memcpy(v, nv, sizeof nv);
    }
    /* w = C^-T e_n, then K = w' phi(A) (Ackermann) */
    memset(w, 0, sizeof w);
    w[n - 1] = 1.0;
    if (solve_fixed(C, w, n) != 0)
        return -1;
    double c[DESIGN_MAXN + 1], phi[DESIGN_MAXN * DESIGN_MAXN], P[DESIGN_MAXN * DESIGN_MAXN];
    poly_from_roots(poles, n, c);
    memset(phi, 0, sizeof phi);
    memset(P, 0, sizeof P);
    for (int i = 0; i < n; i++)
        P[n * i + i] = 1.0; /* A^0 */
    for (int k = 0; k <= n; k++) {
        for (int i = 0; i < n * n; i++)
            phi[i] += c[k] * P[i];
        matmul(P, A, n, P);
    }
    for (int j = 0; j < n; j++) {
        K[j] = 0;
        for (int i = 0; i < n; i++)
            K[j] += w[i] * phi[n * i + j];
    }
    return 0;
}

static lapack_logical stable_first(const double *re, const double *im)
{
    (void)im;
    return *re < 0.0;
}

int design_lqr(const double *A, const double *B, int n, const double *q, double r, double *K)
{
    const int N = 2 * n;
    double H[4 * DESIGN_MAXN * DESIGN_MAXN], U[4 * DESIGN_MAXN * DESIGN_MAXN];
    double wr[2 * DESIGN_MAXN], wi[2 * DESIGN_MAXN];
    /* Hamiltonian [[A, -B R^-1 B'], [-Q, -A']] */
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            H[N * i + j] = A[n * i + j];
            H[N * i + n + j] = -B[i] * B[j] / r;
            H[N * (n + i) + j] = i == j ? -q[i] : 0.0;
            H[N * (n + i) + n + j] = -A[n * j + i];
        }
    lapack_int sdim = 0;
    if (LAPACKE_dgees(LAPACK_ROW_MAJOR, 'V', 'S', stable_first, N, H, N, &sdim, wr, wi, U, N) !=
            0 ||
        sdim != n)
        return -1;
    /* P = U21 U11^-1, i.e. U11' P' = U21' (P is symmetric) */
    double U11t[DESIGN_MAXN * DESIGN_MAXN], U21t[DESIGN_MAXN * DESIGN_MAXN];
    for (int i = 0; i < n; i++)
        for (int j = 0; j < n; j++) {
            U11t[n * j + i] = U[N * i + j];
            U21t[n * j + i] = U[N * (n + i) + j];
        }
    lapack_int ipiv[DESIGN_MAXN];
    if (LAPACKE_dgesv(LAPACK_ROW_MAJOR, n, n, U11t, n, ipiv, U21t, n) != 0)
        return -1;
    /* U21t now holds P' = P */
    for (int j = 0; j < n; j++) {
        K[j] = 0.0;
        for (int i = 0; i < n; i++)
            K[j] += B[i] * U21t[n * i + j] / r;
    }
    return 0;
}

int design_eig(const double *A, int n, double *wr, double *wi)
{
    double a[DESIGN_MAXN * DESIGN_MAXN];
    memcpy(a, A, (size_t)(n * n) * sizeof *a);
    return LAPACKE_dgeev(LAPACK_ROW_MAJOR, 'N', 'N', n, a, n, wr, wi, NULL, n, NULL, n) == 0 ? 0
                                                                                             : -1;
}

int design_left_null(const double *A, int n, int k, double *S)
{
    /* S' A = 0 with S_k = 1: the n - 1 equations of the columns other than k in the n - 1
     * unknowns S_i, i != k (row r of the system is column j of A, its unknowns the rows of A
     * other than k), by the fixed-order elimination, not an eigensolver; then the dropped
     * equation, column k, must hold too (it does for a singular A whose null vector has
     * S_k != 0: in the SMC planes column k, psi or z, is the zero column of A). */
    const int m = n - 1;
    double M[DESIGN_MAXN * DESIGN_MAXN], rhs[DESIGN_MAXN], scale = 0.0;
    for (int j = 0, r = 0; j < n; j++) {
        if (j == k)
            continue;
        for (int i = 0, c = 0; i < n; i++)
            if (i != k)
                M[m * r + c++] = A[n * i + j];
        rhs[r++] = -A[n * k + j];
    }
    for (int i = 0; i < n * n; i++)
        scale = fmax(scale, fabs(A[i]));
    if (solve_fixed(M, rhs, m) != 0)
        return -1;
    for (int i = 0, c = 0; i < n; i++)
        S[i] = i == k ? 1.0 : rhs[c++];
    double res = 0.0, size = 0.0;
    for (int i = 0; i < n; i++) {
        res += S[i] * A[n * i + k];
        size = fmax(size, fabs(S[i]));
    }
    return fabs(res) <= 1e-9 * scale * size ? 0 : -1;
}

void design_charpoly(const double *A, int n, double *c)
{
    /* Faddeev-LeVerrier: M_0 = 0, c_n = 1; M_k = A M_(k-1) + c_(n-k+1) I,
     * c_(n-k) = -trace(A M_k) / k */
    double M[DESIGN_MAXN * DESIGN_MAXN] = {0}, AM[DESIGN_MAXN * DESIGN_MAXN];
    c[n] = 1.0;
    for (int k = 1; k <= n; k++) {
        matmul(A, M, n, AM);
        for (int i = 0; i < n; i++)
            AM[n * i + i] += c[n - k + 1];
        memcpy(M, AM, sizeof M);
        matmul(A, M, n, AM);
        double tr = 0;
        for (int i = 0; i < n; i++)
            tr += AM[n * i + i];
        c[n - k] = -tr / k;
    }
}

/* The PID's loop closed on the augmented plane (plant plus integral) with `gains` on the
 * states gidx[0..ng): its poles into eig_re/eig_im (either may be NULL). 0 when every pole is
 * stable, -1 otherwise or when the eigenvalue problem fails. One check for both PID designs. */
static int pid_loop_stable(const double *Aa, const double *Ba, int N, const int *gidx,
                           const double *gains, int ng, double *eig_re, double *eig_im)
{
    double T[DESIGN_MAXN * DESIGN_MAXN], wr[DESIGN_MAXN], wi[DESIGN_MAXN];
    memcpy(T, Aa, sizeof T);
    for (int g = 0; g < ng; g++)
        for (int i = 0; i < N; i++)
            T[N * i + gidx[g]] -= Ba[i] * gains[g];
    if (design_eig(T, N, wr, wi) != 0)
        return -1;
    int stable = 1;
    for (int i = 0; i < N; i++) {
        stable &= wr[i] < 0.0;
        if (eig_re != NULL)
            eig_re[i] = wr[i];
        if (eig_im != NULL)
            eig_im[i] = wi[i];
    }
    return stable ? 0 : -1;
}

int design_pid(const double *A, const double *b, int n, int pos, int rate, double zeta,
               double omega_n, double ratio, double gains[3], double *eig_re, double *eig_im)
{
    const int N = n + 1; /* plant plus the integral state */
    double Aa[DESIGN_MAXN * DESIGN_MAXN] = {0}, Ba[DESIGN_MAXN] = {0};
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            Aa[N * i + j] = A[n * i + j];
        Ba[i] = b[i];
    }
    Aa[N * n + pos] = 1.0;              /* xi' = x[pos] */
    const int gidx[3] = {pos, n, rate}; /* kp on x[pos], ki on xi, kd on x[rate] */
    const int ng = rate >= 0 ? 3 : 2;

    /* det(sI - A + B k') is affine in the gains (B k' has rank one): one basis per gain */
    double c0[DESIGN_MAXN + 1], cg[3][DESIGN_MAXN + 1];
    design_charpoly(Aa, N, c0);
    for (int g = 0; g < ng; g++) {
        double T[DESIGN_MAXN * DESIGN_MAXN];
        memcpy(T, Aa, sizeof T);
        for (int i = 0; i < N; i++)
            T[N * i + gidx[g]] -= Ba[i];
        design_charpoly(T, N, cg[g]);
        for (int i = 0; i <= N; i++)
            cg[g][i] -= c0[i];
    }
    /* fixed factor Q: the pair, and with a derivative term the real pole */
    double Q[DESIGN_MAXN + 1] = {omega_n * omega_n, 2.0 * zeta * omega_n, 1.0};
    int dq = 2;
    if (ng == 3) {
        const double p = ratio * omega_n;
        double R[DESIGN_MAXN + 1] = {0};
        for (int k = 0; k <= dq; k++) {
            R[k + 1] += Q[k];
            R[k] += p * Q[k];
        }
        memcpy(Q, R, sizeof Q);
        dq = 3;
    }
    const int m = N - dq; /* free monic factor s^m + f_(m-1) s^(m-1) + ... + f_0 */
    if (m < 0)
        return -1;
    /* unknowns z = [gains..., f_0..f_(m-1)], equations for s^0..s^(N-1) */
    double M[DESIGN_MAXN * DESIGN_MAXN] = {0}, rhs[DESIGN_MAXN] = {0};
    for (int i = 0; i < N; i++) {
        for (int g = 0; g < ng; g++)
            M[N * i + g] = cg[g][i];
        for (int j = 0; j < m; j++) /* coefficient of s^i in Q(s) s^j */
            M[N * i + ng + j] = (i - j >= 0 && i - j <= dq) ? -Q[i - j] : 0.0;
        rhs[i] = ((i - m >= 0 && i - m <= dq) ? Q[i - m] : 0.0) - c0[i];
    }
    if (solve_fixed(M, rhs, N) != 0)
        return -1;
    gains[0] = rhs[0];
    gains[1] = rhs[1];
    gains[2] = ng == 3 ? rhs[2] : 0.0;
    /* verify: every closed-loop pole stable */
    return pid_loop_stable(Aa, Ba, N, gidx, gains, ng, eig_re, eig_im);
}

int design_pid_lqr(const double *A, const double *b, int n, int pos, int rate, const double *q,
                   double r, double gains[3], double *eig_re, double *eig_im)
{
    const int N = n + 1; /* plant plus the integral state, as design_pid */
    double Aa[DESIGN_MAXN * DESIGN_MAXN] = {0}, Ba[DESIGN_MAXN] = {0}, K[DESIGN_MAXN];
    for (int i = 0; i < n; i++) {
        for (int j = 0; j < n; j++)
            Aa[N * i + j] = A[n * i + j];
        Ba[i] = b[i];
    }
    Aa[N * n + pos] = 1.0; /* xi' = x[pos] */
    if (design_lqr(Aa, Ba, N, q, r, K) != 0)
        return -1;
    /* the PID keeps the gains on what it measures (the position, its rate, the integral) and
     * drops the others (sway, heave): output feedback, checked for stability below */
    gains[0] = K[pos];
    gains[1] = K[n];
    gains[2] = rate >= 0 ? K[rate] : 0.0;
    const int gidx[3] = {pos, n, rate};
    const int ng = rate >= 0 ? 3 : 2;
    return pid_loop_stable(Aa, Ba, N, gidx, gains, ng, eig_re, eig_im);
}
