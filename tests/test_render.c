/*
 * Drawings against golden files (tests/golden, one .txt each): the trainer
 * from above, the side and ahead, a section, a plot and bars; and the grid
 * they draw in. RBT_UPDATE_GOLDEN=1 writes the files anew (read the diff).
 * The describe counterparts must name what the drawing shows.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../src/model/design_file.h"
#include "../src/render/plot.h"
#include "../src/render/views.h"
#include "test_util.h"

static struct airplane_def trainer;
static struct view_marks marks;

static int setup(void **state)
{
	static struct design d;
	char err[1024], path[1024];

	(void)state;
	snprintf(path, sizeof path, "%s/designs/trainer.json", test_data_dir());
	return design_load(path, &d, err, sizeof err) &&
	    design_to_airplane(&d, &trainer, NULL, err, sizeof err) &&
	    view_marks_of(&trainer, &marks) ? 0 : -1;
}

/* The grid's rows as text, one line each. */
static char *rows_of(const struct grid *g)
{
	size_t cap = (size_t)(g->w + 1) * (size_t)g->h + 1, n = 0;
	char *out = malloc(cap), row[512];

	out[0] = '\0';
	for (int y = 0; y < g->h; y++)
		n += (size_t)snprintf(out + n, cap - n, "%s\n", grid_row(g, y, row));
	return out;
}

static void expect_golden(const struct grid *g, const char *name)
{
	char path[256], *got = rows_of(g), *want;
	FILE *f;
	long len;

	snprintf(path, sizeof path, "tests/golden/%s.txt", name);
	if (getenv("RBT_UPDATE_GOLDEN") != NULL) {
		f = fopen(path, "w");
		assert_non_null(f);
		fputs(got, f);
		fclose(f);
	}
	f = fopen(path, "rb");
	if (f == NULL)
		fail_msg("%s is missing (RBT_UPDATE_GOLDEN=1 writes it)", path);
	fseek(f, 0, SEEK_END);
	len = ftell(f);
	rewind(f);
	want = calloc((size_t)len + 1, 1);
	assert_int_equal(fread(want, 1, (size_t)len, f), (size_t)len);
	fclose(f);
	if (strcmp(got, want) != 0)
		fail_msg("%s differs; now:\n%s", path, got);
	free(got);
	free(want);
}

static void test_grid(void **state)
{
	struct grid *g = grid_create(10, 4);
	char row[16];

	(void)state;
	grid_line(g, 0, 0, 9, 3, '*');
	grid_text(g, 7, 0, "abcdef");      /* clipped at the edge */
	grid_put(g, -1, 2, 'x');           /* outside: ignored */
	assert_string_equal(grid_row(g, 0, row), "**     abc");
	assert_int_equal(grid_get(g, 9, 3), '*');
	assert_int_equal(grid_used_rows(g), 4);
	{
		char wide[64];
		grid_text(g, 0, 1, "-|+/\\*=");
		assert_string_equal(grid_row_utf8(g, 1, wide, sizeof wide),
		    "\u2500\u2502\u253c\u2571\u2572\u2022=");
		/* An axis's number keeps its minus sign; a line into a digit
		 * stays a line. */
		grid_text(g, 0, 2, " -5.4 --3");
		assert_string_equal(grid_row_utf8(g, 2, wide, sizeof wide),
		    " -5.4 \u2500\u25003");
	}
	grid_clear(g);
	assert_int_equal(grid_used_rows(g), 0);
	grid_free(g);
	g = grid_create(0, 100000);        /* held to 1..500 */
	assert_int_equal(g->w, 1);
	assert_int_equal(g->h, 500);
	grid_free(g);
}

