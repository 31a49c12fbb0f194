/*
 * The full-screen face: the terminal taken and given back on every way
 * out, and the loop that turns keys into commands (see tui.h).
 *
 * The terminal: newterm() rather than initscr(), so a terminal that cannot
 * hold a full-screen face sends the player to the text mode instead of
 * ending the program; endwin() on quit, at exit, on SIGTERM and SIGHUP
 * (every loop sees the signal and leaves; unsaved work is then kept, see
 * game/recovery.h), and on a crash, by a handler on a stack of its own (a
 * stack overflow has none left) that only gives the terminal back. Ctrl-C
 * is Esc to every loop until the hangar's asks about quitting. Drawing:
 * each pane into its own window, wnoutrefresh() each and one doupdate(),
 * so only what changed reaches the terminal, in one write a frame.
 */
#include "tui.h"

#include <langinfo.h>
#include <locale.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "../game/command.h"
#include "../game/recovery.h"
#include "../model/design.h"
#include "../model/sanitize.h"
#include "tui_int.h"

static SCREEN *screen;
static volatile sig_atomic_t got_signal;

/* Gives the terminal back: cursor shown, the alternate screen left. A
 * terminal without one (vt100, the Linux console) keeps the game's last
 * screen, and the shell's prompt would land in its key bar: it is cleared
 * first, the prompt then at its top. */
static void restore_terminal(void)
{
	if (screen != NULL && !isendwin()) {
		if (!tui_has_alternate_screen()) {
			erase();
			move(0, 0);
			refresh();
		}
		curs_set(1);
		endwin();
	}
}

static void on_leave_signal(int sig)
{
	got_signal = sig;
}

/* Whether the terminal has gone (the window closed, the SSH link
 * dropped): reading it then fails at once, with no signal to say so. */
static bool terminal_gone(void)
{
	struct pollfd p = { .fd = STDIN_FILENO, .events = POLLIN };

	return poll(&p, 1, 0) < 0 || (p.revents & (POLLHUP | POLLERR |
	    POLLNVAL)) != 0;
}

int tui_get_key(struct tui *t, WINDOW *w, wint_t *ch)
{
	int kind;

	/* Asked before reading too: a page's read waits for a key, and a
	 * signal just before it would wait with it. */
	if (got_signal == SIGINT) {
		/* Ctrl-C: Esc to whatever is open (a page, the flight, the
		 * designer), until the hangar's loop asks about quitting. */
		*ch = 27;
		return OK;
	}
	kind = got_signal != 0 ? ERR : wget_wch(w, ch);
	if (kind == ERR && got_signal == SIGINT) {
		*ch = 27;
		return OK;
	}
	if (kind == ERR && (got_signal != 0 || terminal_gone())) {
		/* A kill, a hang-up or a lost terminal: every loop leaves. */
		t->quit = true;
		t->gone = true;
	}
	return kind;
}

/* A crash: only the terminal given back, then the signal's own end.
 * Nothing is written from a crashing process: its memory may be what
 * went wrong. */
static void on_crash_signal(int sig)
{
	/* Only what is safe in a signal handler: the terminal's own reset
	 * strings, worked out at the start, and its saved modes. */
	tui_crash_reset();
	signal(sig, SIG_DFL);
	raise(sig);
}

/* The crash handler's own stack: a stack overflow leaves none to run it
 * on. Static, so it is there before anything can go wrong; 64 KiB, or
 * more where the system asks for more (with a sanitizer's handlers). */
#define CRASH_STACK_MIN (64 * 1024)
static char crash_stack_static[CRASH_STACK_MIN]
    __attribute__((aligned(16)));

static void give_crashes_a_stack(void)
{
	stack_t ss;
#ifdef _SC_SIGSTKSZ
	long want = sysconf(_SC_SIGSTKSZ);
#else
	long want = SIGSTKSZ;
#endif

	memset(&ss, 0, sizeof ss);
	ss.ss_sp = crash_stack_static;
	ss.ss_size = sizeof crash_stack_static;
	if (want > 0 && (size_t)want * 4 > ss.ss_size) {
		void *big = malloc((size_t)want * 4);
		if (big != NULL) {
			ss.ss_sp = big;       /* for the life of the process */
			ss.ss_size = (size_t)want * 4;
		}
	}
	sigaltstack(&ss, NULL);
}

