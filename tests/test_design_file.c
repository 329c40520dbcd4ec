/* Design files: what auv-design writes, the target reads back to the same bits, and refuses
 * for any vehicle or controller design other than the one it was made from. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>

#include "design/ctrl_design.h"
#include "ctrl/design_file.h"
#include "testutil.h"

static void design_of(const char *name, ctrl_config_t *c, model_params_t *v, ctrl_design_t *d)
{
    tu_vehicle(v);
    tu_controller(name, c);
    ck_assert_int_eq(ctrl_design(c, v, d), 0);
}

static void tmp_path(char *buf, size_t n, const char *what)
{
    snprintf(buf, n, "/tmp/auv-test-%ld-%s.design.yaml", (long)getpid(), what);
}

/* Designs controller `name`, writes its design file and reads it back into `back`. */
static void round_trip(const char *name, ctrl_config_t *c, model_params_t *v, ctrl_design_t *d,
                       ctrl_design_t *back, char *path, size_t n)
{
    design_of(name, c, v, d);
    tmp_path(path, n, name);
    ck_assert_int_eq(design_file_write(path, d, c->name, "the test"), 0);
    cfg_error_t err;
    ck_assert_msg(design_file_load(path, back, &err) == 0, "%s", err.msg);
}

static void same_bits(const double *a, const double *b, int n)
{
    ck_assert_int_eq(memcmp(a, b, (size_t)n * sizeof *a), 0);
}

START_TEST(smc_design_reads_back_to_the_same_bits)
{
    ctrl_config_t c;
    model_params_t v;
    static ctrl_design_t d, back;
    char path[256];
    round_trip("smc-ga", &c, &v, &d, &back, path, sizeof path);
    cfg_error_t err;
    ck_assert_int_eq(back.type, CTRL_TYPE_SMC);
    ck_assert_int_eq(memcmp(&back.design_speed, &d.design_speed, sizeof d.design_speed), 0);
    for (int k = 0; k < 2; k++) {
        const smc_plane_t *a = &d.smc[k], *b = &back.smc[k];
        ck_assert_int_eq(a->n, b->n);
        same_bits(a->A, b->A, a->n * a->n);
        same_bits(a->B, b->B, a->n);
        same_bits(a->K, b->K, a->n);
        same_bits(a->S, b->S, a->n);
        same_bits(&a->SB, &b->SB, 1);
        same_bits(a->eig_re, b->eig_re, a->n);
    }
    ck_assert_int_eq(memcmp(d.vehicle_digest, back.vehicle_digest, CFG_DIGEST_BYTES), 0);
    ck_assert_int_eq(memcmp(d.controller_digest, back.controller_digest, CFG_DIGEST_BYTES), 0);
    ck_assert_int_eq(design_file_check(&back, path, &c, &v, "c", "v", "", &err), 0);
    unlink(path);
}
END_TEST

START_TEST(pid_design_reads_back_and_runs_the_same_law)
{
    ctrl_config_t c;
    model_params_t v;
    static ctrl_design_t d, back;
    char path[256];
    round_trip("pid", &c, &v, &d, &back, path, sizeof path);
    for (int k = 0; k < 3; k++)
        same_bits(&d.pid[k].kp, &back.pid[k].kp, 3);
    /* the controller made from the file and the one designed in-process: the same output */
    static ctrl_t a, b;
    speed_params_t sp;
    tu_speed(&sp);
    ck_assert_int_eq(ctrl_design_init(&a, &c, &sp, &v), 0);
    ck_assert_int_eq(ctrl_init(&b, &c, &sp, &v, &back), 0);
    double x[MODEL_NX] = {0};
    x[MX_U] = 1.5;
    x[MX_Z] = 28.0;
    x[MX_PSI] = 0.3;
    const ctrl_ref_t r = {0.0, 0.0, 30.0, 0.0, 0.0, 0.0, 1.54, 0.5};
    ctrl_out_t oa, ob;
    for (int i = 0; i < 100; i++) {
        ctrl_step(&a, &r, x, 0.01, &oa);
        ctrl_step(&b, &r, x, 0.01, &ob);
        ck_assert_int_eq(memcmp(&oa.rudder, &ob.rudder, 3 * sizeof(double)), 0);
    }
    ck_assert_double_ne(oa.rudder, 0.0);
    unlink(path);
}
END_TEST