static void test_trainer_views(void **state)
{
	static const char *const names[] = { "trainer-top", "trainer-side",
		"trainer-front" };
	struct grid *g = grid_create(78, 22);
	char text[4096];

	(void)state;
	for (int v = 0; v < 3; v++) {
		render_airplane(g, &trainer, (enum view)v, &marks);
		expect_golden(g, names[v]);
	}
	/* The marks are where the physics puts them, and said in words. */
	describe_airplane(&trainer, VIEW_SIDE, &marks, text, sizeof text);
	assert_non_null(strstr(text, "C, the centre of mass, is 2.24 m aft"));
	assert_non_null(strstr(text, "0.36 m behind C, so the airplane is "
	    "stable in pitch"));
	assert_non_null(strstr(text, "power pitches the nose up"));
	describe_airplane(&trainer, VIEW_FRONT, &marks, text, sizeof text);
	assert_non_null(strstr(text, "The wing has 1.7 degrees of dihedral."));
	describe_airplane(&trainer, VIEW_TOP, &marks, text, sizeof text);
	assert_non_null(strstr(text, "The wing spans 11.00 m"));
	/* What the drawing shows of the wing: its panel break, its taper and
	 * its flaps; and where the weights are, the tail-heavy mission's
	 * lesson. */
	assert_non_null(strstr(text, "Its panels from the root: 2.50 m of "
	    "1.63 m chord with slotted flaps over 100 % of it, 3.00 m tapering "
	    "from 1.63 m to 1.12 m of chord with slotted flaps over 20 % of it."));
	assert_non_null(strstr(text, "Fuel in tanks at 2.32 m aft"));
	assert_non_null(strstr(text, "210 kg at 2.10 m"));
	describe_airplane(&trainer, VIEW_SIDE, &marks, text, sizeof text);
	assert_non_null(strstr(text, "It is a high wing: its root 0.55 m above "
	    "the fuselage's axis."));
	grid_free(g);
}

/* Whether grid g holds character ch anywhere. */
static bool grid_has(const struct grid *g, char ch)
{
	char row[512];

	for (int y = 0; y < g->h; y++) {
		grid_row(g, y, row);
		if (strchr(row, ch) != NULL)
			return true;
	}
	return false;
}

/* C and N in one cell are drawn side by side, neither hiding the other
 * (N was lost under C): ahead first in the side view. */
static void test_c_and_n_in_one_cell(void **state)
{
	struct grid *g = grid_create(40, 12);
	struct view_marks near = marks;
	char row[512];
	bool pair = false;

	(void)state;
	near.np_x_m = near.cg_m[0] + 0.01;
	for (int v = 0; v < 2; v++) {
		render_airplane(g, &trainer, (enum view)v, &near);
		assert_true(grid_has(g, 'C'));
		assert_true(grid_has(g, 'N'));
	}
	render_airplane(g, &trainer, VIEW_SIDE, &near);
	for (int y = 0; y < g->h; y++) {
		grid_row(g, y, row);
		pair |= strstr(row, "CN") != NULL;
	}
	assert_true(pair);       /* N aft of C: stable, C first */
	near.np_x_m = near.cg_m[0] - 0.01;
	render_airplane(g, &trainer, VIEW_SIDE, &near);
	pair = false;
	for (int y = 0; y < g->h; y++) {
		grid_row(g, y, row);
		pair |= strstr(row, "NC") != NULL;
	}
	assert_true(pair);
	grid_free(g);
}

/* The cell of mark ch in g, into *x and *y; false when it is not drawn. */
static bool mark_at(const struct grid *g, char ch, int *x, int *y)
{
	char row[512];

	for (*y = 0; *y < g->h; (*y)++) {
		const char *at;
		grid_row(g, *y, row);
		if ((at = strchr(row, ch)) != NULL) {
			*x = (int)(at - row);
			return true;
		}
	}
	return false;
}

/* Zooming in keeps the centre of mass where it was drawn (the hangar
 * zoomed about the drawing's middle, and C ran off it). */
static void test_zoom_about_the_centre_of_mass(void **state)
{
	struct grid *g = grid_create(78, 22);
	int x1 = 0, y1 = 0, x4 = -9, y4 = -9;

	(void)state;
	for (int v = 0; v < 2; v++) {
		render_airplane_camera(g, &trainer, (enum view)v, &marks,
		    &(struct view_camera){ 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 });
		assert_true(mark_at(g, 'C', &x1, &y1));
		render_airplane_camera(g, &trainer, (enum view)v, &marks,
		    &(struct view_camera){ 4.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 });
		assert_true(mark_at(g, 'C', &x4, &y4));
		assert_true(abs(x4 - x1) <= 1 && abs(y4 - y1) <= 1);
	}
	grid_free(g);
}

/* Zoomed in, the airplane reaches the bottom row; the scale bar there
 * stays whole: its bar, its ends and its length, and nothing of the
 * airplane through them. */
/* The axes' numbers stay in their columns, however small or large, and
 * the x axis's name is left out rather than drawn over them: a flight's
 * path at 4.9e-5 m and 10,590 m once read "4.883e-05***" and
 * "1.059e+distance (m).423e+04". */
/* A fixed camera keeps its scale: a wing made longer draws longer, where
 * a camera that fits it would draw it the same; and the camera says when
 * the part has left its box. */
