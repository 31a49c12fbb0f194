/*
 * The flight display's cost on the wire: rbt run under a pseudo-terminal
 * at 80x24, the trainer flown at full throttle at the default frame rate
 * for a fixed stretch of time, and what it wrote counted: bytes a second;
 * the game's own write calls (from /proc/PID/io's syscw; ncurses left in
 * its first state would write at every jump of the cursor); and the reads
 * that take them from the terminal's other end, as an SSH server reads it
 * (writes made within a fraction of a millisecond arrive together). The estimate
 * on an SSH link is bytes + 90 bytes of framing a read; the worst case, a
 * packet for every write call, is said too. Then the same flight with the whole screen repainted every frame
 * (RBT_BENCH_REPAINT=1), for comparison, and the CPU the game used.
 *
 * Usage: bench_tui PATH/TO/rbt (from the source tree's top). RBT_BENCH_S
 * sets the seconds flown (default 60: a minute at x1).
 */
#include <fcntl.h>
#include <poll.h>
#include <pty.h>
#include <stdbool.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <termios.h>
#include <unistd.h>

#include "bench_util.h"

#define SSH_FRAMING_BYTES 90.0

struct counts {
	double bytes, reads, cpu_s;
	double calls;       /* the game's write calls; -1: not known here */
};

/* The write calls process pid has made (Linux's /proc/PID/io), or -1. */
static double write_calls(pid_t pid)
{
	char path[64], line[128];
	double n = -1.0;
	FILE *f;

	snprintf(path, sizeof path, "/proc/%ld/io", (long)pid);
	if ((f = fopen(path, "r")) == NULL)
		return -1.0;
	while (fgets(line, sizeof line, f) != NULL)
		if (strncmp(line, "syscw: ", 7) == 0)
			n = atof(line + 7);
	fclose(f);
	return n;
}

/* Reads what the game writes for seconds; counted when count. */
static void drain(int fd, double seconds, struct counts *c, int count)
{
	double end = now_s() + seconds;
	char buf[65536];

	while (now_s() < end) {
		struct pollfd p = { .fd = fd, .events = POLLIN };
		int left = (int)((end - now_s()) * 1000.0);
		ssize_t n;
		if (poll(&p, 1, left > 0 ? left : 0) <= 0)
			continue;
		if ((n = read(fd, buf, sizeof buf)) <= 0)
			return;
		if (count) {
			c->bytes += (double)n;
			c->reads += 1.0;
		}
	}
}

static void keys(int fd, const char *text)
{
	ssize_t ignored = write(fd, text, strlen(text));
	(void)ignored;
}

static int run(const char *bin, int repaint, double seconds,
    struct counts *c)
{
	struct winsize ws = { .ws_row = 24, .ws_col = 80 };
	char home[] = "/tmp/rbt-bench-XXXXXX";
	struct rusage ru;
	int fd, status;
	pid_t pid;

	if (mkdtemp(home) == NULL)
		return -1;
	pid = forkpty(&fd, NULL, NULL, &ws);
	if (pid < 0)
		return -1;
	if (pid == 0) {
		char dir[256];
		setenv("TERM", "xterm-256color", 1);
		setenv("LC_ALL", "C.UTF-8", 1);
		snprintf(dir, sizeof dir, "%s/c", home);
		setenv("XDG_CONFIG_HOME", dir, 1);
		snprintf(dir, sizeof dir, "%s/d", home);
		setenv("XDG_DATA_HOME", dir, 1);
		snprintf(dir, sizeof dir, "%s/s", home);
		setenv("XDG_STATE_HOME", dir, 1);
		if (repaint)
			setenv("RBT_BENCH_REPAINT", "1", 1);
		execl(bin, bin, (char *)NULL);
		_exit(127);
	}
	memset(c, 0, sizeof *c);
	drain(fd, 1.0, c, 0);
	keys(fd, ":open trainer\r");
	drain(fd, 1.0, c, 0);
	keys(fd, "t");
	drain(fd, 0.5, c, 0);
	for (int i = 0; i < 5; i++)
		keys(fd, "\033OB");  /* Down (keypad mode): the tag a notch */
	drain(fd, 1.0, c, 0);
	for (int i = 0; i < 10; i++)
		keys(fd, "\033[5~");           /* PgUp: the throttle up */
	drain(fd, 1.0, c, 0);
	{
		double before = write_calls(pid), after;
		drain(fd, seconds, c, 1);
		after = write_calls(pid);
		c->calls = before >= 0.0 && after >= before ? after - before : -1.0;
	}
	kill(pid, SIGTERM);
	drain(fd, 0.5, c, 0);
	close(fd);
	waitpid(pid, &status, 0);
	getrusage(RUSAGE_CHILDREN, &ru);
	c->cpu_s = (double)ru.ru_utime.tv_sec + 1e-6 * ru.ru_utime.tv_usec +
	    (double)ru.ru_stime.tv_sec + 1e-6 * ru.ru_stime.tv_usec;
	{
		char cmd[300];
		snprintf(cmd, sizeof cmd, "rm -rf '%s'", home);
		if (system(cmd) != 0)
			fprintf(stderr, "bench_tui: could not remove %s\n", home);
	}
	return 0;
}

int main(int argc, char **argv)
{
	const char *env = getenv("RBT_BENCH_S");
	double seconds = env != NULL ? atof(env) : 60.0;
	struct counts diff, full;
	double cpu_before;

	if (argc < 2 || seconds <= 0.0) {
		fprintf(stderr, "usage: bench_tui PATH/TO/rbt\n");
		return 2;
	}
	if (run(argv[1], 0, seconds, &diff) != 0) {
		fprintf(stderr, "bench_tui: cannot run %s under a pseudo-terminal\n",
		    argv[1]);
		return 1;
	}
	cpu_before = diff.cpu_s;
	if (run(argv[1], 1, seconds, &full) != 0)
		return 1;
	full.cpu_s -= cpu_before;     /* the children's times add up */
	printf("flight display at 80x24, 10 frames a second, %.0f s flown: "
	    "%.0f bytes a second, read in %.1f reads a second; on an SSH link "
	    "about %.0f bytes a second\n", seconds, diff.bytes / seconds,
	    diff.reads / seconds, (diff.bytes + SSH_FRAMING_BYTES * diff.reads) /
	    seconds);
	if (diff.calls >= 0.0)
		printf("the game's write calls: %.1f a second; a packet for each, "
		    "the worst case, would be %.0f bytes a second\n",
		    diff.calls / seconds, (diff.bytes + SSH_FRAMING_BYTES *
		    diff.calls) / seconds);
	printf("the same flight repainting the whole screen every frame: %.0f "
	    "bytes a second in %.1f reads (%.0f times as much)\n",
	    full.bytes / seconds, full.reads / seconds,
	    full.bytes / (diff.bytes > 0.0 ? diff.bytes : 1.0));
	printf("CPU of the game flying at x1: %.1f %% of one core (the whole "
	    "run, start-up included)\n", 100.0 * cpu_before / (seconds + 5.0));
	return 0;
}
