/* SMC: the designed surface, the switching law, and sliding in closed loop. */
#include <math.h>
#include <string.h>

#include "eval/closedloop.h"
#include "ctrl/ctrl_smc.h"
#include "design/ctrl_design.h"
#include "design/design.h"
#include "common/num.h"
#include "testutil.h"

static void check_design(const smc_plane_t *pl, const double *want, int n)
{
    /* S'(A - BK) = 0 (Eq. 20) */
    for (int j = 0; j < n; j++) {
        double s = 0.0;
        for (int i = 0; i < n; i++)
            s += pl->S[i] * (pl->A[n * i + j] - pl->B[i] * pl->K[j]);
        ck_assert_double_eq_tol(s, 0.0, 1e-9);
    }
    /* eig(A - BK) are the requested poles (zero plus the configured ones) */
    for (int k = 0; k < n; k++) {
        int found = 0;
        for (int i = 0; i < n; i++)
            found |= fabs(pl->eig_re[i] - want[k]) < 1e-6 && fabs(pl->eig_im[i]) < 1e-6;
        ck_assert_msg(found, "pole %g not placed", want[k]);
    }
    ck_assert_double_eq(pl->S[2], 1.0); /* psi / z coefficient normalised */
}

START_TEST(surface_is_left_null_vector_with_requested_poles)
{
    model_params_t v;
    ctrl_config_t c;
    tu_vehicle(&v);
    tu_controller("smc", &c);
    smc_plane_t h, d;
    ck_assert_int_eq(smc_design_plane(&h, PLANE_HEADING, &c.smc, &c.smc.heading, &v), 0);
    ck_assert_int_eq(smc_design_plane(&d, PLANE_DEPTH, &c.smc, &c.smc.depth, &v), 0);
    const double wh[3] = {0.0, c.smc.heading.poles[0], c.smc.heading.poles[1]};
    const double wd[4] = {0.0, c.smc.depth.poles[0], c.smc.depth.poles[1], c.smc.depth.poles[2]};
    check_design(&h, wh, 3);
    check_design(&d, wd, 4);
}
END_TEST

/* The surface's solve on its own: a singular matrix whose third row is 2 r1 - r2 has the
 * left null vector (2, -1, -1), i.e. (-2, 1, 1) with S_2 = 1, though no column is zero; a
 * regular matrix has none, and says so. */
START_TEST(left_null_vector_solves_generic_and_refuses_regular)
{
    const double A[9] = {1, 2, 3, 4, 5, 7, 2 - 4, 4 - 5, 6 - 7};
    double S[3];
    ck_assert_int_eq(design_left_null(A, 3, 2, S), 0);
    ck_assert_double_eq_tol(S[0], -2.0, 1e-14);
    ck_assert_double_eq_tol(S[1], 1.0, 1e-14);
    ck_assert_double_eq(S[2], 1.0);
    const double R[9] = {1, 2, 3, 4, 5, 7, 0, 1, 1};
    ck_assert_int_eq(design_left_null(R, 3, 2, S), -1);
}
END_TEST

/* The seed's appendix design model (a11..b21, Eq. 9) as an explicit heading model. */
START_TEST(explicit_seed_design_model_gives_a_valid_surface)
{
    model_params_t v;
    ctrl_config_t c;
    tu_vehicle(&v);
    tu_controller("smc", &c);
    c.smc.design_model = SMC_MODEL_EXPLICIT;
    const double A[9] = {-0.3405, -0.4950, 0, -1.9650, -0.2095, 0, 0, 1, 0};
    const double B[3] = {0.3591, -1.3255, 0};
    memcpy(c.smc.heading.A, A, sizeof A);
    memcpy(c.smc.heading.B, B, sizeof B);
    c.smc.heading.nA = 9;
    c.smc.heading.nB = 3;
    smc_plane_t h;
    ck_assert_int_eq(smc_design_plane(&h, PLANE_HEADING, &c.smc, &c.smc.heading, &v), 0);
    const double wh[3] = {0.0, c.smc.heading.poles[0], c.smc.heading.poles[1]};
    check_design(&h, wh, 3);
    ck_assert_double_eq(h.A[1], -0.4950);
}
END_TEST

