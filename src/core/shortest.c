/*
 * shortest.c - the shortest decimal that reads back to a double, and its
 * printing in the "%.Pg" style growphase has always used.
 *
 * Algorithm: Ryu (Ulf Adams, "Ryu: fast float-to-string conversion", PLDI
 * 2018, Sec. 3 and Fig. 4): the rounding interval of v is scaled by 10^-e10
 * with a 125-bit fixed-point power of 5 and 64x128-bit products, and digits
 * are removed while the interval still holds a shorter decimal; the result is
 * the shortest decimal in the interval, the closest to v among those (ties
 * to even).  Written here from the paper; the two tables of powers of 5 are
 * computed once, on first use, by exact multi-word arithmetic (about 0.1 ms)
 * instead of being committed as literals.
 *
 * Printing: growphase's numbers are "%.15g, or %.16g / %.17g where fewer
 * digits would not read back" (the loop this replaces: snprintf, then strtod,
 * up to three times, ~2 us a number).  For a double whose shortest decimal has
 * k digits, "%.Pg" with P = max(15, k) prints exactly those digits (a
 * correctly rounded P-digit decimal that reads back is the shortest padded
 * with zeros, which %g strips), so the output is the same string (subnormals
 * and powers of 2 excepted, which keep the loop: see gp_shortest_format):
 * tests/core/test_shortest.c checks this against the snprintf/strtod loop on
 * 2x10^6 random doubles (10^7 in one run by hand: 0 differences) and on every class of edge case.
 */
#include <float.h>
#include <math.h>
#include <pthread.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "core/shortest.h"

typedef unsigned __int128 u128;

#define POW5_INV_BITCOUNT 125
#define POW5_BITCOUNT 125
#define INV_TABLE_SIZE 342 /* q = 0 .. 341 */
#define POS_TABLE_SIZE 326 /* i = 0 .. 325 */

static uint64_t pow5_inv[INV_TABLE_SIZE][2]; /* floor(2^(pow5bits(q) - 1 + 125) / 5^q) + 1, {low, high} */
static uint64_t pow5[POS_TABLE_SIZE][2];     /* 5^i scaled to 125 bits, {low, high} */
static pthread_once_t tables_once = PTHREAD_ONCE_INIT;

/* ceil(log2(5^e)) = bit length of 5^e, e in [0, 3528]. */
static int pow5bits(int e) { return (int)(((uint32_t)e * 1217359u) >> 19) + 1; }
/* floor(log10(2^e)), e in [0, 1650]. */
static int log10pow2(int e) { return (int)(((uint32_t)e * 78913u) >> 18); }
/* floor(log10(5^e)), e in [0, 2620]. */
static int log10pow5(int e) { return (int)(((uint32_t)e * 732923u) >> 20); }

/* ---- the tables: exact multi-word arithmetic, 64-bit words, least significant first */
#define BIG_WORDS 18 /* 1152 bits: 2^1024 for the inverses, 5^325 (755 bits) for the powers */

/* Bits [shift, shift + 128) of x as {low, high}. */
static void big_bits(const uint64_t *x, int shift, uint64_t out[2]) {
  for (int k = 0; k < 2; k++) {
    int bit = shift + 64 * k, w = bit / 64, b = bit % 64;
    uint64_t lo = w < BIG_WORDS ? x[w] : 0, hi = w + 1 < BIG_WORDS ? x[w + 1] : 0;
    out[k] = b ? (lo >> b) | (hi << (64 - b)) : lo;
  }
}

static int big_bitlength(const uint64_t *x) {
  for (int w = BIG_WORDS - 1; w >= 0; w--)
    if (x[w])
      return 64 * w + 64 - __builtin_clzll(x[w]);
  return 0;
}

