#include "common/fmtd.h"

#include <math.h>
#include <stdint.h>
#include <string.h>

#include "common/ryu/digit_table.h"
#include "common/ryu/ryu_d2d.h"

/* The eight decimal digits of v < 10^8 as ASCII, the first in the lowest byte: the four
 * halvings (10^4, 10^2, 10) in the lanes of one 64-bit word, each division a multiplication
 * by a reciprocal (D. Lemire's SWAR conversion). */
static inline uint64_t swar8(uint32_t v)
{
    const uint32_t hi4 = v / 10000u, lo4 = v - hi4 * 10000u;
    const uint64_t merged = (uint64_t)hi4 | ((uint64_t)lo4 << 32);
    const uint64_t top = ((merged * 10486u) >> 20) & ((UINT64_C(0x7F) << 32) | UINT64_C(0x7F));
    const uint64_t bot = merged - 100u * top;
    const uint64_t hundreds = (bot << 16) + top;
    uint64_t tens = (hundreds * 103u) >> 10;
    tens &= (UINT64_C(0xF) << 48) | (UINT64_C(0xF) << 32) | (UINT64_C(0xF) << 16) | UINT64_C(0xF);
    tens += (hundreds - 10u * tens) << 8;
    return tens + UINT64_C(0x3030303030303030);
}

/* Writes the n digits of m (m < 10^17) at p; may write up to 24 bytes from p (the rest is
 * scratch that the caller overwrites or leaves beyond the end it returns). The digits go
 * from registers straight to p, the leading zeros shifted out of the words: building them
 * in a scratch array and copying n of them out read back bytes that had just been stored at
 * other offsets, which the CPU cannot forward from its store buffer (a stall on every
 * number; put_digits was a fifth of auv-sim's CPU time with RK4). */
static void put_digits(char *p, uint64_t m, int n)
{
    const uint64_t hi = m / 100000000u;
    const uint32_t lo = (uint32_t)(m - hi * 100000000u);
    const uint64_t wl = swar8(lo);
    if (n <= 8) { /* 8 - n leading zeros: the lowest bytes of wl */
        const uint64_t o = wl >> (8 * (8 - n));
        memcpy(p, &o, 8);
        return;
    }
    const uint32_t h2 = (uint32_t)(hi / 100000000u); /* the 17th digit, 0..9 */
    const uint32_t h1 = (uint32_t)(hi - (uint64_t)h2 * 100000000u);
    const uint64_t wh = swar8(h1);
    if (n == 17) {
        *p = (char)('0' + h2);
        memcpy(p + 1, &wh, 8);
        memcpy(p + 9, &wl, 8);
        return;
    }
    const int k = 16 - n; /* leading zeros in wh, 0..7 */
    if (k == 0) {
        memcpy(p, &wh, 8);
        memcpy(p + 8, &wl, 8);
        return;
    }
    const uint64_t o0 = (wh >> (8 * k)) | (wl << (64 - 8 * k)), o1 = wl >> (8 * k);
    memcpy(p, &o0, 8);
    memcpy(p + 8, &o1, 8);
}

static int n_digits(uint64_t m)
{
    static const uint64_t pow10[17] = {1u,
                                       10u,
                                       100u,
                                       1000u,
                                       10000u,
                                       100000u,
                                       1000000u,
                                       10000000u,
                                       100000000u,
                                       1000000000u,
                                       10000000000u,
                                       100000000000u,
                                       1000000000000u,
                                       10000000000000u,
                                       100000000000000u,
                                       1000000000000000u,
                                       10000000000000000u};
    int n = 17;
    while (n > 1 && m < pow10[n - 1])
        n--;
    return n;
}

char *fmtd_put(char *p, double x)
{
    if (isnan(x)) {
        memcpy(p, "nan", 3);
        return p + 3;
    }
    if (signbit(x))
        *p++ = '-';
    if (isinf(x)) {
        memcpy(p, "inf", 3);
        return p + 3;
    }
    floating_decimal_64 v;
    if (ryu_d2d(x, &v) != 0) { /* zero */
        *p = '0';
        return p + 1;
    }
    const int n = n_digits(v.mantissa);
    const int e = v.exponent + n - 1; /* x = d.ddd * 10^e */
    if (e >= -4 && e < 17) {
        if (e >= n - 1) { /* an integer: the digits, then zeros */
            put_digits(p, v.mantissa, n);
            memset(p + n, '0', (size_t)(e - n + 1));
            return p + e + 1;
        }
        if (e >= 0) { /* the point inside the digits: the first e + 1 move left */
            put_digits(p + 1, v.mantissa, n);
            for (int i = 0; i <= e; i++)
                p[i] = p[i + 1];
            p[e + 1] = '.';
            return p + n + 1;
        }
        /* 0.000ddd */
        p[0] = '0';
        p[1] = '.';
        memset(p + 2, '0', (size_t)(-e - 1));
        put_digits(p + 1 - e, v.mantissa, n);
        return p + 1 - e + n;
    }
    /* d.ddde-XX, at least two exponent digits as printf */
    put_digits(p + 1, v.mantissa, n);
    p[0] = p[1];
    if (n > 1) {
        p[1] = '.';
        p += n + 1;
    } else {
        p += 1;
    }
    *p++ = 'e';
    *p++ = e < 0 ? '-' : '+';
    const int a = e < 0 ? -e : e;
    if (a >= 100)
        *p++ = (char)('0' + a / 100);
    *p++ = (char)('0' + a / 10 % 10);
    *p++ = (char)('0' + a % 10);
    return p;
}

char *fmtd_put_uint(char *p, unsigned u)
{
    char t[10];
    int n = 0;
    do {
        t[n++] = (char)('0' + u % 10u);
        u /= 10u;
    } while (u != 0);
    while (n > 0)
        *p++ = t[--n];
    return p;
}
