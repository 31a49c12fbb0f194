#!/bin/sh
# Terminals: the game under each TERM a player may have (xterm-256color,
# screen, tmux-256color, vt100, linux; dumb, unset and unknown give the
# text mode), in a locale that is not UTF-8, at 80x24 and 200x60, through
# storms of SIGWINCH, and a hang-up in the middle of a flight. Each start is
# used, not only looked at: a design opened, a key answered, a quit.
# One line per check: "[       OK ] tui: ..." or "[  FAILED  ] tui: ...".
#
# Usage: tests/tui/terminals.sh PATH/TO/rbt
# Every wait polls for what it expects (up to a minute), so a slow machine
# is slower, not wrong. SIGINT, SIGTERM, SIGHUP and a closed window in the
# hangar are hangar.sh's.
bin=$1
. "$(dirname "$0")/../tui_lib.sh"

# launch ENV W H [ARGS]: the game in a fresh home in a W x H window, its
# environment given to env(1) as ENV (its -u options first, then NAME=VALUE
# words). The terminal's modes are saved before and after rbt, and the
# shell stays after it, so what it left behind can be looked at.
launch() {
	envargs=$1 w=$2 h=$3
	shift 3
	# A server of its own each time (tui_lib.sh's new_server).
	new_server
	rm -rf "$tmp/home" "$tmp/stty.before" "$tmp/stty.after"
	mkdir -p "$tmp/home"
	t -f /dev/null new-session -d -s game -x "$w" -y "$h" \
	    "stty -g >$tmp/stty.before; env $envargs XDG_CONFIG_HOME=$tmp/home/c \
	    XDG_DATA_HOME=$tmp/home/d XDG_STATE_HOME=$tmp/home/s $bin $*; \
	    echo \"rbt ended: \$?\"; stty -g >$tmp/stty.after; sleep 600"
	t set-option -t game status off >/dev/null
}

# quit_seen KEYS...: the game has ended with status 0; when it asks about
# unsaved changes, KEYS are sent again (once).
quit_seen() {
	scr=$(screen_now)
	case $scr in
	*"rbt ended: 0"*)
		return 0
		;;
	*"changes that are not saved"*)
		if [ $asked = 0 ]; then
			keys "$@"
			asked=1
		fi
		;;
	esac
	return 1
}

# quit_game NAME KEYS...: sends KEYS (q, or 'quit' Enter) and, when the
# game asks about unsaved changes, the same again; passes when it ends
# with status 0.
quit_game() {
	label=$1
	shift
	keys "$@"
	asked=0
	if eventually quit_seen "$@"; then
		ok "$label"
		return 0
	fi
	bad "$label (waited for 'rbt ended: 0')"
	return 1
}

# given_back NAME: after rbt ended, the terminal is as it found it: the
# alternate screen left, the cursor shown, the keypad and cursor keys back
# in their normal modes, and the tty's modes (echo, canonical input) those
# from before the game.
given_back() {
	restored "$1"
	eventually [ -s "$tmp/stty.after" ]
	kp=$(t display-message -p -t game '#{keypad_flag}#{keypad_cursor_flag}')
	if [ "$kp" != 00 ]; then
		bad "$1: keypad modes (keypad $(echo "$kp" | cut -c1), cursor keys $(echo "$kp" | cut -c2))"
	elif [ ! -s "$tmp/stty.before" ] || [ ! -s "$tmp/stty.after" ]; then
		bad "$1: the tty's modes (not saved by the pane's shell)"
	elif ! cmp -s "$tmp/stty.before" "$tmp/stty.after"; then
		bad "$1: the tty's modes (stty -g was $(cat "$tmp/stty.before"), is $(cat "$tmp/stty.after"))"
	else
		ok "$1: keypad and tty modes as before"
	fi
}

# Columns counted as characters whatever the locale: a UTF-8 sequence is
# one '#'.
asciify() { LC_ALL=C tr -d '\200-\277' | LC_ALL=C tr '\300-\377' '#'; }

