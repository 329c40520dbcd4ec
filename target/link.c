#include "link.h"

#include <math.h>
#include <string.h>

const char *const mb_class_names[MB_NCLASS] = {
    "accepted", "bad_size",  "bad_type",  "bad_crc",  "foreign",  "nonfinite", "out_of_range",
    "stale",    "duplicate", "reordered", "replayed", "conflict", "restarting"};

void mailbox_init(state_mailbox_t *m, int64_t run_id)
{
    memset(m, 0, sizeof *m);
    m->run_id = run_id;
    m->restart_states = 5;
    m->takeover_us = 1000000;
}

#define REORDER_WINDOW 10 /* seqs: an older state within this many is "reordered", else replay */

static int plausible(const auv_state_t *s)
{
    /* what a REMUS-class vehicle can do, with a wide margin: beyond it, a corrupt field */
    if (!(s->t >= 0.0 && s->t < 1e7))
        return 0;
    for (int i = 0; i < 2; i++)
        if (fabs(s->eta[i]) > 1e7)
            return 0;
    if (s->eta[2] < -100.0 || s->eta[2] > 11000.0)
        return 0;
    for (int i = 3; i < 6; i++)
        if (fabs(s->eta[i]) > 1e4)
            return 0;
    for (int i = 0; i < 3; i++)
        if (fabs(s->nu[i]) > 20.0 || fabs(s->nu[3 + i]) > 20.0)
            return 0;
    return s->seq >= 0;
}

static mb_class_t classify(state_mailbox_t *m, const uint8_t *d, int size, int64_t now,
                           auv_state_t *s)
{
    if (size < 8)
        return MB_BAD_SIZE;
    int64_t hash;
    if (__int64_t_decode_array(d, 0, 8, &hash, 1) != 8 || hash != (int64_t)__auv_state_t_get_hash())
        return MB_BAD_TYPE;
    if (size != auv_state_t_encoded_size(&m->msg))
        return MB_BAD_SIZE;
    if (!seal_ok(d, size))
        return MB_BAD_CRC;
    if (auv_state_t_decode(d, 0, size, s) != size)
        return MB_BAD_SIZE;
    if (m->run_id != 0 && s->run_id != m->run_id)
        return MB_FOREIGN;
    double sum = s->t;
    for (int i = 0; i < 6; i++)
        sum += s->eta[i] + s->nu[i];
    if (!isfinite(sum))
        return MB_NONFINITE;
    if (!plausible(s))
        return MB_RANGE;
    if (m->max_age_us > 0 && (now - s->utime > m->max_age_us || s->utime - now > 1000000))
        return MB_STALE;
    if (m->boot_id != 0 && s->boot_id != m->boot_id) {
        if (s->boot_id == m->conflict_boot)
            return MB_CONFLICT; /* a publisher that was seen beside the accepted one */
        /* a new publisher: a restart if it sends restart_states consecutive valid states with
         * nothing from the old one in between; the old one interleaving is a conflict */
        if (s->boot_id != m->pending_boot || s->seq != m->pending_seq + 1)
            m->pending_count = 0;
        m->pending_boot = s->boot_id;
        m->pending_seq = s->seq;
        if (++m->pending_count < m->restart_states)
            return MB_RESTARTING;
        m->boot_id = s->boot_id;
        m->restarted = 1;
        m->pending_boot = 0;
        m->pending_count = 0;
        m->last_seen_us = now;
        return MB_NEW;
    }
    if (m->pending_count > 0) {
        /* the accepted publisher is still alive while another one talks: two publishers on
         * one channel, an alarm; the other one is refused from now on */
        m->conflict = 1;
        m->conflict_boot = m->pending_boot;
        m->pending_count = 0;
        m->pending_boot = 0;
    }
    if (m->boot_id != 0 && m->received > 0) {
        if (s->seq == m->msg.seq)
            return MB_DUPLICATE;
        if (s->seq < m->msg.seq)
            return m->msg.seq - s->seq <= REORDER_WINDOW ? MB_REORDERED : MB_REPLAY;
    }
    m->boot_id = s->boot_id;
    m->last_seen_us = now;
    return MB_NEW;
}

mb_class_t mailbox_offer(state_mailbox_t *m, const void *data, int size, int64_t now_us)
{
    auv_state_t s;
    const mb_class_t c = classify(m, data, size, now_us, &s);
    m->count[c]++;
    if (c != MB_NEW)
        return c;
    if (m->fresh)
        m->superseded++;
    if (m->received > 0 && s.boot_id == m->msg.boot_id && s.seq > m->msg.seq + 1)
        m->gaps += (uint64_t)(s.seq - m->msg.seq - 1); /* lost on the way (or not sent) */
    m->msg = s;
    m->fresh = 1;
    m->received++;
    return c;
}

uint64_t mailbox_rejected(const state_mailbox_t *m)
{
    uint64_t n = 0;
    for (int i = 1; i < MB_NCLASS; i++)
        n += m->count[i];
    return n;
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

void safety_init(safety_t *s, int64_t now_ns, double neutral_after_s, double failsafe_after_s,
                 uint64_t overrun_limit, double grace_s)
{
    memset(s, 0, sizeof *s);
    s->neutral_after_ns = (int64_t)(neutral_after_s * 1e9);
    s->failsafe_after_ns = (int64_t)(failsafe_after_s * 1e9);
    s->overrun_limit = overrun_limit;
    s->grace_ns = (int64_t)(grace_s * 1e9);
    s->start_ns = now_ns;
    s->first_neutral_ms = -1.0;
}

void safety_state(safety_t *s, int64_t now_ns)
{
    s->last_state_ns = now_ns;
}

int safety_tick(safety_t *s, int64_t now_ns, uint64_t overruns)
{
    if (!s->grace_over && now_ns - s->start_ns >= s->grace_ns) {
        s->grace_over = 1;
        s->overruns_at_grace = overruns;
    }
    if (s->grace_over && s->overrun_limit > 0 && !s->failsafe &&
        overruns - s->overruns_at_grace >= s->overrun_limit) {
        s->failsafe = 1; /* overloaded: the xPC default halts at the first overload */
        s->failsafe_events++;
    }
    const int64_t age = s->last_state_ns ? now_ns - s->last_state_ns : 0;
    if (s->last_state_ns && age >= s->neutral_after_ns && !s->neutral) {
        s->neutral = 1;
        s->neutral_events++;
        if (s->first_neutral_ms < 0)
            s->first_neutral_ms = (double)age / 1e6;
    }
    if (s->last_state_ns && age >= s->failsafe_after_ns && !s->failsafe) {
        s->failsafe = 1;
        s->failsafe_events++;
    }
    if (s->last_state_ns && age < s->neutral_after_ns && !s->failsafe)
        s->neutral = 0;
    return s->neutral || s->failsafe;
}

void safety_rearm(safety_t *s)
{
    s->failsafe = 0;
}
