/* The GA (seed 3.1): genes, operators, and an optimum it must find. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "eval/ctrl_yaml.h"
#include "eval/ga.h"
#include "testutil.h"

START_TEST(genes_decode_linearly_over_the_range)
{
    /* 8 + 8 bits: parameter 0 in the high byte, 1 in the low byte */
    ck_assert_double_eq(ga_decode(0x0000, 0, 8, 0.5, 2.5), 0.5);
    ck_assert_double_eq(ga_decode(0xFF00, 0, 8, 0.5, 2.5), 2.5);
    ck_assert_double_eq(ga_decode(0x00FF, 1, 8, -1.0, 1.0), 1.0);
    ck_assert_double_eq(ga_decode(0x00FF, 0, 8, -1.0, 1.0), -1.0);
    ck_assert_double_eq_tol(ga_decode(0x8000, 0, 8, 0.0, 1.0), 128.0 / 255.0, 1e-15);
    ck_assert_double_eq_tol(ga_decode(0x0080, 1, 8, 10.0, 20.0), 10.0 + 10.0 * 128 / 255, 1e-12);
}
END_TEST

START_TEST(roulette_picks_in_proportion_to_inverse_fitness)
{
    const double J[4] = {1.0, 2.0, 4.0, INFINITY}; /* weights 1, 1/2, 1/4, 0 */
    int count[4] = {0};
    rng_t r;
    rng_seed(&r, 3);
    const int n = 200000;
    for (int i = 0; i < n; i++)
        count[ga_roulette(&r, J, 4)]++;
    const double w = 1.0 + 0.5 + 0.25;
    /* 5 standard deviations of a binomial proportion: sqrt(p(1-p)/n) < 0.0012 */
    ck_assert_double_eq_tol((double)count[0] / n, 1.0 / w, 0.006);
    ck_assert_double_eq_tol((double)count[1] / n, 0.5 / w, 0.006);
    ck_assert_double_eq_tol((double)count[2] / n, 0.25 / w, 0.006);
    ck_assert_int_eq(count[3], 0); /* a failed run is never picked */
}
END_TEST

START_TEST(crossover_and_mutation_happen_at_their_rates)
{
    rng_t r;
    rng_seed(&r, 4);
    const int n = 100000;
    int crossed = 0, changed = 0;
    long flips = 0;
    for (int i = 0; i < n; i++) {
        unsigned a = 0xFFFF, b = 0x0000;
        if (ga_crossover(&r, &a, &b, 16, 0.75)) {
            crossed++;
            /* single point: a keeps a high part of ones, b gets the complement */
            ck_assert_uint_eq(a ^ b, 0xFFFF);
            ck_assert(a != 0xFFFF && a != 0);
            const unsigned low = ~a & 0xFFFF; /* the ones of b are a contiguous low run */
            ck_assert_uint_eq(low & (low + 1), 0);
        }
        unsigned c = 0x5A5A;
        const int f = ga_mutate(&r, &c, 16, 0.01);
        flips += f;
        changed += c != 0x5A5A;
        ck_assert_int_eq(__builtin_popcount(c ^ 0x5A5A), f);
    }
    ck_assert_double_eq_tol((double)crossed / n, 0.75, 0.007);
    ck_assert_double_eq_tol((double)flips / (16.0 * n), 0.01, 0.0005);
    ck_assert_int_gt(changed, 0);
}
END_TEST

/* f(x, y) = (x - 0.3)^2 + (y - 0.7)^2 + 0.01 on [0, 1]^2: one optimum */
static int bowl(void *user, const double *x, int n, double *J)
{
    long *calls = user;
    for (int i = 0; i < n; i++) {
        const double a = x[2 * i] - 0.3, b = x[2 * i + 1] - 0.7;
        J[i] = a * a + b * b + 0.01;
    }
    *calls += n;
    return 0;
}

START_TEST(finds_a_known_optimum_within_gene_resolution)
{
    ga_params_t p = {50, 8, 0.75, 0.01, 60, 20, 11, {0.0, 0.0}, {1.0, 1.0}};
    long calls = 0;
    ga_result_t r;
    ck_assert_int_eq(ga_run(&p, bowl, NULL, &calls, &r), 0);
    ck_assert_double_le(fabs(r.x[0] - 0.3), 1.0 / 255.0);
    ck_assert_double_le(fabs(r.x[1] - 0.7), 1.0 / 255.0);
    ck_assert_int_eq(calls, r.evaluations); /* each chromosome simulated once at most */
    ck_assert_int_le(r.evaluations, 65536);
    /* same seed, same answer */
    ga_result_t r2;
    long calls2 = 0;
    ck_assert_int_eq(ga_run(&p, bowl, NULL, &calls2, &r2), 0);
    ck_assert_uint_eq(r.chrom, r2.chrom);
    ck_assert_int_eq(r.generations, r2.generations);
}
END_TEST

START_TEST(written_controller_reads_back_bit_for_bit)
{
    ctrl_config_t c, back;
    tu_controller("smc-ga", &c);
    c.smc.heading.eta = 0.6539782929364949;
    c.smc.depth.phi = 1.0 / 3.0;
    c.smc.measurement_filter = 0.1 / 3.0;
    snprintf(c.smc.provenance.tuned_by, sizeof c.smc.provenance.tuned_by, "auv-ga");
    c.smc.provenance.seed = 7;
    char buf[8192];
    FILE *f = fmemopen(buf, sizeof buf, "w");
    ck_assert_ptr_nonnull(f);
    ck_assert_int_eq(ctrl_write_smc_yaml(f, &c, "# test\n"), 0);
    fclose(f);
    cfg_error_t err;
    ck_assert_msg(cfg_load_string("w.yaml", buf, strlen(buf), "controller", &ctrl_schema, &back,
                                  NULL, &err) == 0,
                  "%s\n%s", err.msg, buf);
    ck_assert(memcmp(&back.smc.heading.eta, &c.smc.heading.eta, sizeof(double)) == 0);
    ck_assert(memcmp(&back.smc.depth.phi, &c.smc.depth.phi, sizeof(double)) == 0);
    ck_assert(memcmp(&back.smc.measurement_filter, &c.smc.measurement_filter, sizeof(double)) == 0);
    ck_assert_double_eq(back.smc.heading.poles[0], c.smc.heading.poles[0]);
    ck_assert_str_eq(back.smc.provenance.tuned_by, "auv-ga");
    ck_assert_str_eq(back.name, c.name);
    ck_assert_msg(strstr(buf, "poles: [-2.3, -1]") != NULL, "%s", buf);
}
END_TEST

Suite *ga_suite(void)
{
    Suite *s = suite_create("ga");
    TCase *tc = tcase_create("core");
    tcase_add_test(tc, genes_decode_linearly_over_the_range);
    tcase_add_test(tc, roulette_picks_in_proportion_to_inverse_fitness);
    tcase_add_test(tc, crossover_and_mutation_happen_at_their_rates);
    tcase_add_test(tc, finds_a_known_optimum_within_gene_resolution);
    tcase_add_test(tc, written_controller_reads_back_bit_for_bit);
    suite_add_tcase(s, tc);
    return s;
}
