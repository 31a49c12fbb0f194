#!/bin/sh
# A whole session (tests/sessions/whole.in: the tutorial, a mission, a
# flight, a debrief) played twice, once with 'speech on' and once with
# 'units aviation', and every line of each checked for what the other
# setting would have said: under aviation units no metric figure unless the
# aviation one stands beside it ("3 m (9.8 ft)") or the line gives an
# equation's numbers in SI by its label; with speech on no unit symbol after
# a number, no exponent, no typographic minus and no drawing. Commands
# quoted for the player to type are left out of both checks, as they must
# be typed as written. One line per check: "[       OK ] sessions: ..." or
# "[  FAILED  ] sessions: ...".
#
# Usage: tests/sessions.sh PATH/TO/rbt
bin=$1
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d) || exit 1
trap 'rm -rf "$tmp"' EXIT

ok() { echo "[       OK ] sessions: $1"; }
bad() { echo "[  FAILED  ] sessions: $1"; shift; for l in "$@"; do echo "    $l"; done; }

# Plays the session after a first line ($1), in a home of its own.
play() {
	rm -rf "$tmp/home" && mkdir -p "$tmp/home"
	{ echo "$1"; grep -v '^#' "$here/sessions/whole.in"; } |
	    XDG_CONFIG_HOME="$tmp/home/config" XDG_DATA_HOME="$tmp/home/data" \
	    XDG_STATE_HOME="$tmp/home/state" RBT_RECOVERY_AS_ROOT=1 \
	    LC_ALL=C.UTF-8 "$bin" --text 2>&1
}

# The lines as checked: the commands echoed after the prompt and the quoted
# commands to type taken out.
checked() {
	sed -E -e '/^> /d' -e "s/(^|[ (\"])'[^']*'/\\1/g" "$1"
}

# A check over the lines: $1 names it, $2 is the file, $3 the regular
# expression no line may match (after $4, a sed script that takes out what
# is allowed).
check() {
	if ! checked "$2" >"$tmp/lines" || ! sed -E "$4" "$tmp/lines" \
	    >"$tmp/kept" || [ ! -s "$tmp/kept" ]; then
		bad "$1" "the lines could not be prepared for the check"
		return
	fi
	grep -nE "$3" "$tmp/kept" >"$tmp/hits"
	if [ -s "$tmp/hits" ]; then
		bad "$1" "$(head -5 "$tmp/hits")"
	else
		ok "$1"
	fi
}

play "units aviation" >"$tmp/aviation"
play "speech on" >"$tmp/speech"

for f in aviation speech; do
	n=$(grep -c '' "$tmp/$f")
	if [ "$n" -gt 300 ] && grep -q "Hot and high, submitted" "$tmp/$f" &&
	    grep -q "Debrief of the Trainer flight" "$tmp/$f"; then
		ok "the $f session is played to its end ($n lines)"
	else
		bad "the $f session is played to its end" "$n lines" \
		    "$(tail -3 "$tmp/$f")"
	fi
done

num='(^|[^A-Za-z0-9_.])[0-9][0-9,]*(\.[0-9]+)?'
metric="$num ?(m|m/s|m/s2|km|km/h|kg|kg/h|kW|m2|N)([^A-Za-z0-9/_]|$)"
# Allowed under aviation: a metric figure with the other beside it, "3 m
# (9.8 ft" or "(300 m)", and an equation's numbers labelled SI.
m='(m|m/s|km|km/h|kg|kg/h|kW|m2|N)'
both="/\\(SI\\)/d; s#[0-9.]+ ?$m \\([0-9][^)]*\\)##g; s#\\([0-9.]+ ?$m\\)##g"
check "no metric figure under aviation units" "$tmp/aviation" "$metric" "$both"

symbols="$num ?(m|m/s|m/s2|m2|m3|ft|ft/min|ft2|km|km/h|NM|kt|kg|kg/h|kg/m3|lb|lbf|N|kW|hp|W/kg|hp/lb|deg|rad|rad/s|rpm|min|h|s|K|Pa|hPa)([^A-Za-z0-9/_]|$)"
check "no unit symbol after a number with speech on" "$tmp/speech" \
    "$symbols" ''
check "no percent sign with speech on" "$tmp/speech" '%' ''
check "no exponent with speech on" "$tmp/speech" '[0-9]e[+-]?[0-9]' ''
check "no typographic minus or degree sign with speech on" "$tmp/speech" \
    '−|°' ''
check "no drawing with speech on" "$tmp/speech" \
    '\|-{3,}|-{6,}|#{3,}|\*{4,}|\+-{4,}' ''