static void catch_signals(void)
{
	struct sigaction sa;

	memset(&sa, 0, sizeof sa);
	sa.sa_handler = on_leave_signal;
	sigemptyset(&sa.sa_mask);
	sigaction(SIGINT, &sa, NULL);
	sigaction(SIGTERM, &sa, NULL);
	sigaction(SIGHUP, &sa, NULL);
	give_crashes_a_stack();
	sa.sa_handler = on_crash_signal;
	sa.sa_flags = SA_RESETHAND | SA_ONSTACK;
	sigaction(SIGSEGV, &sa, NULL);
	sigaction(SIGBUS, &sa, NULL);
	sigaction(SIGFPE, &sa, NULL);
	sigaction(SIGABRT, &sa, NULL);
}

/* Keys today's terminals send whatever TERM says: a vt100 entry has no
 * PgUp, yet the emulator behind it sends ESC [ 5 ~, which would read as
 * Esc and three keys. Only sequences the entry leaves free are added. */
static void define_missing_keys(void)
{
	static const struct { const char *seq; int code; } keys[] = {
		{ "\033[5~", KEY_PPAGE }, { "\033[6~", KEY_NPAGE },
		{ "\033[1~", KEY_HOME }, { "\033[4~", KEY_END },
		{ "\033[H", KEY_HOME }, { "\033[F", KEY_END },
		{ "\033[2~", KEY_IC }, { "\033[3~", KEY_DC },
		{ "\033[A", KEY_UP }, { "\033[B", KEY_DOWN },
		{ "\033[C", KEY_RIGHT }, { "\033[D", KEY_LEFT },
		{ "\033OA", KEY_UP }, { "\033OB", KEY_DOWN },
		{ "\033OC", KEY_RIGHT }, { "\033OD", KEY_LEFT },
		{ "\033[Z", KEY_BTAB },
	};

	for (size_t i = 0; i < sizeof keys / sizeof keys[0]; i++)
		if (key_defined(keys[i].seq) == 0)
			define_key(keys[i].seq, keys[i].code);
}

/* The terminal, if it can place the cursor; false leaves it untouched. */
static bool take_terminal(bool *utf8)
{
	const char *term = getenv("TERM");

	if (term == NULL || term[0] == '\0' || strcmp(term, "dumb") == 0 ||
	    !isatty(STDIN_FILENO) || !isatty(STDOUT_FILENO))
		return false;
	/* Only the character set: numbers are read and written the C way
	 * whatever the locale (a comma for a decimal point would break every
	 * command and file). */
	setlocale(LC_CTYPE, "");
	{
		const char *cs = nl_langinfo(CODESET);
		*utf8 = cs != NULL && strcmp(cs, "UTF-8") == 0;
	}
	if (getenv("ESCDELAY") == NULL)
		set_escdelay(50);
	tui_save_modes();
	if (!tui_terminal_known())
		return false;
	screen = newterm(NULL, stdout, stdin);
	if (screen == NULL)
		return false;
	if (!tui_can_place_cursor()) {
		endwin();
		delscreen(screen);
		screen = NULL;
		return false;
	}
	atexit(restore_terminal);
	tui_prepare_crash_reset();
	catch_signals();
	cbreak();
	noecho();
	nonl();
	keypad(stdscr, TRUE);
	define_missing_keys();
	curs_set(1);
	/* ncurses writes at every jump of the cursor until it has once been
	 * left and taken back (its "initial" state flushes each move for
	 * terminfo-level callers): left and taken back here, a frame goes
	 * out in one write, one SSH packet instead of five. */
	endwin();
	doupdate();
	return true;
}

static void start_colour(struct tui *t)
{
	const char *no = getenv("NO_COLOR");

	t->colour = has_colors() && (no == NULL || no[0] == '\0');
	if (!t->colour)
		return;
	start_color();
	use_default_colors();
	init_pair(COL_TROUBLE, COLOR_RED, -1);
	init_pair(COL_MARK, COLOR_YELLOW, -1);
	init_pair(COL_TITLE, COLOR_CYAN, -1);
}

/* --- What the session says ------------------------------------------------- */

