/*
 * Units, exponents and minus signs in words (spoken.h).
 */
#include <ctype.h>
#include <stdbool.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "spoken.h"
#include "xalloc.h"

struct unit_words {
	const char *symbol, *plural, *singular;
};

/* Longest symbols first where one begins another ("% MAC" before "%"). The
 * symbols that are also letters of equations (W, J, g) are left out: after
 * a number they are as often a weight or a gravity as a unit. */
static const struct unit_words units[] = {
	{ "% MAC", "percent of the mean chord", "percent of the mean chord" },
	{ "%", "percent", "percent" },
	{ "m/s2", "metres per second squared", "metre per second squared" },
	{ "m2/s", "square metres per second", "square metre per second" },
	{ "m/s", "metres per second", "metre per second" },
	{ "m2", "square metres", "square metre" },
	{ "m3", "cubic metres", "cubic metre" },
	{ "m", "metres", "metre" },
	{ "cm", "centimetres", "centimetre" },
	{ "ft/min", "feet per minute", "foot per minute" },
	{ "ft2", "square feet", "square foot" },
	{ "ft", "feet", "foot" },
	{ "km/h", "kilometres an hour", "kilometre an hour" },
	{ "km", "kilometres", "kilometre" },
	{ "NM", "nautical miles", "nautical mile" },
	{ "kt", "knots", "knot" },
	{ "kg/h", "kilograms an hour", "kilogram an hour" },
	{ "kg/kWh", "kilograms per kilowatt hour", "kilogram per kilowatt hour" },
	{ "kg/J", "kilograms per joule", "kilogram per joule" },
	{ "kg/m3", "kilograms per cubic metre", "kilogram per cubic metre" },
	{ "kg/m2", "kilograms per square metre", "kilogram per square metre" },
	{ "kg m2", "kilogram square metres", "kilogram square metre" },
	{ "kg", "kilograms", "kilogram" },
	{ "lb/h", "pounds an hour", "pound an hour" },
	{ "lb/ft2", "pounds per square foot", "pound per square foot" },
	{ "lbf", "pounds of thrust", "pound of thrust" },
	{ "lb", "pounds", "pound" },
	{ "N/m2", "newtons per square metre", "newton per square metre" },
	{ "N", "newtons", "newton" },
	{ "kW", "kilowatts", "kilowatt" },
	{ "W/kg", "watts per kilogram", "watt per kilogram" },
	{ "hp/lb", "horsepower per pound", "horsepower per pound" },
	{ "hp", "horsepower", "horsepower" },
	{ "per deg", "per degree", "per degree" },
	{ "deg C", "degrees Celsius", "degree Celsius" },
	{ "deg", "degrees", "degree" },
	{ "rad/s", "radians per second", "radian per second" },
	{ "rad", "radians", "radian" },
	{ "rpm", "revolutions a minute", "revolution a minute" },
	{ "min", "minutes", "minute" },
	{ "h", "hours", "hour" },
	{ "s", "seconds", "second" },
	{ "K", "kelvin", "kelvin" },
	{ "hPa", "hectopascals", "hectopascal" },
	{ "Pa s", "pascal seconds", "pascal second" },
	{ "Pa", "pascals", "pascal" },
	{ "slug/ft3", "slugs per cubic foot", "slug per cubic foot" },
	{ "slug ft2", "slug square feet", "slug square foot" },
};

#define N_UNITS (sizeof units / sizeof units[0])

const char *spoken_unit(const char *symbol)
{
	for (size_t i = 0; i < N_UNITS; i++)
		if (strcmp(units[i].symbol, symbol) == 0)
			return units[i].plural;
	return symbol;
}

/* A growing output string. */
struct out {
	char *buf;
	size_t len, cap;
};

static void put(struct out *o, const char *s, size_t n)
{
	if (o->len + n + 1 > o->cap) {
		o->cap = (o->len + n + 1) * 2;
		o->buf = xrealloc(o->buf, o->cap);
	}
	memcpy(o->buf + o->len, s, n);
	o->len += n;
	o->buf[o->len] = '\0';
}

static void puts_out(struct out *o, const char *s)
{
	put(o, s, strlen(s));
}

/* The unit written at p (after the number's blank, or straight after it
 * for '%'), ending where a word would: its entry, or NULL. */
static const struct unit_words *unit_at(const char *p)
{
	for (size_t i = 0; i < N_UNITS; i++) {
		size_t n = strlen(units[i].symbol);
		char end;
		if (strncmp(p, units[i].symbol, n) != 0)
			continue;      /* p may end before n: p[n] is read only now */
		end = p[n];
		if (!isalnum((unsigned char)end) && end != '/' && end != '_')
			return &units[i];
	}
	return NULL;
}

/* A quote that opens a command to type: ' after nothing, a blank or an
 * opening bracket (an apostrophe follows a letter). */
static bool opens_quote(const char *line, const char *p)
{
	return *p == '\'' && (p == line || p[-1] == ' ' || p[-1] == '(' ||
	    p[-1] == '"');
}

