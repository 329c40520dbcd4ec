/**
 * @file timeutil.h
 * @brief Clocks and ids for the processes: wall time for message stamps, monotonic time for
 * loops, and a random id per process start (the boot id of the messages).
 */
#ifndef AUV_TIMEUTIL_H
#define AUV_TIMEUTIL_H

#include <stdint.h>

/** Wall-clock time [us since the Unix epoch] (CLOCK_REALTIME): message time stamps. */
int64_t time_now_us(void);
/** Monotonic time [ns] (CLOCK_MONOTONIC): deadlines and durations. */
int64_t time_mono_ns(void);
/** A random non-zero 63-bit id (from /dev/urandom, else from the clock and pid). */
int64_t time_random_id(void);

#endif
