/* Drawings of the airplane: see views.h. */
#include "views.h"

#include <ctype.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "../physics/geometry.h"
#include "../physics/mass.h"
#include "../physics/stability.h"

#define BODY_STATIONS 48
#define CIRCLE_POINTS 48
#define CELL_ASPECT 2.0       /* a character cell is about twice as tall as
                               * it is wide */

const char *view_name(enum view v)
{
	return v == VIEW_TOP ? "top" : v == VIEW_SIDE ? "side" : "front";
}

int view_from_name(const char *name)
{
	if (strcmp(name, "top") == 0)
		return VIEW_TOP;
	if (strcmp(name, "side") == 0)
		return VIEW_SIDE;
	if (strcmp(name, "front") == 0)
		return VIEW_FRONT;
	return -1;
}

bool view_marks_of(const struct airplane_def *a, struct view_marks *out)
{
	struct mass_props mp;
	struct stab_result sr;
	double weight = 0.0;

	memset(out, 0, sizeof *out);
	if (mass_properties(a, &mp) != PHYS_OK)
		return false;
	out->cg = true;
	memcpy(out->cg_m, mp.cg_m, sizeof out->cg_m);
	if (airplane_main_wing(a) >= 0 &&
	    stab_neutral_point(a, 0.2, mp.cg_m, &sr) == PHYS_OK) {
		out->np = true;
		out->np_x_m = sr.x_np_m;
	}
	for (int i = 0; i < a->n_engines; i++) {
		const struct engine_def *e = &a->engines[i];
		double w = e->prop.kind == PROP_JET ? e->prop.rated_thrust_n :
		    e->prop.rated_power_w;
		for (int k = 0; k < 3; k++)
			out->thrust_m[k] += w * (k == 0 ? e->x_m : k == 1 ? e->y_m :
			    e->z_m);
		weight += w;
	}
	if (weight > 0.0) {
		out->thrust = true;
		for (int k = 0; k < 3; k++)
			out->thrust_m[k] /= weight;
	}
	return true;
}

/* --- Projection ------------------------------------------------------------ */

/* A point of the view's plane: h across (to the right), v up. */
struct pt {
	double h, v;
};

static struct pt project(enum view view, const double p[3])
{
	switch (view) {
	case VIEW_TOP:
		return (struct pt){ p[1], -p[0] };      /* nose up, right right */
	case VIEW_SIDE:
		return (struct pt){ p[0], p[2] };       /* nose left */
	case VIEW_FRONT:
		break;
	}
	return (struct pt){ -p[1], p[2] };          /* seen from ahead */
}

/* Everything drawn is first collected as segments, so the scale can fit
 * them all. */
#define SEGMENTS_MAX 2048

struct scene {
	int n;
	struct pt a[SEGMENTS_MAX], b[SEGMENTS_MAX];
	char ch[SEGMENTS_MAX];      /* 0: pick by slope */
	double h_min, h_max, v_min, v_max;
};

static void add_segment(struct scene *sc, struct pt a, struct pt b, char ch)
{
	if (sc->n == SEGMENTS_MAX)
		return;
	sc->a[sc->n] = a;
	sc->b[sc->n] = b;
	sc->ch[sc->n] = ch;
	sc->n++;
	sc->h_min = fmin(sc->h_min, fmin(a.h, b.h));
	sc->h_max = fmax(sc->h_max, fmax(a.h, b.h));
	sc->v_min = fmin(sc->v_min, fmin(a.v, b.v));
	sc->v_max = fmax(sc->v_max, fmax(a.v, b.v));
}

static void add_line3(struct scene *sc, enum view v, const double p[3],
    const double q[3], char ch)
{
	add_segment(sc, project(v, p), project(v, q), ch);
}

/* A surface's panels: leading and trailing edges and the chords between
 * them; the trailing edge as '=' where a flap is. */
