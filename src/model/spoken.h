/*
 * Lines as a screen reader should hear them: a unit written as a symbol
 * after a number ("31.5 m/s", "100 %", "12 deg") becomes its words
 * ("31.5 metres per second"), an exponent ("1.06e+04") is said, and the
 * typographic minus is the ASCII one. Commands quoted for the player to type
 * ('until altitude 500ft') stay as they are, as they must be typed so.
 * The session passes every line through spoken_dup() when speech is on, so
 * no string anywhere can leave a symbol to be spelled out. No I/O.
 */
#ifndef RBT_SPOKEN_H
#define RBT_SPOKEN_H

#include <stdbool.h>
#include <stddef.h>

/* A unit's words ("m/s": "metres per second"); the symbol itself when it
 * has none. */
const char *spoken_unit(const char *symbol);

/* A number found in a line, as written: its digits, its exponent (if
 * any), and the unit after it (one blank between, none before '%'). */
struct spoken_number {
	const char *text;           /* the digits, with commas and point */
	size_t length;
	const char *exponent;       /* "e+04", exponent_length 0 if none */
	size_t exponent_length;
	const char *unit;           /* its symbol, or NULL */
	size_t unit_gap;            /* blanks between number and unit */
	const char *words;          /* the unit in words, singular for 1 */
};

/* Writes a number's replacement (number, exponent and unit together) into
 * buf and says true; false keeps it as written. */
typedef bool (*spoken_number_fn)(void *user, const struct spoken_number *n,
    char *buf, size_t size);

/* line with each number (outside a quoted command) passed through fn,
 * newly allocated (free it). */
char *spoken_rewrite_dup(const char *line, spoken_number_fn fn, void *user);

/* line as spoken, newly allocated (free it). Out of memory is fatal. */
char *spoken_dup(const char *line);

/* An equation written in linear ASCII ("V_s = sqrt(2 W / (rho S C_L,max))")
 * read in words into buf ("V sub s equals the square root of open bracket 2
 * W over ..."): its mathematical segments, the prose around them left out;
 * "" when it holds none. */
void spoken_equation(const char *equation, char *buf, size_t size);

#endif