START_TEST(lqr_matches_textbook_solutions)
{
    /* scalar: K = (a + sqrt(a^2 + q b^2 / r)) / b */
    const double a = 1.0, b = 2.0, q = 3.0, r = 0.5;
    double K[4];
    ck_assert_int_eq(design_lqr(&a, &b, 1, &q, r, K), 0);
    ck_assert_double_eq_tol(K[0], (a + sqrt(a * a + q * b * b / r)) / b, 1e-10);
    /* double integrator, Q = I, R = 1: K = [1, sqrt(3)] */
    const double A2[4] = {0, 1, 0, 0}, B2[2] = {0, 1}, q2[2] = {1, 1};
    ck_assert_int_eq(design_lqr(A2, B2, 2, q2, 1.0, K), 0);
    ck_assert_double_eq_tol(K[0], 1.0, 1e-10);
    ck_assert_double_eq_tol(K[1], sqrt(3.0), 1e-10);
}
END_TEST

START_TEST(lqr_surface_keeps_the_zero_pole)
{
    model_params_t v;
    tu_vehicle(&v);
    static ctrl_config_t c;
    cfg_error_t err;
    const char *y = "type: smc\nname: lqr\nsmc:\n"
                    "  heading: {lqr_q: [1, 10], lqr_r: 20, eta: 0.1, phi: 0.1}\n"
                    "  depth: {lqr_q: [1, 10, 10], lqr_r: 20, eta: 0.1, phi: 0.2}\n";
    ck_assert_msg(
        cfg_load_string("lqr.yaml", y, strlen(y), "controller", &ctrl_schema, &c, NULL, &err) == 0,
        "%s", err.msg);
    for (int k = 0; k < 2; k++) {
        smc_plane_t pl;
        ck_assert_int_eq(
            smc_design_plane(&pl, (plane_t)k, &c.smc, k ? &c.smc.depth : &c.smc.heading, &v), 0);
        int zero = 0;
        for (int i = 0; i < pl.n; i++) {
            const int z = fabs(pl.eig_re[i]) < 1e-9 && fabs(pl.eig_im[i]) < 1e-9;
            zero += z;
            if (!z)
                ck_assert_double_lt(pl.eig_re[i], 0.0);
        }
        ck_assert_int_eq(zero, 1);
        for (int j = 0; j < pl.n; j++) { /* S'(A - BK) = 0 */
            double sum = 0.0;
            for (int i = 0; i < pl.n; i++)
                sum += pl.S[i] * (pl.A[pl.n * i + j] - pl.B[i] * pl.K[j]);
            ck_assert_double_eq_tol(sum, 0.0, 1e-9);
        }
        ck_assert_double_eq(pl.K[2], 0.0);
    }
    /* poles and lqr_q together are refused, with the location */
    const char *both = "type: smc\nname: x\nsmc:\n"
                       "  heading: {poles: [-1, -2], lqr_q: [1, 1], eta: 0.1, phi: 0.1}\n"
                       "  depth: {poles: [-1, -2, -3], eta: 0.1, phi: 0.2}\n";
    ck_assert(cfg_load_string("b.yaml", both, strlen(both), "controller", &ctrl_schema, &c, NULL,
                              &err) != 0);
    ck_assert_msg(strstr(err.msg, "b.yaml:4:37: controller.smc.heading.lqr_q: give either") ==
                      err.msg,
                  "%s", err.msg);
}
END_TEST

/* The shipped conventional SMC, designed, with the measurement filter's time constant tf. */
static void smc_with_filter(ctrl_t *ctl, ctrl_config_t *c, model_params_t *v, double tf)
{
    speed_params_t sp;
    tu_vehicle(v);
    tu_controller("smc", c);
    tu_speed(&sp);
    c->smc.measurement_filter = tf;
    ck_assert_int_eq(ctrl_design_init(ctl, c, &sp, v), 0);
}