static void add_surface(struct scene *sc, enum view v,
    const struct surface_def *s)
{
	for (int side = 0; side < 2; side++) {
		double root[3] = { s->x_m, s->y_m, s->z_m }, twist = 0.0;
		for (int k = 0; k < s->n_panels[side]; k++) {
			const struct panel_def *p = &s->panels[side][k];
			struct panel_geom g;
			double rte[3], tte[3], fte[3];
			if (geom_panel(p, root, (enum side)side, twist, &g) != PHYS_OK)
				break;
			memcpy(rte, g.root_le_m, sizeof rte);
			memcpy(tte, g.tip_le_m, sizeof tte);
			rte[0] += p->root_chord_m;
			tte[0] += p->tip_chord_m;
			add_line3(sc, v, g.root_le_m, g.tip_le_m, 0);
			add_line3(sc, v, g.root_le_m, rte, 0);
			add_line3(sc, v, g.tip_le_m, tte, 0);
			if (p->flap != FLAP_NONE && p->flap_span_fraction > 0.0) {
				double f = p->flap_span_fraction;
				for (int i = 0; i < 3; i++)
					fte[i] = rte[i] + f * (tte[i] - rte[i]);
				add_line3(sc, v, rte, fte, v == VIEW_TOP ? '=' : 0);
				add_line3(sc, v, fte, tte, 0);
			} else {
				add_line3(sc, v, rte, tte, 0);
			}
			memcpy(root, g.tip_le_m, sizeof root);
			twist = g.root_twist_rad + p->twist_rad;
		}
	}
}

/* A body's outline: seen from above or the side, its radius along it; from
 * ahead, its widest circle. */
static void add_body(struct scene *sc, enum view v, const struct body_def *b)
{
	double c[3] = { b->x_m, b->y_m, b->z_m };

	if (v == VIEW_FRONT) {
		struct pt o = project(v, c), last = o;
		double r = b->diameter_m / 2.0;
		for (int i = 0; i <= CIRCLE_POINTS; i++) {
			double t = 2.0 * M_PI * i / CIRCLE_POINTS;
			struct pt p = { o.h + r * cos(t), o.v + r * sin(t) };
			if (i > 0)
				add_segment(sc, last, p, 'o');
			last = p;
		}
		return;
	}
	for (int side = -1; side <= 1; side += 2) {
		double last[3] = { 0 };
		for (int i = 0; i <= BODY_STATIONS; i++) {
			double x = b->length_m * i / BODY_STATIONS, p[3];
			double r = geom_body_radius(b, x);
			p[0] = b->x_m + x;
			p[1] = b->y_m + (v == VIEW_TOP ? side * r : 0.0);
			p[2] = b->z_m + (v == VIEW_SIDE ? side * r : 0.0);
			if (i > 0)
				add_line3(sc, v, last, p, 0);
			memcpy(last, p, sizeof last);
		}
	}
}

/* An engine: its propeller disk as a line across the thrust axis (a circle
 * from ahead); a jet as a short '#' line along it. */
static void add_engine(struct scene *sc, enum view v, const struct engine_def *e)
{
	double c[3] = { e->x_m, e->y_m, e->z_m }, p[3], q[3];
	double r = e->prop.kind == PROP_JET ? 0.25 : e->prop.prop_diameter_m / 2.0;

	memcpy(p, c, sizeof p);
	memcpy(q, c, sizeof q);
	if (e->prop.kind == PROP_JET) {
		q[0] += 1.2;
		add_line3(sc, v, p, q, '#');
		return;
	}
	if (v == VIEW_FRONT) {
		struct pt o = project(v, c), last = o;
		for (int i = 0; i <= CIRCLE_POINTS; i++) {
			double t = 2.0 * M_PI * i / CIRCLE_POINTS;
			struct pt pt = { o.h + r * cos(t), o.v + r * sin(t) };
			if (i > 0)
				add_segment(sc, last, pt, '*');
			last = pt;
		}
		return;
	}
	if (v == VIEW_TOP) {
		p[1] -= r;
		q[1] += r;
	} else {
		p[2] -= r;
		q[2] += r;
	}
	add_line3(sc, v, p, q, '*');
}

