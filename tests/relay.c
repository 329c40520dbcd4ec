/*
 * relay: a seeded fault injector between two LCM ports for the faults tests (tc netem is not
 * available on this kernel). Receives the datagrams of one multicast group and port and
 * re-sends them to another port, with, per datagram and by a seeded generator:
 *   duplication (sent twice), reordering (held back and sent after the next one), and delay
 *   beyond the receiver's max age (held for --delay-ms).
 * Stops after --count datagrams and prints the number of each fault injected.
 * Usage: relay --in-port 7667 --out-port 7668 --count N [--dup P] [--reorder P] [--delay P]
 *              [--delay-ms MS] [--seed S]
 */
/* struct ip_mreq (multicast membership) is not POSIX: glibc shows it with _GNU_SOURCE */
#define _GNU_SOURCE
#include <arpa/inet.h>
#include <netinet/in.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include "rng.h"

int main(int argc, char **argv)
{
    int in_port = 7667, out_port = 7668, delay_ms = 1500;
    long count = 1000;
    double p_dup = 0.05, p_reorder = 0.05, p_delay = 0.02;
    uint64_t seed = 1;
    for (int i = 1; i + 1 < argc; i += 2) {
        if (!strcmp(argv[i], "--in-port"))
            in_port = atoi(argv[i + 1]);
        else if (!strcmp(argv[i], "--out-port"))
            out_port = atoi(argv[i + 1]);
        else if (!strcmp(argv[i], "--count"))
            count = atol(argv[i + 1]);
        else if (!strcmp(argv[i], "--dup"))
            p_dup = atof(argv[i + 1]);
        else if (!strcmp(argv[i], "--reorder"))
            p_reorder = atof(argv[i + 1]);
        else if (!strcmp(argv[i], "--delay"))
            p_delay = atof(argv[i + 1]);
        else if (!strcmp(argv[i], "--delay-ms"))
            delay_ms = atoi(argv[i + 1]);
        else if (!strcmp(argv[i], "--seed"))
            seed = (uint64_t)atoll(argv[i + 1]);
    }
    const char *group = "239.255.76.67";
    int rx = socket(AF_INET, SOCK_DGRAM, 0), tx = socket(AF_INET, SOCK_DGRAM, 0), one = 1;
    setsockopt(rx, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    struct sockaddr_in a;
    memset(&a, 0, sizeof a);
    a.sin_family = AF_INET;
    a.sin_port = htons((uint16_t)in_port);
    a.sin_addr.s_addr = htonl(INADDR_ANY);
    if (bind(rx, (struct sockaddr *)&a, sizeof a) != 0) {
        perror("relay: bind");
        return 1;
    }
    struct ip_mreq mr;
    inet_pton(AF_INET, group, &mr.imr_multiaddr);
    mr.imr_interface.s_addr = htonl(INADDR_ANY);
    setsockopt(rx, IPPROTO_IP, IP_ADD_MEMBERSHIP, &mr, sizeof mr);
    unsigned char ttl = 0, loop = 1;
    setsockopt(tx, IPPROTO_IP, IP_MULTICAST_TTL, &ttl, sizeof ttl);
    setsockopt(tx, IPPROTO_IP, IP_MULTICAST_LOOP, &loop, sizeof loop);
    struct sockaddr_in d = a;
    d.sin_port = htons((uint16_t)out_port);
    inet_pton(AF_INET, group, &d.sin_addr);
    rng_t r;
    rng_seed(&r, seed);
    static uint8_t buf[65536], held[65536], late[65536];
    ssize_t held_n = 0, late_n = 0;
    long dups = 0, reorders = 0, delays = 0, got = 0;
    struct timespec late_at = {0, 0};
    while (got < count) {
        const ssize_t n = recv(rx, buf, sizeof buf, 0);
        if (n <= 0)
            continue;
        got++;
        struct timespec now;
        clock_gettime(CLOCK_MONOTONIC, &now);
        if (late_n > 0 && (now.tv_sec > late_at.tv_sec ||
                           (now.tv_sec == late_at.tv_sec && now.tv_nsec >= late_at.tv_nsec))) {
            sendto(tx, late, (size_t)late_n, 0, (struct sockaddr *)&d, sizeof d);
            late_n = 0;
        }
        const double u = rng_uniform(&r);
        if (u < p_delay && late_n == 0 && held_n == 0) { /* held past the receiver's max age */
            memcpy(late, buf, (size_t)n);
            late_n = n;
            late_at = now;
            late_at.tv_sec += delay_ms / 1000;
            late_at.tv_nsec += (long)(delay_ms % 1000) * 1000000L;
            if (late_at.tv_nsec >= 1000000000L) {
                late_at.tv_sec++;
                late_at.tv_nsec -= 1000000000L;
            }
            delays++;
            continue;
        }
        if (u < p_delay + p_reorder && held_n == 0) { /* sent after the next one */
            memcpy(held, buf, (size_t)n);
            held_n = n;
            reorders++;
            continue;
        }
        sendto(tx, buf, (size_t)n, 0, (struct sockaddr *)&d, sizeof d);
        if (held_n > 0) {
            sendto(tx, held, (size_t)held_n, 0, (struct sockaddr *)&d, sizeof d);
            held_n = 0;
        }
        if (u < p_delay + p_reorder + p_dup) { /* sent twice */
            sendto(tx, buf, (size_t)n, 0, (struct sockaddr *)&d, sizeof d);
            dups++;
        }
    }
    if (late_n > 0) {
        const struct timespec w = {delay_ms / 1000, (long)(delay_ms % 1000) * 1000000L};
        nanosleep(&w, NULL);
        sendto(tx, late, (size_t)late_n, 0, (struct sockaddr *)&d, sizeof d);
    }
    printf("forwarded=%ld\nduplicated=%ld\nreordered=%ld\ndelayed=%ld\n", got, dups, reorders,
           delays);
    return 0;
}
