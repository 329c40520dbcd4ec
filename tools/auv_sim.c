/*
 * auv-sim: offline simulation, plant and controller (or open-loop program) in one process.
 * Open-loop maneuvers of the seed's Fig. 2, and closed-loop runs of a controller file on a
 * scenario with the same library code the real-time target runs.
 */
#include <errno.h>
#include <getopt.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "cfg.h"
#include "closedloop.h"
#include "ctrl.h"
#include "log.h"
#include "metrics.h"
#include "openloop.h"
#include "paths.h"
#include "plant.h"
#include "reference.h"
#include "vehicle_cfg.h"

static volatile sig_atomic_t g_stop = 0; /* set by the signal handler only */

static void on_signal(int sig)
{
    (void)sig;
    g_stop = 1;
}

static void usage(FILE *f)
{
    fputs("Usage: auv-sim --controller FILE --scenario FILE [options]\n"
          "       auv-sim --open-loop {direct,zigzag,turning} [options]\n"
          "\n"
          "Simulates the 6-DOF REMUS vehicle (CVODE or RK4) in closed loop with a controller\n"
          "(PID, FPDC or SMC, the code the real-time target runs) on a scenario, or through\n"
          "one of the seed paper's open-loop maneuvers, and writes the run as CSV (SI units,\n"
          "radians).\n"
          "\n"
          "Options:\n"
          "  --controller FILE    controller file (config/controller/*.yaml)\n"
          "  --scenario FILE      scenario file (config/scenario/*.yaml)\n"
          "  --speed FILE         surge speed loop (default config/controller/speed.yaml)\n"
          "  --metrics FILE.json  write the run's metrics (Table IV figures) as JSON\n"
          "  --open-loop KIND     direct (fins at zero), zigzag (rudder +-20 deg at 20 deg\n"
          "                       heading deviation), turning (rudder +20 deg from t = 75 s)\n"
          "  --maneuver FILE      maneuver file (default config/maneuver/KIND.yaml)\n"
          "  --vehicle FILE       vehicle file (default config/vehicle/remus100.yaml)\n"
          "  --plant FILE         integrator and sample period (default config/plant.yaml)\n"
          "  --duration S         run length [s]   (--set maneuver.duration=S or\n"
          "                       scenario.duration=S)\n"
          "  --dt S               sample period [s] (same as --set plant.sample_period=S)\n"
          "  --integrator NAME    cvode or rk4     (same as --set plant.integrator.method=NAME)\n"
          "  --out FILE.csv       output file (default: standard output)\n"
          "  --set DOC.KEY=VALUE  override one config value after loading; DOC is vehicle,\n"
          "                       plant, maneuver, scenario, controller, speed or\n"
          "                       disturbance (repeatable)\n"
          "  -q, --quiet          no summary on standard error\n"
          "  -h, --help           this text\n"
          "  -V, --version        version\n"
          "\n"
          "Exit status: 0 done, 1 the simulation failed, 2 bad arguments or config,\n"
          "130 interrupted (the CSV then holds every sample up to the interruption).\n",
          f);
}

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

static int add_set(cfg_overrides_t *ovr, const char *key, const char *val)
{
    char arg[320];
    cfg_error_t err;
    snprintf(arg, sizeof arg, "%s=%s", key, val);
    if (cfg_overrides_add(ovr, arg, &err) != 0) {
        log_error("%s", err.msg);
        return -1;
    }
    return 0;
}

static int run_open_loop(const char *kind, const char *maneuver_file, const model_params_t *vehicle,
                         const plant_settings_t *settings, const maneuver_t *man, FILE *out,
                         const char *out_file, int quiet)
{
    static const char *const kinds[] = {"direct", "zigzag", "turning"};
    if (strcmp(kind, kinds[man->kind]) != 0) {
        log_error("%s: maneuver.kind is '%s' but --open-loop asked for '%s'", maneuver_file,
                  kinds[man->kind], kind);
        return 2;
    }
    double x0[MODEL_NX];
    run_initial_state(&man->initial, vehicle, x0);
    static plant_t plant;
    if (plant_init(&plant, vehicle, settings, &man->plant, 0.0, x0) != 0)
        return 1;
    openloop_t ol;
    openloop_init(&ol, man, vehicle->prop.X_prop);
    const long nsteps = (long)llround(man->duration / settings->sample_period);
    plant_sample_t s;
    fin_cmd_t cmd;
    int rc = 0;
    const double w0 = now_s();
    plant_csv_header(out);
    for (long k = 0; k < nsteps && !g_stop; k++) {
        openloop_step(&ol, plant.t, plant.y, &cmd);
        plant.cmd = cmd;
        plant_sample(&plant, &s);
        s.cmd = cmd;
        plant_csv_row(out, &s);
        if (plant_step(&plant, &cmd) != 0) {
            log_error("%s", plant.err);
            rc = 1;
            break;
        }
    }
    if (rc == 0) {
        plant_sample(&plant, &s);
        plant_csv_row(out, &s);
    }
    const double wall = now_s() - w0;
    if (g_stop && rc == 0) {
        log_warn("interrupted at t = %.2f s; the CSV holds every sample up to it", plant.t);
        rc = 130;
    }
    if (!quiet && rc != 1)
        log_info("%s: %.1f s simulated in %.3f s (%.0fx real time), %ld right-hand sides, %ld "
                 "re-initialisations%s%s",
                 kind, plant.t, wall, wall > 0 ? plant.t / wall : 0.0, plant.integ.nfe,
                 plant.integ.nreinit, out_file ? " -> " : "", out_file ? out_file : "");
    plant_free(&plant);
    return rc;
}

