/* Character grids: see grid.h. */
#include "grid.h"

#include <ctype.h>
#include <stdbool.h>
#include <stdlib.h>
#include <string.h>

#include "../model/xalloc.h"

#define GRID_MAX 500

struct grid *grid_create(int w, int h)
{
	struct grid *g = xcalloc(1, sizeof *g);

	g->w = w < 1 ? 1 : w > GRID_MAX ? GRID_MAX : w;
	g->h = h < 1 ? 1 : h > GRID_MAX ? GRID_MAX : h;
	g->cells = xcalloc((size_t)g->w * (size_t)g->h, 1);
	grid_clear(g);
	return g;
}

void grid_free(struct grid *g)
{
	if (g == NULL)
		return;
	free(g->cells);
	free(g);
}

void grid_clear(struct grid *g)
{
	memset(g->cells, ' ', (size_t)g->w * (size_t)g->h);
}

void grid_put(struct grid *g, int x, int y, char ch)
{
	if (x >= 0 && y >= 0 && x < g->w && y < g->h)
		g->cells[(size_t)y * (size_t)g->w + (size_t)x] = ch;
}

char grid_get(const struct grid *g, int x, int y)
{
	if (x >= 0 && y >= 0 && x < g->w && y < g->h)
		return g->cells[(size_t)y * (size_t)g->w + (size_t)x];
	return ' ';
}

void grid_line(struct grid *g, int x0, int y0, int x1, int y1, char ch)
{
	int dx = abs(x1 - x0), dy = -abs(y1 - y0);
	int sx = x0 < x1 ? 1 : -1, sy = y0 < y1 ? 1 : -1, err = dx + dy;

	/* Bresenham's, clipped by grid_put(); bounded by the longer side. */
	for (int n = 0; n <= 2 * GRID_MAX + dx - dy; n++) {
		int e2 = 2 * err;
		grid_put(g, x0, y0, ch);
		if (x0 == x1 && y0 == y1)
			break;
		if (e2 >= dy) {
			err += dy;
			x0 += sx;
		}
		if (e2 <= dx) {
			err += dx;
			y0 += sy;
		}
	}
}

void grid_text(struct grid *g, int x, int y, const char *text)
{
	for (; *text != '\0'; text++, x++)
		grid_put(g, x, y, *text);
}

const char *grid_row(const struct grid *g, int y, char *buf)
{
	int n = g->w;

	if (y < 0 || y >= g->h) {
		buf[0] = '\0';
		return buf;
	}
	memcpy(buf, g->cells + (size_t)y * (size_t)g->w, (size_t)g->w);
	while (n > 0 && buf[n - 1] == ' ')
		n--;
	buf[n] = '\0';
	return buf;
}

const char *grid_row_utf8(const struct grid *g, int y, char *buf,
    size_t size)
{
	char ascii[GRID_MAX + 1];
	size_t n = 0;

	grid_row(g, y, ascii);
	for (const char *c = ascii; *c != '\0' && n + 5 < size; c++) {
		/* A minus sign, before a number's digit and after no line, is
		 * one still: "-5.493" on an axis, not a line into it. */
		bool minus = *c == '-' && (c[1] == '.' || isdigit((unsigned char)c[1]))
		    && (c == ascii || c[-1] == ' ');
		const char *u = minus ? NULL : *c == '-' ? "\u2500" :
		    *c == '|' ? "\u2502" :
		    *c == '+' ? "\u253c" : *c == '/' ? "\u2571" :
		    *c == '\\' ? "\u2572" : *c == '*' ? "\u2022" : NULL;
		if (u != NULL) {
			memcpy(buf + n, u, strlen(u));
			n += strlen(u);
		} else {
			buf[n++] = *c;
		}
	}
	buf[n] = '\0';
	return buf;
}

int grid_used_rows(const struct grid *g)
{
	for (int y = g->h - 1; y >= 0; y--)
		for (int x = 0; x < g->w; x++)
			if (g->cells[(size_t)y * (size_t)g->w + (size_t)x] != ' ')
				return y + 1;
	return 0;
}