START_TEST(zero_tracking_error_gives_zero_switching)
{
    model_params_t v;
    ctrl_config_t c;
    static ctrl_t ctl;
    smc_with_filter(&ctl, &c, &v, 0.0); /* the law itself: each step sees its measurement */
    ctrl_ref_t r = {0};
    r.psi_d = 0.3;
    r.r_d = 0.01;
    r.z_d = 30.0;
    r.theta_d = -0.05;
    r.thetadot_d = 0.0;
    r.u_d = 1.54;
    r.theta_max = 0.349;
    /* on the reference, at the trim the design is made about (its sway, heave and pitch) */
    design_trim_t t;
    ck_assert_int_eq(smc_design_trim(&c.smc, &v, &t), 0);
    double x[MODEL_NX] = {0};
    x[MX_PSI] = 0.3;
    x[MX_R] = 0.01;
    x[MX_Z] = 30.0;
    x[MX_THETA] = t.x[MX_THETA] + r.theta_d;
    x[MX_V] = t.x[MX_V];
    x[MX_W] = t.x[MX_W];
    x[MX_U] = 1.54;
    ctrl_out_t o;
    ctrl_step(&ctl, &r, x, 0.01, &o);
    ck_assert_double_eq_tol(o.internal[0], 0.0, 1e-15); /* sigma_heading */
    ck_assert_double_eq_tol(o.internal[1], 0.0, 1e-15); /* sigma_depth */
    ck_assert_double_eq_tol(o.internal[2], 0.0, 1e-13); /* switching part, heading */
    ck_assert_double_eq_tol(o.internal[3], 0.0, 1e-13); /* switching part, depth */
    x[MX_PSI] = 0.31; /* a heading error: the switching part acts, against it */
    ctrl_step(&ctl, &r, x, 0.01, &o);
    ck_assert_double_gt(fabs(o.internal[2]), 0.0);
    ck_assert_double_eq_tol(o.internal[0], 0.01, 1e-12);
}
END_TEST

START_TEST(sat_is_continuous_across_the_boundary_layer)
{
    const double eps = 1e-9;
    for (int s = -1; s <= 1; s += 2) {
        const double a = smc_switch(SMC_SAT, s * (1.0 - eps)),
                     b = smc_switch(SMC_SAT, s * (1.0 + eps));
        ck_assert_double_le(fabs(a - b), 2.0 * eps);
        ck_assert_double_eq(b, (double)s);
    }
    ck_assert_double_eq(smc_switch(SMC_SAT, 0.25), 0.25); /* linear inside, Eq. 14 */
    ck_assert_double_eq(smc_switch(SMC_SAT, 7.0), 1.0);
    ck_assert_double_eq(smc_switch(SMC_SIGN, 1e-12), 1.0);
    ck_assert_double_eq(smc_switch(SMC_SIGN, -1e-12), -1.0);
    ck_assert_double_eq_tol(smc_switch(SMC_TANH, 0.5), tanh(0.5), 1e-15);
}
END_TEST

/* Test case 1 without sensor noise, the law as printed (no measurement filter): after each
 * heading step's reaching phase (once the reference has stopped moving), sigma enters the
 * boundary layer and stays there until the next step. (The filter's lag lets sigma overshoot
 * the conventional SMC's thin heading layer, 0.29 deg, to about 2.3 times its width.) */
START_TEST(sigma_returns_to_and_stays_in_the_boundary_layer)
{
    static sim_scenario_t s;
    ctrl_config_t c;
    cl_trace_t tr;
    tu_controller("smc", &c);
    c.smc.measurement_filter = 0.0;
    tu_run_with(&c, "test-case-1", 1, &tr, &s);
    const double phi = c.smc.heading.phi;
    const double starts[3] = {0.0, 40.0, 100.0}, ends[3] = {40.0, 100.0, 160.0};
    for (int k = 0; k < 3; k++) {
        double entered = NAN, worst = 0.0;
        for (size_t i = 0; i < tr.n; i++) {
            const cl_sample_t *c2 = &tr.s[i];
            if (c2->t < starts[k] || c2->t >= ends[k])
                continue;
            const int settled_ref = i > 0 && c2->psi_d == tr.s[i - 1].psi_d;
            if (isnan(entered) && settled_ref && fabs(c2->sigma_heading) <= phi)
                entered = c2->t;
            if (!isnan(entered) && fabs(c2->sigma_heading) > worst)
                worst = fabs(c2->sigma_heading);
        }
        ck_assert_msg(!isnan(entered), "step %d: sigma never entered the boundary layer", k);
        ck_assert_msg(entered - starts[k] < 35.0, "step %d: reaching took %g s", k,
                      entered - starts[k]);
        ck_assert_msg(worst <= phi, "step %d: sigma left the layer (%g > %g)", k, worst, phi);
    }
    closedloop_free(&tr);
}
END_TEST

/* The trim of level flight is an equilibrium of the nonlinear model itself: with its state and
 * inputs every body acceleration and the depth rate vanish. Prestero's REMUS is 7 N positively
 * buoyant and has a propeller torque: it needs a nose-down elevator and a roll. */
