#!/bin/sh
# What the hangar draws from outside (a design's name, its parts' names, a
# mission's title and requirements, the catalog's names and cards) is
# shown by the rule for text from outside, and its wrapping and cutting
# count the columns it draws: a CJK character or an emoji takes 2, an
# accented letter 1; nothing is cut inside a character. A design, a
# catalog and a mission whose words are wide and long: every screen stays
# 80 columns wide with its boxes whole. Outside a UTF-8 locale the same
# words are <U+XXXX>, and the screen plain ASCII.
#
# Usage: tests/tui/wide_text.sh PATH/TO/rbt
bin=$1
. "$(dirname "$0")/../tui_lib.sh"
here=$(cd "$(dirname "$0")" && pwd)


# The words: 44 characters drawn in 74 columns; 41 in 81; 25 in 41.
name='Ångström 練習機練習機練習機練習機練習機練習機練習機練習機練習機練習機 café'
title='A長い題名の練習ミッション長い題名の練習ミッション長い題名の練習ミッション長い題名'
wing='翼の試作品、とても長い名前の主翼 🛫 Flügel'

# A data directory of its own: the trainer under the wide name, its wing
# and the catalog's trainer wing named in wide words, the card's
# description too.
cp -R "$here/../../data" "$tmp/data"
sed -e "s/\"name\": \"Trainer\"/\"name\": \"$name\"/" \
    -e "s/\"name\": \"Strut-braced high wing\"/\"name\": \"$wing\"/" \
    "$here/../../data/designs/trainer.json" >"$tmp/data/designs/wide.json"
awk -v wing="$wing" -v about="長い説明文です。とても長い説明文で、カードの中で折り返されます。Ça ne déborde jamais: $wing, 🛫🛫🛫 très large." '
    /"name": "Strut-braced trainer wing"/ { sub(/Strut-braced trainer wing/, wing); found = 1 }
    found && /"description": / { sub(/"description": ".*"/, "\"description\": \"" about "\""); found = 0 }
    { print }' "$here/../../data/parts.json" >"$tmp/data/parts.json"
mkdir -p "$tmp/missions"
sed -e 's/"id": "stubby-wing"/"id": "wide"/' \
    -e "s/\"title\": \"The stubby wing\"/\"title\": \"$title\"/" \
    -e 's/"id": "glide"/"id": "滑空比"/' \
    "$here/../../missions/01-stubby-wing.json" >"$tmp/missions/wide.json"

width() { printf '%s' "$1" | LC_ALL=C.UTF-8 wc -L; }

# quit_game NAME: q, and q again when the game asks about unsaved changes.
quit_game() {
	keys q
	asked=0 i=0
	while [ $i -lt 100 ]; do
		scr=$(t capture-pane -p -t game)
		case $scr in
		*"rbt ended: 0"*)
			ok "$1"
			return 0
			;;
		*"changes that are not saved"*)
			[ $asked = 1 ] || keys q
			asked=1
			;;
		esac
		sleep 0.1
		i=$((i + 1))
	done
	bad "$1 (waited for 'rbt ended: 0')"
}

# hangar_shape NAME: the hangar's pane rows (3 to 19) are 80 columns, each
# with its three boxes' six sides (counted in UTF-8, where the drawing has
# none of them; in ASCII, where it has '|' too, at their columns); no row
# is wider than 80.
hangar_shape() {
	t capture-pane -p -t game >"$tmp/screen"
	bad_rows=""
	n=0
	while IFS= read -r row; do
		n=$((n + 1))
		w=$(width "$row")
		if [ "$w" -gt 80 ]; then
			bad_rows="$bad_rows $n(${w} columns)"
		elif [ $n -ge 3 ] && [ $n -le 19 ]; then
			if [ "$side" = '|' ]; then
				sides=$(printf '%s' "$row" | cut -c1,20,21,50,51,80 |
				    tr -d -c '|' | wc -c)
			else
				sides=$(printf '%s' "$row" | grep -o "$side" | wc -l)
			fi
			[ "$w" -eq 80 ] && [ "$sides" -eq 6 ] ||
			    bad_rows="$bad_rows $n(${w} columns, $sides sides)"
		fi
	done <"$tmp/screen"
	if [ -z "$bad_rows" ]; then
		ok "$1: every row within 80 columns, the panes' boxes whole"
	else
		bad "$1: every row within 80 columns, the panes' boxes whole (rows out of shape:$bad_rows)"
	fi
}

# screen_shape NAME: a screen of one box (the catalog, a designer, the
# flight): 24 rows of 80 columns, each between the box's sides.
screen_shape() {
	t capture-pane -p -t game >"$tmp/screen"
	bad_rows=""
	n=0
	while IFS= read -r row; do
		n=$((n + 1))
		w=$(width "$row")
		case $n in
		1) edges="^$top.*$top\$" ;;
		24) edges="^$bottom.*$bottom\$" ;;
		*) edges="^$side.*$side\$" ;;
		esac
		printf '%s\n' "$row" | grep -q -e "$edges" ||
		    w="$w, not between the sides"
		[ "$w" = 80 ] || bad_rows="$bad_rows $n($w)"
	done <"$tmp/screen"
	[ $n -eq 24 ] || bad_rows="$bad_rows ($n rows)"
	if [ -z "$bad_rows" ]; then
		ok "$1: 24 rows of 80 columns, each inside the box"
	else
		bad "$1: 24 rows of 80 columns, each inside the box (rows out of shape:$bad_rows)"
	fi
}