static void forget_output(struct tui *t)
{
	for (int i = 0; i < t->n_out; i++)
		free(t->out[i]);
	t->n_out = 0;
}

static void on_line(void *user, enum session_line kind, const char *line)
{
	struct tui *t = user;
	size_t len = strlen(line);

	if (t->n_out == TUI_OUT_LINES)
		return;
	t->out[t->n_out] = malloc(len + 1);
	if (t->out[t->n_out] == NULL)
		return;
	memcpy(t->out[t->n_out], line, len + 1);
	t->out_error[t->n_out++] = kind == SESSION_LINE_ERROR;
}

static void on_event(void *user, const struct session_event *e)
{
	struct tui *t = user;

	if (e->kind == EVENT_DESIGN_CHANGED)
		t->dirty = true;
	if (session_bell(t->s) && (e->kind == EVENT_STALL_WARNING ||
	    e->kind == EVENT_STALLED || e->kind == EVENT_FLIGHT_OVER ||
	    e->kind == EVENT_OVERSPEED))
		beep();
}

/* --- Commands ----------------------------------------------------------- */

/* Commands whose answer is a page to read, not a line to glance at. */
static bool answer_is_a_page(const struct tui *t)
{
	return t->n_out > 2;
}

enum cmd_status tui_run_command(struct tui *t, const char *line)
{
	const struct design *d;
	enum cmd_status st;

	forget_output(t);
	snprintf(t->out_title, sizeof t->out_title, "%s", line);
	/* A plot is drawn to fit the page its answer opens in. */
	session_set_page_width(t->s, popup_inner_w(t));
	st = cmd_run_line(t->s, line);
	/* Ctrl-C while a command waited (a FIFO typed as a file) ended that
	 * wait, which the command has said: it is not also a quit. */
	if (got_signal == SIGINT)
		got_signal = 0;
	if (st == CMD_QUIT) {
		t->quit = true;
		return st;
	}
	d = session_design(t->s);
	if (d != NULL && t->part_sel >= d->n_parts)
		t->part_sel = d->n_parts > 0 ? d->n_parts - 1 : 0;
	hangar_refresh_figures(t);
	t->dirty = true;
	if (answer_is_a_page(t)) {
		tui_draw_below(t);
		popup_lines(t, t->out_title, t->out, t->out_error, t->n_out);
	}
	return st;
}

void tui_draw_below(struct tui *t)
{
	if (t->draw_below != NULL)
		t->draw_below(t, t->below_user);
	else
		hangar_draw(t);
}

void tui_run_quietly(struct tui *t, char lines[][TUI_PROMPT_MAX], int n,
    const char *done)
{
	int verbosity = session_verbosity(t->s);

	forget_output(t);
	if (done != NULL)
		on_line(t, SESSION_LINE_RESULT, done);
	session_set_verbosity(t->s, 0);
	for (int i = 0; i < n; i++)
		cmd_run_line(t->s, lines[i]);
	session_set_verbosity(t->s, verbosity);
	hangar_refresh_figures(t);
	t->dirty = true;
}

/* 'D': each figure beside the saved file's, or not; said either way. */
static void compare_key(struct tui *t)
{
	const char *what;

	if (!t->compare && hangar_compared_design(t, &what) == NULL) {
		tui_say_error(t, "Nothing to compare with: the design has no file "
		    "yet ('s' saves it), and no mission is on.");
		return;
	}
	t->compare = !t->compare;
	hangar_refresh_figures(t);
	hangar_compared_design(t, &what);
	tui_say(t, !t->compare ? "The figures alone again." :
	    strcmp(what, "saved") == 0 ? "Under each figure that differs: its "
	    "value in the saved file. D again hides them; ':diff' says every "
	    "figure and value that differs." : "Under each figure that differs: "
	    "its value at the mission's start. D again hides them; ':compare "
	    "start' says every figure and value that differs.");
}

/* The selected part's id, or "". */
static const char *selected_part(const struct tui *t)
{
	const struct design *d = session_design(t->s);

	return d != NULL && t->part_sel < d->n_parts ?
	    d->parts[t->part_sel].id : "";
}

static const char *selected_figure(const struct tui *t)
{
	return t->fig_sel < t->n_figs && t->figs[t->fig_sel].why != NULL ?
	    t->figs[t->fig_sel].why : "";
}