static int run_closed_loop(const cl_setup_t *su, FILE *out, const char *out_file,
                           const char *metrics_file, int quiet)
{
    cl_trace_t tr;
    char err[1024];
    const double w0 = now_s();
    int rc = closedloop_run(su, out, &tr, &g_stop, err, sizeof err);
    const double wall = now_s() - w0;
    if (rc < 0) {
        log_error("%s", err);
        closedloop_free(&tr);
        return 1;
    }
    if (metrics_file != NULL && tr.n > 0) {
        metrics_t m;
        metrics_compute(&tr, su->scenario, su->settings->sample_period, &m);
        FILE *f = fopen(metrics_file, "w");
        if (f == NULL || metrics_write_json(f, &m, su->controller->name, su->scenario->name) ||
            fclose(f) != 0) {
            log_error("cannot write %s: %s", metrics_file, strerror(errno));
            closedloop_free(&tr);
            return 1;
        }
    }
    const double tend = tr.n ? tr.s[tr.n - 1].t : 0.0;
    if (rc == 1) {
        log_warn("interrupted at t = %.2f s; the CSV holds every sample up to it", tend);
        rc = 130;
    } else if (!quiet) {
        log_info("%s on %s: %.1f s simulated in %.3f s (%.0fx real time)%s%s", su->controller->name,
                 su->scenario->name, tend, wall, wall > 0 ? tend / wall : 0.0,
                 out_file ? " -> " : "", out_file ? out_file : "");
    }
    closedloop_free(&tr);
    return rc;
}