# --- A UTF-8 locale: the words drawn, cut by their columns ------------------
side='│' top='[┌┐]' bottom='[└┘]'
mkdir -p "$tmp/home/d/rbt"
cp -R "$tmp/missions" "$tmp/home/d/rbt/missions"
KEEP_HOME=1 start --data-dir "$tmp/data"
wait_for "the hangar opens" "Remove Before Takeoff - hangar"
keys ':' 'open wide' Enter
wait_for "the wide design opens, its name cut at a character with '...'" \
    "hangar - Ångström 練習機練習機.*\.\.\.$"
hangar_shape "the hangar with the wide design"
keys Down Right
wait_for "a change: the title still says it is not saved, the name cut shorter" \
    "hangar - Ångström 練習機.*\.\.\. (not saved)$"
hangar_shape "the hangar, the wide design changed"
keys ':' 'design' Enter
wait_for "the design's page names the wide wing" "翼の試作品"
keys Escape
wait_gone "the page closes" "Esc closes"
keys w
wait_for "the wing designer" "Wing designer: wing"
screen_shape "the designer of the wide wing"
keys Escape a
wait_for "the catalog, with the wide name in its grid" "翼の試作品"
screen_shape "the catalog with a wide name"
# The card of the wide part: it is the first wing.
i=0
while [ $i -lt 40 ] && ! t capture-pane -p -t game | grep -q "長い説明文"; do
	keys Down
	sleep 0.1
	i=$((i + 1))
done
wait_for "the wide part's card, its description wrapped" "長い説明文"
screen_shape "the catalog with the wide part's card"
keys Escape
wait_gone "back in the hangar" "The catalog:"
keys t Down Down Down Down Down
wait_for "the flight display, its title with the wide name cut" \
    "Flight: Ångström 練習機.*\.\.\.  *[0-9.]* s"
screen_shape "the flight of the wide design"
keys x Escape
wait_for "the debrief" "Debrief of the"
keys Escape
wait_gone "the hangar again" "Esc closes"
# The design has changes not saved: the first start warns, the same
# again goes ahead.
keys ':' 'mission start wide' Enter
wait_for "a mission over unsaved work warns first" \
    "has changes that are not saved"
keys ':' 'mission start wide' Enter
wait_for "a mission with a long wide title" "Mission wide"
keys Escape
wait_gone "its briefing's page closes" "Esc closes"
# Its title does not fit beside the state: the mission's id takes its
# place, not a title cut short.
wait_for "its line: the mission's id for the title, the state whole" \
    "^Mission wide: 0 of 3 met, not yet '滑空比' ('m' says)$"
hangar_shape "the hangar on the wide mission"
# Typed or pasted: a hidden character on the command line is shown too.
printf 'why \342\200\256abc' >"$tmp/rlo"
keys ':'
wait_for "the command line opens" "^rbt>"
t load-buffer -b rlo "$tmp/rlo"
t paste-buffer -d -b rlo -t game
wait_for "a pasted U+202E is shown as <U+202E> on the command line" \
    "^rbt> why <U+202E>abc$"
keys Escape
wait_gone "Esc leaves the line" "^rbt>"
quit_game "q quits"

# --- A locale that is not UTF-8: the same words as <U+XXXX> -------------------
side='|' top='+' bottom='+'
RBT_LOCALE=C KEEP_HOME=1 start --data-dir "$tmp/data"
wait_for "C locale: the hangar opens" "Remove Before Takeoff - hangar"
keys ':' 'open wide' Enter
wait_for "C locale: the design's name shown as <U+XXXX>" \
    "hangar - <U+00C5>ngstr<U+00F6>m <U+7DF4>"
no_mojibake "C locale: the hangar is plain ASCII"
hangar_shape "C locale: the hangar"
keys a
wait_for "C locale: the catalog's wide name as <U+XXXX>" "<U+7FFC><U+306E>"
no_mojibake "C locale: the catalog is plain ASCII"
screen_shape "C locale: the catalog"
keys Escape ':' 'mission start wide' Enter
wait_for "C locale: the mission's line" "Mission wide: 0 of 3 met"
keys Escape
wait_gone "C locale: its briefing's page closes" "Esc closes"
wait_for "C locale: its line, the requirement's id shown too" \
    "not yet '<U+6ED1><U+7A7A><U+6BD4>' ('m' says)$"
no_mojibake "C locale: the mission's line is plain ASCII"
hangar_shape "C locale: the hangar on the wide mission"
# The wide design changed, then a hang-up: the message after the hangar
# names it by the rule too.
keys ':' 'open wide' Enter
wait_for "C locale: the wide design again" "hangar - <U+00C5>ngstr<U+00F6>m"
keys Down Right
wait_for "C locale: a change" "(not saved)"
kill_game HUP
wait_for "C locale: a hang-up keeps the work" "rbt ended: 129"
wait_for "C locale: and says so, the design's name shown by the rule" \
    "'<U+00C5>ngstr<U+00F6>m <U+7DF4>"
no_mojibake "C locale: what is said after the hangar is plain ASCII"