/* --- Drawing ------------------------------------------------------------- */

struct frame {
	double aspect;          /* a cell's height over its width */
	double s;               /* columns per metre */
	double h0, v0;          /* the point at the grid's top left */
	int rows;               /* rows for the drawing (the last is the scale) */
};

static void to_cell(const struct frame *f, struct pt p, int *x, int *y)
{
	*x = (int)lround((p.h - f->h0) * f->s);
	*y = (int)lround((f->v0 - p.v) * f->s / f->aspect);
}

static char slope_char(int dx, int dy)
{
	if (abs(dy) * 2 <= abs(dx))
		return '-';
	if (abs(dx) * 2 <= abs(dy) * 1)
		return '|';
	return (dx > 0) == (dy > 0) ? '\\' : '/';
}

/* The scene drawn through the camera; zoomed in, about focus (where it
 * is drawn at zoom 1 it stays: the centre of mass does not run off the
 * view), or about the middle where focus is NULL. */
static void draw_scene(struct grid *g, const struct scene *sc, struct frame *f,
    const struct view_camera *cam, const struct pt *focus)
{
	double width = fmax(sc->h_max - sc->h_min, 1e-6);
	double height = fmax(sc->v_max - sc->v_min, 1e-6);
	double zoom = fmin(fmax(cam->zoom, VIEW_ZOOM_MIN), VIEW_ZOOM_MAX);
	double mh = 0.5 * (sc->h_min + sc->h_max);
	double mv = 0.5 * (sc->v_min + sc->v_max);
	double ch, cv;

	if (focus != NULL) {
		mh = focus->h + (mh - focus->h) / zoom;
		mv = focus->v + (mv - focus->v) / zoom;
	}
	ch = mh + cam->pan_h * width;
	cv = mv + cam->pan_v * height;

	f->rows = g->h - 2;
	f->aspect = cam->cell_aspect > 0.0 ? cam->cell_aspect : CELL_ASPECT;
	f->s = zoom * fmin((g->w - 1) / width, (f->rows - 1) * f->aspect /
	    height);
	if (cam->fixed_m_per_col > 0.0) {
		f->s = 1.0 / cam->fixed_m_per_col;
		ch = cam->fixed_h;
		cv = cam->fixed_v;
	}
	/* The camera's point in the middle across and down. */
	f->h0 = ch - (g->w - 1) / f->s / 2.0;
	f->v0 = cv + (f->rows - 1) * f->aspect / f->s / 2.0;
	for (int i = 0; i < sc->n; i++) {
		int x0, y0, x1, y1;
		to_cell(f, sc->a[i], &x0, &y0);
		to_cell(f, sc->b[i], &x1, &y1);
		grid_line(g, x0, y0, x1, y1, sc->ch[i] ? sc->ch[i] :
		    slope_char(x1 - x0, y1 - y0));
	}
}

static void draw_mark(struct grid *g, const struct frame *f, enum view v,
    const double p[3], char ch)
{
	int x, y;

	to_cell(f, project(v, p), &x, &y);
	grid_put(g, x, y, ch);
}

/* The loads where they sit, each an '@': crew, payload and equipment (not
 * the gear, which is drawn by its wheels' place in the figures, not here),
 * tanks, batteries. Marks drawn after them stay on top. */
static void draw_loads(struct grid *g, const struct frame *f, enum view v,
    const struct airplane_def *a)
{
	for (int i = 0; i < a->n_masses; i++) {
		const struct point_mass_def *m = &a->masses[i];
		const double p[3] = { m->x_m, m->y_m, m->z_m };
		if (m->mass_kg <= 0.0 || (a->gear.present && m->x_m == a->gear.x_m &&
		    m->y_m == a->gear.y_m && m->z_m == a->gear.z_m))
			continue;
		draw_mark(g, f, v, p, '@');
	}
	for (int i = 0; i < a->n_tanks; i++) {
		const double p[3] = { a->tanks[i].x_m, a->tanks[i].y_m,
			a->tanks[i].z_m };
		draw_mark(g, f, v, p, '@');
	}
	for (int i = 0; i < a->n_batteries; i++) {
		const double p[3] = { a->batteries[i].x_m, a->batteries[i].y_m,
			a->batteries[i].z_m };
		draw_mark(g, f, v, p, '@');
	}
}