void tui_say(struct tui *t, const char *text)
{
	forget_output(t);
	on_line(t, SESSION_LINE_RESULT, text);
	t->dirty = true;
}

void tui_say_error(struct tui *t, const char *text)
{
	forget_output(t);
	on_line(t, SESSION_LINE_ERROR, text);
	t->dirty = true;
}

void tui_show_keys(struct tui *t, enum key_area here)
{
	size_t n;
	const struct key_binding *k = key_bindings(&n);
	char *lines[128];
	int count = 0;

	/* Where the player is first, then the others in their order. */
	for (int a = AREA_PARTS - 1; a <= AREA_COUNT && count < 120; a++) {
		enum key_area area = a == AREA_PARTS - 1 ? here : a == AREA_COUNT ?
		    AREA_ANY : (enum key_area)a;
		if (a >= AREA_PARTS && (area == here || (a == AREA_COUNT &&
		    here == AREA_ANY)))
			continue;
		char head[96];
		snprintf(head, sizeof head, "In %s:", key_area_name(area));
		lines[count++] = strdup(head);
		for (size_t i = 0; i < n && count < 127; i++) {
			const struct key_context named = { .named = true };
			char line[512], command[256];
			bool shown;
			if (k[i].area != area)
				continue;
			shown = k[i].action == ACT_COMMAND && key_command_line(&k[i],
			    &named, command, sizeof command);
			snprintf(line, sizeof line, "  %-9s %s%s%s%s", k[i].key,
			    k[i].note, shown ? " ('" : "", shown ? command : "",
			    shown ? "')" : "");
			lines[count++] = strdup(line);
		}
	}
	popup_lines(t, "The keys (the text mode's 'keys' lists the same)", lines,
	    NULL, count);
	for (int i = 0; i < count; i++)
		free(lines[i]);
}

static void move_selection(struct tui *t, int by)
{
	if (t->focus == AREA_FIGURES) {
		t->fig_sel += by;
		if (t->fig_sel < 0)
			t->fig_sel = 0;
		if (t->fig_sel >= t->n_figs)
			t->fig_sel = t->n_figs > 0 ? t->n_figs - 1 : 0;
	} else {
		const struct design *d = session_design(t->s);
		int n = d != NULL ? d->n_parts : 0;
		t->part_sel += by;
		if (t->part_sel >= n)
			t->part_sel = n - 1;
		if (t->part_sel < 0)
			t->part_sel = 0;
	}
	t->dirty = true;
}

