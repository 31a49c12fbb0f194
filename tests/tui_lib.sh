# Shared by the scripts in tests/tui: a tmux server of their own for each
# game, a game started in a fresh home, keys, and checks that wait for the
# screen. Source it after setting bin.
#
# Nothing here depends on how fast the machine is: every wait polls for a
# condition (the screen shows it, the process runs, the server has gone)
# up to wait_s seconds, a ceiling only a real failure reaches; a wait on
# the screen gives up at once when the game has ended and the screen can
# no longer change.
case "$bin" in /*) ;; *) bin=$(pwd)/$bin ;; esac
tmp=$(mktemp -d) || exit 1
wait_s=60
# Each start has a server of its own, on a socket in this script's private
# folder: tmux's kill-server returns before the server has gone, and a new
# session on the same socket can reach the dying server ("server exited
# unexpectedly", then "no server running"); and no other script, or
# another checkout's run, can share or shut it.
servers=0
sock=$tmp/tmux.0
t() { tmux -S "$sock" "$@"; }

# eventually COMMAND...: runs COMMAND every 0.1 s until it succeeds (status
# 0), or fails when wait_s seconds have passed.
eventually() {
	_ev_until=$(($(date +%s) + wait_s))
	while ! "$@"; do
		[ "$(date +%s)" -lt "$_ev_until" ] || return 1
		sleep 0.1
	done
}

# gone PID: the process has ended (no longer there, or a zombie).
gone() {
	_state=$(sed -n 's/^[0-9]* (.*) \([A-Za-z]\) .*/\1/p' "/proc/$1/stat" \
	    2>/dev/null)
	[ -z "$_state" ] || [ "$_state" = Z ] || [ "$_state" = X ]
}

# The processes whose parent is $1, from /proc (no procps needed).
children_of() {
	# "pid (name) state ppid ...": the name may hold spaces. A process
	# that ends while this reads is left out.
	sed -n "s/^\([0-9]*\) (.*) [A-Za-z] $1 .*/\1/p" /proc/[0-9]*/stat \
	    2>/dev/null
}

# stop_server: the games still running in it killed first, then the
# server, waited for until it has gone, and its socket removed. Left to
# the hang-up, a game built with AddressSanitizer can hang in
# LeakSanitizer's exit check with its terminal gone, and spin on after the
# tests (make check left such processes behind).
stop_server() {
	_server=$(t display-message -p '#{pid}' 2>/dev/null)
	for pane in $(t list-panes -a -F '#{pane_pid}' 2>/dev/null); do
		for game in $(children_of "$pane"); do
			kill -9 "$game" 2>/dev/null
		done
	done
	t kill-server 2>/dev/null
	if [ -n "$_server" ] && ! eventually gone "$_server"; then
		kill -9 "$_server" 2>/dev/null
	fi
	rm -f "$sock"
}

# new_server: the last server stopped, and the next socket named; the
# next tmux command starts a server on it.
new_server() {
	stop_server
	servers=$((servers + 1))
	sock=$tmp/tmux.$servers
}
cleanup() { stop_server; rm -rf "$tmp"; }
trap cleanup EXIT
trap 'exit 1' HUP INT TERM

# The locale the games start in (TUI_LOCALE, UTF-8 unless told), and the
# screen's box lines and blocks as they are drawn in it, for patterns
# that hold in both: run-suites.sh runs the scripts that say "# Locales:
# both" once in C.UTF-8 and once in C.
tui_locale=${TUI_LOCALE:-C.UTF-8}
case $tui_locale in
*UTF-8 | *utf8)
	utf8=1 H='─' V='│' TL='┌' TR='┐' BLOCK='█' in_locale=""
	;;
*)
	utf8=0 H='-' V='|' TL='+' TR='+' BLOCK='#' in_locale=" [LC_ALL=$tui_locale]"
	;;
esac

ok() { echo "[       OK ] tui: $1$in_locale"; }
bad() {
	echo "[  FAILED  ] tui: $1$in_locale"
	echo "    the screen was:"
	t capture-pane -p -t game 2>/dev/null | sed 's/^/    | /'
}

if ! command -v tmux >/dev/null 2>&1; then
	bad "tmux is needed for these tests (tools/deps.sh installs it)"
	exit 0
fi

# screen_now: what the game's window shows (fails once the server is gone).
screen_now() { t capture-pane -p -t game 2>/dev/null; }

