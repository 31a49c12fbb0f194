/*
 * Over the hangar: a page of lines (a command's whole answer, the keys) in
 * a panel, and the command line. Both put the hardware cursor where the
 * reader is: the page's first line shown, the command line's caret.
 */
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <wchar.h>

#include "../game/command.h"
#include "../model/sanitize.h"
#include "tui_int.h"

void tui_key_name(int is_key, wint_t ch, char *buf, size_t size)
{
	static const struct {
		int code;
		const char *name;
	} keys[] = {
		{ KEY_UP, "Up" }, { KEY_DOWN, "Down" }, { KEY_LEFT, "Left" },
		{ KEY_RIGHT, "Right" }, { KEY_PPAGE, "PgUp" }, { KEY_NPAGE, "PgDn" },
		{ KEY_HOME, "Home" }, { KEY_END, "End" }, { KEY_ENTER, "Enter" },
		{ KEY_DC, "Delete" }, { KEY_BACKSPACE, "Backspace" },
		{ KEY_BTAB, "Shift-Tab" }, { KEY_RESIZE, "Resize" },
		{ KEY_SLEFT, "Shift-Left" }, { KEY_SRIGHT, "Shift-Right" },
	};

	if (is_key) {
		for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
			if (keys[i].code == (int)ch) {
				snprintf(buf, size, "%s", keys[i].name);
				return;
			}
		snprintf(buf, size, "key-%d", (int)ch);
		return;
	}
	if (ch == '\n' || ch == '\r')
		snprintf(buf, size, "Enter");
	else if (ch == '\t')
		snprintf(buf, size, "Tab");
	else if (ch == 27)
		snprintf(buf, size, "Esc");
	else if (ch == ' ')
		snprintf(buf, size, "Space");
	else if (ch == 127 || ch == 8)
		snprintf(buf, size, "Backspace");
	else if (ch < 32)
		snprintf(buf, size, "Ctrl-%c", (char)('A' + ch - 1));
	else if (ch < 127)
		snprintf(buf, size, "%c", (char)ch);
	else
		snprintf(buf, size, "U+%04X", (unsigned)ch);
}

const char *tui_shown(const struct tui *t, const char *text, char *out,
    size_t size)
{
	sanitize_copy(text, t->text_utf8 ? 0 : SANITIZE_ASCII, out, size);
	return out;
}

char *tui_shown_dup(const struct tui *t, const char *text)
{
	return sanitize_dup(text, t->text_utf8 ? 0 : SANITIZE_ASCII);
}

/* The bytes of text, whole characters, that fill at most width columns,
 * with the columns they take in *used. */
static int fit_cols(const char *text, int width, int *used)
{
	size_t len = strlen(text), i = 0;
	mbstate_t st;
	int cols = 0;

	memset(&st, 0, sizeof st);
	while (i < len) {
		wchar_t wc;
		size_t k = mbrtowc(&wc, text + i, len - i, &st);
		int w = 1;
		if (k == (size_t)-1 || k == (size_t)-2) {
			k = 1;             /* a stray byte takes a cell */
			memset(&st, 0, sizeof st);
		} else if (k == 0) {
			break;
		} else if ((w = wcwidth(wc)) < 0) {
			w = 1;
		}
		if (cols + w > width)
			break;
		cols += w;
		i += k;
	}
	*used = cols;
	return (int)i;
}

int tui_fit(const char *text, int width)
{
	int used;

	return fit_cols(text, width, &used);
}

int tui_width(const char *text)
{
	int used;

	fit_cols(text, INT_MAX, &used);
	return used;
}

const char *tui_cut(const char *text, int cols, char *out, size_t size)
{
	int fit = tui_fit(text, cols);

	if (text[fit] != '\0')
		fit = tui_fit(text, cols - 3);
	snprintf(out, size, "%.*s%s", fit, text, text[fit] != '\0' ? "..." : "");
	return out;
}

/* text by the rule a cell shortens by: an aside in parentheses after a
 * space left out (a unit's "kg/(kN h)" stays whole), spaces made single;
 * into out. */
static void shorter_by_rule(const char *text, char *out, size_t size)
{
	size_t n = 0;
	int depth = 0;

	for (const char *p = text; *p != '\0' && n + 1 < size; p++) {
		if (*p == '(' && (depth > 0 || (p > text && p[-1] == ' ')))
			depth++;
		else if (*p == ')' && depth > 0)
			depth--;
		else if (depth == 0 && !(*p == ' ' && (n == 0 || out[n - 1] == ' ')))
			out[n++] = *p;
	}
	while (n > 0 && out[n - 1] == ' ')
		n--;
	out[n] = '\0';
}

/* A cut the rule could not avoid: counted, and written where RBT_CUT_LOG
 * says (a test's file), as "width|text". */