/* C and N: each in its cell, or, when they fall in one, side by side so
 * that neither hides the other: from the side in their true order (C
 * ahead of N: stable), from above across the centre line. */
static void draw_pair(struct grid *g, const struct frame *f, enum view v,
    const double cg[3], const double np[3])
{
	int xc, yc, xn, yn;

	to_cell(f, project(v, cg), &xc, &yc);
	to_cell(f, project(v, np), &xn, &yn);
	if (xc != xn || yc != yn) {
		grid_put(g, xn, yn, 'N');
		grid_put(g, xc, yc, 'C');
		return;
	}
	if (xc + 1 >= g->w)
		xc--;
	grid_put(g, xc, yc, np[0] >= cg[0] ? 'C' : 'N');
	grid_put(g, xc + 1, yc, np[0] >= cg[0] ? 'N' : 'C');
}

/* A scale line under the drawing: a round length and what it is. */
static void draw_scale(struct grid *g, const struct frame *f)
{
	static const double steps[] = { 0.1, 0.2, 0.5, 1, 2, 5, 10, 20, 50 };
	double len = steps[0];
	char label[32];
	int cols;

	for (size_t i = 0; i < sizeof steps / sizeof steps[0]; i++)
		if (steps[i] * f->s <= g->w / 4.0)
			len = steps[i];
	cols = (int)lround(len * f->s);
	snprintf(label, sizeof label, " %g m", len);
	/* Zoomed in, the airplane reaches the bottom row: the bar and its
	 * label are drawn on cells of their own, and one more of space. */
	for (int x = 0; x <= cols + (int)strlen(label) + 1 && x < g->w; x++)
		grid_put(g, x, g->h - 1, ' ');
	grid_line(g, 0, g->h - 1, cols, g->h - 1, '-');
	grid_put(g, 0, g->h - 1, '|');
	grid_put(g, cols, g->h - 1, '|');
	grid_text(g, cols + 1, g->h - 1, label);
}

void render_airplane(struct grid *g, const struct airplane_def *a,
    enum view v, const struct view_marks *marks)
{
	static const struct view_camera whole = { 1.0, 0.0, 0.0, 0.0, 0.0, 0.0,
		0.0 };

	render_airplane_camera(g, a, v, marks, &whole);
}

/* The lines of a's view v, and their extent, into sc. */
static void build_scene(const struct airplane_def *a, enum view v,
    struct scene *sc)
{
	memset(sc, 0, sizeof *sc);
	sc->h_min = sc->v_min = INFINITY;
	sc->h_max = sc->v_max = -INFINITY;
	for (int i = 0; i < a->n_bodies; i++)
		add_body(sc, v, &a->bodies[i]);
	for (int i = 0; i < a->n_surfaces; i++)
		add_surface(sc, v, &a->surfaces[i]);
	for (int i = 0; i < a->n_engines; i++)
		add_engine(sc, v, &a->engines[i]);
}

void view_fit_camera(const struct airplane_def *a, enum view v, int cols,
    int rows, double share, double cell_aspect, struct view_camera *cam)
{
	static struct scene sc;
	double aspect = cell_aspect > 0.0 ? cell_aspect : CELL_ASPECT;
	double width, height, room_v = (rows - 3) * aspect;

	build_scene(a, v, &sc);
	*cam = (struct view_camera){ 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, aspect };
	if (sc.n == 0 || cols < 2 || rows < 4)
		return;
	width = fmax(sc.h_max - sc.h_min, 1e-3);
	height = fmax(sc.v_max - sc.v_min, 1e-3);
	cam->fixed_m_per_col = fmax(width / ((cols - 1) * share), height /
	    (room_v * share));
	cam->fixed_h = 0.5 * (sc.h_min + sc.h_max);
	cam->fixed_v = 0.5 * (sc.v_min + sc.v_max);
}