# no_mojibake NAME: only ASCII on the screen (no UTF-8 box lines, nothing
# mis-decoded), and none of the "~T~B" curses writes for bytes it cannot
# show in the locale (the game itself never writes a '~').
no_mojibake() {
	screen_now >"$tmp/screen"
	n=$(LC_ALL=C tr -d '\n -~' <"$tmp/screen" | wc -c)
	m=$(LC_ALL=C grep -c '~[@-_]' "$tmp/screen")
	if [ "$n" -eq 0 ] && [ "$m" -eq 0 ]; then
		ok "$1"
	else
		bad "$1 ($n bytes that are not ASCII, $m lines with curses' ~X for bytes it cannot show)"
	fi
}

# screen_until yes|no PATTERN: polls the screen until it shows PATTERN
# (yes) or does not (no); false after wait_s seconds, or at once when it
# is not so on a screen that can no longer change: the pane's shell said
# rbt ended, or the server is gone.
screen_until() {
	_su_until=$(($(date +%s) + wait_s))
	while :; do
		_over=0
		_scr=$(screen_now) || _over=1
		case $_scr in *"rbt ended: "*) _over=1 ;; esac
		if printf '%s\n' "$_scr" | grep -q -e "$2"; then
			_shows=yes
		else
			_shows=no
		fi
		[ "$_shows" = "$1" ] && return 0
		[ "$_over" = 0 ] && [ "$(date +%s)" -lt "$_su_until" ] || return 1
		sleep 0.1
	done
}

# wait_for NAME PATTERN: passes when the screen shows PATTERN.
wait_for() {
	if screen_until yes "$2"; then
		ok "$1"
		return 0
	fi
	bad "$1 (waited for '$2')"
	return 1
}

# wait_gone NAME PATTERN: passes when PATTERN has left the screen.
wait_gone() {
	if screen_until no "$2"; then
		ok "$1"
		return 0
	fi
	bad "$1 (waited for '$2' to go)"
	return 1
}

keys() { t send-keys -t game "$@"; }

# keys_times N KEY: KEY pressed N times.
keys_times() {
	_kt=0
	while [ "$_kt" -lt "$1" ]; do keys "$2"; _kt=$((_kt + 1)); done
}

# game_pid: the game's pid, once it runs; empty if it does not within the
# wait. The pane's shell runs rbt as its child, through env: until env has
# exec'd it, that child has another name, and signalling it would not
# reach the game.
rbt_name=$(basename "$bin" | cut -c1-15)
game_running() {
	_game=""
	_pane=$(t display-message -p -t game '#{pane_pid}' 2>/dev/null)
	[ -n "$_pane" ] || return 1
	for c in $(children_of "$_pane"); do
		[ "$(cat "/proc/$c/comm" 2>/dev/null)" = "$rbt_name" ] && _game=$c
	done
	[ -n "$_game" ]
}
game_pid() { eventually game_running && echo "$_game"; }

# kill_game SIGNAL: sends the signal to rbt once it runs; a game not found
# is said.
kill_game() {
	_pid=$(game_pid)
	if [ -n "$_pid" ]; then
		kill -"$1" "$_pid"
	else
		bad "SIG$1 sent to the game (no game process found)"
	fi
}

# start: a game in a fresh home (the last one's with KEEP_HOME=1), 80x24,
# on an xterm-256color (or TERM_FOR_TEST), in a server of its own, with
# GAME_ENV's NAME=VALUE words added to its environment; after rbt ends,
# the shell says so and stays, so the terminal it left behind can be
# looked at.
start() {
	new_server
	[ "${KEEP_HOME:-0}" = 1 ] || rm -rf "$tmp/home"
	mkdir -p "$tmp/home"
	t -f /dev/null new-session -d -s game -x 80 -y 24 \
	    "env XDG_CONFIG_HOME=$tmp/home/c XDG_DATA_HOME=$tmp/home/d \
	    XDG_STATE_HOME=$tmp/home/s ${GAME_ENV:-} TERM=${TERM_FOR_TEST:-xterm-256color} LC_ALL=\${RBT_LOCALE:-$tui_locale} $bin $*; \
	    echo \"rbt ended: \$?\"; sleep 600"
	t set-option -t game status off >/dev/null
}

# restored NAME: the alternate screen is off and the cursor visible.
restored() {
	alt=$(t display-message -p -t game '#{alternate_on}')
	cur=$(t display-message -p -t game '#{cursor_flag}')
	if [ "$alt" = 0 ] && [ "$cur" = 1 ]; then
		ok "$1"
	else
		bad "$1 (alternate screen $alt, cursor shown $cur)"
	fi
}