static void note_cut(struct tui *t, const char *text, int width)
{
	const char *log = getenv("RBT_CUT_LOG");
	FILE *f;

	t->cuts++;
	if (log == NULL || log[0] == '\0' || (f = fopen(log, "a")) == NULL)
		return;
	fprintf(f, "%d|%s\n", width, text);
	fclose(f);
}

int tui_cell(struct tui *t, WINDOW *w, int y, int x, int width,
    const char *text)
{
	char shorter[1024], cut[1024];
	const char *drawn = text;

	if (width <= 0)
		return 0;
	if (tui_width(text) > width) {
		shorter_by_rule(text, shorter, sizeof shorter);
		drawn = shorter;
		if (tui_width(shorter) > width) {
			note_cut(t, text, width);
			drawn = width >= 4 ? tui_cut(shorter, width, cut, sizeof cut) :
			    shorter;
		}
	}
	mvwaddnstr(w, y, x, drawn, tui_fit(drawn, width));
	return tui_width(drawn) < width ? tui_width(drawn) : width;
}

int tui_paragraph(struct tui *t, WINDOW *w, int y, int x, int width,
    int rows, const char *text, const char *more)
{
	int used = 0;

	for (const char *p = text; *p != '\0' && used < rows; used++) {
		int cut;
		if (used < rows - 1 || tui_width(p) <= width || more == NULL ||
		    tui_width(more) >= width) {
			if (used == rows - 1) {
				tui_cell(t, w, y + used, x, width, p);
				return used + 1;
			}
			cut = tui_wrap(p, width);
		} else {
			/* The last row: what fits at a word, then where the whole
			 * of it is. */
			cut = tui_wrap(p, width - tui_width(more));
			mvwaddnstr(w, y + used, x, p, cut);
			waddstr(w, more);
			return used + 1;
		}
		mvwaddnstr(w, y + used, x, p, cut);
		for (p += cut; *p == ' '; p++)
			;
	}
	return used;
}

int tui_wrap(const char *text, int width)
{
	int fit = tui_fit(text, width);

	if (text[fit] == '\0')
		return fit;
	for (int cut = fit; cut > fit / 2; cut--)
		if (text[cut] == ' ')
			return cut;
	return fit;
}

/* Where a report's "  label   value" line has its value: continuation
 * rows hang there. 0 for other lines. */
static int hang_of(const char *line, int w)
{
	const char *p = line;

	while (*p == ' ')
		p++;
	for (; *p != '\0'; p++)
		if (p[0] != ' ' && p[1] == ' ' && p[2] == ' ') {
			p++;
			while (*p == ' ')
				p++;
			return p - line < 2 * w / 3 ? (int)(p - line) : 0;
		}
	return 0;
}

/* How many screen rows a line takes wrapped at width w, with its hanging
 * indent. */
static int rows_of(const char *line, int w)
{
	int rows = 0, hang = hang_of(line, w);

	do {
		line += tui_wrap(line, rows == 0 ? w : w - hang);
		while (*line == ' ')
			line++;
		rows++;
	} while (*line != '\0');
	return rows;
}

int popup_inner_w(const struct tui *t)
{
	return t->w - 2 - 3;
}

int popup_inner_h(const struct tui *t)
{
	return t->h - 2 - 2;
}

/* The page's window for the screen as it is now: as tall as its lines
 * need, up to the screen less a row above and below; total gets the rows
 * the lines take at this width. */
static WINDOW *page_window(struct tui *t, char *const *lines, int n,
    int *h, int *w, int *inner, int *total)
{
	WINDOW *win;

	*h = t->h - 2;
	*w = t->w - 2;
	*inner = popup_inner_w(t);
	*total = 0;
	for (int i = 0; i < n; i++)
		*total += rows_of(lines[i], *inner);
	if (*total + 2 < *h)
		*h = *total + 2 < 5 ? 5 : *total + 2;
	win = newwin(*h, *w, (t->h - *h) / 2, 1);
	keypad(win, TRUE);
	return win;
}