bool view_camera_holds(const struct airplane_def *a, enum view v, int cols,
    int rows, const struct view_camera *cam)
{
	static struct scene sc;
	double half_w, half_h;

	if (cam->fixed_m_per_col <= 0.0)
		return false;
	build_scene(a, v, &sc);
	if (sc.n == 0)
		return true;
	half_w = 0.5 * (cols - 1) * cam->fixed_m_per_col;
	half_h = 0.5 * (rows - 3) * (cam->cell_aspect > 0.0 ? cam->cell_aspect :
	    CELL_ASPECT) * cam->fixed_m_per_col;
	return sc.h_min >= cam->fixed_h - half_w &&
	    sc.h_max <= cam->fixed_h + half_w &&
	    sc.v_min >= cam->fixed_v - half_h && sc.v_max <= cam->fixed_v + half_h;
}

void render_airplane_camera(struct grid *g, const struct airplane_def *a,
    enum view v, const struct view_marks *marks, const struct view_camera *cam)
{
	static struct scene sc;
	struct frame f;

	grid_clear(g);
	build_scene(a, v, &sc);
	if (sc.n == 0 || g->h < 4) {
		grid_text(g, 0, 0, "(nothing to draw)");
		return;
	}
	{
		struct pt c = marks != NULL && marks->cg ? project(v, marks->cg_m) :
		    (struct pt){ 0.0, 0.0 };
		draw_scene(g, &sc, &f, cam, marks != NULL && marks->cg ? &c : NULL);
	}
	draw_loads(g, &f, v, a);
	if (marks != NULL) {
		double np[3] = { marks->np_x_m, 0.0, marks->cg_m[2] };
		if (marks->thrust)
			draw_mark(g, &f, v, marks->thrust_m, 'T');
		if (marks->np && marks->cg && v != VIEW_FRONT)
			draw_pair(g, &f, v, marks->cg_m, np);
		else if (marks->np && v != VIEW_FRONT)
			draw_mark(g, &f, v, np, 'N');
		else if (marks->cg)
			draw_mark(g, &f, v, marks->cg_m, 'C');
	}
	draw_scale(g, &f);
}

const char *render_half_blocks(const struct grid *g, int y, char *buf,
    size_t size)
{
	/* Nothing, the upper half, the lower half, both. */
	static const char *const blocks[4] = { " ", "\u2580", "\u2584",
		"\u2588" };
	size_t n = 0;

	for (int x = 0; x < g->w; x++) {
		int k = (grid_get(g, x, 2 * y) != ' ') | (grid_get(g, x,
		    2 * y + 1) != ' ') << 1;
		size_t len = strlen(blocks[k]);
		if (n + len + 1 > size)
			break;
		memcpy(buf + n, blocks[k], len);
		n += len;
	}
	while (n > 0 && buf[n - 1] == ' ')
		n--;
	buf[n] = '\0';
	return buf;
}

const char *render_braille(const struct grid *g, int y, char *buf,
    size_t size)
{
	/* The dot of each place in a 2 x 4 cell (Unicode's braille block:
	 * dots 1-3 and 7 down the left, 4-6 and 8 down the right). */
	static const unsigned char dot[4][2] = { { 0x01, 0x08 },
		{ 0x02, 0x10 }, { 0x04, 0x20 }, { 0x40, 0x80 } };
	size_t n = 0;

	for (int x = 0; 2 * x < g->w && n + 4 <= size; x++) {
		unsigned bits = 0;
		for (int dy = 0; dy < 4; dy++)
			for (int dx = 0; dx < 2; dx++)
				if (grid_get(g, 2 * x + dx, 4 * y + dy) != ' ')
					bits |= dot[dy][dx];
		if (bits == 0) {
			buf[n++] = ' ';
			continue;
		}
		/* U+2800 + bits in UTF-8. */
		buf[n++] = (char)0xe2;
		buf[n++] = (char)(0xa0 | bits >> 6);
		buf[n++] = (char)(0x80 | (bits & 0x3f));
	}
	while (n > 0 && buf[n - 1] == ' ')
		n--;
	buf[n] = '\0';
	return buf;
}