START_TEST(trim_is_an_equilibrium_of_the_nonlinear_model)
{
    model_params_t v;
    tu_vehicle(&v);
    design_trim_t t;
    ck_assert_int_eq(design_trim(&v, model_trim_speed(&v), &t), 0);
    model_t m;
    ck_assert_int_eq(model_init(&m, &v, NULL), 0);
    model_input_t in;
    memset(&in, 0, sizeof in);
    in.rudder = t.rudder;
    in.elevator = t.elevator;
    in.thrust = t.thrust;
    double f[MODEL_NX];
    ck_assert_int_eq(model_rhs(&m, t.x, &in, f), 0);
    const int eq[7] = {MX_U, MX_V, MX_W, MX_P, MX_Q, MX_R, MX_Z};
    for (int i = 0; i < 7; i++)
        ck_assert_msg(fabs(f[eq[i]]) < 1e-10, "derivative %d is %g at the trim", eq[i], f[eq[i]]);
    ck_assert_double_eq(t.x[MX_U], model_trim_speed(&v));
    ck_assert_msg(v.mass.B > v.mass.W && t.elevator < -3.0 * NUM_DEG &&
                      t.elevator > -10.0 * NUM_DEG,
                  "elevator at trim %g deg", t.elevator / NUM_DEG);
    ck_assert_msg(fabs(t.x[MX_PHI]) > 1.0 * NUM_DEG, "roll at trim %g deg", t.x[MX_PHI] / NUM_DEG);
    ck_assert_double_gt(t.thrust, v.prop.X_prop); /* fins and incidence add drag */
    /* a neutral vehicle without propeller torque flies level with everything at zero */
    v.mass.B = v.mass.W;
    v.mass.x_b = v.mass.x_g;
    v.prop.K_prop = 0.0;
    ck_assert_int_eq(design_trim(&v, model_trim_speed(&v), &t), 0);
    const double z[6] = {t.x[MX_V], t.x[MX_W], t.x[MX_PHI], t.x[MX_THETA], t.rudder, t.elevator};
    for (int i = 0; i < 6; i++)
        ck_assert_msg(fabs(z[i]) < 1e-9, "neutral vehicle: trim value %d is %g", i, z[i]);
}
END_TEST

/* Test case 1 without sensor noise, the mean depth error over its last 20 s: about the trim,
 * the law holds the depth (the seed's "without steady-state error"); about the fins at zero
 * (trim: none, the law as printed) the boundary layer keeps a standing sigma: a depth error of
 * several centimetres. */
START_TEST(trim_feed_forward_removes_the_standing_depth_error)
{
    static sim_scenario_t s;
    const char *modes[2] = {"level", "none"};
    double err[2];
    for (int k = 0; k < 2; k++) {
        ctrl_config_t c;
        cl_trace_t tr;
        tu_controller("smc", &c);
        c.smc.trim = k == 0 ? SMC_TRIM_LEVEL : SMC_TRIM_NONE;
        tu_run_with(&c, "test-case-1", 1, &tr, &s);
        double sum = 0.0;
        size_t n = 0;
        for (size_t i = 0; i < tr.n; i++)
            if (tr.s[i].t >= s.ref.duration - 20.0) {
                sum += tr.s[i].z - tr.s[i].z_d;
                n++;
            }
        err[k] = sum / (double)n;
        closedloop_free(&tr);
    }
    ck_assert_msg(fabs(err[0]) < 1e-3, "trim: level: standing depth error %g m", err[0]);
    ck_assert_msg(fabs(err[1]) > 0.05, "trim: none: standing depth error %g m (%s)", err[1],
                  modes[1]);
}
END_TEST

/* The measurement filter (smc.measurement_filter): seeded by the first measurement after a
 * reset, then first order, x_f += dt / (T_f + dt) (x - x_f), psi on the circle. */