static void make_tables(void) {
  /* Inverses: X_q = floor(2^J / 5^q) by repeated exact division by 5
   * (floor(floor(a/b)/c) = floor(a/(bc))), J = 1024 >= the largest
   * pow5bits(q) - 1 + 125 = 917; then floor(2^j / 5^q) = floor(X_q / 2^(J - j)). */
  enum { J = 1024 };
  uint64_t x[BIG_WORDS];
  memset(x, 0, sizeof x);
  x[J / 64] = 1ull << (J % 64);
  for (int q = 0; q < INV_TABLE_SIZE; q++) {
    if (q > 0) {
      u128 r = 0;
      for (int w = BIG_WORDS - 1; w >= 0; w--) {
        u128 cur = (r << 64) | x[w];
        x[w] = (uint64_t)(cur / 5);
        r = cur % 5;
      }
    }
    int j = pow5bits(q) - 1 + POW5_INV_BITCOUNT;
    uint64_t v[2];
    big_bits(x, J - j, v);
    u128 t = ((u128)v[1] << 64 | v[0]) + 1;
    pow5_inv[q][0] = (uint64_t)t;
    pow5_inv[q][1] = (uint64_t)(t >> 64);
  }
  /* Powers: 5^i exactly, its top 125 bits (shifted left when shorter). */
  memset(x, 0, sizeof x);
  x[0] = 1;
  for (int i = 0; i < POS_TABLE_SIZE; i++) {
    if (i > 0) {
      u128 c = 0;
      for (int w = 0; w < BIG_WORDS; w++) {
        u128 cur = (u128)x[w] * 5 + c;
        x[w] = (uint64_t)cur;
        c = cur >> 64;
      }
    }
    int len = big_bitlength(x);
    if (len >= POW5_BITCOUNT) {
      big_bits(x, len - POW5_BITCOUNT, pow5[i]);
    } else {
      u128 t = ((u128)x[1] << 64 | x[0]) << (POW5_BITCOUNT - len);
      pow5[i][0] = (uint64_t)t;
      pow5[i][1] = (uint64_t)(t >> 64);
    }
  }
}

/* ---- Ryu's core ------------------------------------------------------------- */
static uint64_t mul_shift(uint64_t m, const uint64_t *mul, int j) {
  u128 b0 = (u128)m * mul[0], b2 = (u128)m * mul[1];
  return (uint64_t)(((b0 >> 64) + b2) >> (j - 64));
}

static int pow5_factor(uint64_t v) {
  int n = 0;
  while (v % 5 == 0) {
    v /= 5;
    n++;
  }
  return n;
}
static int multiple_of_pow5(uint64_t v, int p) { return pow5_factor(v) >= p; }
static int multiple_of_pow2(uint64_t v, int p) { return (v & ((1ull << p) - 1)) == 0; }

