/**
 * @file link.h
 * @brief The target's side of the LCM link: the newest-state mailbox and the status message.
 *
 * LCM's udpm receive queue drops the newest message when it is full, so the target drains the
 * socket every cycle and keeps only the latest state itself (the mailbox). The handlers
 * decode fixed-size types into preallocated structs: nothing here allocates.
 */
#ifndef AUV_LINK_H
#define AUV_LINK_H

#include <stdint.h>

#include "auv_state_t.h"
#include "auv_target_status_t.h"
#include "rt.h"

/** Latest state received, and what happened to the others. */
typedef struct {
    auv_state_t msg;        /**< newest state of our run */
    int fresh;              /**< 1 until taken */
    int64_t run_id;         /**< states of other runs are ignored (0: accept any) */
    uint64_t received;      /**< states of our run received */
    uint64_t superseded;    /**< states replaced by a newer one before they were taken */
    uint64_t old;           /**< states older than one already received (reordered, replayed) */
    uint64_t foreign;       /**< states of another run */
    uint64_t decode_errors; /**< datagrams that did not decode as a state */
} state_mailbox_t;

void mailbox_init(state_mailbox_t *m, int64_t run_id);
/** Offers a raw message (an LCM handler calls this). */
void mailbox_offer(state_mailbox_t *m, const void *data, int size);
/** Takes the newest state if one arrived since the last take. 1 taken, 0 none. */
int mailbox_take(state_mailbox_t *m, auv_state_t *out);

/** Counters the status message reports besides the scheduler's. */
typedef struct {
    uint64_t stale_cycles;  /**< cycles that found no new state */
    uint64_t decode_errors; /**< messages that did not decode */
} link_counters_t;

/** Fills the 1 Hz status message from the loop's statistics (times in us). */
void status_fill(auv_target_status_t *st, int64_t utime, int64_t boot_id, int64_t run_id,
                 const rt_sched_t *sched, const rt_hist_t *wake, const rt_hist_t *compute,
                 const link_counters_t *c, int realtime, int locked);

#endif