# storm N: N resizes, one tmux command each and no pause between them,
# through sizes too small, larger and odd; it ends at 80x24.
storm() {
	i=0
	while [ $i -lt "$1" ]; do
		case $((i % 5)) in
		0) t resize-window -t game -x 200 -y 60 ;;
		1) t resize-window -t game -x 60 -y 20 ;;
		2) t resize-window -t game -x 121 -y 41 ;;
		3) t resize-window -t game -x 81 -y 25 ;;
		4) t resize-window -t game -x 79 -y 23 ;;
		esac
		i=$((i + 1))
	done
	t resize-window -t game -x 80 -y 24
}

# burst N: N resizes in one tmux command, as fast as tmux can make them;
# it ends at 80x24.
burst() {
	n=$1
	set --
	i=0
	while [ $i -lt "$n" ]; do
		set -- "$@" resize-window -t game -x $((60 + i % 7 * 23)) \
		    -y $((18 + i % 5 * 9)) ';'
		i=$((i + 1))
	done
	t "$@" resize-window -t game -x 80 -y 24
}

# settled_screen FILE: the screen once the game has drawn all of it, in
# FILE: the same in two captures in a row (tmux may be between two reads
# of one frame). Fails, said, if it keeps changing for wait_s seconds.
screen_kept() {
	screen_now >"$tmp/settle.2"
	cmp -s "$tmp/settle.1" "$tmp/settle.2" && return 0
	mv "$tmp/settle.2" "$tmp/settle.1"
	sleep 0.2
	return 1
}
settled_screen() {
	screen_now >"$tmp/settle.1"
	sleep 0.2
	if eventually screen_kept; then
		mv "$tmp/settle.1" "$1"
	else
		bad "the screen to settle (it kept changing)"
		screen_now >"$1"
	fi
}

# same_screen FILE NAME: the screen comes to show exactly FILE again.
screen_is() { screen_now >"$tmp/now" && cmp -s "$1" "$tmp/now"; }
same_screen() {
	if eventually screen_is "$1"; then
		ok "$2"
		return 0
	fi
	bad "$2 (it differs from before:)"
	diff "$1" "$tmp/now" | sed 's/^/    /'
	return 1
}

# --- Terminals that can hold the hangar -------------------------------------
for term in xterm-256color screen tmux-256color vt100 linux; do
	launch "TERM=$term LC_ALL=C.UTF-8" 80 24
	wait_for "TERM=$term: the hangar opens" "Remove Before Takeoff - hangar" ||
	    continue
	wait_for "TERM=$term: its boxes drawn with UTF-8 lines" "^┌> Parts ─.*┐$"
	wait_for "TERM=$term: the help bar on the last row" "? keys  q quit"
	if infocmp -1 "$term" 2>/dev/null | grep -q 'smcup='; then
		if [ "$(t display-message -p -t game '#{alternate_on}')" = 1 ]; then
			ok "TERM=$term: the hangar is on the alternate screen"
		else
			bad "TERM=$term: the hangar is on the alternate screen"
		fi
	fi
	keys ':'
	wait_for "TERM=$term: ':' opens the command line" "^rbt>"
	keys 'open trainer' Enter
	wait_for "TERM=$term: the trainer's figures" "static margin 23.5 % MAC"
	wait_for "TERM=$term: its parts, the first selected" "> fuselage"
	keys Down
	wait_for "TERM=$term: an arrow key selects the next part" "> wing  "
	keys '?'
	wait_for "TERM=$term: ? lists the keys" "The keys (the text mode's 'keys'"
	keys Escape
	wait_gone "TERM=$term: Esc closes the page" "The keys (the text mode"
	wait_for "TERM=$term: the hangar under it" "static margin 23.5 % MAC"
	quit_game "TERM=$term: q quits" q
	given_back "TERM=$term: the terminal is restored"
	# Without an alternate screen the game's last one stays: cleared,
	# so the shell's next line is not written into its key bar.
	if screen_now | grep -q "? keys  q quit"; then
		bad "TERM=$term: the key bar is not left under the shell's prompt"
	else
		ok "TERM=$term: the key bar is not left under the shell's prompt"
	fi
done

