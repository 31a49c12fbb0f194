/*
 * Lines as a screen reader hears them (src/model/spoken.h): a unit after a
 * number in words, an exponent said, the ASCII minus; a quoted command and
 * the letters of an equation left as they are.
 */
#include <stdlib.h>
#include <string.h>

#include "../src/model/spoken.h"
#include "test_util.h"

static void expect_spoken(const char *line, const char *want)
{
	char *got = spoken_dup(line);

	if (strcmp(got, want) != 0) {
		print_error("spoken_dup(\"%s\")\n gave \"%s\"\n  not \"%s\"\n", line,
		    got, want);
		free(got);
		fail();
	}
	free(got);
}

static void test_units_become_words(void **state)
{
	(void)state;
	expect_spoken("At 18.1 s: lift-off at 31.5 m/s, 326 m down the runway.",
	    "At 18.1 seconds: lift-off at 31.5 metres per second, 326 metres "
	    "down the runway.");
	expect_spoken("Throttle 100 %.", "Throttle 100 percent.");
	expect_spoken("throttle 100%", "throttle 100 percent");
	expect_spoken("static margin 23.5 % MAC", "static margin 23.5 percent "
	    "of the mean chord");
	expect_spoken("1.18 m/s2 over 16.39 m2 at 1.2250 kg/m3",
	    "1.18 metres per second squared over 16.39 square metres at 1.2250 "
	    "kilograms per cubic metre");
	expect_spoken("endurance 4 h 40 min, ISA +20 K", "endurance 4 hours 40 "
	    "minutes, ISA +20 kelvin");
	expect_spoken("its 2,550 lb maximum, 180 hp", "its 2,550 pounds maximum, "
	    "180 horsepower");
	expect_spoken("-0.0225 per deg", "-0.0225 per degree");
	expect_spoken("1 m, 1.0 m, 1 kt", "1 metre, 1.0 metres, 1 knot");
	expect_spoken("692 N/m2, 1.5e-05 m2/s, 0.2737 kg/kWh, 7.6e-08 kg/J, 30 cm",
	    "692 newtons per square metre, 1.5 times ten to the power minus 5 "
	    "square metres per second, 0.2737 kilograms per kilowatt hour, 7.6 "
	    "times ten to the power minus 8 kilograms per joule, 30 centimetres");
	/* An axis's unit in brackets after its name. */
	expect_spoken("distance (m) across, height (ft) up, airspeed (m/s)",
	    "distance (metres) across, height (feet) up, airspeed (metres per "
	    "second)");
}

static void test_exponents_minus_and_degrees(void **state)
{
	(void)state;
	expect_spoken("1.059e+04 and 4.883e-05", "1.059 times ten to the power 4 "
	    "and 4.883 times ten to the power minus 5");
	expect_spoken("\xe2\x88\x92" "3.5 at 12\xc2\xb0", "-3.5 at 12 degrees");
}

static void test_what_stays(void **state)
{
	(void)state;
	/* A command to type is typed as written. */
	expect_spoken("Try 'until altitude 500 ft' or 'throttle 100%'.",
	    "Try 'until altitude 500 ft' or 'throttle 100%'.");
	/* An apostrophe is not a quote. */
	expect_spoken("the customer's 28 m/s", "the customer's 28 metres per "
	    "second");
	/* Names and equations: no number before, or a letter before it. */
	expect_spoken("Cessna 172S, NACA 2412, C_L,max, V_s = sqrt(2 W / (rho S))",
	    "Cessna 172S, NACA 2412, C_L,max, V_s = sqrt(2 W / (rho S))");
	expect_spoken("h + V^2 / (2 g) over 3 mph", "h + V^2 / (2 g) over 3 mph");
	/* Brackets that hold no unit, or not after a blank. */
	expect_spoken("the wing(s) (rho S) (W) 'plot path (m)'",
	    "the wing(s) (rho S) (W) 'plot path (m)'");
	expect_spoken("", "");
}

static void expect_read(const char *equation, const char *want)
{
	char got[1024];

	spoken_equation(equation, got, sizeof got);
	if (strcmp(got, want) != 0) {
		print_error("spoken_equation(\"%s\")\n gave \"%s\"\n  not \"%s\"\n",
		    equation, got, want);
		fail();
	}
}

/* An equation read in words: its subscripts, operators, powers, functions
 * and every bracket, the prose after it left to the written line. */
static void test_equations_read(void **state)
{
	(void)state;
	expect_read("V_s = sqrt(2 W / (rho S C_L,max)): the speed at which the "
	    "most lift the wing can be trimmed to just holds the weight",
	    "V sub s equals the square root of open bracket 2 W over open "
	    "bracket rho S C sub L max close bracket close bracket");
	expect_read("s = V_LO^2 / (2 a): the lift-off speed squared, a = (T - D "
	    "- mu (W - L)) / m; the simulator flies it",
	    "s equals V sub LO squared over open bracket 2 a close bracket; a "
	    "equals open bracket T minus D minus mu open bracket W minus L close "
	    "bracket close bracket over m");
	expect_read("2 zeta omega_n = -(M_q + Z_a / u0)", "2 zeta omega sub n "
	    "equals minus open bracket M sub q plus Z sub a over u0 close "
	    "bracket");
	expect_read("45 minutes at the cruise", "");
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_units_become_words),
		cmocka_unit_test(test_exponents_minus_and_degrees),
		cmocka_unit_test(test_what_stays),
		cmocka_unit_test(test_equations_read),
	};

	return cmocka_run_group_tests_name("spoken", tests, NULL, NULL);
}