static void do_binding(struct tui *t, const struct key_binding *b)
{
	char line[TUI_PROMPT_MAX], typed[TUI_PROMPT_MAX];

	switch (b->action) {
	case ACT_COMMAND:
		if (!key_command_line(b, &(struct key_context){
		    .part = selected_part(t), .figure = selected_figure(t),
		    .view = view_name(t->view),
		    .page_w = popup_inner_w(t) - 1, .page_h = popup_inner_h(t) - 4 },
		    line, sizeof line)) {
			tui_say(t, strstr(b->command, "%f") != NULL ? "That figure has no "
			    "'why'; try another." : "No part is selected.");
			return;
		}
		/* Right after Esc dropped a designer's changes, 'u' brings them
		 * back rather than undoing what came before. */
		if (strcmp(line, "undo") == 0 && designer_restore_dropped(t))
			return;
		tui_run_command(t, line);
		return;
	case ACT_PROMPT:
		if (!key_command_line(b, &(struct key_context){
		    .part = selected_part(t) }, line, sizeof line))
			line[0] = '\0';
		if (prompt_read(t, line, typed, sizeof typed) && typed[0] != '\0')
			tui_run_command(t, typed);
		t->dirty = true;
		return;
	case ACT_HELP:
		tui_show_keys(t, t->focus);
		return;
	case ACT_NEXT_AREA:
		t->focus = t->focus == AREA_PARTS ? AREA_VIEW : t->focus == AREA_VIEW ?
		    AREA_FIGURES : AREA_PARTS;
		break;
	case ACT_PREV:
		move_selection(t, -1);
		break;
	case ACT_NEXT:
		move_selection(t, 1);
		break;
	case ACT_PAN_LEFT:
		t->cam.pan_h -= 0.1 / t->cam.zoom;
		break;
	case ACT_PAN_RIGHT:
		t->cam.pan_h += 0.1 / t->cam.zoom;
		break;
	case ACT_PAN_UP:
		t->cam.pan_v += 0.1 / t->cam.zoom;
		break;
	case ACT_PAN_DOWN:
		t->cam.pan_v -= 0.1 / t->cam.zoom;
		break;
	case ACT_ZOOM_IN:
		if (t->cam.zoom < VIEW_ZOOM_MAX)
			t->cam.zoom *= 2.0;
		break;
	case ACT_ZOOM_OUT:
		if (t->cam.zoom > VIEW_ZOOM_MIN)
			t->cam.zoom /= 2.0;
		break;
	case ACT_ZOOM_RESET:
		t->cam = (struct view_camera){ 1.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0 };
		break;
	case ACT_NEXT_VIEW:
		t->view = t->view == VIEW_TOP ? VIEW_SIDE : t->view == VIEW_SIDE ?
		    VIEW_FRONT : VIEW_TOP;
		break;
	case ACT_OUTPUT:
		if (t->n_out > 0)
			popup_lines(t, t->out_title, t->out, t->out_error, t->n_out);
		break;
	case ACT_REDRAW:
		clearok(curscr, TRUE);
		break;
	case ACT_CATALOG:
		catalog_screen(t);
		break;
	case ACT_DESIGNER:
		designer_screen(t, selected_part(t));
		break;
	case ACT_BIG:
		t->big = !t->big;
		break;
	case ACT_COMPARE:
		compare_key(t);
		break;
	case ACT_FLY:
		flight_screen(t);
		break;
	case ACT_PULL:
	case ACT_END:
		break;       /* the flight's own */
	case ACT_LEFT:
	case ACT_RIGHT:
	case ACT_PIN:
	case ACT_CLOSE:
	case ACT_MUCH_LESS:
	case ACT_MUCH_MORE:
	case ACT_PREV_PANEL:
	case ACT_NEXT_PANEL:
	case ACT_TYPE:
	case ACT_APPLY:
	case ACT_SPANLOAD:
		break;       /* the screens' over the hangar */
	}
	t->dirty = true;
}

/* A click focuses the area under it and picks the row; the wheel moves
 * the selection, or zooms the drawing. */
static void handle_mouse(struct tui *t)
{
	MEVENT ev;
	bool wheel_up, wheel_down;
	int y, x;

	if (getmouse(&ev) != OK || t->too_small)
		return;
	wheel_up = (ev.bstate & BUTTON4_PRESSED) != 0;
	wheel_down = (ev.bstate & BUTTON5_PRESSED) != 0;
	if (wenclose(t->parts, ev.y, ev.x))
		t->focus = AREA_PARTS;
	else if (wenclose(t->drawing, ev.y, ev.x))
		t->focus = AREA_VIEW;
	else if (wenclose(t->figures, ev.y, ev.x))
		t->focus = AREA_FIGURES;
	else
		return;
	t->dirty = true;
	if (t->focus == AREA_VIEW) {
		if (wheel_up && t->cam.zoom < VIEW_ZOOM_MAX)
			t->cam.zoom *= 2.0;
		if (wheel_down && t->cam.zoom > VIEW_ZOOM_MIN)
			t->cam.zoom /= 2.0;
		return;
	}
	if (wheel_up || wheel_down) {
		move_selection(t, wheel_up ? -1 : 1);
		return;
	}
	getbegyx(t->focus == AREA_PARTS ? t->parts : t->figures, y, x);
	(void)x;
	hangar_pick_row(t, ev.y - y - 1);
}