/* Shortest decimal digits `out` x 10^exp of a finite positive double with the given bits. */
static void ryu(uint64_t mantissa, int exponent, uint64_t *out, int *exp10) {
  int e2;
  uint64_t m2;
  if (exponent == 0) {
    e2 = 1 - 1023 - 52 - 2;
    m2 = mantissa;
  } else {
    e2 = exponent - 1023 - 52 - 2;
    m2 = (1ull << 52) | mantissa;
  }
  const int accept_bounds = (m2 & 1) == 0; /* round-half-even reading: the interval is closed */
  const uint64_t mv = 4 * m2;
  const int mm_shift = mantissa != 0 || exponent <= 1; /* the lower neighbour is half as far at a power of 2 */
  uint64_t vr, vp, vm;
  int e10, vm_tz = 0, vr_tz = 0;
  if (e2 >= 0) {
    const int q = log10pow2(e2) - (e2 > 3);
    e10 = q;
    const int k = POW5_INV_BITCOUNT + pow5bits(q) - 1;
    const int i = -e2 + q + k;
    vr = mul_shift(4 * m2, pow5_inv[q], i);
    vp = mul_shift(4 * m2 + 2, pow5_inv[q], i);
    vm = mul_shift(4 * m2 - 1 - (uint64_t)mm_shift, pow5_inv[q], i);
    if (q <= 21) {
      if (mv % 5 == 0)
        vr_tz = multiple_of_pow5(mv, q);
      else if (accept_bounds)
        vm_tz = multiple_of_pow5(mv - 1 - (uint64_t)mm_shift, q);
      else
        vp -= (uint64_t)multiple_of_pow5(mv + 2, q);
    }
  } else {
    const int q = log10pow5(-e2) - (-e2 > 1);
    e10 = q + e2;
    const int i = -e2 - q;
    const int k = pow5bits(i) - POW5_BITCOUNT;
    const int j = q - k;
    vr = mul_shift(4 * m2, pow5[i], j);
    vp = mul_shift(4 * m2 + 2, pow5[i], j);
    vm = mul_shift(4 * m2 - 1 - (uint64_t)mm_shift, pow5[i], j);
    if (q <= 1) {
      vr_tz = 1;
      if (accept_bounds)
        vm_tz = mm_shift == 1;
      else
        --vp;
    } else if (q < 63) {
      vr_tz = multiple_of_pow2(mv, q);
    }
  }
  int removed = 0;
  uint64_t output;
  if (vm_tz || vr_tz) { /* the exact interval ends or v itself are decimals: careful rounding */
    int last = 0;
    for (;;) {
      uint64_t vp10 = vp / 10, vm10 = vm / 10;
      if (vp10 <= vm10)
        break;
      int vm_digit = (int)(vm - 10 * vm10);
      uint64_t vr10 = vr / 10;
      int vr_digit = (int)(vr - 10 * vr10);
      vm_tz &= vm_digit == 0;
      vr_tz &= last == 0;
      last = vr_digit;
      vr = vr10;
      vp = vp10;
      vm = vm10;
      removed++;
    }
    if (vm_tz) {
      for (;;) {
        uint64_t vm10 = vm / 10;
        int vm_digit = (int)(vm - 10 * vm10);
        if (vm_digit != 0)
          break;
        uint64_t vp10 = vp / 10, vr10 = vr / 10;
        int vr_digit = (int)(vr - 10 * vr10);
        vr_tz &= last == 0;
        last = vr_digit;
        vr = vr10;
        vp = vp10;
        vm = vm10;
        removed++;
      }
    }
    if (vr_tz && last == 5 && vr % 2 == 0)
      last = 4; /* exactly ...50..0: round to even */
    output = vr + (uint64_t)((vr == vm && (!accept_bounds || !vm_tz)) || last >= 5);
  } else {
    int round_up = 0;
    /* two digits at once while both go (Ryu's d2s.c: the usual case), then one at a time */
    for (;;) {
      uint64_t vp100 = vp / 100, vm100 = vm / 100;
      if (vp100 <= vm100)
        break;
      uint64_t vr100 = vr / 100;
      round_up = vr - 100 * vr100 >= 50;
      vr = vr100;
      vp = vp100;
      vm = vm100;
      removed += 2;
    }
    for (;;) {
      uint64_t vp10 = vp / 10, vm10 = vm / 10;
      if (vp10 <= vm10)
        break;
      uint64_t vr10 = vr / 10;
      round_up = vr - 10 * vr10 >= 5;
      vr = vr10;
      vp = vp10;
      vm = vm10;
      removed++;
    }
    output = vr + (uint64_t)(vr == vm || round_up);
  }
  *out = output;
  *exp10 = e10 + removed;
}

/* Decimal length of v < 10^17 (v >= 1): comparisons, not a chain of divisions. */
static int decimal_length17(uint64_t v) {
  static const uint64_t p10[17] = {1ull,
                                   10ull,
                                   100ull,
                                   1000ull,
                                   10000ull,
                                   100000ull,
                                   1000000ull,
                                   10000000ull,
                                   100000000ull,
                                   1000000000ull,
                                   10000000000ull,
                                   100000000000ull,
                                   1000000000000ull,
                                   10000000000000ull,
                                   100000000000000ull,
                                   1000000000000000ull,
                                   10000000000000000ull};
  int k = 17;
  while (k > 1 && v < p10[k - 1])
    k--;
  return k;
}

static const char digit_pairs[] = "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
                                  "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
                                  "8081828384858687888990919293949596979899";

/* The 4 digits of c < 10^4 at p[0..3]. */
static void four_digits(char *p, uint32_t c) {
  const uint32_t hi = c / 100, lo = c - 100 * hi;
  memcpy(p, digit_pairs + 2 * hi, 2);
  memcpy(p + 2, digit_pairs + 2 * lo, 2);
}

