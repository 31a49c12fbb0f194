/*
 * The flight, full-screen: the REMOVE BEFORE TAKEOFF tag with the
 * preflight warnings, pulled a notch at a time; then the flight display in
 * real time (the same simulation as the text mode's `wait`, at its fixed
 * step, as many steps as the clock and the warp say), with text gauges,
 * the path seen from the side, what happened, and the controls as
 * commands; then the debrief as a page: how it ended, the flight's plots,
 * and the mission's requirements.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "../game/command.h"
#include "../game/flightrun.h"
#include "../game/report.h"
#include "../mission/mission.h"
#include "../mission/require.h"
#include "../render/grid.h"
#include "../render/plot.h"
#include "tui_int.h"

#define DEG (M_PI / 180.0)
#define TAG_NOTCHES 5
#define LOG_LINES 64
#define GAUGES_W 40
/* The most a frame flies, however late it is: a stalled terminal must not
 * make the airplane jump minutes. */
#define FRAME_MAX_S 0.5

struct flight_ui {
	struct tui *t;
	WINDOW *win;
	char log[LOG_LINES][320];
	int n_log;
	int out_seen;         /* of the hangar's output lines, those logged */
	char value[32];       /* a control's next value, as a command's word */
	/* The mission's requirements judged when the tag came off. */
	struct req_result judged[MISSION_REQUIREMENTS_MAX];
};