static void handle_key(struct tui *t, int kind, wint_t ch)
{
	const struct key_binding *b;
	char name[32];

	if (kind == KEY_CODE_YES && ch == KEY_MOUSE) {
		handle_mouse(t);
		return;
	}
	tui_key_name(kind == KEY_CODE_YES, ch, name, sizeof name);
	if (strcmp(name, "Resize") == 0) {
		hangar_layout(t);
		return;
	}
	if (t->too_small) {
		if (strcmp(name, "q") == 0)
			tui_run_command(t, "quit");
		return;
	}
	if (strcmp(name, "Delete") == 0)
		snprintf(name, sizeof name, "x");
	if (strcmp(name, "k") == 0 && t->focus != AREA_VIEW)
		snprintf(name, sizeof name, "Up");
	if (strcmp(name, "j") == 0 && t->focus != AREA_VIEW)
		snprintf(name, sizeof name, "Down");
	if (strcmp(name, "=") == 0)
		snprintf(name, sizeof name, "+");
	b = key_find(t->focus, name);
	if (b == NULL) {
		char text[96];
		if (strcmp(name, "Esc") == 0)
			return;
		snprintf(text, sizeof text, "The key %s does nothing here; '?' "
		    "lists the keys.", name);
		tui_say(t, text);
		return;
	}
	do_binding(t, b);
}

/* Stopped from outside (a kill, a hang-up, the terminal gone): unsaved
 * work kept for the next start, and said on the terminal if it is there. */
static void keep_unsaved(struct session *s, int sig)
{
	char msg[9000];

	signal(SIGPIPE, SIG_IGN);
	recovery_keep_on_stop(s, sig, msg, sizeof msg);
	if (msg[0] != '\0') {
		/* It names the design: shown by the rule for text from outside. */
		char *shown = sanitize_dup(msg, session_charset_utf8(s) ? 0 :
		    SANITIZE_ASCII);
		fprintf(stderr, "%s\n", shown);
		free(shown);
	}
}

/* Draws what changed; returns the window keys are read in. */
static WINDOW *frame_out(struct tui *t)
{
	WINDOW *w;

	if (t->dirty || t->too_small)
		hangar_draw(t);
	w = hangar_place_cursor(t);
	doupdate();
	return w;
}

int tui_run(struct session *s, const struct tui_options *o)
{
	static struct tui t;
	bool utf8 = false;

	if (!take_terminal(&utf8))
		return -1;
	memset(&t, 0, sizeof t);
	t.s = s;
	t.ascii = o->ascii || !utf8;
	t.text_utf8 = utf8;
	t.fps = o->fps > 0 ? o->fps : TUI_FLIGHT_FPS;
	/* Commands' pictures follow the face's line drawing while it runs;
	 * the player's setting stays as it is. */
	session_set_ascii_only(s, t.ascii);
	if (o->mouse) {
		mousemask(BUTTON1_CLICKED | BUTTON1_PRESSED | BUTTON4_PRESSED |
		    BUTTON5_PRESSED, NULL);
		mouseinterval(0);
	}
	t.view = VIEW_TOP;
	t.cam.zoom = 1.0;
	t.focus = AREA_PARTS;
	start_colour(&t);
	session_set_output(s, on_line, &t);
	session_set_events(s, on_event, &t);
	session_set_interactive(s, true);
	session_set_full_screen(s, true);
	timeout(TUI_KEY_WAIT_MS);
	hangar_layout(&t);
	hangar_refresh_figures(&t);
	/* What went wrong at the start (a bad settings file), then work kept
	 * from a game stopped from outside, in the status rows. */
	session_say_notes(s);
	recovery_offer(s);
	if (t.n_out == 0)
		tui_say(&t, session_design(s) != NULL ? "Tab moves between the "
		    "parts, the drawing and the figures; '?' lists every key, ':' "
		    "takes any command." : "No design open: ':' then 'open "
		    "trainer', or 'mission start tutorial'. '?' lists every key.");
	while (!t.quit) {
		wint_t ch;
		int kind;
		kind = tui_get_key(&t, frame_out(&t), &ch);
		if (got_signal == SIGINT) {
			/* Ctrl-C is a quit: it asks first about unsaved changes. */
			got_signal = 0;
			tui_run_command(&t, "quit");
			continue;
		}
		if (t.gone)
			break;     /* a kill or a hang-up: the terminal put back */
		if (kind == ERR)
			continue;
		handle_key(&t, kind, ch);
	}
	forget_output(&t);
	hangar_free(&t);
	session_set_output(s, NULL, NULL);
	session_set_events(s, NULL, NULL);
	session_set_ascii_only(s, false);
	session_set_full_screen(s, false);
	restore_terminal();
	delscreen(screen);
	screen = NULL;
	if (t.gone)
		keep_unsaved(s, got_signal);
	return t.gone ? 128 + (got_signal ? got_signal : SIGHUP) : 0;
}
