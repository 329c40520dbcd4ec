/* The plant per sample: actuator limits, servo lag, current, noise, failure reports. */
#include <math.h>
#include <string.h>

#include "plant/actuator.h"
#include "plant/noise.h"
#include "testutil.h"
#include "common/num.h"

#define PI  NUM_PI
#define DEG NUM_DEG

START_TEST(fin_commands_saturate_with_flags)
{
    model_params_t p;
    tu_vehicle(&p);
    actuator_t a;
    const fin_cmd_t zero = {0, 0, p.prop.X_prop};
    actuator_init(&a, &p, &zero);
    fin_cmd_t out;
    const fin_cmd_t big = {30 * DEG, -25 * DEG, 50.0};
    unsigned f = actuator_sample(&a, &big, 0.01, &out);
    ck_assert_double_eq_tol(out.rudder, 20 * DEG, 1e-15);
    ck_assert_double_eq_tol(out.elevator, -20 * DEG, 1e-15);
    ck_assert_double_eq(out.thrust, p.prop.thrust_max);
    ck_assert_uint_eq(f, ACT_SAT_RUDDER | ACT_SAT_ELEVATOR | ACT_SAT_THRUST);
    const fin_cmd_t ok = {5 * DEG, 1 * DEG, 3.0};
    ck_assert_uint_eq(actuator_sample(&a, &ok, 0.01, &out), 0);
    ck_assert_double_eq(out.rudder, 5 * DEG);
}
END_TEST

START_TEST(fin_rate_limit_and_nonfinite_command)
{
    model_params_t p;
    tu_vehicle(&p);
    p.fins.rate_limit = 10 * DEG; /* 0.1 deg per 10 ms sample */
    actuator_t a;
    const fin_cmd_t zero = {0, 0, p.prop.X_prop};
    actuator_init(&a, &p, &zero);
    fin_cmd_t out;
    const fin_cmd_t step = {10 * DEG, 0, p.prop.X_prop};
    actuator_sample(&a, &step, 0.01, &out); /* first sample: no history, no limit */
    ck_assert_double_eq_tol(out.rudder, 10 * DEG, 1e-15);
    const fin_cmd_t back = {-10 * DEG, 0, p.prop.X_prop};
    unsigned f = actuator_sample(&a, &back, 0.01, &out);
    ck_assert_uint_eq(f, ACT_RATE_RUDDER);
    ck_assert_double_eq_tol(out.rudder, 9.9 * DEG, 1e-12);
    const fin_cmd_t bad = {NAN, INFINITY, NAN};
    f = actuator_sample(&a, &bad, 0.01, &out);
    ck_assert(f & ACT_NONFINITE);
    ck_assert(isfinite(out.rudder) && isfinite(out.elevator) && isfinite(out.thrust));
}
END_TEST

START_TEST(servo_lag_state_follows_the_command_within_limits)
{
    model_params_t p;
    tu_vehicle(&p);
    p.fins.time_constant = 0.2;
    plant_settings_t s;
    plant_env_t env;
    tu_settings(&s);
    tu_env_none(&env);
    double x0[MODEL_NX];
    tu_x0(x0, 1.54);
    static plant_t pl;
    ck_assert_int_eq(plant_init(&pl, &p, &s, &env, 0.0, x0), 0);
    ck_assert_int_eq(pl.n, 14);
    const fin_cmd_t cmd = {40 * DEG, 0, p.prop.X_prop}; /* beyond the limit */
    plant_sample_t smp;
    for (int k = 0; k < 20; k++) /* 0.2 s = one time constant */
        ck_assert(plant_step(&pl, &cmd) == 0);
    plant_sample(&pl, &smp);
    ck_assert_double_eq_tol(smp.rudder, 20 * DEG * (1 - exp(-1.0)), 1e-5);
    for (int k = 0; k < 300; k++)
        ck_assert(plant_step(&pl, &cmd) == 0);
    plant_sample(&pl, &smp);
    ck_assert_double_le(smp.rudder, 20 * DEG + 1e-12);
    ck_assert_double_eq_tol(smp.rudder, 20 * DEG, 1e-6);
    plant_free(&pl);
}
END_TEST

START_TEST(constant_current_drifts_the_vehicle)
{
    model_params_t p;
    tu_vehicle(&p);
    p.mass.B = p.mass.W;
    p.prop.K_prop = 0;
    plant_settings_t s;
    plant_env_t env, env0;
    tu_settings(&s);
    tu_env_none(&env);
    tu_env_none(&env0);
    env.current_ned[1] = 0.3; /* 0.3 m/s towards east */
    double x0[MODEL_NX];
    tu_x0(x0, 1.54);
    static plant_t a, b;
    ck_assert_int_eq(plant_init(&a, &p, &s, &env, 0.0, x0), 0);
    ck_assert_int_eq(plant_init(&b, &p, &s, &env0, 0.0, x0), 0);
    const fin_cmd_t cmd = {0, 0, p.prop.X_prop};
    for (int k = 0; k < 1000; k++) {
        ck_assert(plant_step(&a, &cmd) == 0);
        ck_assert(plant_step(&b, &cmd) == 0);
    }
    /* relative velocities identical; the position differs by current x time */
    ck_assert_double_eq_tol(a.y[MX_Y] - b.y[MX_Y], 3.0, 1e-6);
    ck_assert_double_eq_tol(a.y[MX_U], b.y[MX_U], 1e-9);
    plant_free(&a);
    plant_free(&b);
}
END_TEST

