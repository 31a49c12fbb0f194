#!/bin/sh
# Checks the libraries and tools that building (and, with "test", testing) rbt
# needs; installs what is missing with apt-get when it runs as root or has
# passwordless sudo, and otherwise stops with one line naming the command.
#   tools/deps.sh build      the game itself
#   tools/deps.sh test       the game, plus what the test suites use
#   tools/deps.sh fuzz       the tests, plus clang and its libFuzzer
# Exit status 0 when everything is there (after installing), 1 otherwise.
set -u

group=${1:-build}

# pkg-config module -> Debian package
build_modules="libcjson:libcjson-dev ncursesw:libncurses-dev
menuw:libncurses-dev readline:libreadline-dev"
test_modules="cmocka:libcmocka-dev"
# command -> Debian package
build_tools="pkg-config:pkg-config cc:gcc make:make"
# strace kills saves at a chosen syscall (tests/faults.sh); groff, mandoc
# and man check and render the man page (tests/man.sh, tests/install.sh).
test_tools="tmux:tmux strace:strace groff:groff-base mandoc:mandoc man:man-db"
fuzz_tools="clang:clang"

modules=$build_modules
tools=$build_tools
if [ "$group" = test ] || [ "$group" = fuzz ]; then
	modules="$modules $test_modules"
	tools="$tools $test_tools"
fi
if [ "$group" = fuzz ]; then
	tools="$tools $fuzz_tools"
fi

# Whether clang can link a libFuzzer target (its runtime is a package of
# its own).
have_libfuzzer() {
	probe=$(mktemp -d) || return 1
	printf 'int LLVMFuzzerTestOneInput(const char *d, unsigned long n)\n{ (void)d; (void)n; return 0; }\n' >"$probe/p.c"
	clang -fsanitize=fuzzer "$probe/p.c" -o "$probe/p" >/dev/null 2>&1
	ok=$?
	rm -rf "$probe"
	return $ok
}

missing=""
add_missing() {
	case " $missing " in
	*" $1 "*) ;;
	*) missing="${missing:+$missing }$1" ;;
	esac
}

find_missing() {
	missing=""
	for pair in $tools; do
		command -v "${pair%%:*}" >/dev/null 2>&1 || add_missing "${pair#*:}"
	done
	for pair in $modules; do
		if ! command -v pkg-config >/dev/null 2>&1 ||
		    ! pkg-config --exists "${pair%%:*}" 2>/dev/null; then
			add_missing "${pair#*:}"
		fi
	done
	if [ "$group" = fuzz ] && command -v clang >/dev/null 2>&1 &&
	    ! have_libfuzzer; then
		add_missing "libclang-rt-$(clang -dumpversion | cut -d. -f1)-dev"
	fi
}

find_missing
[ -z "$missing" ] && exit 0

if [ "$(id -u)" = 0 ]; then
	sudo=""
elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then
	sudo="sudo"
else
	sudo="none"
fi

if [ "$sudo" = none ] || ! command -v apt-get >/dev/null 2>&1; then
	echo "rbt: missing build dependencies; install them with: sudo apt-get install $missing" >&2
	exit 1
fi

echo "rbt: installing missing build dependencies: $missing"
apt="$sudo env DEBIAN_FRONTEND=noninteractive apt-get -y -q -o DPkg::Lock::Timeout=300"
# shellcheck disable=SC2086
if ! $apt install $missing >/dev/null 2>&1; then
	# A fresh machine may have no package lists yet.
	$apt update >/dev/null 2>&1
	# shellcheck disable=SC2086
	if ! $apt install $missing; then
		echo "rbt: could not install $missing; install them with: sudo apt-get install $missing" >&2
		exit 1
	fi
fi

find_missing
if [ -n "$missing" ]; then
	echo "rbt: still missing after install: $missing; install them with: sudo apt-get install $missing" >&2
	exit 1
fi
exit 0
