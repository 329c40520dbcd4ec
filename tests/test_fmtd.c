/* The CSV number writer: every double reads back to itself, in the fewest digits, laid out
 * as printf's %.17g would. */
#include <errno.h>
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "common/fmtd.h"
#include "common/rng.h"
#include "eval/csvw.h"
#include "suites.h"

/* x through fmtd_put, NUL-terminated in buf (FMTD_MAX + 1 bytes); returns the length. */
static int fmt(char *buf, double x)
{
    char *e = fmtd_put(buf, x);
    const int n = (int)(e - buf);
    ck_assert_int_le(n, 24); /* the longest: "-d." + 16 digits + "e-324" */
    *e = '\0';
    return n;
}

/* the number of significant digits of a decimal text (leading zeros and the exponent out) */
static int sig_digits(const char *s)
{
    int n = 0, lead = 1, trail = 0;
    for (; *s != '\0' && *s != 'e'; s++) {
        if (*s < '0' || *s > '9')
            continue;
        if (lead && *s == '0')
            continue;
        lead = 0;
        n++;
        trail = *s == '0' ? trail + 1 : 0;
    }
    return n - trail;
}

/* x reads back bit for bit from fmtd_put's text, which has no more digits than the shortest
 * of printf's %.1g .. %.17g that reads back */
static void check_one(double x)
{
    char buf[FMTD_MAX + 1], ref[40];
    fmt(buf, x);
    char *end;
    const double y = strtod(buf, &end);
    ck_assert_msg(*end == '\0', "'%s' is not one number", buf);
    ck_assert_msg(memcmp(&x, &y, sizeof x) == 0, "%a -> '%s' -> %a", x, buf, y);
    if (!isfinite(x) || x == 0.0)
        return;
    int p = 1;
    for (; p < 17; p++) {
        snprintf(ref, sizeof ref, "%.*g", p, x);
        if (strtod(ref, NULL) == x)
            break;
    }
    ck_assert_msg(sig_digits(buf) <= p, "%a -> '%s': %d digits, printf needs %d", x, buf,
                  sig_digits(buf), p);
}

START_TEST(random_bit_patterns_read_back)
{
    rng_t r;
    rng_seed(&r, 20261215);
    for (int i = 0; i < 150000; i++) {
        uint64_t b = rng_next(&r);
        double x;
        memcpy(&x, &b, sizeof x); /* every exponent: subnormals, huge and tiny, both signs */
        if (isnan(x))
            continue;
        check_one(x);
    }
}
END_TEST

START_TEST(subnormals_and_edges_read_back)
{
    rng_t r;
    rng_seed(&r, 7);
    for (int i = 0; i < 50000; i++) {
        /* subnormals: exponent field zero, any mantissa */
        uint64_t b = rng_next(&r) & ((UINT64_C(1) << 52) - 1);
        if (i & 1)
            b |= UINT64_C(1) << 63;
        double x;
        memcpy(&x, &b, sizeof x);
        check_one(x);
    }
    const double edge[] = {2.2250738585072014e-308,
                           1.7976931348623157e308,
                           -1.7976931348623157e308,
                           5e-324,
                           1.0,
                           -1.0,
                           0.1,
                           0.3,
                           1e16,
                           1e17,
                           9007199254740993.0,
                           123456789012345678.0,
                           1e-4,
                           9.9999999999999991e-5,
                           1e-5,
                           0.5,
                           450.0,
                           0.030000000000000002,
                           1e23,
                           9.5e-307};
    for (size_t i = 0; i < sizeof edge / sizeof edge[0]; i++) {
        check_one(edge[i]);
        check_one(nextafter(edge[i], INFINITY));
        check_one(nextafter(edge[i], -INFINITY));
    }
    /* doubles near the samples a run writes: k * 0.01 and values of a few significant digits */
    for (int k = 0; k < 50000; k++) {
        check_one(k * 0.01);
        check_one(k / 1000.0 - 50.0);
    }
}
END_TEST

START_TEST(layout_is_printfs)
{
    static const struct {
        double x;
        const char *s;
    } c[] = {{0.0, "0"},
             {-0.0, "-0"},
             {1.0, "1"},
             {-2.5, "-2.5"},
             {450.0, "450"},
             {0.01, "0.01"},
             {3.86, "3.86"},
             {30.0, "30"},
             {1e-4, "0.0001"},
             {1.5e-5, "1.5e-05"},
             {1e16, "10000000000000000"},
             {1e17, "1e+17"},
             {-1.25e100, "-1.25e+100"},
             {5e-324, "5e-324"},
             {1.7976931348623157e308, "1.7976931348623157e+308"},
             {0.1 + 0.2, "0.30000000000000004"},
             {123.456, "123.456"},
             {INFINITY, "inf"},
             {-INFINITY, "-inf"}};
    char buf[FMTD_MAX + 1];
    for (size_t i = 0; i < sizeof c / sizeof c[0]; i++) {
        fmt(buf, c[i].x);
        ck_assert_str_eq(buf, c[i].s);
    }
    fmt(buf, NAN);
    ck_assert_str_eq(buf, "nan");
    char u[16];
    *fmtd_put_uint(u, 0) = '\0';
    ck_assert_str_eq(u, "0");
    *fmtd_put_uint(u, 4294967295u) = '\0';
    ck_assert_str_eq(u, "4294967295");
}
END_TEST