# --- Terminals that cannot: the text mode -----------------------------------
for env in "TERM=dumb" "-u TERM" "TERM=no-such-terminal-xyz"; do
	case $env in
	-u*) who="TERM unset" ;;
	*) who=$env ;;
	esac
	launch "$env LC_ALL=C.UTF-8" 80 24
	wait_for "$who: the text mode's banner" "text mode. New here?" ||
	    continue
	wait_for "$who: its prompt" "^rbt> *$"
	if screen_now | grep -q -i -e "error opening terminal" -e "unknown terminal"; then
		bad "$who: no complaint about the terminal"
	else
		ok "$who: no complaint about the terminal"
	fi
	if [ "$(t display-message -p -t game '#{alternate_on}')" = 0 ]; then
		ok "$who: the alternate screen is not taken"
	else
		bad "$who: the alternate screen is not taken"
	fi
	keys 'open trainer' Enter
	wait_for "$who: open answers" "^Opened Trainer"
	keys 'figures' Enter
	wait_for "$who: figures answers, to its last line" "total: C_D 0.0597, share 100.0 %"
	wait_for "$who: ...and the prompt again" "^rbt> *$"
	quit_game "$who: quit ends it" 'quit' Enter
	given_back "$who: the terminal is as it was"
done

# --- Locales that are not UTF-8: ASCII lines, nothing mis-decoded ----------
# A Latin-1 locale: an installed one, or one made for the test with
# localedef (LOCPATH keeps it in the test's own folder).
latin1=$(locale -a 2>/dev/null | grep -i -e 'iso-\?8859-\?1$' | head -n 1)
latin1_env=""
if [ -n "$latin1" ]; then
	latin1_env="LC_ALL=$latin1"
elif command -v localedef >/dev/null 2>&1 &&
    mkdir -p "$tmp/locale" &&
    localedef -i en_US -f ISO-8859-1 "$tmp/locale/en_US.ISO-8859-1" \
    >/dev/null 2>&1 &&
    [ "$(LOCPATH=$tmp/locale LC_ALL=en_US.ISO-8859-1 locale charmap 2>/dev/null)" = ISO-8859-1 ]; then
	latin1_env="LOCPATH=$tmp/locale LC_ALL=en_US.ISO-8859-1"
else
	echo "(no Latin-1 locale: none installed and localedef could not make one; the Latin-1 checks are left out)"
fi

for env in "-u LC_ALL -u LC_CTYPE LANG=C" "LC_ALL=C" ${latin1_env:+"$latin1_env"}; do
	case $env in
	*8859*) who="Latin-1 (${env##*LC_ALL=})" ;;
	*LANG=C) who="LANG=C" ;;
	*) who=$env ;;
	esac
	launch "$env TERM=xterm-256color" 80 24
	wait_for "$who: the hangar opens" "Remove Before Takeoff - hangar" ||
	    continue
	wait_for "$who: its boxes are ASCII" "^+> Parts ---.*+$"
	keys ':' 'open trainer' Enter
	wait_for "$who: the trainer open" "static margin 23.5 % MAC"
	no_mojibake "$who: the hangar is plain ASCII"
	keys '?'
	wait_for "$who: the keys" "The keys (the text mode's 'keys'"
	no_mojibake "$who: the page of keys is plain ASCII"
	keys Escape a
	wait_for "$who: the catalog" "The catalog: 33 parts"
	no_mojibake "$who: the catalog is plain ASCII"
	keys Escape Down w
	wait_for "$who: the wing designer" "Wing designer: wing"
	no_mojibake "$who: the designer is plain ASCII"
	keys Escape
	wait_for "$who: back in the hangar" "hangar - Trainer"
	keys t
	wait_for "$who: the tag" "REMOVE BEFORE TAKEOFF"
	keys Down Down Down Down Down
	wait_for "$who: the flight display" "Flight: Trainer"
	keys PPage PPage PPage PPage PPage PPage PPage PPage PPage PPage w w w
	wait_for "$who: it lifts off" "lift-off at"
	no_mojibake "$who: the flight display is plain ASCII"
	keys x Escape
	wait_for "$who: the debrief" "Debrief of the Trainer flight"
	no_mojibake "$who: the debrief is plain ASCII"
	keys Escape
	wait_for "$who: the hangar again" "hangar - Trainer"
	# The drawing setting asked for in the middle of the session: the
	# terminal still cannot show UTF-8, so the pictures must stay readable.
	keys ':' 'drawing utf8' Enter ':' 'view top' Enter
	wait_for "$who: 'drawing utf8', then 'view top' as a page" \
	    "+- view top --*+"
	no_mojibake "$who: ...and the page is still plain ASCII"
	keys Escape
	wait_gone "$who: the page closes" "+- view top --*+"
	keys ':' 'drawing braille' Enter Down w
	wait_for "$who: 'drawing braille', then a designer" "Wing designer"
	no_mojibake "$who: ...and its views are still plain ASCII"
	keys Escape ':' 'view top' Enter
	wait_for "$who: 'view top' again" "+- view top --*+"
	keys Escape
	wait_gone "$who: the page closes" "+- view top --*+"
	quit_game "$who: q quits" q
	given_back "$who: the terminal is restored"