void popup_lines(struct tui *t, const char *title, char *const *lines,
    const bool *error, int n)
{
	int h, w, inner, total, top = 0;
	bool resized = false;
	WINDOW *win;
	static char shown_title[TUI_PROMPT_MAX * 9];

	if (t->too_small || n == 0)
		return;
	win = page_window(t, lines, n, &h, &w, &inner, &total);
	/* The title may be what was typed: shown by the rule. */
	tui_shown(t, title, shown_title, sizeof shown_title);
	for (;;) {
		int y = 1, row = 0, skip = top;
		wint_t ch;
		int kind;
		char name[32], cut_title[TUI_PROMPT_MAX * 9];

		werase(win);
		tui_box(t, win);
		mvwprintw(win, 0, 2, " %s ", tui_cut(shown_title, w - 8, cut_title,
		    sizeof cut_title));
		for (int i = 0; i < n && y < h - 1; i++) {
			const char *p = lines[i];
			int parts = rows_of(p, inner), hang = hang_of(p, inner);
			for (int k = 0; k < parts && y < h - 1; k++, row++) {
				int cut = tui_wrap(p, k == 0 ? inner : inner - hang);
				if (skip > 0) {
					skip--;
				} else {
					bool bad = error != NULL && error[i];
					if (bad && t->colour)
						wattron(win, COLOR_PAIR(COL_TROUBLE));
					mvwprintw(win, y++, 1 + (k > 0 ? hang : 0), "%s%.*s",
					    bad && k == 0 ? "!" : " ", cut, p);
					if (bad && t->colour)
						wattroff(win, COLOR_PAIR(COL_TROUBLE));
				}
				p += cut;
				while (*p == ' ')
					p++;
			}
		}
		mvwprintw(win, h - 1, 2, " %s Esc closes ", total > h - 2 ?
		    "Up/Down/PgUp/PgDn scroll," : "");
		wmove(win, 1, 2);
		wnoutrefresh(win);
		doupdate();
		kind = tui_get_key(t, win, &ch);
		if (kind == ERR) {
			if (t->quit)
				break;
			continue;
		}
		tui_key_name(kind == KEY_CODE_YES, ch, name, sizeof name);
		if (strcmp(name, "Esc") == 0 || strcmp(name, "q") == 0 ||
		    strcmp(name, "Enter") == 0 || t->quit)
			break;
		if (strcmp(name, "Resize") == 0) {
			/* The hangar below laid out again, and the page over it at
			 * the new size, scrolled where it was. */
			delwin(win);
			win = NULL;
			resized = true;
			hangar_layout(t);
			if (!tui_wait_for_room(t, "(the page waits: make the window "
			    "larger)"))
				break;
			tui_draw_below(t);
			win = page_window(t, lines, n, &h, &w, &inner, &total);
			if (top > total - (h - 2))
				top = total - (h - 2) > 0 ? total - (h - 2) : 0;
			continue;
		}
		if (strcmp(name, "Down") == 0 || strcmp(name, "j") == 0)
			top++;
		else if (strcmp(name, "Up") == 0 || strcmp(name, "k") == 0)
			top--;
		else if (strcmp(name, "PgDn") == 0 || strcmp(name, "Space") == 0)
			top += h - 3;
		else if (strcmp(name, "PgUp") == 0)
			top -= h - 3;
		else if (strcmp(name, "Home") == 0)
			top = 0;
		else if (strcmp(name, "End") == 0)
			top = total;
		if (top > total - (h - 2))
			top = total - (h - 2);
		if (top < 0)
			top = 0;
	}
	if (win != NULL)
		delwin(win);
	/* What is below (the flight, the designer) lays itself out too. */
	if (resized)
		ungetch(KEY_RESIZE);
	t->dirty = true;
	touchwin(stdscr);
	wnoutrefresh(stdscr);
}

/* --- The command line ---------------------------------------------------- */

struct completion {
	char words[64][64];
	int n;
};

static void add_word(void *user, const char *word)
{
	struct completion *c = user;

	if (c->n < 64)
		snprintf(c->words[c->n++], sizeof c->words[0], "%s", word);
}

/* Tab: the word being typed completed as far as the choices agree. */
static void complete(struct tui *t, char *text, size_t size, size_t *len)
{
	static struct completion c;
	char *start = strrchr(text, ' ');
	char before[TUI_PROMPT_MAX], prefix[TUI_PROMPT_MAX];
	size_t common;

	start = start != NULL ? start + 1 : text;
	snprintf(before, sizeof before, "%.*s", (int)(start - text), text);
	snprintf(prefix, sizeof prefix, "%s", start);
	c.n = 0;
	cmd_complete(t->s, before, prefix, add_word, &c);
	if (c.n == 0)
		return;
	common = strlen(c.words[0]);
	for (int i = 1; i < c.n; i++) {
		size_t k = 0;
		while (k < common && c.words[i][k] == c.words[0][k])
			k++;
		common = k;
	}
	if (common > strlen(prefix) && (size_t)(start - text) + common + 2 <
	    size) {
		memcpy(start, c.words[0], common);
		start[common] = '\0';
		if (c.n == 1)
			strcat(start, " ");
		*len = strlen(text);
	}
}

/* Where the tail of text (len bytes) that fills at most cols columns
 * starts, at a whole character: found from the end, so drawing the line
 * costs its width, not its length. */