START_TEST(a_changed_vehicle_or_design_input_is_refused_and_named)
{
    ctrl_config_t c;
    model_params_t v;
    static ctrl_design_t d;
    design_of("smc", &c, &v, &d);
    cfg_error_t err;
    model_params_t v2 = v;
    v2.mass.W = 300.0;
    ck_assert_int_eq(design_file_check(&d, "D.yaml", &c, &v2, "C.yaml", "V.yaml", "", &err), -1);
    ck_assert_ptr_nonnull(strstr(err.msg, "D.yaml: design was made for another vehicle"));
    ck_assert_ptr_nonnull(
        strstr(err.msg, "redo it: auv-design --controller C.yaml --vehicle V.yaml --out D.yaml"));
    ctrl_config_t c2 = c;
    c2.smc.depth.poles[0] = -2.0;
    ck_assert_int_eq(design_file_check(&d, "D.yaml", &c2, &v, "C.yaml", "V.yaml", "", &err), -1);
    ck_assert_ptr_nonnull(strstr(err.msg, "the controller file changed"));
    c2 = c;
    c2.type = CTRL_TYPE_PID;
    ck_assert_int_eq(design_file_check(&d, "D.yaml", &c2, &v, "C.yaml", "V.yaml", "", &err), -1);
    ck_assert_ptr_nonnull(strstr(err.msg, "another controller type"));
    /* what the design does not use may change: the switching law, the measurement filter, the
     * name, the provenance */
    c2 = c;
    c2.smc.measurement_filter = c.smc.measurement_filter + 0.25;
    c2.smc.heading.eta = 0.1;
    c2.smc.depth.phi = 0.9;
    c2.smc.heading.switching = SMC_TANH;
    snprintf(c2.name, sizeof c2.name, "renamed");
    c2.smc.provenance.seed = 99;
    ck_assert_int_eq(design_file_check(&d, "D.yaml", &c2, &v, "C.yaml", "V.yaml", "", &err), 0);
}
END_TEST

/* The digest is of what was loaded: comments, key order and an override that gives the same
 * value change nothing; a changed value changes it. */
START_TEST(digest_depends_on_values_not_on_layout)
{
    static const char a[] = "kp: 20\nki: 2\ni_limit: 5\n";
    static const char b[] = "# the speed loop\ni_limit: 5.0   # N\nki: 2e0\nkp: 20\n";
    static const char c[] = "kp: 20\nki: 2.5\ni_limit: 5\n";
    speed_params_t sa, sb, sc;
    cfg_error_t err;
    ck_assert_int_eq(cfg_load_string("a", a, sizeof a - 1, "speed", &speed_schema, &sa, NULL, &err),
                     0);
    ck_assert_int_eq(cfg_load_string("b", b, sizeof b - 1, "speed", &speed_schema, &sb, NULL, &err),
                     0);
    ck_assert_int_eq(cfg_load_string("c", c, sizeof c - 1, "speed", &speed_schema, &sc, NULL, &err),
                     0);
    uint8_t da[CFG_DIGEST_BYTES], db[CFG_DIGEST_BYTES], dc[CFG_DIGEST_BYTES];
    ck_assert_int_eq(cfg_digest(&speed_schema, &sa, da), 0);
    ck_assert_int_eq(cfg_digest(&speed_schema, &sb, db), 0);
    ck_assert_int_eq(cfg_digest(&speed_schema, &sc, dc), 0);
    ck_assert_int_eq(memcmp(da, db, sizeof da), 0);
    ck_assert_int_ne(memcmp(da, dc, sizeof da), 0);
    char hex[2 * CFG_DIGEST_BYTES + 1];
    uint8_t back[CFG_DIGEST_BYTES];
    cfg_digest_hex(da, hex);
    ck_assert_int_eq((int)strlen(hex), 64);
    ck_assert_int_eq(cfg_digest_parse(hex, back), 0);
    ck_assert_int_eq(memcmp(da, back, sizeof da), 0);
    hex[3] = 'G';
    ck_assert_int_eq(cfg_digest_parse(hex, back), -1);
}
END_TEST