int main(int argc, char **argv)
{
    static const struct option opts[] = {{"open-loop", required_argument, NULL, 'o'},
                                         {"maneuver", required_argument, NULL, 'm'},
                                         {"vehicle", required_argument, NULL, 'v'},
                                         {"plant", required_argument, NULL, 'p'},
                                         {"duration", required_argument, NULL, 'd'},
                                         {"dt", required_argument, NULL, 't'},
                                         {"integrator", required_argument, NULL, 'i'},
                                         {"out", required_argument, NULL, 'O'},
                                         {"set", required_argument, NULL, 's'},
                                         {"quiet", no_argument, NULL, 'q'},
                                         {"controller", required_argument, NULL, 'c'},
                                         {"scenario", required_argument, NULL, 'S'},
                                         {"speed", required_argument, NULL, 'u'},
                                         {"metrics", required_argument, NULL, 'M'},
                                         {"help", no_argument, NULL, 'h'},
                                         {"version", no_argument, NULL, 'V'},
                                         {NULL, 0, NULL, 0}};
    static cfg_overrides_t ovr;
    const char *kind = NULL, *maneuver_file = NULL, *vehicle_file = NULL, *plant_file = NULL;
    const char *out_file = NULL, *controller_file = NULL, *scenario_file = NULL;
    const char *speed_file = NULL, *metrics_file = NULL, *duration = NULL;
    char vbuf[512], pbuf[512], mbuf[512], sbuf[512];
    int quiet = 0, c;
    cfg_error_t err;

    log_set_program("auv-sim");
    while ((c = getopt_long(argc, argv, "qhV", opts, NULL)) != -1) {
        switch (c) {
        case 'o':
            kind = optarg;
            break;
        case 'm':
            maneuver_file = optarg;
            break;
        case 'v':
            vehicle_file = optarg;
            break;
        case 'p':
            plant_file = optarg;
            break;
        case 'c':
            controller_file = optarg;
            break;
        case 'S':
            scenario_file = optarg;
            break;
        case 'u':
            speed_file = optarg;
            break;
        case 'M':
            metrics_file = optarg;
            break;
        case 'd':
            duration = optarg;
            break;
        case 't':
            if (add_set(&ovr, "plant.sample_period", optarg) != 0)
                return 2;
            break;
        case 'i':
            if (add_set(&ovr, "plant.integrator.method", optarg) != 0)
                return 2;
            break;
        case 'O':
            out_file = optarg;
            break;
        case 's':
            if (cfg_overrides_add(&ovr, optarg, &err) != 0) {
                log_error("%s", err.msg);
                return 2;
            }
            break;
        case 'q':
            quiet = 1;
            break;
        case 'h':
            usage(stdout);
            return 0;
        case 'V':
            printf("auv-sim %s\n", auv_version());
            return 0;
        default:
            usage(stderr);
            return 2;
        }
    }
    if (optind < argc) {
        log_error("unexpected argument '%s' (see --help)", argv[optind]);
        return 2;
    }
    const int closed = controller_file != NULL || scenario_file != NULL;
    if (closed && kind != NULL) {
        log_error("--open-loop and --controller/--scenario exclude each other (see --help)");
        return 2;
    }
    if (!closed && kind == NULL) {
        log_error("give --controller FILE --scenario FILE, or --open-loop KIND (see --help)");
        return 2;
    }
    if (closed && (controller_file == NULL || scenario_file == NULL)) {
        log_error("a closed-loop run needs both --controller and --scenario");
        return 2;
    }
    if (!closed && strcmp(kind, "direct") != 0 && strcmp(kind, "zigzag") != 0 &&
        strcmp(kind, "turning") != 0) {
        log_error("--open-loop: unknown maneuver '%s' (direct, zigzag or turning)", kind);
        return 2;
    }
    if (!closed && metrics_file != NULL) {
        log_error("--metrics needs a closed-loop run (--controller and --scenario)");
        return 2;
    }
    if (duration != NULL &&
        add_set(&ovr, closed ? "scenario.duration" : "maneuver.duration", duration) != 0)
        return 2;
    if (vehicle_file == NULL)
        vehicle_file = paths_config("vehicle/remus100.yaml", vbuf, sizeof vbuf);
    if (plant_file == NULL)
        plant_file = paths_config("plant.yaml", pbuf, sizeof pbuf);
    if (speed_file == NULL)
        speed_file = paths_config("controller/speed.yaml", sbuf, sizeof sbuf);
    if (!closed && maneuver_file == NULL) {
        char rel[64];
        snprintf(rel, sizeof rel, "maneuver/%s.yaml", kind);
        maneuver_file = paths_config(rel, mbuf, sizeof mbuf);
    }

    static model_params_t vehicle;
    static plant_settings_t settings;
    static maneuver_t man;
    static scenario_t scn;
    static ctrl_config_t ctl;
    static speed_params_t speed;
    if (vehicle_load(vehicle_file, &vehicle, &ovr, &err) != 0 ||
        cfg_load_file(plant_file, "plant", &plant_settings_schema, &settings, &ovr, &err) != 0) {
        log_error("%s", err.msg);
        return 2;
    }
    if (closed) {
        if (scenario_load(scenario_file, &scn, &ovr, &err) != 0 ||
            cfg_load_file(controller_file, "controller", &ctrl_schema, &ctl, &ovr, &err) != 0 ||
            cfg_load_file(speed_file, "speed", &speed_schema, &speed, &ovr, &err) != 0 ||
            cfg_overrides_check_used(
                &ovr, "vehicle, plant, scenario, controller, speed, disturbance", &err) != 0) {
            log_error("%s", err.msg);
            return 2;
        }
    } else if (cfg_load_file(maneuver_file, "maneuver", &maneuver_schema, &man, &ovr, &err) != 0 ||
               plant_env_load_disturbance(&man.plant, maneuver_file, &ovr, &err) != 0 ||
               cfg_overrides_check_used(&ovr, "vehicle, plant, maneuver, disturbance", &err) != 0) {
        log_error("%s", err.msg);
        return 2;
    }

    FILE *out = stdout;
    if (out_file != NULL && strcmp(out_file, "-") != 0) {
        out = fopen(out_file, "w");
        if (out == NULL) {
            log_error("cannot write %s: %s", out_file, strerror(errno));
            return 2;
        }
    } else {
        out_file = NULL;
    }
    struct sigaction sa;
    memset(&sa, 0, sizeof sa);
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, NULL);
    sigaction(SIGTERM, &sa, NULL);

    int rc;
    if (closed) {
        const cl_setup_t su = {&vehicle, &settings, &scn, &ctl, &speed};
        rc = run_closed_loop(&su, out, out_file, metrics_file, quiet);
    } else {
        rc = run_open_loop(kind, maneuver_file, &vehicle, &settings, &man, out, out_file, quiet);
    }
    if (fflush(out) != 0 || (out != stdout && fclose(out) != 0)) {
        log_error("writing %s failed: %s", out_file ? out_file : "standard output",
                  strerror(errno));
        rc = 1;
    }
    return rc;
}