/* Past the number at p (digits, thousands commas, a decimal point); the
 * exponent, if any, is left for the caller. */
static const char *number_end(const char *p)
{
	while (isdigit((unsigned char)*p) || ((*p == ',' || *p == '.') &&
	    isdigit((unsigned char)p[1])))
		p++;
	return p;
}

/* An exponent at p ("e+04", "e-5"): its length, or 0. */
static size_t exponent_length(const char *p)
{
	size_t n = 1;

	if (*p != 'e' && *p != 'E')
		return 0;
	if (p[1] == '+' || p[1] == '-')
		n++;
	if (!isdigit((unsigned char)p[n]))
		return 0;
	while (isdigit((unsigned char)p[n]))
		n++;
	return isalpha((unsigned char)p[n]) ? 0 : n;
}

static void say_exponent(struct out *o, const char *p, size_t n)
{
	const char *digits = p + 1;

	puts_out(o, " times ten to the power ");
	if (*digits == '-')
		puts_out(o, "minus ");
	if (*digits == '+' || *digits == '-')
		digits++;
	while (*digits == '0' && isdigit((unsigned char)digits[1]))
		digits++;
	put(o, digits, (size_t)(p + n - digits));
}

char *spoken_rewrite_dup(const char *line, spoken_number_fn fn, void *user)
{
	struct out o = { NULL, 0, 0 };
	const char *p = line;
	char said[256];

	puts_out(&o, "");
	while (*p != '\0') {
		if (opens_quote(line, p)) {
			const char *close = strchr(p + 1, '\'');
			size_t n = close != NULL ? (size_t)(close - p + 1) : strlen(p);
			put(&o, p, n);
			p += n;
		} else if (isdigit((unsigned char)*p) && (p == line ||
		    !(isalnum((unsigned char)p[-1]) || p[-1] == '_' ||
		    p[-1] == '.'))) {
			struct spoken_number num = { .text = p };
			const char *end = number_end(p);
			const struct unit_words *u = NULL;

			num.length = (size_t)(end - p);
			num.exponent = end;
			num.exponent_length = exponent_length(end);
			end += num.exponent_length;
			if (*end == '%' && (u = unit_at(end)) != NULL)
				num.unit_gap = 0;
			else if (*end == ' ' && (u = unit_at(end + 1)) != NULL)
				num.unit_gap = 1;
			num.unit = u != NULL ? u->symbol : NULL;
			num.words = u == NULL ? NULL : num.length == 1 && *p == '1' &&
			    num.exponent_length == 0 ? u->singular : u->plural;
			if (u != NULL)
				end += num.unit_gap + strlen(u->symbol);
			if (fn(user, &num, said, sizeof said))
				puts_out(&o, said);
			else
				put(&o, p, (size_t)(end - p));
			p = end;
		} else {
			put(&o, p, 1);
			p++;
		}
	}
	return o.buf;
}

/* A number as spoken: its exponent said, its unit in words. */
static bool say_number(void *user, const struct spoken_number *n, char *buf,
    size_t size)
{
	struct out o = { NULL, 0, 0 };

	(void)user;
	put(&o, n->text, n->length);
	if (n->exponent_length > 0)
		say_exponent(&o, n->exponent, n->exponent_length);
	if (n->unit != NULL) {
		put(&o, " ", 1);
		puts_out(&o, n->words);
	}
	snprintf(buf, size, "%s", o.buf);
	free(o.buf);
	return true;
}

/* What no callback sees: the typographic minus and the degree sign. */
static char *plain_signs_dup(const char *line)
{
	struct out o = { NULL, 0, 0 };

	puts_out(&o, "");
	for (const char *p = line; *p != '\0'; ) {
		if (strncmp(p, "\xe2\x88\x92", 3) == 0) {
			put(&o, "-", 1);       /* U+2212, the typographic minus */
			p += 3;
		} else if (strncmp(p, "\xc2\xb0", 2) == 0) {
			puts_out(&o, " degrees");   /* U+00B0 */
			p += 2;
		} else {
			put(&o, p++, 1);
		}
	}
	return o.buf;
}

/* A unit named in brackets after a word, as an axis is labelled
 * ("height (m)"): its words ("height (metres)"); commands quoted to type
 * stay as they are. */
static char *bracket_units_dup(const char *line)
{
	struct out o = { NULL, 0, 0 };
	const char *p = line;

	puts_out(&o, "");
	while (*p != '\0') {
		const struct unit_words *u = NULL;
		if (opens_quote(line, p)) {
			const char *close = strchr(p + 1, '\'');
			size_t n = close != NULL ? (size_t)(close - p + 1) : strlen(p);
			put(&o, p, n);
			p += n;
			continue;
		}
		if (*p == '(' && p > line && p[-1] == ' ' &&
		    (u = unit_at(p + 1)) != NULL && p[1 + strlen(u->symbol)] == ')') {
			puts_out(&o, "(");
			puts_out(&o, u->plural);
			puts_out(&o, ")");
			p += 2 + strlen(u->symbol);
			continue;
		}
		put(&o, p++, 1);
	}
	return o.buf;
}

