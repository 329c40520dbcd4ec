#include "log.h"

#include <errno.h>
#include <limits.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

static const char *g_program = "auv";
static log_level_t g_level = LOG_INFO;

void log_set_program(const char *name)
{
    if (name != NULL)
        g_program = name;
}

void log_set_level(log_level_t level)
{
    g_level = level;
}

log_level_t log_get_level(void)
{
    return g_level;
}

void log_vmsg(log_level_t level, const char *fmt, va_list ap)
{
    static const char *const tag[] = {"debug: ", "", "warning: ", "error: ", ""};
    if (level < g_level)
        return;
    fprintf(stderr, "%s: %s", g_program, tag[level]);
    vfprintf(stderr, fmt, ap);
    fputc('\n', stderr);
}

void log_msg(log_level_t level, const char *fmt, ...)
{
    va_list ap;
    va_start(ap, fmt);
    log_vmsg(level, fmt, ap);
    va_end(ap);
}

int opt_number(const char *opt, const char *arg, int zero_ok, const char *unit, double *out)
{
    char *end = NULL;
    const double v = strtod(arg, &end);
    if (end == arg || *end != '\0' || !(zero_ok ? v >= 0 : v > 0) || !isfinite(v)) {
        log_error("--%s: expected %s %s 0, got '%s'", opt, unit, zero_ok ? ">=" : ">", arg);
        return -1;
    }
    *out = v;
    return 0;
}

int opt_seconds(const char *opt, const char *arg, int zero_ok, double *out)
{
    return opt_number(opt, arg, zero_ok, "seconds", out);
}

int opt_whole(const char *opt, const char *arg, long long lo, long long hi, long long *out)
{
    char *end = NULL;
    errno = 0;
    const long long v = strtoll(arg, &end, 10);
    /* strtoll alone takes '' as 0 and clamps an overflow to LLONG_MAX */
    if (end == arg || *end != '\0' || errno == ERANGE || v < lo || v > hi) {
        if (hi == LLONG_MAX)
            log_error("--%s: expected a whole number >= %lld, got '%s'", opt, lo, arg);
        else
            log_error("--%s: expected a whole number from %lld to %lld, got '%s'", opt, lo, hi,
                      arg);
        return -1;
    }
    *out = v;
    return 0;
}