done

# --- 200x60: the room is used -----------------------------------------------
launch "TERM=xterm-256color LC_ALL=C.UTF-8" 200 60
wait_for "200x60: the hangar opens" "Remove Before Takeoff - hangar"
keys ':' 'open trainer' Enter
wait_for "200x60: the trainer open" "static margin 23.5 % MAC"
wait_for "200x60: the help bar has room for more keys" \
    "Enter show  w design  Tab area"
screen_now | asciify >"$tmp/wide"
rows=$(wc -l <"$tmp/wide")
top=$(sed -n 2p "$tmp/wide")
bar=$(sed -n 60p "$tmp/wide")
# The figures at the right edge; the drawing far past row 24 and column 80.
figs_at=$(awk '/takeoff roll/ { print index($0, "takeoff roll"); exit }' "$tmp/wide")
drawn=$(awk 'NR > 24 && NR < 55 && substr($0, 81, 100) ~ /[^ #]/' "$tmp/wide" | wc -l)
if [ "$rows" -eq 60 ] && [ ${#top} -eq 200 ] && [ "${top%#}" != "$top" ] &&
    case $bar in *"? keys  q quit"*) true ;; *) false ;; esac; then
	ok "200x60: the boxes span 200 columns and the help bar is on row 60"
else
	bad "200x60: the boxes span 200 columns and the help bar is on row 60 ($rows rows, the top line ${#top} columns)"
fi
if [ "${figs_at:-0}" -gt 150 ]; then
	ok "200x60: the figures sit at the right edge (column $figs_at)"
else
	bad "200x60: the figures sit at the right edge (column ${figs_at:-none})"
fi
if [ "$drawn" -ge 10 ]; then
	ok "200x60: the drawing fills the room ($drawn rows below row 24 drawn past column 80)"
else
	bad "200x60: the drawing fills the room (only $drawn rows below row 24 drawn past column 80)"
fi
keys '?'
wait_for "200x60: ? lists the keys" "The keys (the text mode's 'keys'"
keys Escape
wait_gone "200x60: and Esc closes it" "The keys (the text mode"
quit_game "200x60: q quits" q
given_back "200x60: the terminal is restored"

# --- SIGWINCH storms in the hangar ------------------------------------------
launch "TERM=xterm-256color LC_ALL=C.UTF-8" 80 24
wait_for "storm: the hangar opens" "Remove Before Takeoff - hangar"
keys ':' 'open trainer' Enter
wait_for "storm: the trainer open" "static margin 23.5 % MAC"
wait_for "storm: its drawing" "C mass N neutral T thrust"
settled_screen "$tmp/before"
storm 100
same_screen "$tmp/before" "storm: after 100 resizes the hangar at 80x24 is drawn as before"
wait_gone "storm: no 'needs 80x24' left behind" "needs 80x24"
keys Down
wait_for "storm: it still answers a key" "> wing  "
keys Up
wait_for "storm: and another" "> fuselage  "
settled_screen "$tmp/before"
burst 100
same_screen "$tmp/before" "storm: after 100 resizes in one burst, drawn as before"
keys '?'
wait_for "storm: a page opens after the burst" "The keys (the text mode's 'keys'"
keys Escape
wait_gone "storm: and closes" "The keys (the text mode"
quit_game "storm: q quits" q
given_back "storm: the terminal is restored"

