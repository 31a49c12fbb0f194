/*
 * The questions for terminfo itself: see tui_int.h. term.h comes last:
 * its macros would rename words in the headers before it.
 */
#include "tui_int.h"

#include <string.h>
#include <termios.h>
#include <unistd.h>

#include <term.h>

/* What a crash writes to give the terminal back, prepared while it is
 * safe to call terminfo: the cursor shown, attributes off, the keypad
 * back in its normal mode, the alternate screen left; and the terminal's
 * modes from before curses took it. */
static char crash_reset[256];
static size_t crash_reset_len;
static struct termios saved_modes;
static bool have_modes;

void tui_prepare_crash_reset(void)
{
	static const char *const caps[] = { "sgr0", "cnorm", "rmkx", "rmcup" };

	crash_reset_len = 0;
	for (size_t i = 0; i < sizeof caps / sizeof caps[0]; i++) {
		const char *cap = tigetstr(caps[i]);
		size_t n;
		if (cap == NULL || cap == (char *)-1)
			continue;
		n = strlen(cap);
		if (crash_reset_len + n < sizeof crash_reset) {
			memcpy(crash_reset + crash_reset_len, cap, n);
			crash_reset_len += n;
		}
	}
}

void tui_save_modes(void)
{
	have_modes = tcgetattr(STDIN_FILENO, &saved_modes) == 0;
}

void tui_crash_reset(void)
{
	ssize_t ignored;

	if (have_modes)
		tcsetattr(STDIN_FILENO, TCSANOW, &saved_modes);
	ignored = write(STDOUT_FILENO, crash_reset, crash_reset_len);
	(void)ignored;
}

bool tui_terminal_known(void)
{
	int err = 0;

	if (setupterm(NULL, STDOUT_FILENO, &err) != OK)
		return false;
	del_curterm(cur_term);
	return true;
}

bool tui_has_alternate_screen(void)
{
	const char *rmcup = tigetstr("rmcup");

	return rmcup != NULL && rmcup != (char *)-1 && rmcup[0] != '\0';
}

bool tui_can_place_cursor(void)
{
	const char *cup = tigetstr("cup");

	return cup != NULL && cup != (char *)-1;
}
