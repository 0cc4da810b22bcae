/* shortest.h - shortest round-trip decimal digits of a double (Ryu; src/core/shortest.c). Private to the library. */
#ifndef GP_CORE_SHORTEST_H
#define GP_CORE_SHORTEST_H

#include <stddef.h>

/* Digits of the shortest decimal that reads back to the finite v > 0, the
 * closest to v among those: v ~ 0.d1...dk x 10^point; returns k (1..17). */
int gp_shortest_digits(double v, char digits[18], int *point);
/* v as "%.Pg" with P = max(15, k): the string the 15/16/17-digit snprintf and
 * strtod loop gives, without the loop.  Returns its length (as snprintf: the
 * whole string's, even when size cuts it). */
int gp_shortest_format(char *buf, size_t size, double v);

#endif