static double now_s(void)
{
	struct timespec ts;

	clock_gettime(CLOCK_MONOTONIC, &ts);
	return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

/* Keeps text as the newest line of what happened, cut (when it is longer
 * than a line holds) between two characters. */
static void log_line(struct flight_ui *f, const char *text)
{
	size_t len = strlen(text);

	if (f->n_log == LOG_LINES) {
		memmove(f->log[0], f->log[1], sizeof f->log[0] * (LOG_LINES - 1));
		f->n_log--;
	}
	if (len >= sizeof f->log[0]) {
		len = sizeof f->log[0] - 1;
		while (len > 0 && ((unsigned char)text[len] & 0xC0) == 0x80)
			len--;
	}
	memcpy(f->log[f->n_log], text, len);
	f->log[f->n_log++][len] = '\0';
}

/* What the commands and T.B.D. said since last time, into the log. */
static void log_output(struct flight_ui *f)
{
	struct tui *t = f->t;

	if (f->out_seen > t->n_out)
		f->out_seen = 0;        /* a command started a new answer */
	for (; f->out_seen < t->n_out; f->out_seen++) {
		char line[sizeof f->log[0] + 8];
		snprintf(line, sizeof line, "%s%s", t->out_error[f->out_seen] ?
		    "! " : "", t->out[f->out_seen]);
		log_line(f, line);
	}
}

/* A flight event, as the text mode says it; the session hears it too (a
 * tutorial waits for lift-off). */
static void on_flight_event(void *user, enum session_event_kind kind,
    double t_s, const char *text)
{
	struct flight_ui *f = user;
	char line[300], shown[sizeof line * 9];

	/* Shown as every line said is: the sentence may quote a part. */
	snprintf(line, sizeof line, "At %.1f s: %s.", t_s, text);
	log_line(f, tui_shown(f->t, line, shown, sizeof shown));
	session_emit(f->t->s, kind, t_s, text);
}

static void draw_flight(struct flight_ui *f, const struct flight_run *r);

/* Under a page opened in the flight (`i`, a ':' command's answer): the
 * flight display as it stands. */
static void flight_below(struct tui *t, void *user)
{
	struct flight_ui *f = user;
	const struct flight_run *r = session_flight(t->s);

	if (r != NULL && !t->too_small)
		draw_flight(f, r);
}

/* The next value of a control, for the key table's placeholders. */
static const char *control_value(void *user, char which, int step)
{
	struct flight_ui *f = user;
	const struct flight_run *r = session_flight(f->t->s);
	const struct flight_controls *c;
	double v;

	if (r == NULL)
		return NULL;
	c = &r->sim.controls;
	switch (which) {
	case 'T':
		v = fmin(fmax(round(c->throttle * 10.0) * 10.0 + 10.0 * step, 0.0),
		    100.0);
		break;
	case 'P':
		v = fmin(fmax(round(c->pitch_target_rad / DEG) + step, -10.0), 25.0);
		break;
	case 'B':
		v = fmin(fmax(round(c->bank_target_rad / DEG / 5.0) * 5.0 + 5.0 *
		    step, -60.0), 60.0);
		break;
	case 'R': {
		/* From the rudder as the helper's feet hold it, if they do: a
		 * press to the right is more right rudder than they give, and
		 * takes the pedals (0 would give them back). */
		bool helper = c->rudder == 0.0 && c->rudder_helper;
		v = fmin(fmax(round((helper ? r->sim.s.rudder : c->rudder) * 10.0) *
		    10.0 + 10.0 * step, -100.0), 100.0);
		if (helper && v == 0.0)
			v = 10.0 * step;
		break;
	}
	case 'F':
		v = fmin(fmax(round(c->flap_setting * 4.0) * 25.0 + 25.0 * step, 0.0),
		    100.0);
		break;
	case 'G':
		snprintf(f->value, sizeof f->value, "%s", c->gear_down ? "up" :
		    "down");
		return f->value;
	case 'L':
		v = fmax(round((r->sim.s.altitude_m - r->sim.field_elevation_m) /
		    100.0) * 100.0 + 300.0, 300.0);
		break;
	case 'W':
		v = fmin(fmax(step > 0 ? r->warp * 2.0 : r->warp / 2.0, 1.0), 100.0);
		break;
	default:
		return NULL;
	}
	snprintf(f->value, sizeof f->value, "%g", v);
	return f->value;
}

/* --- The tag ------------------------------------------------------------- */

static void draw_tag(struct flight_ui *f, int notch)
{
	struct tui *t = f->t;
	int x = t->w / 2 - 12, y = 2 + notch * 2;
	attr_t red = A_BOLD | A_REVERSE | (t->colour ? COLOR_PAIR(COL_TROUBLE) :
	    0);

	if (t->too_small) {
		tui_draw_too_small(t, f->win, "(the tag waits: make the window larger)");
		doupdate();
		return;
	}
	werase(f->win);
	tui_box(t, f->win);
	mvwprintw(f->win, 0, 2, " Before the flight: the tag ");
	/* The pin the tag hangs from, and the tag, lower each notch. */
	for (int k = 1; k < y; k++)
		mvwaddch(f->win, k, x + 12, '|');
	wattron(f->win, red);
	mvwprintw(f->win, y, x, "                        ");
	mvwprintw(f->win, y + 1, x, "  REMOVE BEFORE TAKEOFF ");
	mvwprintw(f->win, y + 2, x, "                        ");
	wattroff(f->win, red);
	mvwprintw(f->win, y + 3, x, "  pulled %d of %d notches", notch,
	    TAG_NOTCHES);
	/* The preflight warnings, read before the pull, not after the crash. */
	for (int i = 0, row = t->h - 4 - t->n_out; i < t->n_out; i++, row++)
		if (row > y + 4)
			mvwaddnstr(f->win, row, 2, t->out[i], tui_fit(t->out[i],
			    t->w - 4));
	mvwprintw(f->win, t->h - 2, 2, " Down pulls the tag a notch (%d take it "
	    "off)  Esc back  ? keys ", TAG_NOTCHES);
	wmove(f->win, y + 1, x + 2);
	wnoutrefresh(f->win);
	doupdate();
}

/* The tag until it is off (true) or the player goes back. */
static bool pull_tag(struct flight_ui *f)
{
	struct tui *t = f->t;
	int notch = 0;

	tui_run_command(t, "fly --check");
	while (!t->quit) {
		const struct key_binding *b;
		wint_t ch;
		int kind;
		char name[32];

		draw_tag(f, notch);
		kind = tui_get_key(t, f->win, &ch);
		if (kind == ERR)
			continue;
		if (kind == KEY_CODE_YES && ch == KEY_MOUSE) {
			/* With --mouse, a click on the tag or below it pulls it a
			 * notch, as a drag down would. */
			MEVENT ev;
			if (getmouse(&ev) == OK && ev.y >= 2 + notch * 2 &&
			    ++notch >= TAG_NOTCHES)
				return true;
			continue;
		}
		tui_key_name(kind == KEY_CODE_YES, ch, name, sizeof name);
		if (strcmp(name, "Resize") == 0) {
			/* Laid out again, the notches pulled still pulled. */
			f->win = tui_full_window(t, f->win, 1000 / t->fps);
			continue;
		}
		if ((b = key_find(AREA_TAG, name)) == NULL)
			continue;
		if (b->action == ACT_PULL && ++notch >= TAG_NOTCHES)
			return true;
		if (b->action == ACT_HELP) {
			tui_show_keys(t, AREA_TAG);
			touchwin(f->win);
		}
		if (b->action == ACT_CLOSE)
			return false;
	}
	return false;
}

/* --- The display ---------------------------------------------------------- */

/* A bar of width cells filled to fraction (0..1). */
static void bar(char *buf, int width, double fraction)
{
	int fill = (int)lround(fmin(fmax(fraction, 0.0), 1.0) * width);

	for (int i = 0; i < width; i++)
		buf[i] = i < fill ? '=' : '-';
	buf[width] = '\0';
}

/* The slip ball in its tube, "(---|o|---)": a cell for each 0.02 g of
 * side force, between the lane lines when centred. */
static void ball(char *buf, double slip_ball)
{
	int at = 5 + (int)lround(fmin(fmax(slip_ball / 0.02, -4.0), 4.0));

	memcpy(buf, "(---| |---)", 12);
	buf[at] = 'o';
}

/* A row of the gauges: its label, then text in the columns left. */
static void gauge_row(struct flight_ui *f, int y, const char *label,
    const char *text)
{
	mvwprintw(f->win, y, 2, "%-9s ", label);
	tui_cell(f->t, f->win, y, 12, GAUGES_W - 13, text);
}

static void gauge(struct flight_ui *f, int y, const char *label,
    double si, enum qty q, const char *more)
{
	char v[48], text[128];

	report_format_cell(f->t->s, si, q, v, sizeof v);
	snprintf(text, sizeof text, "%-11s %s", v, more);
	gauge_row(f, y, label, text);
}

static void draw_gauges(struct flight_ui *f, const struct flight_run *r)
{
	const struct flight_state *s = &r->sim.s;
	const struct flight_controls *c = &r->sim.controls;
	enum flap_kind kind = r->sim.def.lattice.flap_kind;
	double height = s->altitude_m - r->sim.field_elevation_m;
	double alpha_stall = 16.0 * DEG;
	char b[32], more[64];
	int y = 2;

	gauge(f, y++, "airspeed", s->airspeed_mps, Q_SPEED, "");
	gauge(f, y++, "height", height, Q_ALTITUDE, s->on_ground ?
	    "on the ground" : "");
	gauge(f, y++, "climbing", s->airspeed_mps * sin(s->gamma_rad), Q_CLIMB,
	    "");
	if (c->pitch_autopilot)
		snprintf(more, sizeof more, "holds %.0f", c->pitch_target_rad / DEG);
	else
		snprintf(more, sizeof more, "free");
	gauge(f, y++, "pitch", s->theta_rad, Q_ANGLE, more);
	if (c->bank_autopilot)
		snprintf(more, sizeof more, "holds %.0f %s",
		    c->bank_target_rad / DEG, s->phi_rad > 0.02 ? "R down" :
		    s->phi_rad < -0.02 ? "L down" : "");
	else
		snprintf(more, sizeof more, "free %s", s->phi_rad > 0.02 ?
		    "R down" : s->phi_rad < -0.02 ? "L down" : "");
	gauge(f, y++, "bank", s->phi_rad, Q_ANGLE, more);
	/* The angle of attack against the stall, in words as well. */
	bar(b, 5, s->alpha_rad / alpha_stall);
	snprintf(more, sizeof more, "[%s]%s", b, s->stalled ? " STALLED" :
	    s->stall_warning ? " STALL!" : "");
	if ((s->stalled || s->stall_warning) && f->t->colour)
		wattron(f->win, COLOR_PAIR(COL_TROUBLE) | A_BOLD);
	gauge(f, y++, "attack", s->alpha_rad, Q_ANGLE, more);
	if ((s->stalled || s->stall_warning) && f->t->colour)
		wattroff(f->win, COLOR_PAIR(COL_TROUBLE) | A_BOLD);
	ball(b, s->slip_ball);
	/* Whose feet, and the rudder rounded, plus zero: a rudder a hair
	 * left of centre reads 0, not -0. */
	if (!c->rudder_helper)
		snprintf(more, sizeof more, "%s feet off", b);
	else
		snprintf(more, sizeof more, "%s %s %.0f %%", b, c->rudder == 0.0 ?
		    "helper" : "rudder", round(100.0 * s->rudder) + 0.0);
	gauge_row(f, y++, "slip", more);
	bar(b, 10, c->throttle);
	snprintf(more, sizeof more, "%3.0f %%       [%s]", 100.0 * c->throttle, b);
	gauge_row(f, y++, "throttle", more);
	/* The lever, and the flaps as they stand while they run to it. */
	if (c->flap_setting != s->flap_setting)
		snprintf(more, sizeof more, "%.0f->%.0f",
		    lift_flap_deflection_rad(kind, s->flap_setting) * 180.0 / M_PI,
		    lift_flap_deflection_rad(kind, c->flap_setting) * 180.0 / M_PI);
	else
		snprintf(more, sizeof more, "%.0f",
		    lift_flap_deflection_rad(kind, s->flap_setting) * 180.0 / M_PI);
	{
		char flaps[96];
		snprintf(flaps, sizeof flaps, "%3.0f %% %s deg, gear %s",
		    100.0 * c->flap_setting, more, c->gear_down ? "down" : "up");
		gauge_row(f, y++, "flaps", flaps);
	}
	gauge(f, y++, "fuel", s->fuel_kg, Q_MASS, "");
	snprintf(more, sizeof more, "%.2f g", s->load_factor);
	gauge_row(f, y++, "load", more);
	/* From the runway's heading, signed, as `instruments` says it: one
	 * number in both faces, never 0 here and 360 there. */
	gauge(f, y++, "heading", s->psi_rad, Q_ANGLE, "off the runway");
	gauge(f, y++, "distance", s->x_m, Q_DISTANCE, "");
	gauge_row(f, y++, "helper", r->helper ? "flying: climb or level" :
	    !c->pitch_autopilot && !c->bank_autopilot ? "off: hands off" :
	    !c->pitch_autopilot ? "off: bank held" : !c->bank_autopilot ?
	    "off: pitch held" : "off: pitch, bank held");
}

/* The attitude: the horizon across a box, a row for every 5 degrees of
 * pitch and tilted with the bank (cells are twice as tall as wide), the
 * ground dotted below it, the airplane's wings fixed in the middle. */
static void draw_attitude(struct flight_ui *f, const struct flight_state *s,
    int y0, int x0, int rows, int cols)
{
	double slope = tan(fmax(fmin(s->phi_rad, 1.4), -1.4)) / 2.0;
	double offset = s->theta_rad / (5.0 * DEG);
	int mid_y = rows / 2, mid_x = cols / 2;

	/* Rounded first, so a wing a hair low reads "0", not "-0". */
	mvwprintw(f->win, y0, x0, "attitude: pitch %.0f, bank %.0f deg",
	    round(s->theta_rad / DEG) + 0.0, round(s->phi_rad / DEG) + 0.0);
	for (int y = 0; y < rows; y++)
		for (int x = 0; x < cols; x++) {
			/* Banked right, the world turns the other way as seen from
			 * the cockpit: the horizon rises on the right. Nose up, it
			 * sinks. */
			double horizon = mid_y + offset - (x - mid_x) * slope;
			char c = y > horizon + 0.5 ? '.' : fabs(y - horizon) <= 0.5 ?
			    '-' : ' ';
			mvwaddch(f->win, y0 + 1 + y, x0 + x, (chtype)c);
		}
	mvwaddstr(f->win, y0 + 1 + mid_y, x0 + mid_x - 4, "---o---");
}

/* The mission's requirements as they stand: by analysis when the tag came
 * off, and the takeoff roll as flown once it has lifted off. */
static void draw_checklist(struct flight_ui *f, const struct flight_run *r,
    int y, int width)
{
	const struct mission *m = session_mission(f->t->s);
	char line[MISSION_REQUIREMENTS_MAX * (TUI_SHOWN_NAME_SIZE + 32)] = "";
	int met = 0;

	if (m == NULL)
		return;
	for (int i = 0; i < m->n_requirements; i++) {
		const struct requirement *q = &m->requirements[i];
		bool ok = f->judged[i].met;
		char id[TUI_SHOWN_NAME_SIZE];
		if (q->figure == REQ_TAKEOFF_ROLL && r->liftoff_seen)
			ok = mission_meets(q, r->liftoff_x_m);
		met += ok;
		snprintf(line + strlen(line), sizeof line - strlen(line), "%s%s %s",
		    i ? ", " : "", tui_shown(f->t, q->id, id, sizeof id), ok ? "met" :
		    "NOT MET");
		if (q->figure == REQ_TAKEOFF_ROLL && r->liftoff_seen)
			snprintf(line + strlen(line), sizeof line - strlen(line),
			    " (flown %.0f m)", r->liftoff_x_m);
	}
	{
		char all[sizeof line + 32];
		snprintf(all, sizeof all, "Mission %d of %d: %s", met,
		    m->n_requirements, line);
		tui_cell(f->t, f->win, y, 2, width, all);
	}
}

/* The path seen from the side, scrolling with the flight. */
static void draw_path(struct flight_ui *f, const struct flight_run *r,
    int y0, int x0, int rows, int cols)
{
	static struct plot p;
	static char x_label[32], y_label[32];
	struct grid *g = grid_create(cols, rows);
	char *row = malloc((size_t)cols + 1);
	int n = r->n_samples, from = n > PLOT_POINTS_MAX ? n - PLOT_POINTS_MAX : 0;
	/* In the player's units, as the gauges beside it are. */
	const char *x_unit, *y_unit;
	double fx = report_factor_in(f->t->s, Q_LENGTH, &x_unit);
	double fy = report_factor_in(f->t->s, Q_ALTITUDE, &y_unit);

	memset(&p, 0, sizeof p);
	p.x_mark = NAN;
	snprintf(x_label, sizeof x_label, "distance (%s)", x_unit);
	snprintf(y_label, sizeof y_label, "height (%s)", y_unit);
	p.x_label = x_label;
	p.y_label = y_label;
	p.x_span_min = 100.0 * fx;  /* the runway's first metres at a sane scale */
	p.y_span_min = 10.0 * fy;
	p.n_series = 1;
	p.series[0].name = "path";
	p.series[0].mark = '*';
	for (int i = from; i < n; i++) {
		p.series[0].x[p.series[0].n] = r->x_m[i] * fx;
		p.series[0].y[p.series[0].n++] = r->height_m[i] * fy;
	}
	mvwprintw(f->win, y0, x0, "the path from the side");
	if (p.series[0].n >= 2 && row != NULL) {
		render_plot(g, &p);
		for (int y = 0; y < rows; y++)
			mvwaddnstr(f->win, y0 + 1 + y, x0, grid_row(g, y, row), cols);
	}
	free(row);
	grid_free(g);
}

/* Rows a log line takes wrapped at words to width, the rows after the
 * first indented by 2. */
static int log_rows_of(const char *p, int width)
{
	int rows = 0;

	do {
		p += tui_wrap(p, rows == 0 ? width : width - 2);
		while (*p == ' ')
			p++;
		rows++;
	} while (*p != '\0');
	return rows;
}

/* The newest lines of what happened, wrapped at words (never cut), in the
 * rows from top; returns the row the newest starts on. */
static int draw_log(struct flight_ui *f, int top, int rows, int width)
{
	int first = f->n_log, used = 0, y = top, newest = top;

	while (first > 0 && used + log_rows_of(f->log[first - 1], width) <= rows)
		used += log_rows_of(f->log[--first], width);
	if (first == f->n_log && f->n_log > 0)
		first = f->n_log - 1;     /* one too long: its start, at least */
	for (int i = first; i < f->n_log; i++) {
		const char *p = f->log[i];
		newest = y;
		for (int k = 0; *p != '\0' && y < top + rows; k++) {
			int cut = tui_wrap(p, k == 0 ? width : width - 2);
			mvwaddnstr(f->win, y++, k == 0 ? 2 : 4, p, cut);
			p += cut;
			while (*p == ' ')
				p++;
		}
	}
	return newest;
}

static void draw_flight(struct flight_ui *f, const struct flight_run *r)
{
	struct tui *t = f->t;
	const struct mission *m = session_mission(t->s);
	int log_rows = 3, log_top = t->h - 3 - log_rows, newest;
	char state[64], bar_text[512] = "", reason[256];
	size_t n;
	const struct key_binding *k = key_bindings(&n);

	werase(f->win);
	tui_box(t, f->win);
	if (r->sim.s.end != FLIGHT_RUNNING)
		snprintf(state, sizeof state, "ENDED");
	else
		snprintf(state, sizeof state, "%s", r->paused ? "PAUSED" :
		    "flying");
	{
		/* The design's name cut to the room the rest of the title
		 * leaves. */
		char rest[96], name[TUI_SHOWN_NAME_SIZE], title[sizeof name + 16];
		snprintf(rest, sizeof rest, "  %.1f s  warp %gx  %s ", r->sim.s.t_s,
		    r->warp, state);
		snprintf(title, sizeof title, " Flight: %s", tui_shown(t,
		    r->design.name, name, sizeof name));
		mvwaddstr(f->win, 0, 2 + tui_cell(t, f->win, 0, 2, t->w - 4 -
		    (int)strlen(rest), title), rest);
	}
	draw_gauges(f, r);
	{
		int cols = t->w - GAUGES_W - 4, att_rows = 5;
		draw_attitude(f, &r->sim.s, 1, GAUGES_W + 2, att_rows, cols);
		draw_path(f, r, 2 + att_rows, GAUGES_W + 2, log_top - 4 - att_rows,
		    cols);
	}
	if (m != NULL)
		draw_checklist(f, r, log_top - 1, t->w - 4);
	if (r->sim.s.end != FLIGHT_RUNNING) {
		flightrun_ending(r, reason, sizeof reason);
		if (t->colour)
			wattron(f->win, A_BOLD);
		{
			char ended[sizeof reason + 48];
			snprintf(ended, sizeof ended, "Ended: %s (Esc: the debrief)",
			    reason);
			/* Esc is in the key bar too: left out where it does not fit;
			 * and a reason too long for the row is the log's last line,
			 * wrapped whole there. */
			if (tui_width(ended) > t->w - 4)
				snprintf(ended, sizeof ended, "Ended: %s", reason);
			if (tui_width(ended) > t->w - 4)
				snprintf(ended, sizeof ended, "Ended: why is the last line "
				    "below (Esc: the debrief)");
			tui_cell(t, f->win, log_top - 1, 2, t->w - 4, ended);
		}
		if (t->colour)
			wattroff(f->win, A_BOLD);
	}
	newest = draw_log(f, log_top, log_rows, t->w - 4);
	/* The help row holds the keys that fit whole; '?' lists them all. */
	for (size_t i = 0; i < n; i++) {
		char item[96];
		if (k[i].area != AREA_FLIGHT || k[i].bar == NULL)
			continue;
		snprintf(item, sizeof item, "%s%s %s", bar_text[0] ? "  " : " ",
		    k[i].key, k[i].bar);
		/* Keys and their notes are ASCII: bytes are columns. */
		if (strlen(bar_text) + strlen(item) <= (size_t)(t->w - 2) &&
		    strlen(bar_text) + strlen(item) < sizeof bar_text)
			strcat(bar_text, item);
	}
	tui_cell(t, f->win, t->h - 2, 1, t->w - 2, bar_text);
	/* The cursor on the newest line of what happened. */
	wmove(f->win, newest, 2);
	wnoutrefresh(f->win);
	doupdate();
}

/* Flies as much as the clock says since last time, times the warp. */
static void fly_on(struct flight_ui *f, struct flight_run *r, double *last)
{
	double now = now_s(), dt = fmin(now - *last, FRAME_MAX_S);

	*last = now;
	if (r->paused || r->sim.s.end != FLIGHT_RUNNING || dt <= 0.0)
		return;
	flightrun_advance(r, dt * r->warp, UNTIL_TIME, 0.0, on_flight_event, f);
}

/* The mission decided in flight: said once, and the flight held there,
 * so the player reads it (Space flies on, Esc gives the debrief). */
static void mission_verdict(struct flight_ui *f, struct flight_run *r)
{
	char why[200], line[300];
	enum flown_verdict k;

	while ((k = flightrun_next_verdict(r, session_mission(f->t->s), why,
	    sizeof why)) != FLOWN_UNDECIDED) {
		r->paused = r->sim.s.end == FLIGHT_RUNNING;
		snprintf(line, sizeof line, "Mission %s in flight: %s. Held: Space "
		    "flies on, Esc for the debrief.", k == FLOWN_MET ? "met" :
		    "FAILED", why);
		log_line(f, line);
	}
}

/* The debrief: how it ended, the plots, the mission; one page. */
static void debrief(struct flight_ui *f)
{
	struct tui *t = f->t;
	static char lines[6][TUI_PROMPT_MAX];
	int n = 0, w = popup_inner_w(t) - 1, h = 12;

	snprintf(lines[n++], sizeof lines[0], "debrief");
	snprintf(lines[n++], sizeof lines[0], "plot altitude --width %d "
	    "--height %d", w, h);
	snprintf(lines[n++], sizeof lines[0], "plot airspeed --width %d "
	    "--height %d", w, h);
	snprintf(lines[n++], sizeof lines[0], "plot alpha --width %d --height %d",
	    w, h);
	if (session_mission(t->s) != NULL)
		snprintf(lines[n++], sizeof lines[0], "mission requirements");
	tui_run_quietly(t, lines, n, "The debrief (Esc: back to the hangar, the "
	    "design as it was):");
	popup_lines(t, "Debrief", t->out, t->out_error, t->n_out);
}

void flight_screen(struct tui *t)
{
	static struct flight_ui f;
	struct flight_run *r;
	double last;
	bool leave = false;
	const char *repaint = getenv("RBT_BENCH_REPAINT");
	bool repaint_all = repaint != NULL && repaint[0] == '1';

	memset(&f, 0, sizeof f);
	f.t = t;
	if (session_design(t->s) == NULL) {
		tui_say(t, "No design to fly: ':' then 'open trainer'.");
		return;
	}
	f.win = newwin(t->h, t->w, 0, 0);
	keypad(f.win, TRUE);
	wtimeout(f.win, 1000 / t->fps);
	if (!pull_tag(&f)) {
		delwin(f.win);
		t->dirty = true;
		return;
	}
	{
		static char fly[1][TUI_PROMPT_MAX] = { "fly" };
		tui_run_quietly(t, fly, 1, NULL);
	}
	if ((r = session_flight(t->s)) == NULL ||
	    r->sim.s.end != FLIGHT_RUNNING) {
		delwin(f.win);
		t->dirty = true;
		return;
	}
	f.out_seen = 0;
	log_output(&f);
	if (session_mission(t->s) != NULL)
		mission_judge(session_mission(t->s), session_design(t->s),
		    session_clmax(t->s, NULL), f.judged);
	t->draw_below = flight_below;
	t->below_user = &f;
	last = now_s();
	while (!leave && !t->quit) {
		const struct key_binding *b;
		wint_t ch;
		int kind;
		char name[32], line[TUI_PROMPT_MAX];

		fly_on(&f, r, &last);
		mission_verdict(&f, r);
		log_output(&f);
		/* For the benchmark's comparison only: the whole screen sent
		 * every frame, as a naive face would. */
		if (repaint_all)
			clearok(f.win, TRUE);
		if (t->too_small) {
			/* Held while the screen is too small to fly by. */
			if (!r->paused)
				log_line(&f, "Held while the screen was too small: Space "
				    "flies on.");
			r->paused = true;
			tui_draw_too_small(t, f.win, "(the flight is held: make the window "
			    "larger)");
			doupdate();
		} else {
			draw_flight(&f, r);
		}
		kind = tui_get_key(t, f.win, &ch);
		if (kind == ERR)
			continue;
		tui_key_name(kind == KEY_CODE_YES, ch, name, sizeof name);
		if (strcmp(name, "Resize") == 0) {
			f.win = tui_full_window(t, f.win, 1000 / t->fps);
			continue;
		}
		if ((b = key_find(AREA_FLIGHT, name)) == NULL)
			continue;
		if (b->action == ACT_END) {
			leave = true;
		} else if (b->action == ACT_HELP) {
			tui_show_keys(t, AREA_FLIGHT);
			last = now_s();     /* the page held the flight */
		} else if (b->action == ACT_PROMPT) {
			/* Any command, as in the hangar; time holds while it is
			 * typed, and the screen is the flight's again after. */
			if (prompt_read(t, "", line, sizeof line) && line[0] != '\0') {
				tui_run_command(t, line);
				f.out_seen = 0;
				log_output(&f);
			}
			f.win = tui_full_window(t, f.win, 1000 / t->fps);
			last = now_s();
			if (session_flight(t->s) != r)
				break;      /* the command ended it, or began another */
		} else if (key_command_line(b, &(struct key_context){
		    .control = control_value, .user = &f }, line, sizeof line)) {
			tui_run_command(t, line);
			f.out_seen = 0;
			log_output(&f);
		}
	}
	t->draw_below = NULL;
	delwin(f.win);
	if (!t->quit)
		debrief(&f);
	t->dirty = true;
}