char *spoken_dup(const char *line)
{
	char *plain = plain_signs_dup(line);
	char *bracketed = bracket_units_dup(plain);
	char *said = spoken_rewrite_dup(bracketed, say_number, NULL);

	free(plain);
	free(bracketed);
	return said;
}

/* Function names an equation may call, and how each is read. */
static const char *const functions[][2] = {
	{ "sqrt", "the square root of" }, { "ln", "the natural log of" },
	{ "exp", "e to the power of" }, { "cos", "the cosine of" },
	{ "sin", "the sine of" }, { "tan", "the tangent of" },
	{ "atan", "the arc tangent of" }, { "log10", "the log to base ten of" },
};

/* Words for one symbol of an equation ("C_L,max": "C sub L max"). */
static const char *read_symbol(struct out *o, const char *p)
{
	const char *q = p;

	while (isalnum((unsigned char)*q))
		q++;
	for (size_t i = 0; i < sizeof functions / sizeof functions[0]; i++)
		if ((size_t)(q - p) == strlen(functions[i][0]) &&
		    strncmp(p, functions[i][0], (size_t)(q - p)) == 0 && *q == '(') {
			puts_out(o, functions[i][1]);
			return q;
		}
	put(o, p, (size_t)(q - p));
	if (*q == '_' && isalnum((unsigned char)q[1])) {
		puts_out(o, " sub ");
		for (q++; isalnum((unsigned char)*q) || (*q == ',' &&
		    isalpha((unsigned char)q[1])) || (*q == '_' &&
		    isalnum((unsigned char)q[1])); q++)
			put(o, *q == ',' || *q == '_' ? " " : q, 1);
	}
	return q;
}

/* Whether '-' at p is a minus sign, not a hyphen ("lift-off"). */
static bool is_minus(const char *start, const char *p)
{
	bool after_word = p > start && isalnum((unsigned char)p[-1]);

	return !after_word;
}

/* Reads one segment of an equation into o. */
static void read_math(struct out *o, const char *p, const char *end)
{
	static const char *const ops[][2] = {
		{ "=", "equals" }, { "+", "plus" }, { "/", "over" }, { "*", "times" },
		{ "(", "open bracket" }, { ")", "close bracket" }, { "<", "less than" },
		{ ">", "greater than" }, { "~", "about" },
	};
	const char *start = p;

	while (p < end) {
		bool done = false;
		if (*p == ' ') {
			p++;
			continue;
		}
		if (o->len > 0 && o->buf[o->len - 1] != ' ')
			put(o, " ", 1);
		if (*p == '^') {
			p++;
			if (*p == '2' && !isalnum((unsigned char)p[1]))
				puts_out(o, "squared"), p++;
			else if (*p == '3' && !isalnum((unsigned char)p[1]))
				puts_out(o, "cubed"), p++;
			else
				puts_out(o, "to the power");
			continue;
		}
		if (*p == '-' && is_minus(start, p)) {
			puts_out(o, "minus");
			p++;
			continue;
		}
		if (*p == 'x' && p > start && p[-1] == ' ' && p[1] == ' ') {
			puts_out(o, "times");
			p++;
			continue;
		}
		for (size_t i = 0; i < sizeof ops / sizeof ops[0] && !done; i++)
			if (*p == ops[i][0][0]) {
				puts_out(o, ops[i][1]);
				p++;
				done = true;
			}
		if (done)
			continue;
		if (isalpha((unsigned char)*p)) {
			p = read_symbol(o, p);
		} else {
			const char *q = p;
			while (q < end && *q != ' ' && *q != '(' && *q != ')' &&
			    *q != '/' && *q != '^' && !(isalpha((unsigned char)*q) &&
			    !isdigit((unsigned char)*p)))
				q++;
			if (q == p)
				q++;
			put(o, p, (size_t)(q - p));
			p = q;
		}
	}
}

/* Whether a segment is mathematics (holds an operator or a subscript). */
static bool is_math(const char *p, const char *end)
{
	for (; p < end; p++)
		if (*p == '=' || *p == '^' || *p == '_' || *p == '/')
			return true;
	return false;
}

void spoken_equation(const char *equation, char *buf, size_t size)
{
	struct out o = { NULL, 0, 0 };
	const char *p = equation;
	int depth = 0;

	puts_out(&o, "");
	/* Segments end at ": ", "; " or ", " outside brackets; the prose
	 * between the mathematics is left to the equation's own line. */
	while (*p != '\0') {
		const char *q = p;
		for (depth = 0; *q != '\0'; q++) {
			depth += *q == '(' ? 1 : *q == ')' ? -1 : 0;
			if (depth <= 0 && (*q == ':' || *q == ';' || *q == ',') &&
			    q[1] == ' ')
				break;
		}
		if (is_math(p, q)) {
			if (o.len > 0)
				puts_out(&o, "; ");
			read_math(&o, p, q);
		}
		p = *q != '\0' ? q + 2 : q;
	}
	snprintf(buf, size, "%s", o.buf);
	free(o.buf);
}