static void test_a_fixed_scale_shows_a_change(void **state)
{
	struct airplane_def a = trainer, longer;
	struct view_camera cam;
	struct grid *g = grid_create(30, 9);
	char row[64];
	int w0 = 0, w1 = 0;

	(void)state;
	view_fit_camera(&a, VIEW_TOP, 30, 9, 0.66, 0.0, &cam);
	assert_true(view_camera_holds(&a, VIEW_TOP, 30, 9, &cam));
	longer = a;
	for (int s = 0; s < longer.n_surfaces; s++)
		for (int side = 0; side < 2; side++)
			for (int k = 0; k < longer.surfaces[s].n_panels[side]; k++)
				longer.surfaces[s].panels[side][k].span_m *= 1.3;
	for (int pass = 0; pass < 2; pass++) {
		render_airplane_camera(g, pass ? &longer : &a, VIEW_TOP, NULL, &cam);
		for (int y = 0; y < g->h - 1; y++) {
			const char *r = grid_row(g, y, row);
			int first = (int)strspn(r, " "), last = (int)strlen(r);
			while (last > first && r[last - 1] == ' ')
				last--;
			*(pass ? &w1 : &w0) = fmax(*(pass ? &w1 : &w0), last - first);
		}
	}
	assert_true(w1 > w0);
	for (int s = 0; s < longer.n_surfaces; s++)
		for (int side = 0; side < 2; side++)
			for (int k = 0; k < longer.surfaces[s].n_panels[side]; k++)
				longer.surfaces[s].panels[side][k].span_m *= 3.0;
	assert_false(view_camera_holds(&longer, VIEW_TOP, 30, 9, &cam));
	grid_free(g);
}

/* Half blocks: two rows of the grid to a row drawn, each half of a cell
 * that holds anything filled. */
static void test_half_blocks(void **state)
{
	struct grid *g = grid_create(4, 4);
	char row[64];

	(void)state;
	grid_put(g, 0, 0, '-');
	grid_put(g, 1, 1, '|');
	grid_put(g, 2, 0, '*');
	grid_put(g, 2, 1, '*');
	assert_string_equal(render_half_blocks(g, 0, row, sizeof row),
	    "\u2580\u2584\u2588");
	assert_string_equal(render_half_blocks(g, 1, row, sizeof row), "");
	grid_free(g);
}

/* Braille: a cell of two columns by four rows to a character, its dots
 * numbered as Unicode's braille block has them (The Unicode Standard,
 * ch. 21.1, "Braille Patterns": dot n is bit n - 1, dots 1-3 and 7 down
 * the left column, 4-6 and 8 down the right). */
static void test_braille(void **state)
{
	struct grid *g = grid_create(5, 8);
	char row[64];

	(void)state;
	grid_put(g, 0, 0, '-');         /* dot 1 */
	grid_put(g, 1, 3, '|');         /* dot 8 */
	grid_put(g, 3, 0, '*');         /* the second cell's dot 4 */
	grid_put(g, 4, 2, '/');         /* the third cell's dot 3 */
	assert_string_equal(render_braille(g, 0, row, sizeof row),
	    "\u2881\u2808\u2804");
	for (int y = 4; y < 8; y++)
		for (int x = 0; x < 2; x++)
			grid_put(g, x, y, '=');
	assert_string_equal(render_braille(g, 1, row, sizeof row), "\u28ff");
	/* Too small a buffer: whole cells only, still a string. */
	assert_string_equal(render_braille(g, 0, row, 5), "\u2881");
	grid_free(g);
}

static void test_axis_numbers_fit(void **state)
{
	static struct plot p;
	struct grid *g = grid_create(30, 10);
	char row[64];

	(void)state;
	memset(&p, 0, sizeof p);
	p.x_mark = NAN;
	p.x_label = "distance (m)";
	p.y_label = "height (m)";
	p.n_series = 1;
	p.series[0].name = "path";
	p.series[0].mark = '*';
	p.series[0].n = 2;
	p.series[0].x[0] = 10590.0;
	p.series[0].x[1] = 14230.0;
	p.series[0].y[0] = 4.883e-05;
	p.series[0].y[1] = 1.2345e-04;
	render_plot(g, &p);
	grid_row(g, 0, row);
	/* The y axis's column is left alone: column 9 is its line. */
	assert_true(row[9] == '|' || row[9] == '*' || row[9] == '+');
	assert_non_null(strstr(row, "0.0001"));
	grid_row(g, g->h - 2, row);
	assert_non_null(strstr(row, "10590"));
	assert_non_null(strstr(row, "14230"));
	assert_null(strstr(row, "distance"));
	grid_free(g);
}

