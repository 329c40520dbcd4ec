/*
 * The report's "Where we differ from the paper, and why" (issue 17): generated from the
 * table4.json of auv-table4 --ablations, never written by hand, so that it cannot claim a
 * cause that no run showed. The factors are config/table4/ablations.yaml's, fixed before any
 * result was seen; the order of that file decides which factor is "first".
 */
#include <string.h>

#include "common/jsonx.h"
#include "common/log.h"
#include "eval/report_t4.h"

/* s, or "?" where the member is missing or not a string (a table4.json of another version) */
static const char *str(const json_t *o, const char *key)
{
    const char *s = json_string_value(json_object_get(o, key));
    return s != NULL ? s : "?";
}

/* How many cells name `factor` as the first that makes them agree. */
static void flips_of(const json_t *cells, const char *factor, int *count)
{
    size_t i;
    const json_t *c;
    *count = 0;
    json_array_foreach(cells, i, c)
    {
        const json_t *f = json_object_get(c, "first_factor_that_agrees");
        if (json_is_string(f) && strcmp(json_string_value(f), factor) == 0)
            (*count)++;
    }
}

/* "noise-off, no-trim" in buf: every factor under which the cell agrees, or "none". */
static void agreeing(const json_t *abl, char *buf, size_t n)
{
    size_t i, len = 0;
    const json_t *a;
    buf[0] = '\0';
    json_array_foreach(abl, i, a)
    {
        if (!json_is_true(json_object_get(a, "agrees")))
            continue;
        int w = snprintf(buf + len, n - len, "%s%s", len ? ", " : "", str(a, "factor"));
        if (w < 0 || (size_t)w >= n - len)
            break;
        len += (size_t)w;
    }
    if (len == 0)
        snprintf(buf, n, "none");
}

int report_t4_differences(report_t *r, const char *json_path)
{
    char why[1200];
    json_t *root = jx_load(json_path, why, sizeof why);
    if (root == NULL) {
        log_error("%s", why);
        return -1;
    }
    const json_t *cells = json_object_get(root, "cells"), *fac = json_object_get(root, "factors");
    double ncmp = 0, ndis = 0;
    if (!json_is_array(cells) || !json_is_array(fac) ||
        jx_number(root, "cells_compared", &ncmp) != 0 ||
        jx_number(root, "cells_disagreeing", &ndis) != 0) {
        log_error("%s: not a table4.json of auv-table4 (cells, factors, cells_compared or "
                  "cells_disagreeing missing)",
                  json_path);
        json_decref(root);
        return -1;
    }
    report_heading(r, 2, "Where we differ from the paper, and why");
    report_para(r,
                "Table IV compares words. Of its %.0f cells, %.0f disagree with the paper's word "
                "on %s. For every disagreeing cell auv-table4 ran the whole table again once per "
                "single-factor change, offline (the lockstep PIL equals auv-sim bit for bit), "
                "with the factors and their order fixed in %s before their results were seen; no "
                "controller was tuned toward the paper's outcome. A cell's cause below is the "
                "first factor in that order under which it agrees, or \"none of the factors "
                "tried\"; all factors under which it agrees are listed beside it.",
                ncmp, ndis, str(root, "vehicle"),
                json_is_string(json_object_get(root, "ablations_file"))
                    ? str(root, "ablations_file")
                    : "(no ablations file: auv-table4 ran without --ablations)");
    if (json_array_size(fac) > 0) {
        report_row(r, "| factor | the single change | cells it is the first to flip |");
        report_row(r, "|---|---|---|");
        size_t i;
        const json_t *f;
        json_array_foreach(fac, i, f)
        {
            int n = 0;
            flips_of(cells, str(f, "name"), &n);
            report_row(r, "| %s | %s | %d |", str(f, "name"), str(f, "what"), n);
        }
        report_table_end(r);
    }
    report_row(r, "| cell | paper | ours | first factor that agrees | agrees under |");
    report_row(r, "|---|---|---|---|---|");
    size_t i;
    const json_t *c;
    json_array_foreach(cells, i, c)
    {
        if (json_is_true(json_object_get(c, "agrees")))
            continue;
        const json_t *abl = json_object_get(c, "ablations");
        const json_t *first = json_object_get(c, "first_factor_that_agrees");
        char under[512];
        if (json_is_array(abl))
            agreeing(abl, under, sizeof under);
        else
            snprintf(under, sizeof under, "not tried");
        report_row(r, "| %s, %s, %s | %s | %s | %s | %s |", str(c, "row"),
                   str(c, "controller_name"), str(c, "scenario"), str(c, "paper"), str(c, "ours"),
                   json_is_string(first) ? json_string_value(first)
                   : json_is_array(abl)  ? "none of the factors tried"
                                         : "not tried",
                   under);
    }
    report_table_end(r);
    json_decref(root);
    return 0;
}