START_TEST(measurement_filter_is_first_order_seeded_and_wraps_psi)
{
    model_params_t v;
    ctrl_config_t c;
    static ctrl_t ctl;
    smc_with_filter(&ctl, &c, &v, 0.05);
    ctrl_ref_t r = {0};
    r.z_d = 30.0;
    r.u_d = 1.54;
    r.theta_max = 0.349;
    double x[MODEL_NX] = {0};
    x[MX_U] = 1.54;
    x[MX_Z] = 30.0;
    x[MX_PSI] = NUM_PI - 0.01;
    ctrl_out_t o;
    const double dt = 0.01, a = dt / (0.05 + dt);
    ctrl_step(&ctl, &r, x, dt, &o);
    const ctrl_smc_t *f = &ctl.u.smc;
    ck_assert_double_eq(f->xv_f[2], 30.0); /* seeded: no lag from zero */
    ck_assert_double_eq(f->xh_f[2], NUM_PI - 0.01);
    x[MX_Z] = 31.0;
    x[MX_PSI] = -NUM_PI + 0.01; /* 0.02 rad on, across the cut */
    double want = 30.0;
    for (int k = 0; k < 5; k++) {
        ctrl_step(&ctl, &r, x, dt, &o);
        want += a * (31.0 - want);
    }
    ck_assert_double_eq_tol(f->xv_f[2], want, 1e-12);
    ck_assert_double_gt(fabs(f->xh_f[2]), NUM_PI - 0.01); /* moved on, past the cut or near it */
    ck_assert_double_lt(
        fabs(num_wrap_pi(f->xh_f[2] - (NUM_PI - 0.01)) - 0.02 * (1.0 - pow(1.0 - a, 5))), 1e-12);
    ctrl_reset(&ctl);
    ctrl_step(&ctl, &r, x, dt, &o);
    ck_assert_double_eq(f->xv_f[2], 31.0); /* a reset seeds it again */
    x[MX_Z] = NAN; /* one bad sample is not kept: the next good one seeds the filter again */
    ctrl_step(&ctl, &r, x, dt, &o);
    x[MX_Z] = 32.0;
    ctrl_step(&ctl, &r, x, dt, &o);
    ck_assert_double_eq(f->xv_f[2], 32.0);
    for (int i = 0; i < 4; i++)
        ck_assert(isfinite(f->xv_f[i]) && (i > 2 || isfinite(f->xh_f[i])));
    ck_assert(isfinite(o.elevator) && isfinite(o.rudder));
}
END_TEST

/* Test case 1 with its sensor noise, the conventional SMC: without the filter its thin
 * boundary layer chatters the elevator between the fin limits and the noise rectifies into a
 * standing depth error over 1 cm; with the shipped filter the standing error is under 1 cm and
 * the elevator moves less (issue 17). */
START_TEST(measurement_filter_keeps_the_noise_from_the_standing_depth_error)
{
    static sim_scenario_t s;
    double err[2], tv[2];
    for (int k = 0; k < 2; k++) {
        ctrl_config_t c;
        cl_trace_t tr;
        tu_controller("smc", &c);
        ck_assert_double_gt(c.smc.measurement_filter, 0.0); /* shipped on */
        if (k == 1)
            c.smc.measurement_filter = 0.0;
        tu_run_with(&c, "test-case-1", 0, &tr, &s);
        ck_assert_double_gt(s.plant.noise.depth, 0.0);
        double sum = 0.0, moved = 0.0;
        size_t n = 0;
        for (size_t i = 1; i < tr.n; i++)
            if (tr.s[i].t >= 0.9 * s.ref.duration) {
                sum += tr.s[i].z - tr.s[i].z_d;
                moved += fabs(tr.s[i].elevator - tr.s[i - 1].elevator);
                n++;
            }
        err[k] = sum / (double)n;
        tv[k] = moved;
        closedloop_free(&tr);
    }
    ck_assert_msg(fabs(err[0]) < 0.01, "filtered: standing depth error %g m", err[0]);
    ck_assert_msg(fabs(err[1]) > 0.01, "unfiltered: standing depth error %g m", err[1]);
    ck_assert_msg(tv[0] < 0.5 * tv[1], "elevator travel %g rad filtered, %g unfiltered", tv[0],
                  tv[1]);
}
END_TEST

Suite *smc_suite(void)
{
    Suite *s = suite_create("smc");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, surface_is_left_null_vector_with_requested_poles);
    tcase_add_test(tc, left_null_vector_solves_generic_and_refuses_regular);
    tcase_add_test(tc, explicit_seed_design_model_gives_a_valid_surface);
    tcase_add_test(tc, lqr_matches_textbook_solutions);
    tcase_add_test(tc, lqr_surface_keeps_the_zero_pole);
    tcase_add_test(tc, zero_tracking_error_gives_zero_switching);
    tcase_add_test(tc, sat_is_continuous_across_the_boundary_layer);
    tcase_add_test(tc, sigma_returns_to_and_stays_in_the_boundary_layer);
    tcase_add_test(tc, trim_is_an_equilibrium_of_the_nonlinear_model);
    tcase_add_test(tc, trim_feed_forward_removes_the_standing_depth_error);
    tcase_add_test(tc, measurement_filter_is_first_order_seeded_and_wraps_psi);
    tcase_add_test(tc, measurement_filter_keeps_the_noise_from_the_standing_depth_error);
    suite_add_tcase(s, tc);
    return s;
}
