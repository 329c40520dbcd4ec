#include "link.h"

#include <math.h>
#include <string.h>

void mailbox_init(state_mailbox_t *m, int64_t run_id)
{
    memset(m, 0, sizeof *m);
    m->run_id = run_id;
}

void mailbox_offer(state_mailbox_t *m, const void *data, int size)
{
    auv_state_t s;
    if (auv_state_t_decode(data, 0, size, &s) != size) {
        m->decode_errors++;
        return;
    }
    if (m->run_id != 0 && s.run_id != m->run_id) {
        m->foreign++;
        return;
    }
    if ((m->received > 0 || m->fresh) && s.seq <= m->msg.seq && s.boot_id == m->msg.boot_id) {
        m->old++; /* a duplicate, reordered or replayed state: keep the newer one */
        return;
    }
    if (m->fresh)
        m->superseded++;
    m->msg = s;
    m->fresh = 1;
    m->received++;
}

int mailbox_take(state_mailbox_t *m, auv_state_t *out)
{
    if (!m->fresh)
        return 0;
    *out = m->msg;
    m->fresh = 0;
    return 1;
}

static double us(int64_t ns)
{
    return (double)ns / 1000.0;
}

void status_fill(auv_target_status_t *st, int64_t utime, int64_t boot_id, int64_t run_id,
                 const rt_sched_t *sched, const rt_hist_t *wake, const rt_hist_t *compute,
                 const link_counters_t *c, int realtime, int locked)
{
    memset(st, 0, sizeof *st);
    st->utime = utime;
    st->boot_id = boot_id;
    st->run_id = run_id;
    st->cycles = (int64_t)sched->cycles;
    st->overruns = (int64_t)sched->overruns;
    st->stale_cycles = (int64_t)c->stale_cycles;
    st->decode_errors = (int64_t)c->decode_errors;
    st->wake_us_min = wake->n ? us(wake->min_ns) : 0.0;
    st->wake_us_mean = wake->n ? rt_hist_mean_us(wake) : 0.0;
    st->wake_us_max = wake->n ? us(wake->max_ns) : 0.0;
    st->compute_us_min = compute->n ? us(compute->min_ns) : 0.0;
    st->compute_us_mean = compute->n ? rt_hist_mean_us(compute) : 0.0;
    st->compute_us_max = compute->n ? us(compute->max_ns) : 0.0;
    st->realtime = (int8_t)realtime;
    st->locked = (int8_t)locked;
}