/* --- Describing ---------------------------------------------------------- */

static void add(char *buf, size_t size, const char *fmt, ...)
    __attribute__((format(printf, 3, 4)));

static void add(char *buf, size_t size, const char *fmt, ...)
{
	size_t n = strlen(buf);
	va_list ap;

	if (n >= size)
		return;
	va_start(ap, fmt);
	vsnprintf(buf + n, size - n, fmt, ap);
	va_end(ap);
}

static const char *role_name(enum surface_role r)
{
	switch (r) {
	case SURFACE_WING:
		return "the wing";
	case SURFACE_HTAIL:
		return "the tailplane";
	case SURFACE_CANARD:
		return "the canard";
	case SURFACE_VTAIL:
		break;
	}
	return "the fin";
}

static char toupper_first(const char *s)
{
	return (char)toupper((unsigned char)s[0]);
}

static const char *flap_words(enum flap_kind k)
{
	static const char *const words[FLAP_KIND_COUNT] = {
		[FLAP_NONE] = "no", [FLAP_PLAIN] = "plain", [FLAP_SPLIT] = "split",
		[FLAP_SLOTTED] = "slotted", [FLAP_FOWLER] = "Fowler",
		[FLAP_DOUBLE_SLOTTED] = "double-slotted",
	};

	return (int)k >= 0 && k < FLAP_KIND_COUNT ? words[k] : "unknown";
}

/* A horizontal surface's panels from the root (its right side's), their
 * chords, and the flaps over them. */
static void describe_panels(const struct surface_def *s, char *buf,
    size_t size)
{
	int n = s->n_panels[SIDE_RIGHT];

	if (n <= 0)
		return;
	add(buf, size, " Its panel%s from the root:", n > 1 ? "s" : "");
	for (int k = 0; k < n; k++) {
		const struct panel_def *p = &s->panels[SIDE_RIGHT][k];
		if (fabs(p->tip_chord_m - p->root_chord_m) < 0.005)
			add(buf, size, "%s %.2f m of %.2f m chord", k ? "," : "",
			    p->span_m, p->root_chord_m);
		else
			add(buf, size, "%s %.2f m tapering from %.2f m to %.2f m of chord",
			    k ? "," : "", p->span_m, p->root_chord_m, p->tip_chord_m);
		if (p->flap != FLAP_NONE && p->flap_span_fraction > 0.0)
			add(buf, size, " with %s flaps over %.0f %% of it",
			    flap_words(p->flap), 100.0 * p->flap_span_fraction);
	}
	add(buf, size, ".");
}