/* A design file that is not whole is refused with file:line:column and key. */
START_TEST(damaged_design_files_are_refused_with_their_key)
{
    ctrl_config_t c;
    model_params_t v;
    static ctrl_design_t d, back;
    design_of("smc", &c, &v, &d);
    char path[256], bad[256];
    tmp_path(path, sizeof path, "good");
    tmp_path(bad, sizeof bad, "bad");
    ck_assert_int_eq(design_file_write(path, &d, c.name, "the test"), 0);
    static const struct {
        const char *from, *to, *want;
    } cases[] = {
        {"type: smc", "type: pid", "design.pid: type is pid but the pid block is missing"},
        {"format: 2", "format: 1", "design.format: 1 is out of range"},
        {"    x_trim: [", "    x_trim: [1, ", "design.smc.heading.x_trim: 4 numbers, 3 expected"},
        {"vehicle_digest: \"", "vehicle_digest: \"zz", "design.vehicle_digest: expected 64"},
        {"    SB: ", "    SB: 0 #", "design.smc.heading.SB: 0: the fin cannot move sigma"},
        {"design_speed: ", "design_speed: -", "design.design_speed: "},
    };
    for (size_t k = 0; k < sizeof cases / sizeof cases[0]; k++) {
        FILE *in = fopen(path, "r"), *out = fopen(bad, "w");
        ck_assert_ptr_nonnull(in);
        ck_assert_ptr_nonnull(out);
        char line[1024];
        int done = 0;
        while (fgets(line, sizeof line, in) != NULL) {
            if (!done && strncmp(line, cases[k].from, strlen(cases[k].from)) == 0) {
                fprintf(out, "%s%s", cases[k].to, line + strlen(cases[k].from));
                done = 1;
            } else {
                fputs(line, out);
            }
        }
        fclose(in);
        fclose(out);
        ck_assert_int_eq(done, 1);
        cfg_error_t err;
        ck_assert_int_eq(design_file_load(bad, &back, &err), -1);
        ck_assert_msg(strstr(err.msg, cases[k].want) != NULL, "case %zu: %s", k, err.msg);
        ck_assert_msg(strncmp(err.msg, bad, strlen(bad)) == 0, "no file name: %s", err.msg);
    }
    unlink(path);
    unlink(bad);
}
END_TEST

/* A controller that needs a design does not start without one of its type. */
START_TEST(no_design_no_controller)
{
    ctrl_config_t c;
    model_params_t v;
    static ctrl_design_t d;
    static ctrl_t ctl;
    speed_params_t sp;
    tu_speed(&sp);
    design_of("pid", &c, &v, &d);
    ck_assert_int_ne(ctrl_init(&ctl, &c, &sp, &v, NULL), 0);
    ctrl_config_t s;
    tu_controller("smc", &s);
    ck_assert_int_ne(ctrl_init(&ctl, &s, &sp, &v, &d), 0); /* a PID design for an SMC */
    ctrl_config_t f;
    tu_controller("fpdc", &f);
    ck_assert_int_eq(ctrl_init(&ctl, &f, &sp, &v, NULL), 0);
}
END_TEST

Suite *design_file_suite(void)
{
    Suite *s = suite_create("design_file");
    TCase *t = tcase_create("design_file");
    tcase_add_test(t, smc_design_reads_back_to_the_same_bits);
    tcase_add_test(t, pid_design_reads_back_and_runs_the_same_law);
    tcase_add_test(t, a_changed_vehicle_or_design_input_is_refused_and_named);
    tcase_add_test(t, digest_depends_on_values_not_on_layout);
    tcase_add_test(t, damaged_design_files_are_refused_with_their_key);
    tcase_add_test(t, no_design_no_controller);
    suite_add_tcase(s, t);
    return s;
}