START_TEST(noise_is_seeded_and_zero_sigma_is_exact)
{
    noise_params_t np;
    cfg_defaults(&noise_schema, &np);
    noise_t n;
    noise_init(&n, &np);
    double x[MODEL_NX], y[MODEL_NX], z[MODEL_NX];
    for (int i = 0; i < MODEL_NX; i++)
        x[i] = 0.1 * i;
    noise_measure(&n, x, y);
    ck_assert(memcmp(x, y, sizeof x) == 0);
    np.depth = 0.1;
    np.attitude = 0.5 * DEG;
    noise_t n1, n2;
    noise_init(&n1, &np);
    noise_init(&n2, &np);
    double s2 = 0;
    for (int k = 0; k < 20000; k++) {
        noise_measure(&n1, x, y);
        noise_measure(&n2, x, z);
        ck_assert(memcmp(y, z, sizeof y) == 0);
        ck_assert_double_eq(y[MX_U], x[MX_U]); /* no sigma on u */
        s2 += (y[MX_Z] - x[MX_Z]) * (y[MX_Z] - x[MX_Z]);
    }
    ck_assert_double_eq_tol(sqrt(s2 / 20000), 0.1, 0.003);
}
END_TEST

/* The shipped vehicle and plant settings, no environment, level at 1.54 m/s. */
static void fixture(model_params_t *p, plant_settings_t *s, plant_env_t *env, double *x0)
{
    tu_vehicle(p);
    tu_settings(s);
    tu_env_none(env);
    tu_x0(x0, 1.54);
}

START_TEST(integrator_failure_reports_time_flag_and_state)
{
    model_params_t p;
    plant_settings_t s;
    plant_env_t env;
    double x0[MODEL_NX];
    fixture(&p, &s, &env, x0);
    s.integ.max_steps = 1;
    s.integ.rtol = 1e-12;
    s.integ.atol = 1e-14;
    static plant_t pl;
    ck_assert_int_eq(plant_init(&pl, &p, &s, &env, 0.0, x0), 0);
    const fin_cmd_t cmd = {20 * DEG, 20 * DEG, p.prop.X_prop};
    int rc = 0;
    for (int k = 0; k < 100 && rc == 0; k++)
        rc = plant_step(&pl, &cmd);
    ck_assert_int_ne(rc, 0);
    ck_assert_msg(strstr(pl.err, "CV_TOO_MUCH_WORK") != NULL, "%s", pl.err);
    ck_assert_msg(strstr(pl.err, "last good state at t = ") != NULL, "%s", pl.err);
    ck_assert_msg(strstr(pl.err, " z=30") != NULL, "%s", pl.err);
    plant_free(&pl);
}
END_TEST

/* A non-finite right-hand side (the fault injection's NaN thrust from t = 1 s) stops the run
 * at the sample before it and says so, whichever flag CVODE gives it (CV_RHSFUNC_FAIL, or
 * CV_CONV_FAILURE once it has cut h to nothing), under each of the fin commands below. */
START_TEST(nonfinite_rhs_is_reported_as_such)
{
    model_params_t p;
    plant_settings_t s;
    plant_env_t env;
    double x0[MODEL_NX];
    fixture(&p, &s, &env, x0);
    const double fins[3] = {0.0, 1e-4, 5 * DEG}; /* below and above the re-init threshold */
    int conv = 0, rhsf = 0;
    for (int c = 0; c < 3; c++) {
        static plant_t pl;
        ck_assert_int_eq(plant_init(&pl, &p, &s, &env, 0.0, x0), 0);
        pl.fault_nan = 1;
        pl.fault_nan_t = 1.0;
        int rc = 0, k = 0;
        for (; k < 200 && rc == 0; k++) {
            const double d = k % 2 ? fins[c] : 0.0;
            const fin_cmd_t cmd = {d, -d, p.prop.X_prop};
            rc = plant_step(&pl, &cmd);
        }
        ck_assert_int_ne(rc, 0);
        ck_assert_double_eq_tol(pl.t, 1.0, 1e-9);
        ck_assert_msg(strstr(pl.err, "the right-hand side was not finite at t = 1.0") != NULL, "%s",
                      pl.err);
        ck_assert_msg(strstr(pl.err, "last good state at t = 1.000000 s") != NULL, "%s", pl.err);
        conv += strstr(pl.err, "CV_CONV_FAILURE") != NULL;
        rhsf += strstr(pl.err, "CV_RHSFUNC_FAIL") != NULL;
        plant_free(&pl);
    }
    /* the premise: these commands reach both of CVODE's ways of saying it (SUNDIALS 6.4) */
    ck_assert_msg(conv > 0 && rhsf > 0, "CV_CONV_FAILURE %d, CV_RHSFUNC_FAIL %d of 3", conv, rhsf);
}
END_TEST

Suite *plant_suite(void)
{
    Suite *s = suite_create("plant");
    TCase *a = tcase_create("actuator");
    tcase_add_test(a, fin_commands_saturate_with_flags);
    tcase_add_test(a, fin_rate_limit_and_nonfinite_command);
    suite_add_tcase(s, a);
    TCase *p = tcase_create("plant");
    tcase_set_timeout(p, 30);
    tcase_add_test(p, servo_lag_state_follows_the_command_within_limits);
    tcase_add_test(p, constant_current_drifts_the_vehicle);
    tcase_add_test(p, noise_is_seeded_and_zero_sigma_is_exact);
    tcase_add_test(p, integrator_failure_reports_time_flag_and_state);
    tcase_add_test(p, nonfinite_rhs_is_reported_as_such);
    suite_add_tcase(s, p);
    return s;
}
