#!/bin/sh
# The text mode at a terminal, with what a careless or hostile student meets:
# a path typed that is a FIFO nobody writes (Ctrl-C ends the wait, and the
# game goes on), Ctrl-C at the prompt (the line is dropped, not the game),
# a FIFO where the history should be (refused at once at the start), a
# replacing command over unsaved work (a warning first, the same again goes
# ahead and keeps it), and Ctrl-D (leaves as quit does). Then the hangar,
# where Ctrl-C during a command's wait ends the wait and is not a quit.
#
# Usage: tests/tui/text.sh PATH/TO/rbt
bin=$1
. "$(dirname "$0")/../tui_lib.sh"

# waiting_on_fifo: rbt sleeps in the kernel waiting for a FIFO's writer
# (its wchan says so, or where that is hidden, the system call it sleeps
# in is open or openat): only then does Ctrl-C end that wait rather than
# come before the command has run.
on_fifo() {
	[ "$(cat "/proc/$1/wchan" 2>/dev/null)" = wait_for_partner ] && return 0
	case "$(cut -d' ' -f1 "/proc/$1/syscall" 2>/dev/null)" in
	2 | 257) [ "$(cat "/proc/$1/wchan" 2>/dev/null)" != 0 ] || return 0 ;;
	esac
	return 1
}
waiting_on_fifo() {
	pid=$(game_pid)
	if [ -n "$pid" ] && eventually on_fifo "$pid"; then
		ok "$1"
	else
		bad "$1 (rbt never waited in the FIFO's open)"
	fi
}

# --- A FIFO where the history is, and one typed as a design ----------------
rm -rf "$tmp/home"
mkdir -p "$tmp/home/s/rbt"
mkfifo "$tmp/home/s/rbt/history" "$tmp/silent.json"
KEEP_HOME=1 start --text
wait_for "a FIFO as the history does not hold the start" "^rbt>"
keys "open $tmp/silent.json" Enter
waiting_on_fifo "a FIFO typed as a design waits for its writer"
keys C-c
wait_for "Ctrl-C ends the wait, and says so" \
    "silent.json: interrupted while waiting to open it"
keys 'version' Enter
wait_for "the game goes on" "^rbt (Remove Before Takeoff)"

# --- Ctrl-C at the prompt drops the line ------------------------------------
keys 'open sailp'
wait_for "a line half typed" "^rbt> open sailp"
keys C-c
keys 'open trainer' Enter
wait_for "Ctrl-C dropped it: the next line is read whole" "^Opened Trainer"
if t capture-pane -p -t game | grep -q "Opened Sailplane"; then
	bad "the dropped line was not run"
else
	ok "the dropped line was not run"
fi

# --- Unsaved work and a command that would replace it ----------------------
keys 'rotate wing 1' Enter
wait_for "a change, not saved" "Rotated 'wing'"
keys 'open sailplane' Enter
wait_for "open over unsaved work warns first" \
    "'Trainer' has changes that are not saved"
keys 'open sailplane' Enter
wait_for "the same again goes ahead, and keeps them" \
    "The unsaved changes to 'Trainer' are kept"
wait_for "...and opens the other" "^Opened Sailplane"
keys 'undo' Enter
wait_for "undo reopens them" "^Reopened Trainer as it was before it was replaced"

# --- Ctrl-D leaves as quit does ------------------------------------------------
# Only at a prompt: readline sets the terminal up before it shows one, and
# a Ctrl-D typed before that is the cooked terminal's end of file, which
# the line discipline drops when readline switches it over.
wait_for "the prompt is back" '^rbt> *$'
keys C-d
wait_for "Ctrl-D with unsaved work warns first" \
    "The design has changes that are not saved"
wait_for "the prompt is back after the warning" '^rbt> *$'
keys C-d
wait_for "Ctrl-D again leaves" "rbt ended: 0"
wait_for "...keeping them" "The unsaved changes to 'Trainer' are kept: 'recover"
stop_server

# --- The hangar: Ctrl-C ends a command's wait, and is not also a quit ------
start
wait_for "the hangar opens" "Remove Before Takeoff - hangar"
keys ':' "open $tmp/silent.json" Enter
waiting_on_fifo "a FIFO opened from the hangar waits for its writer"
keys C-c
wait_for "Ctrl-C ends the wait, said in the hangar" \
    "silent.json: interrupted while waiting to open it"
keys ':' 'open trainer' Enter
wait_for "the hangar goes on" "hangar - Trainer"
stop_server
exit 0
