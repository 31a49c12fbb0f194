/*
 * Drawings of the airplane in a character grid: the whole airplane seen from
 * above, the side or ahead, with its centre of mass (C), neutral point (N)
 * and centre of thrust (T) marked; a wing section's outline. Each drawing
 * has a describe counterpart that says the same in sentences, because a
 * picture must never hold the only copy of anything.
 *
 * Pure functions of their arguments into the caller's grid or buffer;
 * ASCII only. Depends on physics/ for the geometry.
 */
#ifndef RBT_VIEWS_H
#define RBT_VIEWS_H

#include <stdbool.h>
#include <stddef.h>

#include "../physics/airfoil.h"
#include "../physics/airplane.h"
#include "grid.h"

enum view { VIEW_TOP, VIEW_SIDE, VIEW_FRONT };
#define VIEW_COUNT 3

/* Points to mark, in design axes (m). */
struct view_marks {
	bool cg, np, thrust;
	double cg_m[3];
	double np_x_m;          /* on the centre line, at the centre of mass's
	                         * height */
	double thrust_m[3];
};

/* The name of a view ("top", "side", "front"), and back (-1: none). */
const char *view_name(enum view v);
int view_from_name(const char *name);

/* The marks of airplane a: its centre of mass and neutral point from the
 * physics, its centre of thrust the engines' positions weighted by their
 * rating. Fails (false) when the airplane cannot be balanced. */
bool view_marks_of(const struct airplane_def *a, struct view_marks *out);

/* Draws a into g, scaled to fill it with the proportions kept (a cell is
 * taken as twice as tall as wide): top view nose up with the right wing on
 * the right; side view nose to the left; front view seen from ahead (the
 * right wing on the left). marks may be NULL. A scale line at the bottom
 * says how long a stretch of the grid is. */
void render_airplane(struct grid *g, const struct airplane_def *a,
    enum view v, const struct view_marks *marks);

/* Where render_airplane_camera() looks: zoom 1 fits the whole airplane
 * (VIEW_ZOOM_MIN to VIEW_ZOOM_MAX), and the pan moves the middle of the
 * picture by fractions of the airplane's size across (right positive) and
 * up. */
#define VIEW_ZOOM_MIN 0.25
#define VIEW_ZOOM_MAX 16.0
struct view_camera {
	double zoom;
	double pan_h, pan_v;
	/* A scale of its own (metres a column, 0: fit the airplane), the
	 * drawing's middle then at (fixed_h, fixed_v) metres across and up:
	 * a designer's views, so a change is seen as a change. */
	double fixed_m_per_col, fixed_h, fixed_v;
	/* How much taller a cell is than wide (0: 2, a character's); 1 for
	 * a grid of half-cells that render_half_blocks() joins in pairs. */
	double cell_aspect;
};

/* A fixed camera for a's view v in a grid of cols x rows: the drawing as
 * it is now takes share (0..1) of the room, centred. */
void view_fit_camera(const struct airplane_def *a, enum view v, int cols,
    int rows, double share, double cell_aspect, struct view_camera *cam);

/* Whether the whole drawing of a through fixed camera cam stays inside a
 * grid of cols x rows. */
bool view_camera_holds(const struct airplane_def *a, enum view v, int cols,
    int rows, const struct view_camera *cam);

/* render_airplane() seen through a camera. */
void render_airplane_camera(struct grid *g, const struct airplane_def *a,
    enum view v, const struct view_marks *marks, const struct view_camera *cam);

/* Row y of the drawing in g as UTF-8 half blocks, rows 2 y and 2 y + 1
 * of g joined (a view's scale line, its last row, is drawn as text): each
 * half of a cell that holds anything is filled. buf holds 3 w + 1
 * bytes. */
const char *render_half_blocks(const struct grid *g, int y, char *buf,
    size_t size);

/* Row y of the drawing in g as braille cells, each of g's columns 2 x,
 * 2 x + 1 by its rows 4 y to 4 y + 3 (a dot where a place holds
 * anything; a cell with none a space). buf holds 3 w / 2 + 2 bytes. */
const char *render_braille(const struct grid *g, int y, char *buf,
    size_t size);

/* The same in sentences, into buf (NUL-terminated, cut at size). */
void describe_airplane(const struct airplane_def *a, enum view v,
    const struct view_marks *marks, char *buf, size_t size);

/* A section's outline, chord across the grid, thickness true to scale. */
void render_section(struct grid *g, const struct naca_section *s);
/* The same with cells cell_aspect times as tall as wide (1 for a grid of
 * half-cells that render_half_blocks() joins). */
void render_section_cells(struct grid *g, const struct naca_section *s,
    double cell_aspect);
void describe_section(const struct naca_section *s, char *buf, size_t size);

#endif
