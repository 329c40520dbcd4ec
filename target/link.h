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
#include "seal.h"
#include "auv_target_status_t.h"
#include "rt.h"

/** What became of one received datagram on AUV_STATE. */
typedef enum {
    MB_NEW = 0,    /**< accepted as the newest state */
    MB_BAD_SIZE,   /**< shorter or longer than a state */
    MB_BAD_TYPE,   /**< another type's fingerprint */
    MB_BAD_CRC,    /**< the CRC-32 seal does not match */
    MB_FOREIGN,    /**< another run's state */
    MB_NONFINITE,  /**< NaN or infinity in a field */
    MB_RANGE,      /**< a field outside what the vehicle can do */
    MB_STALE,      /**< older than max_age (or stamped in the future) */
    MB_DUPLICATE,  /**< the same seq again */
    MB_REORDERED,  /**< an older seq, within the reorder window */
    MB_REPLAY,     /**< a much older seq */
    MB_CONFLICT,   /**< a second publisher while the first is alive (alarm) */
    MB_RESTARTING, /**< a new publisher, waiting for enough consecutive valid states */
    MB_NCLASS
} mb_class_t;

extern const char *const mb_class_names[MB_NCLASS];

/** Latest state received, and what happened to the others. */
typedef struct {
    auv_state_t msg;      /**< newest accepted state */
    int fresh;            /**< 1 until taken */
    int64_t run_id;       /**< states of other runs are refused (0: accept any) */
    int64_t max_age_us;   /**< refuse states older than this [us]; 0: no age check */
    int restart_states;   /**< consecutive valid states a new publisher needs [-] */
    int64_t takeover_us;  /**< silence of the old publisher before a new one may take over */
    int64_t boot_id;      /**< the accepted publisher, 0 none yet */
    int64_t last_seen_us; /**< when it was last heard [us, the caller's clock] */
    int64_t pending_boot; /**< a new publisher being checked */
    int64_t pending_seq;
    int pending_count;
    int conflict;              /**< 1 once a conflict was seen (an alarm, never cleared) */
    int64_t conflict_boot;     /**< the publisher seen beside the accepted one, refused */
    int restarted;             /**< set when a new publisher was accepted; the caller clears it */
    uint64_t received;         /**< states accepted */
    uint64_t gaps;             /**< states of the accepted publisher never seen (seq gaps) */
    uint64_t superseded;       /**< accepted states replaced before they were taken */
    uint64_t count[MB_NCLASS]; /**< every datagram, by class */
} state_mailbox_t;

void mailbox_init(state_mailbox_t *m, int64_t run_id);
/** Classifies and perhaps accepts a raw datagram received at now_us (us, any clock). */
mb_class_t mailbox_offer(state_mailbox_t *m, const void *data, int size, int64_t now_us);
/** Takes the newest state if one arrived since the last take. 1 taken, 0 none. */
int mailbox_take(state_mailbox_t *m, auv_state_t *out);
/** Datagrams refused, all classes but MB_NEW. */
uint64_t mailbox_rejected(const state_mailbox_t *m);

/** Safe behaviour on a lost link or overload, as a function of injected times. */
typedef struct {
    int64_t neutral_after_ns;   /**< state missing longer: command neutral */
    int64_t failsafe_after_ns;  /**< state missing longer: latch the failsafe */
    uint64_t overrun_limit;     /**< overruns after the grace period that latch it, 0 off */
    int64_t grace_ns;           /**< start-up time in which overruns do not count */
    int64_t start_ns;           /**< when the loop started */
    int64_t last_state_ns;      /**< when the last state was accepted, 0 none yet */
    uint64_t overruns_at_grace; /**< overruns counted when the grace period ended */
    int grace_over;
    int neutral;  /**< commanding neutral */
    int failsafe; /**< latched until safety_rearm */
    uint64_t neutral_events, failsafe_events;
    double first_neutral_ms; /**< state age when neutral was first commanded, -1 never */
} safety_t;

void safety_init(safety_t *s, int64_t now_ns, double neutral_after_s, double failsafe_after_s,
                 uint64_t overrun_limit, double grace_s);
/** A state was accepted at now. */
void safety_state(safety_t *s, int64_t now_ns);
/**
 * Updates the mode for a cycle at now with `overruns` so far.
 * @return 1 when the command must be neutral (or failsafe), 0 when the law may act.
 */
int safety_tick(safety_t *s, int64_t now_ns, uint64_t overruns);
/** Clears the latched failsafe (an explicit re-arm). */
void safety_rearm(safety_t *s);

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