static void describe_surface(const struct surface_def *s, enum view v,
    char *buf, size_t size)
{
	struct surface_geom g;
	double dihedral = s->n_panels[SIDE_RIGHT] > 0 ?
	    s->panels[SIDE_RIGHT][0].dihedral_rad : 0.0;

	if (geom_surface(s, &g) != PHYS_OK)
		return;
	switch (v) {
	case VIEW_TOP:
		if (g.vertical)
			add(buf, size, " %c%s stands on the centre line from %.2f m "
			    "aft.", toupper_first(role_name(s->role)),
			    role_name(s->role) + 1, s->x_m);
		else
			add(buf, size, " %c%s spans %.2f m, its leading edge %.2f m "
			    "aft at the root, swept %.0f degree%s at the quarter chord, "
			    "%.2f m2.", toupper_first(role_name(s->role)),
			    role_name(s->role) + 1, g.span_m, s->x_m,
			    g.sweep_qc_rad * 180.0 / M_PI, fabs(round(g.sweep_qc_rad *
			    180.0 / M_PI)) == 1.0 ? "" : "s", g.projected_area_m2);
		if (g.side_span_m[SIDE_LEFT] > 0.0 &&
		    fabs(g.side_span_m[SIDE_LEFT] - g.side_span_m[SIDE_RIGHT]) >
		    0.01)
			add(buf, size, " Its left side reaches %.2f m, its right "
			    "%.2f m.", g.side_span_m[SIDE_LEFT],
			    g.side_span_m[SIDE_RIGHT]);
		if (!g.vertical)
			describe_panels(s, buf, size);
		break;
	case VIEW_SIDE:
		if (g.vertical)
			add(buf, size, " %c%s is %.2f m tall, from %.2f m aft.",
			    toupper_first(role_name(s->role)), role_name(s->role) + 1,
			    g.span_m, s->x_m);
		else
			add(buf, size, " %c%s is %.2f m up.",
			    toupper_first(role_name(s->role)), role_name(s->role) + 1,
			    s->z_m);
		break;
	case VIEW_FRONT:
		if (!g.vertical)
			add(buf, size, " %c%s has %.1f degrees of %s.",
			    toupper_first(role_name(s->role)), role_name(s->role) + 1,
			    fabs(dihedral) * 180.0 / M_PI, dihedral >= 0.0 ?
			    "dihedral" : "anhedral");
		break;
	}
}

/* A high, mid or low wing: the main wing's root against the axis of the
 * fuselage that holds it (the first). */
static void describe_wing_height(const struct airplane_def *a, char *buf,
    size_t size)
{
	int w = airplane_main_wing(a);
	double r, dz;

	if (w < 0 || a->n_bodies < 1)
		return;
	r = 0.5 * a->bodies[0].diameter_m;
	dz = a->surfaces[w].z_m - a->bodies[0].z_m;
	add(buf, size, " It is a %s wing: its root %.2f m %s the fuselage's "
	    "axis.", dz > 0.5 * r ? "high" : dz < -0.5 * r ? "low" : "mid",
	    fabs(dz), dz >= 0.0 ? "above" : "below");
}

/* Where the weights sit: the tanks, the gear and the heavier loads (crew,
 * cabin, payload), metres aft of the nose. */
static void describe_loads(const struct airplane_def *a, char *buf,
    size_t size)
{
	int heavy = 0;

	for (int i = 0; i < a->n_tanks; i++)
		add(buf, size, "%s %.2f m aft (%.0f kg of %.0f kg)%s", i ? "," :
		    " Fuel in tanks at", a->tanks[i].x_m, a->tanks[i].fuel_kg,
		    a->tanks[i].capacity_kg, i + 1 == a->n_tanks ? "." : "");
	for (int i = 0; i < a->n_masses; i++)
		if (a->masses[i].mass_kg >= 20.0)
			add(buf, size, "%s %.0f kg at %.2f m", heavy++ ? "," :
			    " Weights aboard (crew, cabin, payload, gear):",
			    a->masses[i].mass_kg, a->masses[i].x_m);
	if (heavy > 0)
		add(buf, size, " aft.");
	if (a->load.mass_kg > 0.0)
		add(buf, size, " Load to its maximum mass, %.0f kg, at %.2f m aft.",
		    a->load.mass_kg, a->load.x_m);
	if (a->gear.present)
		add(buf, size, " The wheels stand %.2f m aft, %.2f m below the "
		    "gear's point.", a->gear.x_m, a->gear.wheel_drop_m);
}