static size_t tail_from(const char *text, size_t len, int cols)
{
	size_t i = len;
	int used = 0;

	while (i > 0) {
		size_t j = i - 1;
		mbstate_t st;
		wchar_t wc;
		int w = 1;
		while (j > 0 && ((unsigned char)text[j] & 0xC0) == 0x80 && i - j < 4)
			j--;
		memset(&st, 0, sizeof st);
		if (mbrtowc(&wc, text + j, i - j, &st) != i - j)
			j = i - 1;         /* a stray byte takes a cell */
		else if ((w = wcwidth(wc)) < 0)
			w = 1;
		if (used + w > cols)
			break;
		used += w;
		i = j;
	}
	return i;
}

/* The command line as typed, its end in view, shown by the rule for text
 * from outside (a pasted U+202E as <U+202E>); when characters past the
 * limit were refused, the status rows above say so. */
static void draw_prompt(struct tui *t, const char *text, size_t len,
    size_t refused)
{
	/* Each byte typed shows as at most 9 ("<U+0085>" for two, "<0xFF>" for
	 * one), and a character shown is never narrower than as typed: the
	 * tail as typed, shown, holds the tail to show. */
	static char shown[TUI_PROMPT_MAX * 9];
	size_t n;

	tui_shown(t, text + tail_from(text, len, t->w - 6), shown, sizeof shown);
	n = strlen(shown);
	werase(t->line);
	mvwprintw(t->line, 0, 0, "rbt> %s", shown + tail_from(shown, n,
	    t->w - 6));
	if (refused > 0) {
		werase(t->status);
		if (t->colour)
			wattron(t->status, COLOR_PAIR(COL_TROUBLE));
		mvwprintw(t->status, 0, 0, "! the line is at most %d bytes: "
		    "%zu more refused", CMD_LINE_MAX, refused);
		mvwaddstr(t->status, 1, 0, "  Backspace or Ctrl-U to edit it, Esc to "
		    "drop it");
		if (t->colour)
			wattroff(t->status, COLOR_PAIR(COL_TROUBLE));
		wnoutrefresh(t->status);
	}
	wnoutrefresh(t->line);
}

bool prompt_read(struct tui *t, const char *start, char *out, size_t size)
{
	char text[TUI_PROMPT_MAX];
	size_t len, refused = 0;
	/* Whether the last key came with more behind it (a paste): the line
	 * is drawn once they are all in, not once a key. */
	bool more = false;
	bool ok = false;

	snprintf(text, sizeof text, "%s", start);
	len = strlen(text);
	curs_set(1);
	for (;;) {
		wint_t ch;
		int kind;
		char name[32];

		if (!more) {
			draw_prompt(t, text, len, refused);
			doupdate();
		}
		wtimeout(t->line, more ? 0 : TUI_KEY_WAIT_MS);
		kind = tui_get_key(t, t->line, &ch);
		if (kind == ERR) {
			if (t->quit)
				break;
			more = false;
			continue;
		}
		more = true;
		tui_key_name(kind == KEY_CODE_YES, ch, name, sizeof name);
		if (strcmp(name, "Resize") == 0) {
			/* The hangar laid out again, and the line goes on with what
			 * was typed; a screen too small puts it away. */
			hangar_layout(t);
			if (t->too_small)
				break;
			hangar_draw(t);
			more = false;
			continue;
		}
		if (strcmp(name, "Esc") == 0)
			break;
		if (strcmp(name, "Enter") == 0) {
			if (refused > 0) {
				/* A cut line would run a command not asked for. */
				char why[160];
				snprintf(why, sizeof why, "Nothing was run: the line is at "
				    "most %d bytes, and %zu more were refused.",
				    CMD_LINE_MAX, refused);
				tui_say_error(t, why);
				break;
			}
			ok = true;
			break;
		}
		if (strcmp(name, "Backspace") == 0) {
			/* Back over one whole UTF-8 character. */
			while (len > 0 && ((unsigned char)text[len - 1] & 0xC0) == 0x80)
				len--;
			if (len > 0)
				len--;
			text[len] = '\0';
			if (refused > 0) {
				refused = 0;
				hangar_draw(t);     /* the status rows as they were */
			}
		} else if (strcmp(name, "Tab") == 0) {
			complete(t, text, sizeof text, &len);
		} else if (strcmp(name, "Ctrl-U") == 0) {
			len = 0;
			text[0] = '\0';
			if (refused > 0) {
				refused = 0;
				hangar_draw(t);
			}
		} else if (kind != KEY_CODE_YES && ch >= 32 && ch != 127) {
			char mb[8];
			mbstate_t st;
			size_t k;
			memset(&st, 0, sizeof st);
			k = wcrtomb(mb, (wchar_t)ch, &st);
			if (k == (size_t)-1)
				continue;
			if (len + k > CMD_LINE_MAX) {
				refused++;      /* said, once the keys waiting are in */
				continue;
			}
			memcpy(text + len, mb, k);
			len += k;
			text[len] = '\0';
		}
	}
	wtimeout(t->line, TUI_KEY_WAIT_MS);
	if (ok)
		snprintf(out, size, "%s", text);
	return ok;
}