/* Row k's values: is_uint columns small integers, the others from r; in the row blocks of
 * 512 (eval/csvw.c's) that are odd, zeros, which format in a fraction of the time. */
static void fill_row(double *v, int ncol, const unsigned char *is_uint, int k, rng_t *r)
{
    const int cheap = (k / 512) % 2 == 1;
    for (int i = 0; i < ncol; i++)
        v[i] = is_uint[i] ? (double)(rng_next(r) % 64u) : cheap ? 0.0 : rng_normal(r) * k;
}

/* The writer threads' file is the one a single thread writes: every row, in order, over many
 * blocks (more than the ring holds, so that blocks are reused) and a last one part full. The
 * rows are only filled here, faster than a formatter formats them, and every other block is
 * cheap to format: a formatter with a cheap block finishes before the one with the block
 * ahead of it, and must wait for its turn to write. (With that wait taken out of csvw.c,
 * this test failed in 6 runs of 6.) The file written in line is made afterwards from the
 * same seed. */
START_TEST(threaded_writer_matches_in_line)
{
    enum { NCOL = 7, NROW = 9001, REPS = 5 };
    const unsigned char is_uint[NCOL] = {0, 0, 1, 0, 0, 0, 1};
    for (int rep = 0; rep < REPS; rep++) {
        FILE *a = tmpfile(), *b = tmpfile();
        ck_assert(a != NULL && b != NULL);
        csvw_t *w = csvw_open(a, NCOL, is_uint);
        ck_assert(w != NULL);
        rng_t r;
        rng_seed(&r, 3 + (uint64_t)rep);
        for (int k = 0; k < NROW; k++) {
            fill_row(csvw_row(w), NCOL, is_uint, k, &r);
            csvw_commit(w);
        }
        ck_assert_int_eq(csvw_close(w), 0);
        rng_seed(&r, 3 + (uint64_t)rep);
        for (int k = 0; k < NROW; k++) {
            double v[NCOL];
            fill_row(v, NCOL, is_uint, k, &r);
            char line[NCOL * (FMTD_MAX + 1) + 2], *p = line;
            for (int i = 0; i < NCOL; i++) {
                if (i > 0)
                    *p++ = ',';
                p = is_uint[i] ? fmtd_put_uint(p, (unsigned)v[i]) : fmtd_put(p, v[i]);
            }
            *p++ = '\n';
            ck_assert_uint_eq(fwrite(line, 1, (size_t)(p - line), b), (size_t)(p - line));
        }
        const long na = ftell(a), nb = ftell(b);
        ck_assert_int_gt(nb, NROW * NCOL);
        ck_assert_int_eq(na, nb);
        rewind(a);
        rewind(b);
        int lines = 0, ca, cb;
        while ((ca = fgetc(a)) != EOF) {
            cb = fgetc(b);
            ck_assert_msg(ca == cb, "repetition %d: the files differ at line %d", rep, lines + 1);
            lines += ca == '\n';
        }
        ck_assert_int_eq(lines, NROW);
        fclose(a);
        fclose(b);
    }
}
END_TEST

/* A write that fails (a full disk: /dev/full) is reported by csvw_close, with its errno,
 * and the writer still takes every row handed to it and stops. */
START_TEST(threaded_writer_reports_a_failed_write)
{
    enum { NCOL = 5, NROW = 5000 };
    const unsigned char is_uint[NCOL] = {0};
    FILE *f = fopen("/dev/full", "w");
    if (f == NULL)
        return; /* no /dev/full here: nothing to test it with */
    csvw_t *w = csvw_open(f, NCOL, is_uint);
    ck_assert(w != NULL);
    for (int k = 0; k < NROW; k++) {
        double *v = csvw_row(w);
        for (int i = 0; i < NCOL; i++)
            v[i] = 1.0 / (k + i + 1);
        csvw_commit(w);
    }
    errno = 0;
    ck_assert_int_eq(csvw_close(w), -1);
    ck_assert_int_eq(errno, ENOSPC);
    fclose(f);
}
END_TEST

Suite *fmtd_suite(void)
{
    Suite *s = suite_create("fmtd");
    TCase *tc = tcase_create("core");
    tcase_set_timeout(tc, 60);
    tcase_add_test(tc, random_bit_patterns_read_back);
    tcase_add_test(tc, subnormals_and_edges_read_back);
    tcase_add_test(tc, layout_is_printfs);
    tcase_add_test(tc, threaded_writer_matches_in_line);
    tcase_add_test(tc, threaded_writer_reports_a_failed_write);
    suite_add_tcase(s, tc);
    return s;
}