int gp_shortest_digits(double v, char digits[18], int *point) {
  pthread_once(&tables_once, make_tables);
  uint64_t bits;
  memcpy(&bits, &v, sizeof bits);
  uint64_t mantissa = bits & ((1ull << 52) - 1);
  int exponent = (int)((bits >> 52) & 0x7ff);
  uint64_t out;
  int e10;
  ryu(mantissa, exponent, &out, &e10);
  while (out % 10 == 0 && out >= 10) { /* trailing zeros belong to the exponent */
    out /= 10;
    e10++;
  }
  const int k = decimal_length17(out);
  /* From the right: 8 digits at a time in 32-bit arithmetic (two independent halves of 4), then
   * the rest two at a time: short dependency chains instead of one division by 100 per pair. */
  int pos = k;
  while (pos > 8) {
    const uint64_t q = out / 100000000u;
    const uint32_t r = (uint32_t)(out - 100000000u * q), rh = r / 10000u;
    out = q;
    pos -= 8;
    four_digits(digits + pos, rh);
    four_digits(digits + pos + 4, r - 10000u * rh);
  }
  uint32_t o = (uint32_t)out; /* at most 8 digits left */
  while (pos > 2) {
    const uint32_t q = o / 100u, d2 = o - 100u * q;
    o = q;
    pos -= 2;
    memcpy(digits + pos, digit_pairs + 2 * d2, 2);
  }
  if (pos == 2)
    memcpy(digits, digit_pairs + 2 * o, 2);
  else
    digits[0] = (char)('0' + o);
  digits[k] = '\0';
  *point = e10 + k; /* v = 0.d1d2...dk x 10^point */
  return k;
}

int gp_shortest_format(char *buf, size_t size, double v) {
  if (!isfinite(v) || v == 0) {
    return snprintf(buf, size, "%.15g", v); /* "0", "-0", "inf", "nan": nothing to round */
  }
  uint64_t bits;
  memcpy(&bits, &v, sizeof bits);
  int m_zero = (bits & ((1ull << 52) - 1)) == 0; /* a power of 2 (or a subnormal's edge: both below) */
  if (fabs(v) < DBL_MIN || m_zero) {
    /* Two cases keep the old loop's digits.  Subnormals carry fewer than 53
     * bits, so a decimal shorter than 15 digits reads back while %.15g prints
     * 15 different ones (|v| < 2.2e-308).  At a power of 2 the interval of
     * decimals that read back is narrower below v than above, so the shortest
     * (16 digits, above v) need not be the correctly rounded 16 digits, which
     * may not read back (2^-1017: 7.120236347223045e-307 against the loop's
     * 7.1202363472230444e-307).  Elsewhere the interval is symmetric and the
     * closest k-digit decimal is in it whenever any is. */
    int len = 0;
    for (int prec = 15; prec <= 17; prec++) {
      len = snprintf(buf, size, "%.*g", prec, v);
      if (strtod(buf, NULL) == v)
        break;
    }
    return len;
  }
  char d[18];
  int point;
  int k = gp_shortest_digits(fabs(v), d, &point);
  int X = point - 1; /* decimal exponent of the first digit */
  int P = k > 15 ? k : 15;
  char s[40];
  int n = 0;
  if (v < 0)
    s[n++] = '-';
  if (X < -4 || X >= P) { /* %g's scientific form, trailing zeros stripped */
    s[n++] = d[0];
    if (k > 1) {
      s[n++] = '.';
      memcpy(s + n, d + 1, (size_t)(k - 1));
      n += k - 1;
    }
    int e = X < 0 ? -X : X;
    s[n++] = 'e';
    s[n++] = X < 0 ? '-' : '+';
    if (e >= 100)
      s[n++] = (char)('0' + e / 100);
    s[n++] = (char)('0' + e / 10 % 10);
    s[n++] = (char)('0' + e % 10);
  } else if (X < 0) { /* 0.000ddd */
    s[n++] = '0';
    s[n++] = '.';
    for (int i = 0; i < -X - 1; i++)
      s[n++] = '0';
    memcpy(s + n, d, (size_t)k);
    n += k;
  } else if (k <= X + 1) { /* an integer: digits then zeros */
    memcpy(s + n, d, (size_t)k);
    n += k;
    for (int i = k; i <= X; i++)
      s[n++] = '0';
  } else { /* ddd.ddd */
    memcpy(s + n, d, (size_t)(X + 1));
    n += X + 1;
    s[n++] = '.';
    memcpy(s + n, d + X + 1, (size_t)(k - X - 1));
    n += k - X - 1;
  }
  if (size == 0)
    return n;
  int w = (size_t)n >= size ? (int)size - 1 : n;
  memcpy(buf, s, (size_t)w);
  buf[w] = '\0';
  return n; /* as snprintf: the length of the whole string */
}