static void test_the_scale_bar_stays_whole(void **state)
{
	struct grid *g = grid_create(60, 16);
	char row[512];
	const char *label;
	size_t bar;

	(void)state;
	for (int k = 0; k < 3 * 9 * 9; k++) {
		const struct view_camera close = { 6.0, -0.4 + 0.1 * (k / 3 % 9),
			-0.4 + 0.1 * (k / 27), 0.0, 0.0, 0.0, 0.0 };
		render_airplane_camera(g, &trainer, (enum view)(k % 3), &marks,
		    &close);
		grid_row(g, g->h - 1, row);
		assert_int_equal(row[0], '|');
		bar = strspn(row + 1, "-");
		assert_true(bar >= 1);
		assert_int_equal(row[1 + bar], '|');
		label = row + 2 + bar;
		assert_int_equal(label[0], ' ');
		/* the label's number, then " m", then a blank cell */
		assert_true(strspn(label + 1, "0123456789.") >= 1);
		label += 1 + strspn(label + 1, "0123456789.");
		assert_int_equal(strncmp(label, " m", 2), 0);
		assert_true(label[2] == '\0' || label[2] == ' ');
		/* and nothing of the airplane between the bar's ends */
		assert_int_equal(strspn(row + 1, "-"), bar);
	}
	grid_free(g);
}

static void test_section(void **state)
{
	struct grid *g = grid_create(60, 9);
	struct naca_section s;
	char text[512];

	(void)state;
	assert_int_equal(airfoil_parse_naca("4415", &s), PHYS_OK);
	render_section(g, &s);
	expect_golden(g, "section-4415");
	describe_section(&s, text, sizeof text);
	assert_non_null(strstr(text, "15 % thick, cambered 4.0 % at 40 %"));
	assert_int_equal(airfoil_parse_naca("0012", &s), PHYS_OK);
	describe_section(&s, text, sizeof text);
	assert_non_null(strstr(text, "symmetric"));
	grid_free(g);
}

static void test_plot_and_bars(void **state)
{
	static struct plot p;
	struct bars b = { .title = "Drag", .unit = "", .n = 3,
		.names = { "wing", "fuselage", "induced" },
		.values = { 0.007, 0.0072, 0.0299 } };
	struct grid *g = grid_create(60, 14);
	char text[1024];

	(void)state;
	memset(&p, 0, sizeof p);
	p.title = "A parabola";
	p.x_label = "x";
	p.y_label = "y";
	p.n_series = 1;
	p.series[0].name = "x squared";
	p.series[0].mark = '*';
	for (int i = 0; i <= 20; i++) {
		p.series[0].x[i] = i - 10.0;
		p.series[0].y[i] = (i - 10.0) * (i - 10.0);
	}
	p.series[0].n = 21;
	p.x_mark = 0.0;
	p.x_mark_name = "the vertex";
	render_plot(g, &p);
	expect_golden(g, "plot-parabola");
	describe_plot(&p, text, sizeof text);
	assert_non_null(strstr(text, "lowest 0 at 0"));
	assert_non_null(strstr(text, "highest 100 at -10"));
	assert_non_null(strstr(text, "The dotted line is the vertex, at 0."));
	render_bars(g, &b);
	expect_golden(g, "bars-drag");
	describe_bars(&b, text, sizeof text);
	assert_non_null(strstr(text, "The largest is induced, 0.0299 (68 % of "
	    "the sum)."));
	grid_free(g);
}

int main(void)
{
	const struct CMUnitTest tests[] = {
		cmocka_unit_test(test_grid),
		cmocka_unit_test(test_trainer_views),
		cmocka_unit_test(test_c_and_n_in_one_cell),
		cmocka_unit_test(test_the_scale_bar_stays_whole),
		cmocka_unit_test(test_axis_numbers_fit),
		cmocka_unit_test(test_half_blocks),
		cmocka_unit_test(test_braille),
		cmocka_unit_test(test_a_fixed_scale_shows_a_change),
		cmocka_unit_test(test_zoom_about_the_centre_of_mass),
		cmocka_unit_test(test_section),
		cmocka_unit_test(test_plot_and_bars),
	};
	return cmocka_run_group_tests_name("render", tests, setup, NULL);
}
