#!/bin/sh
# No cell of text is cut: every screen of the full-screen face, at 80x24
# and at 100x30, in UTF-8 and in the C locale, drawn while the game notes
# each cut tui_cell() could not avoid by its rule (RBT_CUT_LOG), and once
# more with speech on (units in words in what is said, not in cells): the
# hangar and its areas, a designer for every part of the trainer and the
# bizjet, the catalog, the pages, a mission's designer, the tag, a flight
# and its debrief. A cut fails the test with the text and the width it
# had.
#
# Usage: tests/tui/cuts.sh PATH/TO/rbt
bin=$1
. "$(dirname "$0")/../tui_lib.sh"

# Each part of the open design in its designer, from the first down, its
# rows walked to the last (a flap's rows show the flaps-down figures).
designers() {
	keys_times "$2" Up
	_i=0
	while [ "$_i" -lt "$2" ]; do
		keys w
		wait_for "$1: a designer, part $((_i + 1))" "designer: " || return
		keys_times 20 Down
		keys Escape
		wait_for "$1: back in the hangar" "Remove Before Takeoff - hangar"
		keys Down
		_i=$((_i + 1))
	done
}

# Every screen once, at the window's size; named by what.
screens() {
	wait_for "$1: the hangar" "Remove Before Takeoff - hangar"
	keys ':' 'open trainer' Enter
	wait_for "$1: the trainer" "hangar - Trainer"
	keys Tab
	keys Tab
	wait_for "$1: the figures focused" "> Figures"
	keys B
	wait_for "$1: big digits" "(kg)"
	keys B Tab
	designers "$1, the trainer" 11
	keys a
	wait_for "$1: the catalog" "The catalog"
	keys Enter Down Down
	wait_for "$1: a pinned part beside the one looked at" "than pinned"
	keys Escape
	keys A
	wait_for "$1: the analysis's page" "Esc closes"
	keys Escape
	keys p
	wait_for "$1: the polar's page" "drag polar"
	keys Escape
	keys '?'
	wait_for "$1: the keys' page" "The keys"
	keys Escape
	keys ':' 'set wing flap_span_fraction 0.9 --panel 2' Enter
	keys D
	wait_for "$1: the figures beside the saved file's" "Figures, and saved"
	keys D u
	keys ':' 'open bizjet' Enter
	keys ':' 'open bizjet' Enter
	wait_for "$1: the bizjet" "hangar - Bizjet"
	keys Escape
	designers "$1, the bizjet" 8
	keys ':' 'mission start tip-stall' Enter
	keys ':' 'mission start tip-stall' Enter
	wait_for "$1: a mission" "T.B.D."
	keys Escape
	keys ':' 'open trainer' Enter
	keys t
	wait_for "$1: the tag" "REMOVE BEFORE TAKEOFF"
	keys Down Down Down Down Down
	wait_for "$1: the flight" "Flight: Trainer"
	keys_times 9 PPage
	keys w w w
	wait_for "$1: the flight climbing" "lift-off at"
	keys x
	wait_for "$1: the flight ended" "debrief\|Debrief"
	keys Escape
}

for size in "80 24" "100 30" "80 24 speech"; do
	for locale in C.UTF-8 C; do
		set -- $size
		[ "${3:-}" = speech ] && [ "$locale" = C ] && continue
		log=$tmp/cuts-$1x$2-$locale${3:-}.log
		rm -f "$log"
		RBT_LOCALE=$locale GAME_ENV="RBT_CUT_LOG=$log RBT_RECOVERY_AS_ROOT=1" \
		    start
		t resize-window -t game -x "$1" -y "$2"
		if [ "${3:-}" = speech ]; then
			wait_for "speech on: the hangar" "Remove Before Takeoff - hangar"
			keys ':' 'speech on' Enter
		fi
		screens "$1x$2, $locale${3:+, $3}"
		name="$1x$2, $locale${3:+, $3}"
		if [ -s "$log" ]; then
			bad "$name: no cell of text is cut ($(wc -l <"$log") cuts)"
			sed 's/^/    cut to /' "$log" | sort | uniq | head -40
		else
			ok "$name: no cell of text is cut"
		fi
		stop_server
	done
done
exit 0
