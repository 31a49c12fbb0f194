#!/bin/sh
# Runs every test suite and ends with one line "N passed, N failed" over all
# of them; exits 1 when anything failed.
#   tests/run-suites.sh RBT_BINARY CMOCKA_PROGRAM...
# The cmocka programs count their own tests; each transcript in
# tests/transcripts (NAME.in piped into `rbt --text`, compared with NAME.out)
# counts as one test, and so does each check of tests/cli.sh, tests/man.sh
# (the man page), tests/install.sh (make install and uninstall),
# tests/faults.sh (saves killed, full and read-only disks), tests/hostile.sh
# (hostile files, tests/hostile), tests/sessions.sh (a whole session with
# speech on and under aviation units, each line checked for the other's
# units and symbols) and the scripts in tests/tui (the full-screen face in
# tmux).
#   tests/run-suites.sh --no-home RBT_BINARY CMOCKA_PROGRAM...
# runs only the cmocka programs and the transcripts, with HOME and the XDG
# folders unset, as on an account with no home: what the game says about
# it must be written whole. A transcript whose output is then not the same
# is compared with NAME.nohome.out instead.
set -u

no_home=0
if [ "${1:-}" = --no-home ]; then
	no_home=1
	shift
fi
bin=$1
case "$bin" in /*) ;; *) bin=./$bin ;; esac
shift
here=$(cd "$(dirname "$0")" && pwd)
passed=0
failed=0
log=$(mktemp)
# The player's own settings, designs and history stay out of the tests, and
# the tests out of them: each transcript and the command-line script get a
# home of their own, so a setting one changes cannot reach another.
home=$(mktemp -d)
fresh_home() {
	rm -rf "$home"
	mkdir -p "$home"
	if [ "$no_home" = 1 ]; then
		unset HOME XDG_CONFIG_HOME XDG_DATA_HOME XDG_STATE_HOME XDG_DATA_DIRS
		return
	fi
	export XDG_CONFIG_HOME="$home/config" XDG_DATA_HOME="$home/data" \
	    XDG_STATE_HOME="$home/state"
}
fresh_home
trap 'rm -f "$log"; rm -rf "$home"' EXIT
# Root keeps no recovery copies unless asked: CI runs the suites as root,
# and what a student gets is what is tested.
export RBT_RECOVERY_AS_ROOT=1

for prog in "$@"; do
	"$prog" >"$log" 2>&1
	rc=$?
	cat "$log"
	p=$(sed -n 's/^\[  PASSED  \] \([0-9]*\) test.*/\1/p' "$log" | tail -n 1)
	f=$(sed -n 's/^\[  FAILED  \] \([0-9]*\) test.*/\1/p' "$log" | tail -n 1)
	p=${p:-0}
	f=${f:-0}
	if [ "$rc" -ne 0 ] && [ "$f" -eq 0 ]; then
		echo "$prog: exited with status $rc before reporting (crash?)"
		f=1
	fi
	passed=$((passed + p))
	failed=$((failed + f))
done

for input in "$here"/transcripts/*.in; do
	[ -e "$input" ] || continue
	name=$(basename "$input" .in)
	expected="$here/transcripts/$name.out"
	if [ "$no_home" = 1 ] && [ -e "$here/transcripts/$name.nohome.out" ]; then
		expected="$here/transcripts/$name.nohome.out"
	fi
	fresh_home
	# The data directory's path depends on the checkout: written as DATA,
	# and the checkout's own folder left off absolute paths. A UTF-8
	# locale, as a transcript may hold a name past ASCII.
	if LC_ALL=C.UTF-8 "$bin" --text <"$input" 2>&1 | sed "s|${RBT_DATA_DIR:-//}|DATA|g;
	    s|$(pwd)/||g" | diff -u "$expected" - >"$log"; then
		echo "[       OK ] transcript $name"
		passed=$((passed + 1))
	else
		echo "[  FAILED  ] transcript $name: output differs from $expected"
		cat "$log"
		failed=$((failed + 1))
	fi
done

if [ "$no_home" = 1 ]; then
	echo "$passed passed, $failed failed (with no home)"
	[ "$failed" -eq 0 ]
	exit
fi

# The headless command line, run as a script would.
fresh_home
sh "$here/cli.sh" "$bin" >"$log" 2>&1
cat "$log"
passed=$((passed + $(grep -c '^\[       OK \] cli:' "$log")))
failed=$((failed + $(grep -c '^\[  FAILED  \] cli:' "$log")))

# The man page against the program's options, commands and keys; make
# install and uninstall into a temporary prefix, the installed copy run as
# a player would; saves killed, on a full disk and a read-only one; hostile
# files, one of each class; a whole session spoken and in aviation units
# (each script's lines start with its name).
for script in man install faults hostile sessions; do
	fresh_home
	sh "$here/$script.sh" "$bin" >"$log" 2>&1
	rc=$?
	cat "$log"
	passed=$((passed + $(grep -c "^\[       OK \] $script:" "$log")))
	failed=$((failed + $(grep -c "^\[  FAILED  \] $script:" "$log")))
	if [ "$rc" -ne 0 ]; then
		echo "[  FAILED  ] $script: tests/$script.sh exited with status $rc"
		failed=$((failed + 1))
	fi
done

# The full-screen face, driven in tmux; a script that says "# Locales:
# both" a second time in the C locale, where the boxes are ASCII and
# UTF-8 drawing cannot be shown.
for script in "$here"/tui/*.sh; do
	[ -e "$script" ] || continue
	locales=C.UTF-8
	grep -q '^# Locales: both$' "$script" && locales="C.UTF-8 C"
	for locale in $locales; do
		# Run by sh, whatever the file's mode; a script that reports
		# nothing at all has failed, not passed.
		TUI_LOCALE=$locale sh "$script" "$bin" >"$log" 2>&1
		cat "$log"
		p=$(grep -c '^\[       OK \] tui:' "$log")
		f=$(grep -c '^\[  FAILED  \] tui:' "$log")
		if [ "$p" -eq 0 ] && [ "$f" -eq 0 ]; then
			echo "[  FAILED  ] tui: $(basename "$script") reported nothing"
			f=1
		fi
		passed=$((passed + p))
		failed=$((failed + f))
	done
done

echo "$passed passed, $failed failed"
[ "$failed" -eq 0 ]