# --- A storm during a flight, then the SSH link drops ----------------------
launch "TERM=xterm-256color LC_ALL=C.UTF-8" 80 24
wait_for "flight storm: the hangar opens" "Remove Before Takeoff - hangar"
keys ':' 'open trainer' Enter
wait_for "flight storm: the trainer open" "hangar - Trainer"
keys t Down Down Down Down Down
wait_for "flight storm: the flight display" "Flight: Trainer"
keys PPage PPage PPage PPage PPage PPage PPage PPage PPage PPage w w w
wait_for "flight storm: full throttle" "throttle  100 %"
storm 100
burst 50
# The box's corners at column 80 on its first and last rows: a frame the
# game drew after the last resize (tmux cuts older ones), so what follows
# is judged on the game's own screen, not on one it has yet to redraw.
wait_for "flight storm: the display's box fills 80x24 again" \
    "^┌─ Flight: Trainer .*┐$"
wait_for "flight storm: ...to the last row" "^└─.*─┘$"
wait_for "flight storm: the gauges are drawn" "^│ throttle  100 %"
wait_for "flight storm: the help row is drawn" "^│ PgUp throttle  Up pitch"
wait_gone "flight storm: no 'needs 80x24' left behind" "needs 80x24"
# The storm went through sizes too small to fly by: if the game saw one,
# it held the flight there, and it stays held until the player lets it go
# (as flight.sh has it); resizes that came together may not have shown it
# one. Either way Space gives a flight that flies.
wait_for "flight storm: the title says how the flight stands" \
    "Flight: Trainer  *[0-9.]* s  warp 8x  [A-Za-z]"
# How the flight stands, from two captures 0.2 s apart that agree: one
# capture can catch the title row in the middle of a redraw (seen under
# load, beside another build), and a Space sent on a misread is out of
# step with every Space after it.
title_state() {
	screen_now | sed -n 's/.*Flight: Trainer  *[0-9.]* s  warp 8x  \([A-Z]*[a-z]*\).*/\1/p'
}
agreed_state() {
	_s1=$(title_state)
	sleep 0.2
	[ -n "$_s1" ] && [ "$_s1" = "$(title_state)" ]
}
# to_flying: a Space each time it agreeably shows PAUSED, the change
# waited for before the next (a resize the game took late may hold the
# flight after a look said it flew), at most three.
to_flying() {
	for _try in 1 2 3; do
		eventually agreed_state || return 1
		[ "$_s1" = flying ] && return 0
		keys Space
		eventually flying_now || true
	done
	return 1
}
flying_now() { title_state | grep -q '^flying$'; }
to_flying || true
wait_for "flight storm: it flies on" "Flight: Trainer .* flying"
# The flight goes on: the clock in the title moves.
clock() { screen_now | sed -n 's/.*Flight: Trainer  *\([0-9.]*\) s.*/\1/p'; }
c0=$(clock)
clock_moved() { [ "$(clock)" != "$c0" ]; }
if [ -n "$c0" ] && eventually clock_moved; then
	ok "flight storm: the flight goes on (the clock moved from $c0 s)"
else
	bad "flight storm: the flight goes on (the clock stays at '${c0}')"
fi
to_flying || true
keys Space
wait_for "flight storm: Space holds it again" "Flight: Trainer .* PAUSED"
keys Space
wait_for "flight storm: and lets it go on again" "Flight: Trainer .* flying"
# The box whole: 24 rows of 80 columns, each between the box's sides.
screen_now | asciify >"$tmp/flight"
shape=$(awk 'length($0) != 80 || (NR > 1 && NR < 24 && !/^#.*#$/) { bad++ }
    END { print NR, bad + 0 }' "$tmp/flight")
if [ "$shape" = "24 0" ]; then
	ok "flight storm: 24 rows of 80 columns, each inside the box"
else
	bad "flight storm: 24 rows of 80 columns, each inside the box (rows, rows out of shape: $shape)"
fi
pid=$(game_pid)
if [ -n "$pid" ]; then
	kill -HUP $pid
	wait_for "SIGHUP during a flight ends the game, status 128+1" "rbt ended: 129"
	given_back "SIGHUP during a flight: the terminal is restored"
else
	bad "SIGHUP during a flight (no game process found)"
fi
exit 0