void describe_airplane(const struct airplane_def *a, enum view v,
    const struct view_marks *marks, char *buf, size_t size)
{
	buf[0] = '\0';
	add(buf, size, "%s.", v == VIEW_TOP ? "Seen from above, nose up" :
	    v == VIEW_SIDE ? "Seen from the left side, nose to the left" :
	    "Seen from ahead, so its right wing is on the left");
	for (int i = 0; i < a->n_bodies; i++)
		add(buf, size, " A fuselage %.2f m long and %.2f m wide%s.",
		    a->bodies[i].length_m, a->bodies[i].diameter_m,
		    v == VIEW_FRONT ? ", a circle" : "");
	for (int i = 0; i < a->n_surfaces; i++)
		describe_surface(&a->surfaces[i], v, buf, size);
	if (v == VIEW_SIDE)
		describe_wing_height(a, buf, size);
	if (v != VIEW_FRONT)
		describe_loads(a, buf, size);
	for (int i = 0; i < a->n_engines; i++)
		add(buf, size, " %s %s engine %.2f m aft, %.2f m up%s.",
		    a->engines[i].prop.kind == PROP_ELECTRIC ? "An" : "A",
		    prop_kind_name(a->engines[i].prop.kind), a->engines[i].x_m,
		    a->engines[i].z_m, a->engines[i].prop.kind == PROP_JET ? "" :
		    ", its propeller disk drawn with *");
	if (marks == NULL)
		return;
	if (marks->cg)
		add(buf, size, " C, the centre of mass, is %.2f m aft and %.2f m "
		    "up.", marks->cg_m[0], marks->cg_m[2]);
	if (marks->np && marks->cg && v != VIEW_FRONT)
		add(buf, size, " N, the neutral point, is %.2f m aft: %.2f m %s C, "
		    "so the airplane is %s in pitch.", marks->np_x_m,
		    fabs(marks->np_x_m - marks->cg_m[0]), marks->np_x_m >=
		    marks->cg_m[0] ? "behind" : "ahead of", marks->np_x_m >=
		    marks->cg_m[0] ? "stable" : "unstable");
	if (marks->thrust && marks->cg)
		add(buf, size, " T, the centre of thrust, is %.2f m %s C%s.",
		    fabs(marks->thrust_m[2] - marks->cg_m[2]), marks->thrust_m[2] >=
		    marks->cg_m[2] ? "above" : "below", v == VIEW_SIDE ?
		    (marks->thrust_m[2] < marks->cg_m[2] ? ": power pitches the "
		    "nose up" : ": power pitches the nose down") : "");
}

/* --- Sections ----------------------------------------------------------- */

void render_section(struct grid *g, const struct naca_section *s)
{
	render_section_cells(g, s, CELL_ASPECT);
}

void render_section_cells(struct grid *g, const struct naca_section *s,
    double cell_aspect)
{
	struct airfoil_point pts[121];
	double scale = (g->w - 1);
	int mid = g->h / 2, lx = 0, ly = 0;

	grid_clear(g);
	airfoil_coordinates(s, 121, pts);
	for (int i = 0; i < 121; i++) {
		int x = (int)lround(pts[i].x * scale);
		int y = mid - (int)lround(pts[i].y * scale / cell_aspect);
		/* The character by the outline's own slope, not by the cells'
		 * rounding: a step of a row along a flat top is still '-'. */
		if (i > 0)
			grid_line(g, lx, ly, x, y, slope_char((int)lround(1e3 *
			    (pts[i].x - pts[i - 1].x) * scale), (int)lround(-1e3 *
			    (pts[i].y - pts[i - 1].y) * scale / cell_aspect)));
		lx = x;
		ly = y;
	}
}

void describe_section(const struct naca_section *s, char *buf, size_t size)
{
	buf[0] = '\0';
	add(buf, size, "NACA %s, drawn chord across, leading edge on the left: "
	    "%.0f %% thick", s->code, 100.0 * s->thickness);
	if (s->max_camber > 0.0)
		add(buf, size, ", cambered %.1f %% at %.0f %% of the chord, so its "
		    "top bulges more than its bottom.", 100.0 * s->max_camber,
		    100.0 * s->max_camber_x);
	else
		add(buf, size, ", symmetric: top and bottom are mirror images.");
}
